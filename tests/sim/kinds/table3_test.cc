// The table3 kind's explanation (issue 15): the sag at home and what each move adds, the reason
// for each row outside a bound, and the sag no geometry can beat, checked another way.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/text.h"
#include "common/units.h"
#include "kinematics/stiffness.h"
#include "sim/kinds/table3_moves.h"
#include "sim/kinds/scenario.h"

namespace hexbench::sim {
namespace {

using ::testing::HasSubstr;

const std::string kScenarios = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/";

// Every row: the whole is the sagged home and the move together (the triangle inequality, exact
// in absolute values), the verdict from the sagged home follows from the move's own part, and
// each row outside a bound says why with its numbers.
TEST(Table3Explained, SplitsEveryErrorIntoSagAtHomeAndTheMove) {
  const Scenario s = loadScenario(kScenarios + "table3.yaml");
  const ResultSet r = s.job->run();
  const ResultTable& t = r.table("table3_explained");
  ASSERT_EQ(t.rows.size(), 12u);  // two loads, six moves
  int outside = 0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    // A translation move is named by its axis: "x 6 mm", "gamma 0.6 deg".
    const std::string axis = t.cell(i, "move").text.substr(0, t.cell(i, "move").text.find(' '));
    const bool translation = axis == "x" || axis == "y" || axis == "z";
    const std::string e = translation ? "_um" : "_arcsec", p = translation ? "_arcsec" : "_um";
    const double error = t.cell(i, "error" + e).number;
    const double home = t.cell(i, "home_error" + e).number;
    const double move = t.cell(i, "move_error" + e).number;
    const double parasitic = t.cell(i, "parasitic" + p).number;
    const double parasitic_move = t.cell(i, "move_parasitic" + p).number;
    ASSERT_TRUE(std::isfinite(error)) << i;
    EXPECT_LE(error, home + move + 1e-12) << i;
    EXPECT_GE(error, std::abs(home - move) - 1e-12) << i;
    const double bound_e = t.cell(i, translation ? "required_um" : "required_arcsec").number;
    const double bound_p = t.cell(i, translation ? "required_arcsec" : "required_um").number;
    EXPECT_EQ(t.cell(i, "meets_from_sagged_home").text, move <= bound_e && parasitic_move <= bound_p ? "yes" : "no") << i;
    // (The default hexapod's safety factors at the moves are all above its requirement.)
    const bool within = error <= bound_e && parasitic <= bound_p;
    EXPECT_EQ(t.cell(i, "meets_requirements").text, within ? "yes" : "no") << i;
    const std::string& why = t.cell(i, "why").text;
    EXPECT_EQ(why.empty(), within) << i << ": " << why;
    if (!within) {
      ++outside;
      EXPECT_THAT(why, HasSubstr("at home the structure already sags"));
      EXPECT_THAT(why, HasSubstr("the move adds"));
    }
  }
  // The rows outside the bounds are the ones table3 itself finds outside (the same solves), and
  // every one of them is the sag's: measured from the sagged home, all twelve are within.
  const ResultTable& table3 = r.table("table3");
  int outside_table3 = 0;
  for (std::size_t i = 0; i < table3.rows.size(); ++i) outside_table3 += table3.cell(i, "meets_requirements").text == "no";
  EXPECT_GT(outside, 0);
  EXPECT_EQ(outside, outside_table3);
  EXPECT_THAT(r.summary, HasSubstr(std::to_string(12 - outside) + " of 12 converged moves meet this hexapod's requirements"));
  EXPECT_THAT(r.summary, HasSubstr("12 of 12 meet them measured from the sagged home"));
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
    const ResultTable& t = r.table("table3_explained");
    // The z move's home error, loaded minus alone.
    const auto home_z = [&](const std::string& load) {
      for (std::size_t i = 0; i < t.rows.size(); ++i)
        if (t.cell(i, "move").text == "z 1 mm" && t.cell(i, "load").text == load) return t.cell(i, "home_error_um").number;
      ADD_FAILURE() << "no z move with " << load;
      return std::nan("");
    };
    const double sag = home_z(h.payloadLabel()) - home_z("platform alone");
    EXPECT_GT(sag, floor_um) << hexapod;
    // The note prints the floor the test computed (the same push, the same legs).
    EXPECT_THAT(t.notes, HasSubstr("sags at least " + formatNumber(floor_um, 4) + " um"));
    // A reference's lateral stiffness is quoted only for a hexapod whose file declares it.
    const bool declared = h.requirements.reference(ReferenceId::kLateralStiffnessSimulated) != nullptr;
    EXPECT_EQ(t.notes.find("with the reference's 139.71 N/um (paper section 5, simulated)") != std::string::npos, declared)
        << hexapod;
    if (hexapod == kScenarios + "hexapod.yaml") {
      EXPECT_TRUE(declared);
      EXPECT_THAT(t.notes, HasSubstr("against the requirement of 17.2 um on the z moves with the payload"));
      EXPECT_LT(sag, 1.01 * floor_um);  // the default hexapod is near the floor (0.17 % above)
    }
  }
}

}  // namespace
}  // namespace hexbench::sim
