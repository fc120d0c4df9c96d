// A hinge given by its geometry in the hexapod file (issue 27): what is refused before any FEA,
// with file, line, key and value, and what a machine without gmsh or ccx says.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <stdlib.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <Eigen/LU>

#include "common/config_error.h"
#include "hinge_model/hinge_geometry.h"
#include "sim/config/fea_hinges.h"
#include "sim/config/hexapod_reader.h"
#include "sim/config/yaml_reader.h"

namespace hexbench::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::Contains;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const std::string kDefaultPath = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/hexapod.yaml";

// The default hexapod with its hinge given by `geometry` (a YAML map, indented under hinge:) in
// place of its stiffness and stress keys.
std::string withGeometry(const std::string& geometry) {
  std::ifstream in(kDefaultPath);
  std::ostringstream read;
  read << in.rdbuf();
  std::string text = read.str();
  const auto stiffness_from = text.find("  axial_stiffness_N_per_m: 3.15e8");
  text.erase(stiffness_from, text.find("  # stiffness_matrix_SI") - stiffness_from);
  const auto stress_from = text.find("  stress_at_limit_MPa: 574");
  text.erase(stress_from, text.find("  pivot_drift_along_m_per_rad") - stress_from);
  return text.replace(text.find("  # stiffness_matrix_SI"), 0, "  geometry: " + geometry + "\n");
}

std::vector<std::string> problemsOf(const std::string& text) {
  YamlDocument doc = YamlDocument::parse(text, "h.yaml");
  YamlMap root = doc.root();
  (void)readHexapodConfig(doc, root);
  std::vector<std::string> out;
  for (const ConfigProblem& p : doc.problems()) out.push_back(p.format());
  return out;
}

const std::string kSmall = "{kind: two_axis_square, radius_mm: 4, throat_mm: 1.5, side_mm: 6, notch_distance_mm: 10, land_mm: 3";

// Everything that cannot be meshed is refused while reading, before gmsh is asked anything.
TEST(FeaHingeConfig, AGeometryThatCannotBeMeshedIsRefusedWithItsValue) {
  EXPECT_THAT(problemsOf(withGeometry(kSmall + ", throat_mm: 0}")),
              Contains(HasSubstr("hinge.geometry.throat_mm")));
  EXPECT_THAT(problemsOf(withGeometry("{kind: two_axis_square, radius_mm: 4, throat_mm: 1.5, side_mm: 6, notch_distance_mm: 7, land_mm: 3}")),
              ElementsAre(HasSubstr("notch distance = 7 mm: the notches cross; at least 2 radius = 8 mm")));
  EXPECT_THAT(problemsOf(withGeometry("{kind: single_notch, radius_mm: 4, throat_mm: 1, width_mm: 5, thickness_mm: 12, land_mm: 3}")),
              ElementsAre(HasSubstr("thickness = 12 mm: more than throat + 2 radius = 9 mm")));
  EXPECT_THAT(problemsOf(withGeometry("{kind: hourglass, radius_mm: 4, throat_mm: 1, land_mm: 3}")),
              Contains(HasSubstr("hinge.geometry.kind = hourglass")));
  // A key of another kind is not read as this one's.
  EXPECT_THAT(problemsOf(withGeometry(kSmall + ", diameter_mm: 6}")), Contains(HasSubstr("diameter_mm")));
  EXPECT_THAT(problemsOf(withGeometry(kSmall + ", fea_level: 2}")), Contains(HasSubstr("hinge.geometry.fea_level = 2")));
  // Geometry and another form of the stiffness are not both given.
  std::string both = withGeometry(kSmall + "}");
  both.replace(both.find("  rotation_limit_deg"), 0, "  bending_stiffness_Nm_per_rad: 1000\n");
  EXPECT_THAT(problemsOf(both), Contains(HasSubstr("give either geometry or this key, not both")));
}

// A machine without gmsh says which Debian packages the hinge needs (the command line exits 2),
// and nothing else of the file is affected.
TEST(FeaHingeConfig, WithoutGmshTheProblemNamesTheDebianPackages) {
  const char* path = std::getenv("PATH");
  const std::string saved = path != nullptr ? path : "";
  std::string name = (fs::temp_directory_path() / "hexbench_no_tools_XXXXXX").string();
  ASSERT_NE(mkdtemp(name.data()), nullptr);
  const fs::path empty = name;
  ::setenv("PATH", empty.c_str(), 1);
  const std::vector<std::string> problems = problemsOf(withGeometry(kSmall + "}"));
  ::setenv("PATH", saved.c_str(), 1);
  fs::remove_all(empty);
  EXPECT_THAT(problems, ElementsAre(AllOf(HasSubstr("hinge.geometry"), HasSubstr("apt-get install gmsh calculix-ccx"))));
}

// Where gmsh and ccx are installed: the FEA's 6×6 is every base hinge's, and every platform
// hinge's turned end for end (its first notch toward the platform), and the record of it says so.
TEST(FeaHingeConfig, ThePlatformHoldsTheSamePartTurnedEndForEnd) {
  try {
    (void)hinge::findFeaTools();
  } catch (const hinge::FeaUnavailable& e) {
    GTEST_SKIP() << e.what();
  }
  std::string name = (fs::temp_directory_path() / "hexbench_fea_cache_XXXXXX").string();
  ASSERT_NE(mkdtemp(name.data()), nullptr);
  ::setenv("HEXBENCH_FEA_CACHE", name.c_str(), 1);
  YamlDocument doc = YamlDocument::parse(withGeometry(kSmall + ", fea_level: 3}"), "h.yaml");
  YamlMap root = doc.root();
  const HexapodConfig c = readHexapodConfig(doc, root);
  ::unsetenv("HEXBENCH_FEA_CACHE");
  ASSERT_TRUE(doc.problems().empty()) << doc.problems()[0].format();
  ASSERT_EQ(c.fea_hinges.size(), 1u);
  const hinge::Matrix6d& K = c.fea_hinges[0].second->stiffness;
  hinge::Vector6d t;
  t << 1, -1, -1, 1, -1, -1;
  for (int leg = 0; leg < 6; ++leg) {
    EXPECT_TRUE(c.baseHinge(leg).parameters().stiffness.matrix().isApprox(K, 1e-12));
    EXPECT_TRUE(c.platformHinge(leg).parameters().stiffness.matrix().isApprox(t.asDiagonal() * K * t.asDiagonal(), 1e-12));
    EXPECT_FALSE(c.legDiffers(leg));  // the turned hinge is the shared one at the platform
  }
  // The bend about x turns about the first notch: toward the base at the base (z < 0), toward the
  // platform at the platform.
  const hinge::Matrix6d C_base = K.inverse(), C_platform = (t.asDiagonal() * K * t.asDiagonal()).inverse();
  EXPECT_LT(C_base(hinge::kShearY, hinge::kBendX) / C_base(hinge::kBendX, hinge::kBendX), 0.0);
  EXPECT_GT(C_platform(hinge::kShearY, hinge::kBendX) / C_platform(hinge::kBendX, hinge::kBendX), 0.0);
  // The result was cached under its key, in the folder given.
  EXPECT_TRUE(fs::exists(fs::path(name) / ("fea-" + c.fea_hinges[0].second->cache_key + ".txt")));
  fs::remove_all(name);
}

// One leg's base hinge given by its geometry: that hinge alone takes the FEA's 6×6 (the same
// part and level as the test above, so the process's memo solves it once), the other eleven keep
// the shared stiffness, and the record lists it under the leg's key.
TEST(FeaHingeConfig, OneLegsHingeGivenByItsGeometryIsThatHingesAlone) {
  try {
    (void)hinge::findFeaTools();
  } catch (const hinge::FeaUnavailable& e) {
    GTEST_SKIP() << e.what();
  }
  std::ifstream in(kDefaultPath);
  std::ostringstream read;
  read << in.rdbuf();
  const std::string text = read.str() + "legs:\n  - leg: 3\n    hinge_base: {geometry: " + kSmall + ", fea_level: 3}}\n";
  std::string name = (fs::temp_directory_path() / "hexbench_fea_cache_XXXXXX").string();
  ASSERT_NE(mkdtemp(name.data()), nullptr);
  ::setenv("HEXBENCH_FEA_CACHE", name.c_str(), 1);
  YamlDocument doc = YamlDocument::parse(text, "h.yaml");
  YamlMap root = doc.root();
  const HexapodConfig c = readHexapodConfig(doc, root);
  ::unsetenv("HEXBENCH_FEA_CACHE");
  fs::remove_all(name);
  ASSERT_TRUE(doc.problems().empty()) << doc.problems()[0].format();
  ASSERT_EQ(c.fea_hinges.size(), 1u);
  EXPECT_THAT(c.fea_hinges[0].first, HasSubstr("hinge_base"));
  const hinge::Matrix6d& K = c.fea_hinges[0].second->stiffness;
  EXPECT_TRUE(c.baseHinge(2).parameters().stiffness.matrix().isApprox(K, 1e-12));
  EXPECT_TRUE(c.legDiffers(2));
  const hinge::Matrix6d shared = c.baseHinge(0).parameters().stiffness.matrix();
  EXPECT_FALSE(shared.isApprox(K, 1e-3));
  for (int leg = 0; leg < 6; ++leg) {
    EXPECT_TRUE(c.platformHinge(leg).parameters().stiffness.matrix().isApprox(shared, 1e-12)) << leg;
    if (leg != 2) {
      EXPECT_TRUE(c.baseHinge(leg).parameters().stiffness.matrix().isApprox(shared, 1e-12)) << leg;
      EXPECT_FALSE(c.legDiffers(leg)) << leg;
    }
  }
}

}  // namespace
}  // namespace hexbench::sim
