// The compensation_table kind (issue 13): the elevation table it writes, checked independently.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "common/units.h"
#include "sim/kinds/scenario.h"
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
  ASSERT_EQ(fits.rows.size(), 5u);
  const auto x_residual = [&](int order) {
    for (std::size_t row = 0; row < fits.rows.size(); ++row)
      if (fits.cell(row, "order").number == order) return fits.cell(row, "x_um").number;
    ADD_FAILURE() << "no fit of order " << order;
    return std::nan("");
  };
  EXPECT_LT(x_residual(5), x_residual(1) / 100.0);
  EXPECT_EQ(r.table("robustness").rows.size(), 8u);
}

}  // namespace
}  // namespace hexbench::sim
