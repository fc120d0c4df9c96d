// The table3 kind's explanation (issue 15): the sag at home and what each move adds, the reason
// for each row outside a bound, and the sag no geometry can beat, checked another way.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/text.h"
#include "common/units.h"
#include "kinematics/stiffness.h"
#include "sim/kinds/moves.h"
#include "sim/kinds/scenario.h"

namespace hexbench::sim {
namespace {

using ::testing::HasSubstr;

const std::string kScenarios = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/";

const ResultTable& tableNamed(const ResultSet& r, const std::string& name) {
  for (const ResultTable& t : r.tables)
    if (t.name == name) return t;
  throw std::runtime_error("no table " + name);
}

int columnOf(const ResultTable& t, const std::string& name) {
  for (std::size_t c = 0; c < t.columns.size(); ++c)
    if (t.columns[c].name == name) return int(c);
  throw std::runtime_error("no column " + name);
}

// Every row: the whole is the sagged home and the move together (the triangle inequality, exact
// in absolute values), the verdict from the sagged home follows from the move's own part, and
// each row outside a bound says why with its numbers.
TEST(Table3Explained, SplitsEveryErrorIntoSagAtHomeAndTheMove) {
  const Scenario s = loadScenario(kScenarios + "table3.yaml");
  const ResultSet r = s.job->run();
  const ResultTable& t = tableNamed(r, "table3_explained");
  ASSERT_EQ(t.rows.size(), 12u);
  int outside = 0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& row = t.rows[i];
    const bool translation = i % 6 < 3;
    const std::string e = translation ? "_um" : "_arcsec", p = translation ? "_arcsec" : "_um";
    const double error = row[std::size_t(columnOf(t, "error" + e))].number;
    const double home = row[std::size_t(columnOf(t, "home_error" + e))].number;
    const double move = row[std::size_t(columnOf(t, "move_error" + e))].number;
    const double parasitic = row[std::size_t(columnOf(t, "parasitic" + p))].number;
    const double parasitic_move = row[std::size_t(columnOf(t, "move_parasitic" + p))].number;
    ASSERT_TRUE(std::isfinite(error)) << i;
    EXPECT_LE(error, home + move + 1e-12) << i;
    EXPECT_GE(error, std::abs(home - move) - 1e-12) << i;
    const double bound_e = row[std::size_t(columnOf(t, translation ? "paper_bound_um" : "paper_bound_arcsec"))].number;
    const double bound_p = row[std::size_t(columnOf(t, translation ? "paper_bound_arcsec" : "paper_bound_um"))].number;
    EXPECT_EQ(row[std::size_t(columnOf(t, "within_from_sagged_home"))].text,
              move < bound_e && parasitic_move < bound_p ? "yes" : "no") << i;
    const bool within = error < bound_e && parasitic < bound_p;
    EXPECT_EQ(row[std::size_t(columnOf(t, "within_paper_bounds"))].text, within ? "yes" : "no") << i;
    const std::string& why = row[std::size_t(columnOf(t, "why"))].text;
    EXPECT_EQ(why.empty(), within) << i << ": " << why;
    if (!within) {
      ++outside;
      EXPECT_THAT(why, HasSubstr("at home the structure already sags"));
      EXPECT_THAT(why, HasSubstr("the move adds"));
    }
  }
  // The default hexapod: the seven rows table3 finds outside the bounds are all the sag's.
  EXPECT_EQ(outside, 7);
  EXPECT_THAT(r.summary, HasSubstr("12 of 12 within the bounds measured from the sagged home"));
}

// The floor, built another way: the trace of the translational block of the analytic K
// (kinematics::stiffnessMatrix, with each leg's series stiffness and screw-torsion coupling) is
// the sum of the legs' stiffness for any layout, and the compliant model's payload sag is above
// m g / (trace - K_x - K_y) with its own lateral stiffness, for the default hexapod and an
// asymmetric one. Measured: default 17.97 um against a floor of 17.94 um.
TEST(Table3Explained, NoGeometryBeatsTheSagFloor) {
  for (const std::string& hexapod : {kScenarios + "hexapod.yaml", kScenarios + "examples/asymmetric_hexapod.yaml"}) {
    const Scenario s = parseScenario("schema_version: 1\nkind: table3\nhexapod: " + hexapod +
                                         "\nparameters: {translation_mm: 1, rotation_deg: 0.1}\n",
                                     kScenarios + "probe.yaml");
    const HexapodConfig& h = s.context.hexapod;
    kinematics::Vector6d k;
    for (int i = 0; i < 6; ++i) {
      const auto& b = h.baseHinge(i).parameters().stiffness;
      const auto& p = h.platformHinge(i).parameters().stiffness;
      const double lead = h.legActuator(i).screw_lead / (2 * units::kPi);
      k[i] = 1.0 / (1.0 / b(hinge::kAxial, hinge::kAxial) + 1.0 / p(hinge::kAxial, hinge::kAxial) +
                    1.0 / h.legActuatorStiffness(i) +
                    lead * lead * (1.0 / b(hinge::kTorsion, hinge::kTorsion) + 1.0 / p(hinge::kTorsion, hinge::kTorsion)));
    }
    const kinematics::HexapodGeometry geometry = h.geometry();
    const kinematics::Matrix6d K = kinematics::stiffnessMatrix(geometry, geometry.homePose(), k);
    const double trace = K.topLeftCorner<3, 3>().trace();
    // The identity; measured 0 and 1.3e-16 relative (rounding), allowed 2e-15.
    EXPECT_NEAR(trace, k.sum(), 2e-15 * k.sum());
    const CompliantModel alone(h, ModelOptions{});
    ModelWorkspace workspace(alone);
    const double lateral = (pushStiffness(workspace, 0, 1000.0) + pushStiffness(workspace, 1, 1000.0)) * units::kNPerUm;
    const double floor_um = h.payload.mass * 9.80665 / (k.sum() - lateral) / units::kUm;
    const ResultSet r = s.job->run();
    const ResultTable& t = tableNamed(r, "table3_explained");
    const int home = columnOf(t, "home_error_um");
    const double sag = t.rows[8][std::size_t(home)].number - t.rows[2][std::size_t(home)].number;  // z move, loaded - alone
    EXPECT_GT(sag, floor_um) << hexapod;
    // The note prints the floor the test computed (the same push, the same legs).
    EXPECT_THAT(t.notes, HasSubstr("sags at least " + formatNumber(floor_um, 4) + " um"));
    if (h.isDefaultHexapod()) {
      EXPECT_LT(sag, 1.01 * floor_um);  // the default hexapod is near the floor (0.17 % above)
      EXPECT_THAT(t.notes, HasSubstr("against the paper's < 17.20 um"));
    }
  }
}

}  // namespace
}  // namespace hexbench::sim
