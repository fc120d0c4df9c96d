// notch_design refined by FEA (issue 27): each material's best design's throat iterated until the
// FEA's bending meets the target, checked against the FEA of the part the table names, and its
// input refused with key and value. A 20 mm notch at level 3 (a study of levels 1 to 3, about
// 1 s a part), cached in a folder of the test's own.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "common/config_error.h"
#include "common/units.h"
#include "hinge_model/notch_design.h"
#include "sim/config/fea_hinges.h"
#include "sim/kinds/scenario.h"

namespace hexbench::sim {
namespace {

using ::testing::HasSubstr;

const std::string kScenarios = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/";

// The paper's hinge stiffness, the radius held at 20 mm.
std::string scenario(const std::string& fea) {
  return "schema_version: 1\nkind: notch_design\nhexapod: hexapod.yaml\nparameters:\n"
         "  radius_min_mm: 20\n  radius_max_mm: 20\n  thickness_min_mm: 0.2\n  thickness_max_mm: 20\n"
         "  width_min_mm: 1\n  width_max_mm: 400\n  radii: 2\n" + fea;
}

std::string refusal(const std::string& fea) {
  try {
    (void)parseScenario(scenario(fea), kScenarios + "probe.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(NotchDesignFea, EachBestDesignIsRefinedToTheBendingTarget) {
  try {
    (void)hinge::findFeaTools();
  } catch (const hinge::FeaUnavailable& e) {
    GTEST_SKIP() << e.what();
  }
  std::string cache = (std::filesystem::temp_directory_path() / "hexbench_notch_fea_cache_XXXXXX").string();
  ASSERT_NE(mkdtemp(cache.data()), nullptr);
  ::setenv("HEXBENCH_FEA_CACHE", cache.c_str(), 1);
  ResultSet r;
  try {
    r = parseScenario(scenario("  fea: {land_mm: 2, level: 3}\n"), kScenarios + "probe.yaml").job->run();
  } catch (const std::exception& e) {
    ::unsetenv("HEXBENCH_FEA_CACHE");
    std::filesystem::remove_all(cache);
    FAIL() << e.what();
  }
  const ResultTable& designs = r.table("notch_design");
  const ResultTable& t = r.table("notch_design_fea");
  ASSERT_EQ(t.rows.size(), designs.rows.size());
  EXPECT_EQ(r.solves, int(t.rows.size()));
  EXPECT_EQ(r.failed_solves, 0);
  const double stop = 2.5 * units::kDeg;
  for (std::size_t row = 0; row < t.rows.size(); ++row) {
    ASSERT_EQ(t.status[row], "ok") << row;
    const hinge::Material m = hinge::materialByName(t.cell(row, "material").text);
    const double bending = t.cell(row, "bending_Nm_per_rad").number;
    EXPECT_NEAR(bending / 1.17e3, 1.0, hinge::kFeaRefinementTolerance);
    // The FEA of the part the row names, asked again (from the cache): the row's figures are its.
    const hinge::CircularNotch notch{t.cell(row, "radius_mm").number * 1e-3, 0.0, t.cell(row, "width_mm").number * 1e-3};
    const hinge::HingeGeometry part = hinge::notchPart(notch, t.cell(row, "min_thickness_mm").number * 1e-3, 2e-3);
    const hinge::FeaHingeResult& fea = *feaHinge(part, m, stop, 3);
    EXPECT_DOUBLE_EQ(bending, 1.0 / (fea.compliance(hinge::kBendX, hinge::kBendX) + fea.compliance(hinge::kBendY, hinge::kBendY)));
    EXPECT_DOUBLE_EQ(t.cell(row, "axial_N_per_m").number, 0.5 / fea.compliance(hinge::kAxial, hinge::kAxial));
    EXPECT_DOUBLE_EQ(t.cell(row, "torsion_Nm_per_rad").number, 0.5 / fea.compliance(hinge::kTorsion, hinge::kTorsion));
    EXPECT_DOUBLE_EQ(t.cell(row, "shear_N_per_m").number,
                     1.0 / (fea.compliance(hinge::kShearX, hinge::kShearX) + fea.compliance(hinge::kShearY, hinge::kShearY)));
    EXPECT_DOUBLE_EQ(t.cell(row, "safety_factor").number, m.yield_strength / fea.stop_stress_x);
    // Against docs/physics.md's closed forms and FEA: at t/R ≈ 0.17 the closed forms' bending is
    // within 2.4 % of the FEA's (0.976 at t/R = 0.1, 1.019 at 0.2), so with k ∝ t^2.5 the FEA's
    // throat is within 1 % of theirs; the stiff axis's share (7 % of the compliance, 9 to 17 % off
    // in the FEA) and the 2 mm lands add about 1 %. Measured 1.014 and 0.990; held to 3 %.
    const double closed = t.cell(row, "closed_form_min_thickness_mm").number, refined = t.cell(row, "min_thickness_mm").number;
    std::printf("%s: throat %.4f mm by the closed forms, %.4f mm by FEA in %d solves; axial %.4g of the target\n",
                m.name.c_str(), closed, refined, int(t.cell(row, "fea_solves").number), t.cell(row, "axial_over_target").number);
    EXPECT_NEAR(refined / closed, 1.0, 0.03);
    // The FEA's axial falls short of the target, as the closed forms' axial is stiff.
    EXPECT_LT(t.cell(row, "axial_over_target").number, 1.0);
  }
  ::unsetenv("HEXBENCH_FEA_CACHE");
  std::filesystem::remove_all(cache);
}

TEST(NotchDesignFea, BadInputIsSaidWithItsKey) {
  EXPECT_THAT(refusal("  fea: {level: 4}\n"), HasSubstr("parameters.fea.land_mm"));
  EXPECT_THAT(refusal("  fea: {land_mm: 5, levle: 4}\n"), HasSubstr("parameters.fea.levle"));
  EXPECT_THAT(refusal("  fea: {land_mm: 5, level: 2}\n"), HasSubstr("parameters.fea.level = 2"));
  EXPECT_THAT(refusal("  fea: {land_mm: 0, level: 4}\n"), HasSubstr("parameters.fea.land_mm = 0"));
}

}  // namespace
}  // namespace hexbench::sim
