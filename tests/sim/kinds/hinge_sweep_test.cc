// The hinge study (issue 15): its bound crossings checked through another kind, and its input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>

#include "common/config_error.h"
#include "common/units.h"
#include "hinge_model/hinge_stress.h"
#include "hinge_model/material.h"
#include "hinge_model/notch_flexure.h"
#include "sim/config/fea_hinges.h"
#include "sim/kinds/scenario.h"

namespace hexbench::sim {
namespace {

using ::testing::HasSubstr;

const std::string kScenarios = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/";

// The row of the crossings table for `quantity` (its last, as the tests below read it), or none.
std::optional<std::size_t> crossingOf(const ResultTable& crossings, const std::string& quantity) {
  std::optional<std::size_t> row;
  for (std::size_t k = 0; k < crossings.rows.size(); ++k)
    if (crossings.cell(k, "quantity").text == quantity) row = k;
  return row;
}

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
  const std::optional<std::size_t> crossing = crossingOf(crossings, "parasitic rotation");
  ASSERT_TRUE(crossing.has_value());
  const double at = crossings.cell(*crossing, "at_Nm_per_rad").number;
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

// A requirement that is not the paper's, and a notch dimension swept (issue 25): the crossing of a
// 0.5 arcsec parasitic-rotation requirement by the notch's throat, checked by the table3 kind on a
// hexapod file with that notch written in, 0.5 % either side; and the safety factor at the stop
// follows the notch (its stress changes with the geometry), against the notch model directly.
TEST(HingeSweep, ANotchSweepCrossesTheHexapodsOwnRequirement) {
  const std::string hexapod = "hexapod:\n  include: " + kScenarios + "hexapod.yaml\n  hinge:\n"
                              "    notch: {radius_mm: 20, min_thickness_mm: 3.363, width_mm: 17.76}\n"
                              "  requirements: {platform_alone: {parasitic_rotation_max_arcsec: 0.5}}\n";
  const std::string study = "schema_version: 1\nkind: hinge_sweep\n" + hexapod +
                            "parameters:\n  sweep: [{notch: min_thickness, from_mm: 3.5, to_mm: 5.5}]\n  points: 3\n"
                            "  spacing: linear\n  payload: off\n  translation_mm: 6\n  rotation_deg: 0.6\n";
  const ResultSet r = parseScenario(study, kScenarios + "probe.yaml").job->run();
  const ResultTable& crossings = r.table("hinge_sweep_crossings");
  const std::optional<std::size_t> crossing = crossingOf(crossings, "parasitic rotation");
  ASSERT_TRUE(crossing.has_value());
  const double at = crossings.cell(*crossing, "at_mm").number;
  EXPECT_EQ(crossings.cell(*crossing, "requirement").number, 0.5);
  ASSERT_TRUE(std::isfinite(at));
  std::printf("parasitic rotation passes 0.5 arcsec at a throat of %.4f mm\n", at);
  for (const double side : {0.995, 1.005}) {
    std::string h = hexapod;
    h.replace(h.find("3.363"), 5, std::to_string(at * side));
    const ResultSet t = parseScenario("schema_version: 1\nkind: table3\n" + h + "parameters: {translation_mm: 6, rotation_deg: 0.6}\n",
                                      kScenarios + "probe.yaml")
                            .job->run();
    const ResultTable& moves = t.table("table3");
    double worst = 0.0;
    for (std::size_t row = 0; row < moves.rows.size(); ++row) {  // the unloaded translation moves
      const char axis = moves.cell(row, "move").text.front();
      if (moves.cell(row, "load").text == "platform alone" && (axis == 'x' || axis == 'y' || axis == 'z'))
        worst = std::max(worst, moves.cell(row, "parasitic_arcsec").number);
    }
    if (side < 1.0) EXPECT_LT(worst, 0.5) << at * side;
    else EXPECT_GT(worst, 0.5) << at * side;
  }
  // The safety factor at the stop of each grid point is the notch model's for that throat.
  const ResultTable& t = r.table("hinge_sweep");
  for (std::size_t row = 0; row < t.rows.size(); ++row) {
    const hinge::CircularNotch n{20e-3, t.cell(row, "value_mm").number * 1e-3, 17.76e-3};
    const hinge::Material steel = hinge::materialByName("17-4PH");
    const hinge::StressModel stress(hinge::notchStressParameters(n, steel, 2.5 * units::kDeg));
    const double at_stop = hinge::StressModel::safetyFactor(stress.vonMises(2.5 * units::kDeg, 0, 0, 0, steel), steel);
    EXPECT_NEAR(t.cell(row, "safety_factor_at_stop").number, at_stop, 1e-12 * at_stop) << row;
  }
  EXPECT_LT(t.cell(2, "safety_factor_at_stop").number, t.cell(0, "safety_factor_at_stop").number);  // a thicker throat: more stress
}

// A dimension of a hinge given by its geometry (issue 27): each point's hinges are the FEA of
// that part. Checked through the reader: the hexapod file with the middle point's throat written
// in gives the same lateral stiffness and safety factor at the stop, and every point's safety
// factor at the stop is the stress model of that part's own FEA. A small square bar at level 3
// (about 2 s a part), cached in a folder of the test's own.
TEST(HingeSweep, AGeometrySweepSolvesEachPartByFea) {
  try {
    (void)hinge::findFeaTools();
  } catch (const hinge::FeaUnavailable& e) {
    GTEST_SKIP() << e.what();
  }
  std::string cache = (std::filesystem::temp_directory_path() / "hexbench_sweep_cache_XXXXXX").string();
  ASSERT_NE(mkdtemp(cache.data()), nullptr);
  ::setenv("HEXBENCH_FEA_CACHE", cache.c_str(), 1);
  const auto hexapod = [](const std::string& throat) {
    return "hexapod:\n  include: " + kScenarios + "examples/fea_hinge_hexapod.yaml\n  hinge:\n    geometry: {kind: two_axis_square, "
           "radius_mm: 4, throat_mm: " + throat + ", side_mm: 6, notch_distance_mm: 10, land_mm: 3, fea_level: 3}\n";
  };
  const std::string study = "schema_version: 1\nkind: hinge_sweep\n" + hexapod("1.5") +
                            "parameters:\n  sweep: [{geometry: throat, from_mm: 1.2, to_mm: 1.8}]\n  points: 3\n"
                            "  spacing: linear\n  payload: off\n  translation_mm: 6\n  rotation_deg: 0.6\n";
  ResultSet r, direct;
  try {
    r = parseScenario(study, kScenarios + "probe.yaml").job->run();
    direct = parseScenario("schema_version: 1\nkind: lateral_stiffness\n" + hexapod("1.5") +
                               "parameters: {max_force_N: 1000, steps: 2, payload: off}\n",
                           kScenarios + "probe.yaml")
                 .job->run();
  } catch (const std::exception& e) {
    ::unsetenv("HEXBENCH_FEA_CACHE");
    std::filesystem::remove_all(cache);
    FAIL() << e.what();
  }
  const ResultTable& t = r.table("hinge_sweep");
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.cell(1, "value_mm").number, 1.5);
  // The sweep's middle point and the file with its throat: one part, one FEA. The sweep pushes
  // once and the lateral kind fits a push-pull (measured 4.3e-7 apart; held to 5e-6).
  const ResultTable& lateral = direct.table("lateral_stiffness");
  double k_direct = 0.0;
  for (std::size_t row = 0; row < lateral.rows.size(); ++row)
    if (lateral.cell(row, "axis").text == "x") k_direct = lateral.cell(row, "hexbench_N_per_um").number;
  std::printf("lateral stiffness: sweep %.12g, the file %.12g N/um\n", t.cell(1, "lateral_stiffness_N_per_um").number, k_direct);
  EXPECT_NEAR(t.cell(1, "lateral_stiffness_N_per_um").number / k_direct, 1.0, 5e-6);
  const hinge::Material steel = hinge::materialByName("17-4PH");
  for (std::size_t row = 0; row < t.rows.size(); ++row) {
    hinge::HingeGeometry g;
    g.kind = hinge::HingeGeometry::Kind::kTwoAxisSquare;
    g.radius = 4e-3, g.throat = t.cell(row, "value_mm").number * 1e-3, g.thickness = 6e-3, g.notch_distance = 10e-3, g.land = 3e-3;
    const hinge::StressModel stress(feaStressParameters(*feaHinge(g, steel, 2.5 * units::kDeg, 3)));
    const double at_stop = hinge::StressModel::safetyFactor(stress.vonMises(2.5 * units::kDeg, 0, 0, 0, steel), steel);
    EXPECT_NEAR(t.cell(row, "safety_factor_at_stop").number, at_stop, 1e-12 * at_stop) << row;
  }
  // A thicker throat: a stiffer hexapod and more stress at the stop.
  EXPECT_GT(t.cell(2, "lateral_stiffness_N_per_um").number, t.cell(0, "lateral_stiffness_N_per_um").number);
  EXPECT_LT(t.cell(2, "safety_factor_at_stop").number, t.cell(0, "safety_factor_at_stop").number);
  // What is refused while reading, before any FEA, with its key and value: the study with one
  // piece of its text replaced.
  const auto refusal = [&](const std::string& piece, const std::string& by) {
    std::string text = study;
    text.replace(text.find(piece), piece.size(), by);
    try {
      (void)parseScenario(text, kScenarios + "probe.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  // A range that leaves a part that cannot be meshed.
  EXPECT_THAT(refusal("to_mm: 1.8", "to_mm: 7"),
              HasSubstr("parameters.sweep[0].to_mm = 7: the hinge it makes: throat = 7 mm: must be thinner"));
  // A dimension the part has not (a two-axis bar has no width): it would change nothing.
  EXPECT_THAT(refusal("geometry: throat", "geometry: width"),
              HasSubstr("parameters.sweep[0].geometry = width: the two-axis square bar has no such dimension"));
  // A part too fine for the FEA's node limit.
  EXPECT_THAT(refusal("from_mm: 1.2", "from_mm: 0.01"),
              HasSubstr("parameters.sweep[0].from_mm = 0.01: at 0.01 mm the part would need about"));
  ::unsetenv("HEXBENCH_FEA_CACHE");
  std::filesystem::remove_all(cache);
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
  // A notch sweep needs a hexapod whose hinge is given by its notch.
  EXPECT_THAT(problems("  sweep: [{notch: radius, from_mm: 10, to_mm: 30}]\n"),
              HasSubstr("parameters.sweep[0].notch = radius: sweeps the notch of a hexapod whose twelve hinges are the shared hinge"));
  // A geometry sweep needs a hexapod whose hinge is given by its geometry.
  EXPECT_THAT(problems("  sweep: [{geometry: throat, from_mm: 3, to_mm: 4}]\n"),
              HasSubstr("parameters.sweep[0].geometry = throat: sweeps the geometry of a hexapod whose twelve hinges are the shared hinge"));
}

}  // namespace
}  // namespace hexbench::sim
