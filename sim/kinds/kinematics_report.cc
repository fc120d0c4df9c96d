// Tests: tests/sim/app/cli_test.cc (hexbench ik and fk) and the ik_table kind's tests.
#include "sim/kinds/kinematics_report.h"

#include "kinematics/inverse_kinematics.h"
#include "common/units.h"

namespace hexbench::sim {
namespace {

using kinematics::kNumLegs;
using units::kDeg;
using units::kMm;
using units::kUm;

}  // namespace

ResultTable inverseKinematicsTable(const kinematics::HexapodGeometry& /*geometry*/, const std::string& title) {
  ResultTable t;
  t.name = "legs";
  t.title = title.empty() ? "Legs per pose" : title;
  // Tolerances: lengths to 1 pm and angles to 1e-9 deg, far above rounding (1e-16 m) and far
  // below anything an engineer reads.
  t.columns = {{"pose", 0},
               {"leg", 0},
               {"length_mm", 6, 1e-9, 0},
               {"delta_length_um", 4, 1e-6, 0},
               {"active_length_um", 4, 1e-6, 0},
               {"passive_length_um", 5, 1e-6, 0},
               {"twist_deg", 6, 1e-9, 0},
               {"base_about_n_deg", 5, 1e-9, 0},
               {"base_about_m_deg", 5, 1e-9, 0},
               {"platform_about_j_deg", 5, 1e-9, 0},
               {"platform_about_k_deg", 5, 1e-9, 0}};
  return t;
}

void appendInverseKinematicsRows(ResultTable& table, const kinematics::HexapodGeometry& geometry,
                                 const kinematics::Pose& pose, const std::string& pose_name) {
  const kinematics::InverseKinematics ik = kinematics::solveInverseKinematics(geometry, pose);
  const auto angles = kinematics::hingeAngles(geometry, pose);
  const kinematics::LimitReport limits = kinematics::checkLimits(geometry, ik, angles);
  for (int i = 0; i < kNumLegs; ++i) {
    const auto& leg = ik.legs[static_cast<std::size_t>(i)];
    const auto& a = angles[static_cast<std::size_t>(i)];
    std::string status;
    for (const kinematics::LimitCheck& c : limits.violations)
      if (c.leg == i + 1) status += (status.empty() ? "limit: " : "; ") + c.describe();
    table.addRow({Cell::of(pose_name), Cell::of(i + 1), Cell::of(leg.length / kMm), Cell::of(leg.delta_length / kUm),
                  Cell::of(leg.active_length / kUm), Cell::of(leg.passive_length / kUm),
                  Cell::of(leg.passive_rotation / kDeg), Cell::of(a.base.about_first_axis / kDeg),
                  Cell::of(a.base.about_second_axis / kDeg), Cell::of(a.platform.about_first_axis / kDeg),
                  Cell::of(a.platform.about_second_axis / kDeg)},
                 status.empty() ? "ok" : status);
  }
}

ResultTable forwardKinematicsTable(const kinematics::HexapodGeometry& geometry,
                                   const kinematics::ForwardKinematicsResult& result) {
  ResultTable t;
  t.name = "pose";
  t.title = "Forward kinematics";
  t.columns = {{"x_mm", 9}, {"y_mm", 9}, {"z_mm", 9}, {"alpha_deg", 9}, {"beta_deg", 9}, {"gamma_deg", 9},
               {"dx_um", 6}, {"dy_um", 6}, {"dz_um", 6}, {"iterations", 0}, {"residual_nm", 6}};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!result.converged()) {
    std::vector<Cell> cells(9, Cell::of(nan));
    cells.push_back(Cell::of(result.iterations));
    cells.push_back(Cell::of(result.residual / units::kNm));
    t.addRow(std::move(cells), std::string(kinematics::toString(result.status)) + ": " + result.message);
    return t;
  }
  const kinematics::Pose& q = result.pose();
  const kinematics::Pose d = q - geometry.homePose();
  t.addRow({Cell::of(q[0] / kMm), Cell::of(q[1] / kMm), Cell::of(q[2] / kMm), Cell::of(q[3] / kDeg),
            Cell::of(q[4] / kDeg), Cell::of(q[5] / kDeg), Cell::of(d[0] / kUm), Cell::of(d[1] / kUm),
            Cell::of(d[2] / kUm), Cell::of(result.iterations), Cell::of(result.residual / units::kNm)});
  return t;
}

}  // namespace hexbench::sim
