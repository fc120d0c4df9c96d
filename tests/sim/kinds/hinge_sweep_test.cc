// The hinge study (issue 15): its bound crossings checked through another kind, and its input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/config_error.h"
#include "sim/kinds/scenario.h"

namespace hexbench::sim {
namespace {

using ::testing::HasSubstr;

const std::string kScenarios = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/";

// The engineer's question, "how stiff may the bending be before the parasitic rotation passes
// 0.65 arcsec with the payload?", answered by bisection; then checked by the table3 kind on the
// hexapod with that bending stiffness written into its YAML, 0.5 % below and above the crossing:
// the largest parasitic rotation of the translation moves with the payload must lie on either
// side of 0.65 arcsec. (The bisection stops at 1e-4 of the value; measured: 3190 N m/rad.)
TEST(HingeSweep, ACrossingIsWhereTheTable3KindSeesTheBoundCrossed) {
  const std::string study = "schema_version: 1\nkind: hinge_sweep\nhexapod: " + kScenarios +
                            "hexapod.yaml\nparameters:\n  sweep: [{stiffness: bending, from_Nm_per_rad: 1000, "
                            "to_Nm_per_rad: 10000}]\n  points: 4\n  spacing: log\n  payload: on\n  translation_mm: 6\n"
                            "  rotation_deg: 0.6\n";
  const ResultSet r = parseScenario(study, kScenarios + "probe.yaml").job->run();
  const ResultTable& crossings = r.table("hinge_sweep_crossings");
  double at = std::nan("");
  for (std::size_t k = 0; k < crossings.rows.size(); ++k)
    if (crossings.cell(k, "quantity").text == "parasitic rotation") at = crossings.cell(k, "at_Nm_per_rad").number;
  ASSERT_TRUE(std::isfinite(at));
  EXPECT_NEAR(at, 3190.0, 30.0);  // the default suite's figure, to the grid's independence
  for (const double side : {0.995, 1.005}) {
    const std::string table3 = "schema_version: 1\nkind: table3\nhexapod:\n  include: " + kScenarios +
                               "hexapod.yaml\n  hinge: {bending_stiffness_Nm_per_rad: " + std::to_string(at * side) +
                               "}\nparameters: {translation_mm: 6, rotation_deg: 0.6}\n";
    const ResultSet t = parseScenario(table3, kScenarios + "probe.yaml").job->run();
    const ResultTable& moves = t.table("table3");
    double worst = 0.0;
    for (std::size_t row = 0; row < moves.rows.size(); ++row) {  // the loaded translation moves
      const char axis = moves.cell(row, "move").text.front();
      if (moves.cell(row, "load").text != "platform alone" && (axis == 'x' || axis == 'y' || axis == 'z'))
        worst = std::max(worst, moves.cell(row, "parasitic_arcsec").number);
    }
    if (side < 1.0) EXPECT_LT(worst, 0.65) << at * side;
    else EXPECT_GT(worst, 0.65) << at * side;
  }
}

TEST(HingeSweep, BadInputIsSaidWithItsKey) {
  const auto problems = [](const std::string& parameters) {
    try {
      parseScenario("schema_version: 1\nkind: hinge_sweep\nhexapod: " + kScenarios + "hexapod.yaml\nparameters:\n" + parameters +
                        "  points: 3\n  spacing: log\n  payload: both\n  translation_mm: 6\n  rotation_deg: 0.6\n",
                    kScenarios + "probe.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_THAT(problems("  sweep: [{stiffness: [bending, axial], from_Nm_per_rad: 1, to_Nm_per_rad: 2}]\n"),
              HasSubstr("can be swept together only as factors"));
  EXPECT_THAT(problems("  sweep: [{stiffness: bending, from_Nm_per_rad: 2000, to_Nm_per_rad: 1000}]\n"),
              HasSubstr("parameters.sweep[0].to_Nm_per_rad = 1000: the range must rise"));
  EXPECT_THAT(problems("  sweep: [{stiffness: bend, from_factor: 1, to_factor: 2}]\n"),
              HasSubstr("must be one of bending, torsion, axial, shear"));
  EXPECT_THAT(problems("  sweep: [{stiffness: [torsion, torsion], from_factor: 1, to_factor: 2}]\n"), HasSubstr("is named twice"));
  EXPECT_THAT(problems("  sweep: [{stiffness: axial, from_Nm_per_rad: 1, to_Nm_per_rad: 2}]\n"), HasSubstr("from_N_per_m"));
  EXPECT_EQ(problems("  sweep: [{stiffness: [torsion, bending], from_Nm_per_rad: 100, to_Nm_per_rad: 2000}]\n"), "");
}

}  // namespace
}  // namespace hexbench::sim
