// The calibration kinds end to end: a simulated hexapod as built calibrated back from its own
// measurement file, the paper's lateral stiffness, and every refusal of bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>

#include "common/config_error.h"
#include "sim/kinds/scenario.h"

namespace hexbench::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
const fs::path kExamples = fs::path(HEXBENCH_SOURCE_DIR) / "scenarios/examples/calibration";
const std::string kHexapod = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/hexapod.yaml";

// A cell of `table` by row (its first column's text) and column name.
double cell(const ResultTable& t, const std::string& row, const std::string& column) {
  std::size_t c = 0;
  while (c < t.columns.size() && t.columns[c].name != column) ++c;
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    if (t.rows[r][0].text == row) return t.rows[r][c].number;
  ADD_FAILURE() << t.name << " has no row " << row;
  return std::nan("");
}

const TextFile* fileOf(const ResultSet& r, const std::string& name) {
  for (const TextFile& f : r.files)
    if (f.name == name) return &f;
  return nullptr;
}

// A folder of its own with a measurement file, for scenarios that read one.
struct Folder {
  fs::path path = fs::temp_directory_path() / ("hexbench_calibration_" + std::to_string(::getpid()) + "_" +
                                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
  Folder() { fs::create_directories(path); }
  ~Folder() { fs::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return (path / name).string();
  }
};

std::string calibrationScenario(const std::string& parameters) {
  return "schema_version: 1\nkind: calibration\nhexapod: " + kHexapod + "\nparameters:\n" + parameters;
}

// Every problem the scenario's reading said, one per line.
std::string refusal(const std::string& text, const std::string& name) {
  try {
    const Scenario s = parseScenario(text, name);
    (void)s.job->run();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(CalibrationKinds, ASimulatedHexapodIsCalibratedBackFromItsMeasurementFile) {
  const Scenario built = loadScenario((kExamples / "as_built.yaml").string());
  const ResultSet truth = built.job->run();
  ASSERT_EQ(truth.failed_solves, 0) << truth.summary;
  ASSERT_NE(fileOf(truth, "measurements.csv"), nullptr);
  Folder folder;
  folder.write("measurements.csv", fileOf(truth, "measurements.csv")->text);
  std::ifstream example(kExamples / "calibration.yaml");
  std::stringstream text;
  text << example.rdbuf();
  std::string scenario = text.str();
  scenario.replace(scenario.find("hexapod: ../../hexapod.yaml"), 27, "hexapod: " + kHexapod);
  const ResultSet r = parseScenario(scenario, folder.write("calibration.yaml", scenario)).job->run();
  ASSERT_EQ(r.failed_solves, 0) << r.summary;
  ASSERT_NE(fileOf(r, "calibrated_hexapod.yaml"), nullptr);
  const ResultTable& validation = r.table("validation");
  // The nominal model is 7 σ off; calibrated, the held-out measurements fall to the noise level
  // (measured 0.95 σ; 1.3 allows for the 80 numbers' own scatter).
  EXPECT_GT(cell(validation, "held out", "rms_before_in_sigma"), 5.0);
  EXPECT_LT(cell(validation, "held out", "rms_after_in_sigma"), 1.3);
  // Every drawn home zero within its 95 % interval (each is identified to 1.3 % of its prior).
  const ResultTable& as_built = truth.table("as_built");
  const ResultTable& parameters = r.table("parameters");
  for (int leg = 1; leg <= 6; ++leg) {
    const std::string key = "legs[" + std::to_string(leg) + "].actuator.length_offset_mm";
    const double drawn = cell(as_built, key, "as_built");
    EXPECT_GT(drawn, cell(parameters, key, "ci95_low")) << key;
    EXPECT_LT(drawn, cell(parameters, key, "ci95_high")) << key;
    EXPECT_LT(cell(parameters, key, "sigma_over_prior"), 0.05) << key;
  }
  // The joints' sideways moves are what pushes and 3 mm moves cannot see: held at the prior.
  EXPECT_THAT(r.summary, HasSubstr("held at the prior"));
  const ResultTable& singular = r.table("singular_values");
  int held = 0;
  for (std::size_t k = 0; k < singular.rows.size(); ++k) held += singular.rows[k][2].text != "yes";
  EXPECT_GT(held, 20);
}

TEST(CalibrationKinds, ThePapersLateralStiffnessGivesTheHingesAxialFactor) {
  const ResultSet r = loadScenario((kExamples / "paper_lateral_hinges.yaml").string()).job->run();
  ASSERT_EQ(r.failed_solves, 0) << r.summary;
  const ResultTable& p = r.table("parameters");
  // 131.6 and 133.0 N/µm against 139.7 modelled: the hinges about 5 % softer in axial
  // (measured 0.9466 ± 0.0051 with σ 1 N/µm per stiffness).
  EXPECT_NEAR(cell(p, "hinge.axial_stiffness_N_per_m", "estimate"), 0.9466, 0.002);
  EXPECT_NEAR(cell(p, "hinge.axial_stiffness_N_per_m", "sigma"), 0.0051, 0.0005);
}

TEST(CalibrationKinds, BadInputIsRefusedWithFileLineAndValue) {
  Folder folder;
  const std::string identify =
      "  identify:\n    - {key: hinge.axial_stiffness_N_per_m, group: one, distribution: normal, sigma_percent: 20}\n";
  const auto with = [&](const std::string& csv, const std::string& more = "") {
    folder.write("m.csv", csv);
    return refusal(calibrationScenario("  measurements: m.csv\n" + identify + more), (folder.path / "c.yaml").string());
  };
  const std::string header = "id,type,force_x_N,stiffness_N_per_um,sigma_stiffness_N_per_um\n";
  EXPECT_THAT(with("id,type,t4_x_mm\n", "  targets_mm: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n"),
              AllOf(HasSubstr("m.csv:1:9"), HasSubstr("t4_x_mm"), HasSubstr("target 4 does not exist")));
  EXPECT_THAT(with("id,type,command_leg7_mm\n"), AllOf(HasSubstr("m.csv:1:9"), HasSubstr("leg 7 does not exist")));
  EXPECT_THAT(with(header + "a,stiffness,1000,131.6,0\n"), AllOf(HasSubstr("m.csv:2:"), HasSubstr("must be above 0")));
  EXPECT_THAT(with(header + "a,stiffness,1000,131.6,-1\n"), AllOf(HasSubstr("m.csv:2:"), HasSubstr("-1")));
  EXPECT_THAT(with("id,type,command_x_mm,force_x_N,stiffness_N_per_um,sigma_stiffness_N_per_um\na,stiffness,50,1000,131.6,1\n"),
              AllOf(HasSubstr("m.csv:2:"), HasSubstr("outside the hexapod's limits")));
  EXPECT_THAT(with(header + "a,stiffness,1000,0,1\n"), AllOf(HasSubstr("m.csv:2:"), HasSubstr("stiffness_N_per_um = 0")));
  EXPECT_THAT(with("id,type,command_x_mm,force_x_N,stiffness_N_per_um,sigma_stiffness_N_per_um\na,stiffness,20000,1000,131.6,1\n"),
              AllOf(HasSubstr("m.csv:2:"), HasSubstr("within 10 m of home")));
  EXPECT_THAT(with(header + "a,stiffness,1000,131.6,1\na,stiffness,1000,131.6,1\n"),
              AllOf(HasSubstr("m.csv:3:"), HasSubstr("is the id of")));
  // A key path that is not a number.
  folder.write("ok.csv", header + "a,stiffness,1000,131.6,1\n");
  const std::string left = folder.write("left.yaml", "include: " + kHexapod + "\nactuator:\n  screw_hand: left\n");
  EXPECT_THAT(refusal("schema_version: 1\nkind: calibration\nhexapod: " + left +
                          "\nparameters:\n  measurements: ok.csv\n  identify:\n    - {key: actuator.screw_hand, "
                          "distribution: normal, sigma_percent: 20}\n",
                      (folder.path / "c.yaml").string()),
              AllOf(HasSubstr("c.yaml:"), HasSubstr("actuator.screw_hand"), HasSubstr("not a number")));
  // Fewer measured numbers than parameters: refused with what they can tell.
  EXPECT_THAT(refusal(calibrationScenario("  measurements: ok.csv\n  identify:\n    - {key: \"legs[*].actuator.length_offset_mm\", "
                                          "distribution: normal, sigma_mm: 0.02}\n"),
                      (folder.path / "c.yaml").string()),
              AllOf(HasSubstr("c.yaml:"), HasSubstr("1 measured numbers in the fit identify at most 1 combinations of the 6"),
                    HasSubstr("singular values")));
}

TEST(CalibrationKinds, APlanWritesItsMeasurementsAsAFileToFillIn) {
  const ResultSet r = loadScenario((kExamples / "plan.yaml").string()).job->run();
  ASSERT_EQ(r.failed_solves, 0) << r.summary;
  EXPECT_EQ(r.table("plan").rows.size(), 12u);
  const TextFile* planned = fileOf(r, "planned_measurements.csv");
  ASSERT_NE(planned, nullptr);
  // 12 measurements and the header; no file name twice (a table is <name>.csv too).
  EXPECT_EQ(std::count(planned->text.begin(), planned->text.end(), '\n'), 14);
  for (const ResultTable& t : r.tables) EXPECT_NE(t.name + ".csv", planned->name);
  // The home zeros are told to a few % of their prior by 12 of the 96 candidates.
  const ResultTable& sigma = r.table("expected_sigma");
  EXPECT_LT(cell(sigma, "legs[1].actuator.length_offset_mm", "expected_over_prior"), 0.1);
}

TEST(CalibrationKinds, ModesThatCannotBeToldApartAreRefused) {
  // The symmetric hexapod's first two modes are a pair at 35.47 Hz.
  const std::string scenario = "schema_version: 1\nkind: measurement_simulation\nhexapod: " + kHexapod +
                               "\nparameters:\n  vary: [{key: hinge.axial_stiffness_N_per_m, distribution: normal, "
                               "sigma_percent: 10}]\n  commands: {elevations_deg: [90]}\n  measure: [frequency]\n  modes: [1]\n"
                               "  sigma_frequency_Hz: 0.05\n";
  EXPECT_THAT(refusal(scenario, (kExamples / "modes.yaml").string()),
              AllOf(HasSubstr("modes.yaml:8"), HasSubstr("mode 1 (35.47 Hz) is within 1 % of mode 2")));
}

TEST(CalibrationKinds, AFitThatDoesNotConvergeWritesNoCalibratedFile) {
  std::ifstream example(kExamples / "calibration.yaml");
  std::stringstream text;
  text << example.rdbuf();
  std::string scenario = text.str();
  scenario += "  max_iterations: 1\n";
  const ResultSet r = parseScenario(scenario, (kExamples / "calibration_stuck.yaml").string()).job->run();
  EXPECT_EQ(r.failed_solves, 1);
  EXPECT_EQ(fileOf(r, "calibrated_hexapod.yaml"), nullptr);
  EXPECT_THAT(r.summary, HasSubstr("did not converge"));
  for (const std::vector<Cell>& row : r.table("parameters").rows) EXPECT_FALSE(std::isfinite(row[4].number));
}

}  // namespace
}  // namespace hexbench::sim
