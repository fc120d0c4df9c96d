// The compensation_table kind (issue 13): the elevation table it writes, checked independently.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "common/units.h"
#include "sim/kinds/scenario.h"
#include "sim/kinds/table3_moves.h"
#include "sim/model/compensation.h"

namespace hexbench::sim {
namespace {

const std::string kScenarios = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/";

TEST(CompensationTable, TheWrittenTableCancelsTheDeflectionWhereverItIsApplied) {
  const std::string text = "schema_version: 1\nkind: compensation_table\nhexapod: " + kScenarios +
                           "hexapod.yaml\nparameters:\n  elevation: {from_deg: 0, to_deg: 90, step_deg: 10}\n"
                           "  payload: on\n  max_order: 5\n  order: 5\n  perturbations: {payload_mass_percent: 5, "
                           "payload_com_mm: 10, hinge_stiffness_percent: 10}\n";
  const Scenario scenario = parseScenario(text, kScenarios + "probe.yaml");
  const ResultSet r = scenario.job->run();
  ASSERT_EQ(r.failed_solves, 0);
  ASSERT_EQ(r.files.size(), 1u);
  EXPECT_EQ(r.files[0].name, "elevation_table.yaml");
  // The file as a control system reads it: six axes, order + 1 coefficients each.
  const YAML::Node coeffs = YAML::Load(r.files[0].text)["elevation_coeffs"];
  std::array<Eigen::VectorXd, 6> table;
  int k = 0;
  for (const char* axis : {"x", "y", "z", "u", "v", "w"}) {
    ASSERT_EQ(coeffs[axis].size(), 6u) << axis;
    table[std::size_t(k)].resize(6);
    for (int i = 0; i < 6; ++i) table[std::size_t(k)][i] = coeffs[axis][i].as<double>();
    ++k;
  }
  // Applied independently of the kind at 37 deg, an elevation it never computed: the offset
  // (x, y, z from um, u, v, w from deg) added to the commanded pose before the rigid IK.
  ModelOptions o;
  o.elevation = 37.0 * units::kDeg;
  const CompliantModel model(scenario.context.hexapod, o);
  ModelWorkspace workspace(model);
  const kinematics::Pose home = model.geometry().homePose();
  kinematics::Pose commanded = home;
  for (int a = 0; a < 6; ++a)
    commanded[a] += evaluatePolynomial(table[std::size_t(a)], 37.0) * (a < 3 ? units::kUm : units::kDeg);
  const StaticSolution with = workspace.solve(model.motorAngles(commanded, true), home);
  const StaticSolution without = workspace.solve(model.motorAngles(home, true), home);
  ASSERT_TRUE(with.converged() && without.converged());
  const kinematics::Vector6d e = kinematics::poseError(with.pose, home), raw = kinematics::poseError(without.pose, home);
  std::printf("order-5 table at 37 deg: %.3g um, %.3g arcsec left of %.3g um, %.3g arcsec\n",
              e.head<3>().cwiseAbs().maxCoeff() / units::kUm, e.tail<3>().cwiseAbs().maxCoeff() / units::kArcsec,
              raw.head<3>().cwiseAbs().maxCoeff() / units::kUm, raw.tail<3>().cwiseAbs().maxCoeff() / units::kArcsec);
  // Measured 2.7e-4 um of 73 um: the order-5 fit's own residual between the computed points.
  // Ten times is asserted.
  EXPECT_LT(e.head<3>().cwiseAbs().maxCoeff(), 3e-9);
  EXPECT_GT(raw.head<3>().cwiseAbs().maxCoeff(), 1e-5);
  // The kind's own check agrees at the computed elevations, and the fits improve with the order.
  const ResultTable& fits = r.table("fit_residuals");
  ASSERT_EQ(fits.rows.size(), 9u);  // power 1..5, harmonic 1..4 (ten elevations allow nine coefficients)
  const auto x_residual = [&](int order) {
    for (std::size_t row = 0; row < fits.rows.size(); ++row)
      if (fits.cell(row, "basis").text == "power" && fits.cell(row, "order").number == order) return fits.cell(row, "x_um").number;
    ADD_FAILURE() << "no fit of order " << order;
    return std::nan("");
  };
  EXPECT_LT(x_residual(5), x_residual(1) / 100.0);
  EXPECT_EQ(r.table("robustness").rows.size(), 8u);
}

// The harmonic basis (issue 25): gravity in B is g (cos(el) h + sin(el) z), so a deflection
// linear in gravity is c0 + a cos(el) + b sin(el). Built another way: the deflection at two
// elevations and the linear superposition of their gravity loads predict the third; one harmonic
// fits all of them to the structure's small nonlinearity and the compensation's 1 nm.
TEST(CompensationTable, OneHarmonicIsThePhysicsOwnForm) {
  const std::string text = "schema_version: 1\nkind: compensation_table\nhexapod: " + kScenarios +
                           "hexapod.yaml\nparameters:\n  elevation: {from_deg: 0, to_deg: 90, step_deg: 10}\n"
                           "  payload: on\n  max_order: 3\n  order: 1\n  basis: harmonic\n  perturbations: "
                           "{payload_mass_percent: 5, payload_com_mm: 10, hinge_stiffness_percent: 10}\n";
  const ResultSet r = parseScenario(text, kScenarios + "probe.yaml").job->run();
  ASSERT_EQ(r.failed_solves, 0);
  const ResultTable& fits = r.table("fit_residuals");
  double power1 = 0, power3 = 0, harmonic1 = 0;
  for (std::size_t row = 0; row < fits.rows.size(); ++row) {
    const std::string basis = fits.cell(row, "basis").text;
    const double order = fits.cell(row, "order").number, x = fits.cell(row, "x_um").number;
    if (basis == "power" && order == 1) power1 = x;
    if (basis == "power" && order == 3) power3 = x;
    if (basis == "harmonic" && order == 1) harmonic1 = x;
  }
  std::printf("largest x residual: power 1 %.3g um, power 3 %.3g um, harmonic 1 %.3g um\n", power1, power3, harmonic1);
  // Measured 12.5, 0.14 and 3.7e-5 um: three coefficients of the harmonic beat four of the
  // polynomial by about 4000 times (asserted: ten times the harmonic's residual, and 100 times).
  EXPECT_LT(harmonic1, 4e-4);
  EXPECT_LT(harmonic1, power3 / 100.0);
  // The written table is the harmonic one, as a control system reads it, and the kind's check
  // through the compliant model leaves about what the fit does.
  const YAML::Node table = YAML::Load(r.files.at(0).text);
  EXPECT_EQ(table["basis"].as<std::string>(), "harmonic");
  ASSERT_EQ(table["elevation_harmonics"]["z"].size(), 3u);
  double worst = 0.0;
  const ResultTable& check = r.table("table_check");
  for (std::size_t row = 0; row < check.rows.size(); ++row) worst = std::max(worst, check.cell(row, "with_table_um").number);
  EXPECT_LT(worst, 5e-3);  // measured 1.0e-3 um between the computed elevations
  // The physics another way, without the kind: the rigid command's deflection at 45 deg is the
  // superposition of those at 0 and 90 deg, cos and sin 45 deg of each (gravity's two components).
  const HexapodConfig h = parseScenario(text, kScenarios + "probe.yaml").context.hexapod;
  const auto deflection = [&](double elevation_deg) {
    ModelOptions o;
    o.elevation = elevation_deg * units::kDeg;
    const CompliantModel model(h, o);
    ModelWorkspace workspace(model);
    const MoveResult home = solveMove(workspace, -1, 0.0, true);  // the rigid home command
    EXPECT_TRUE(home.converged);
    return home.error;
  };
  const kinematics::Vector6d d0 = deflection(0), d90 = deflection(90), d45 = deflection(45);
  const kinematics::Vector6d predicted = d0 * std::cos(45 * units::kDeg) + d90 * std::sin(45 * units::kDeg);
  const double off = (d45 - predicted).head<3>().cwiseAbs().maxCoeff() / units::kUm;
  std::printf("deflection at 45 deg against the superposition of 0 and 90 deg: %.3g um of %.3g um\n", off,
              d45.head<3>().cwiseAbs().maxCoeff() / units::kUm);
  // Measured 3.9e-3 um of 64.5 um: the structure is linear to 6e-5; ten times is asserted.
  EXPECT_LT(off, 4e-2);
}

}  // namespace
}  // namespace hexbench::sim
