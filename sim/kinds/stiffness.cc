// stiffness: the analytic stiffness K = Jᵀ·diag(k_leg)·J at a pose and a point.
//
// Tests: tests/sim/app/runner_test.cc, tests/sim/kinds/geometry_forms_test.cc and the
//  golden_regression test.
#include <cmath>
#include <cstdio>
#include <limits>

#include "common/text.h"
#include "common/units.h"
#include "kinematics/stiffness.h"
#include "sim/kinds/key_figures.h"
#include "sim/kinds/kinds.h"
#include "sim/kinds/table3_moves.h"
#include "sim/kinds/pose_input.h"

namespace hexbench::sim {
namespace {

using units::kMm;

class StiffnessJob : public ScenarioJob {
 public:
  StiffnessJob(const HexapodConfig& hexapod, NamedPose pose, Eigen::Vector3d point)
      : geometry_(hexapod.geometry()),
        legs_(legsText(hexapod)),
        pivot_(!hexapod.pivot.isZero()),
        k_leg_(hexapod.legAxialStiffness()), pose_(std::move(pose)),
        p_PoQ_P_(point), requirements_(hexapod.requirements) {
    for (int i = 0; i < kinematics::kNumLegs; ++i) actuator_[std::size_t(i)] = hexapod.legActuatorStiffness(i);
  }

  ResultSet run() const override {
    const kinematics::Pose pose = geometry_.homePose() + pose_.offset;
    const kinematics::Vector6d& k = k_leg_;
    const Eigen::Vector3d p_PoQ_B = kinematics::transformFromPose(pose).R_BP * p_PoQ_P_;
    const kinematics::StiffnessSummary s = kinematics::stiffnessAt(geometry_, pose, k, p_PoQ_B);
    ResultSet result;
    ResultTable summary;
    summary.name = "stiffness";
    summary.title = "Stiffness at the point (analytic, ideal hinges)";
    const double tol = 1e-6;  // N/µm; the analytic figures are deterministic to rounding
    summary.columns = {{"quantity", 0}, {"hexbench_N_per_um", 3, tol, 1e-9}};
    const LateralStiffnessColumns lateral(requirements_);
    const std::vector<Column> more = lateral.columns();
    summary.columns.insert(summary.columns.end(), more.begin(), more.end());
    // The lateral rows carry the references and the requirement; the others have none.
    auto row = [&](const char* q, double value, int lateral_axis) {
      std::vector<Cell> cells{Cell::of(q), Cell::of(value / units::kNPerUm)};
      std::vector<Cell> rest = lateral.cells(requirements_, std::max(lateral_axis, 0), value / units::kNPerUm);
      if (lateral_axis < 0) {
        for (Cell& c : rest) c = Cell::of(std::numeric_limits<double>::quiet_NaN());
        rest.back() = Cell::of(std::string("-"));
      }
      cells.insert(cells.end(), rest.begin(), rest.end());
      summary.addRow(std::move(cells));
    };
    row("lateral x, platform free to rotate", s.lateral_x, 0);
    row("lateral y, platform free to rotate", s.lateral_y, 1);
    row("vertical, platform free to rotate", s.vertical, -1);
    row("lateral x, rotation held", s.lateral_x_rotation_held, -1);
    row("lateral y, rotation held", s.lateral_y_rotation_held, -1);
    row("vertical, rotation held", s.vertical_rotation_held, -1);
    summary.notes = "K = J^T diag(k_leg) J (kinematics/stiffness.h): " + legs_ + ". Left out: the hinges' bending, which stiffens the "
                    "hexapod, and the screws' back-drive through the hinges' torsion, which softens each leg; the "
                    "compliant model (lateral_stiffness) has both, and differs from this figure in either direction "
                    "with the hinges. The lateral rows are checked against the lateral stiffness requirement. " +
                    requirementsSentence(requirements_, {Quantity::kLateralStiffness}) +
                    (referencesSentence(requirements_, kLateralReferences).empty() ? "" : " ") +
                    referencesSentence(requirements_, kLateralReferences);
    result.tables.push_back(std::move(summary));

    const kinematics::Matrix6d K = kinematics::stiffnessMatrix(geometry_, pose, k);
    // K in two tables, one unit per column: the forces (rows x, y, z) and the moments (rows rx,
    // ry, rz) per unit translation (um) and rotation (urad). An entry below 1e-12 of
    // sqrt(K_ii K_jj) is the rounding of the sum over the legs (about 1e-16 of it; the layout
    // makes it zero, e.g. x-y at a symmetric home) and is written as an exact 0.
    const auto block = [&](bool moments) {
      ResultTable t;
      t.name = moments ? "stiffness_matrix_moments" : "stiffness_matrix_forces";
      t.title = std::string("Stiffness matrix K about ") + (pivot_ ? "the pivot" : "Po") + " in B: the " +
                (moments ? "moments" : "forces") + " per translation and per rotation";
      const char* unit = moments ? "Nm" : "N";
      t.columns = {{"row", 0}};
      for (int c = 0; c < 6; ++c)
        t.columns.push_back({std::string("K_") + kinematics::kTwistAxisNames[std::size_t(c)] + "_" + unit +
                                 (c < 3 ? "_per_um" : "_per_urad"),
                             moments ? 6 : 4, 1e-9, 1e-9});
      for (int r = moments ? 3 : 0; r < (moments ? 6 : 3); ++r) {
        std::vector<Cell> cells{Cell::of(std::string(kinematics::kTwistAxisNames[std::size_t(r)]))};
        for (int c = 0; c < 6; ++c) {
          const double scale = std::sqrt(std::abs(K(r, r) * K(c, c)));
          const double value = std::abs(K(r, c)) <= 1e-12 * scale ? 0.0 : K(r, c);
          cells.push_back(Cell::of(value * (c < 3 ? units::kUm : 1e-6)));
        }
        t.addRow(std::move(cells));
      }
      t.notes = "Entries below 1e-12 of sqrt(K_ii K_jj) are rounding of the sum over the legs and are written as 0.";
      return t;
    };
    result.tables.push_back(block(false));
    result.tables.push_back(block(true));
    char line[160];
    std::snprintf(line, sizeof line, "lateral %.2f / %.2f N/um, vertical %.1f N/um", s.lateral_x / units::kNPerUm,
                  s.lateral_y / units::kNPerUm, s.vertical / units::kNPerUm);
    addLateralFigures(result.figures, requirements_, s.lateral_x / units::kNPerUm, s.lateral_y / units::kNPerUm,
                      "analytic, ideal hinges");
    result.figures.push_back(informativeFigure("vertical stiffness, analytic, ideal hinges",
                                               formatNumber(s.vertical / units::kNPerUm, 4) + " N/um"));
    result.summary = line + lateralVerdict(requirements_, s.lateral_x / units::kNPerUm, s.lateral_y / units::kNPerUm);
    return result;
  }
  Json inputs() const override {
    return {{"pose", poseJson(pose_)},
            {"point_mm", {p_PoQ_P_[0] / kMm, p_PoQ_P_[1] / kMm, p_PoQ_P_[2] / kMm}},
            {"leg_axial_stiffness_N_per_m", std::vector<double>(k_leg_.data(), k_leg_.data() + k_leg_.size())},
            {"actuator_stiffness_N_per_m", actuator_}};
  }

 private:
  // What the legs are made of, for the note: "legs of two hinges (axial ... N/m each) in series
  // with the actuator", or each leg's k_leg where the legs differ.
  static std::string legsText(const HexapodConfig& h) {
    const double shared = h.hinge.parameters().stiffness(hinge::kAxial, hinge::kAxial);
    if (!h.legsDiffer())
      return "legs of two hinges (axial " + formatNumber(shared) + " N/m each) in series with the actuator";
    const kinematics::Vector6d k = h.legAxialStiffness();
    std::string text = "each leg its two hinges in series with its actuator, with the legs' own values: k_leg = [";
    for (int i = 0; i < kinematics::kNumLegs; ++i) text += (i ? ", " : "") + formatNumber(k[i], 4);
    return text + "] N/m for legs 1-6";
  }

  kinematics::HexapodGeometry geometry_;
  std::string legs_;
  bool pivot_;  // poses and the matrix are about the pivot, not P's origin
  kinematics::Vector6d k_leg_;  // N/m, each leg's hinges and actuator in series
  std::array<double, kinematics::kNumLegs> actuator_{};
  NamedPose pose_;
  Eigen::Vector3d p_PoQ_P_;
  Requirements requirements_;
};

}  // namespace

ScenarioKind stiffnessKind() {
  return {"stiffness", "analytic stiffness K = J^T diag(k_leg) J, lateral and vertical stiffness and compliance at a point",
          [](KindInput& in) -> std::unique_ptr<ScenarioJob> {
            const NamedPose pose = readOptionalPose(in);
            const Eigen::Vector3d point = in.parameters.vector3("point_mm", Range::closed(-1e4, 1e4));
            return std::make_unique<StiffnessJob>(in.context.hexapod, pose, point);
          }};
}

}  // namespace hexbench::sim
