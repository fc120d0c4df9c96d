// hexbench init (issue 25): a new folder with a commented hexapod file, every value a template
// value marked as an assumption, and one scenario per kind that runs on it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "common/files.h"
#include "sim/app/hexapod_template.h"
#include "sim/config/hexapod_reader.h"
#include "sim/kinds/scenario.h"
#include "tests/sim/app/run_command.h"

namespace hexbench::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using hexbench::testing::runHexbench;
const fs::path kSource = HEXBENCH_SOURCE_DIR;

class Init : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hexbench_init_test_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// The template's values are the default hexapod's (an independent source: scenarios/hexapod.yaml),
// in either form: the same hinge centres, hinges and bodies.
TEST_F(Init, TheTemplateIsTheDefaultHexapodInEitherForm) {
  const HexapodConfig reference = loadHexapodConfig((kSource / "scenarios" / "hexapod.yaml").string());
  for (const bool joints : {false, true}) {
    const fs::path file = dir_ / (joints ? "joints.yaml" : "symmetric.yaml");
    writeFileAtomically(file.string(), hexapodTemplate("mine", joints));
    const HexapodConfig h = loadHexapodConfig(file.string());
    EXPECT_EQ(h.joints.has_value(), joints);
    const kinematics::ExplicitParameters a = h.coordinates(), b = reference.coordinates();
    for (std::size_t i = 0; i < a.p_BoBi_B.size(); ++i) {
      // The joints are written to 1 nm (six decimals in mm).
      EXPECT_LE((a.p_BoBi_B[i] - b.p_BoBi_B[i]).norm(), joints ? 1e-9 : 0.0) << i;
      EXPECT_LE((a.home_pose.head<3>() + a.p_PoAi_P[i] - b.home_pose.head<3>() - b.p_PoAi_P[i]).norm(), joints ? 1e-9 : 0.0) << i;
    }
    EXPECT_EQ(h.hinge.parameters().stiffness.matrix(), reference.hinge.parameters().stiffness.matrix());
    EXPECT_EQ(h.hinge.vonMisesAtStop(), reference.hinge.vonMisesAtStop());
    EXPECT_EQ(h.platform.mass, reference.platform.mass);
    EXPECT_EQ(h.payload.principal_inertia, reference.payload.principal_inertia);
    EXPECT_EQ(h.drive.encoder_counts_per_rev, reference.drive.encoder_counts_per_rev);
    EXPECT_EQ(h.leg_bodies.housing_mass, reference.leg_bodies.housing_mass);
    // Every value is an assumption that says it is a template value: all but the two pivot
    // drifts and the magnetic scale (zero: none) and the schema version; 41 in the symmetric
    // form (six geometry keys), 37 in the joints form (two joint lists).
    std::size_t templated = 0;
    for (const Assumption& x : h.assumptions) templated += x.reason.find("template value") != std::string::npos ? 1u : 0u;
    EXPECT_EQ(templated, h.assumptions.size());
    EXPECT_EQ(templated, joints ? 37u : 41u);
    // No requirement until the engineer declares one.
    EXPECT_TRUE(h.requirements.empty());
    EXPECT_TRUE(h.requirements.references.empty());
  }
}

TEST_F(Init, WritesANewFolderWhoseScenariosRunAndNeverReplacesOne) {
  const fs::path folder = dir_ / "m2";
  const auto run = runHexbench({"init", folder.string(), "--joints"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("next: edit"));
  for (const char* f : {"hexapod.yaml", "table3.yaml", "moves.yaml", "monte_carlo.yaml", "pointing_model.csv",
                        "moves_pointing_model.yaml"})
    EXPECT_TRUE(fs::exists(folder / f)) << f;
  std::size_t scenarios = 0;
  for (const auto& entry : fs::directory_iterator(folder))
    scenarios += entry.path().extension() == ".yaml" && isScenarioFile(entry.path().string()) ? 1u : 0u;
  EXPECT_EQ(scenarios, scenarioKinds().size() + 1);  // one per kind, and the pointing model's moves
  const auto check = runHexbench({"check", folder.string()});
  EXPECT_EQ(check.exit_code, 0) << check.output;
  // The symmetric template is the default hexapod: table3 on it gives the golden numbers, and says
  // that no requirement is declared. (The joints form's centres are written to 1 nm, which moves
  // the errors by about that.)
  const fs::path symmetric = dir_ / "m2s";
  ASSERT_EQ(runHexbench({"init", symmetric.string()}).exit_code, 0);
  const auto ran = runHexbench({"run", (symmetric / "table3.yaml").string(), "--out", (dir_ / "out").string()});
  ASSERT_EQ(ran.exit_code, 0) << ran.output;
  EXPECT_THAT(ran.output, HasSubstr("no requirement declared"));
  // The pose-error figures of every row against the golden table3, to its tolerance (2e-9 um or
  // arcsec: the template's numbers read to the same values, and the solves differ in their last
  // digits only).
  const auto cells = [](const std::string& csv) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream lines(csv);
    for (std::string line; std::getline(lines, line);) {
      std::vector<std::string> row;
      std::istringstream fields(line);
      for (std::string f; std::getline(fields, f, ',');) row.push_back(f);
      rows.push_back(row);
    }
    return rows;
  };
  const auto mine = cells(readFile((dir_ / "out" / "table3" / "table3.csv").string()).value());
  const auto golden = cells(readFile((kSource / "results" / "golden" / "table3" / "table3.csv").string()).value());
  ASSERT_EQ(mine.size(), golden.size());
  for (std::size_t r = 1; r < mine.size(); ++r)
    for (std::size_t k = 2; k < 12; ++k) {
      if (golden[r][k].empty()) {
        EXPECT_TRUE(mine[r][k].empty());
        continue;
      }
      EXPECT_NEAR(std::stod(mine[r][k]), std::stod(golden[r][k]), 2e-9) << mine[0][k] << " row " << r;
    }
  // A second init of the same name changes nothing and says why.
  const auto again = runHexbench({"init", folder.string()});
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_THAT(again.output, HasSubstr("already exists: init writes a new folder and never replaces one"));
  EXPECT_THAT(readFile((folder / "hexapod.yaml").string()).value(), HasSubstr("joints:"));
  EXPECT_EQ(runHexbench({"init", (dir_ / "x").string(), "--joints", "--symmetric"}).exit_code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "x"));
  // A trailing slash names the same folder; a name that is no plain folder name, a missing parent
  // or an unwritable one is refused with exit 2 and leaves nothing behind.
  EXPECT_EQ(runHexbench({"init", (dir_ / "slash").string() + "/"}).exit_code, 0);
  EXPECT_TRUE(fs::exists(dir_ / "slash" / "hexapod.yaml"));
  for (const std::string& bad : {(dir_ / "a\nb").string(), (dir_ / "no" / "such" / "m2").string(), std::string("/proc/m2")}) {
    const auto refused = runHexbench({"init", bad});
    EXPECT_EQ(refused.exit_code, 2) << bad << ": " << refused.output;
    EXPECT_THAT(refused.output, HasSubstr("hexbench init: ")) << bad;
  }
  EXPECT_FALSE(fs::exists(dir_ / "no"));
  std::size_t left = 0;  // no staging folder left behind
  for (const auto& entry : fs::directory_iterator(dir_)) left += entry.path().filename().string().rfind(".", 0) == 0 ? 1u : 0u;
  EXPECT_EQ(left, 0u);
}

}  // namespace
}  // namespace hexbench::sim
