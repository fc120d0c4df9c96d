#include "sim/kinds/table3_moves.h"

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "common/paper.h"
#include "common/units.h"
#include "sim/kinds/pose_input.h"
#include "sim/model/modal.h"

namespace hexbench::sim {

std::string paperFigures() { return "The paper's figures for its hexapod: "; }

PaperBound paperBound(bool loaded, bool translation_move) {
  if (translation_move)
    return loaded ? PaperBound{paper::kTranslationMoveErrorLoaded.value, paper::kTranslationMoveParasiticLoaded.value}
                  : PaperBound{paper::kTranslationMoveError.value, paper::kTranslationMoveParasitic.value};
  return loaded ? PaperBound{paper::kRotationMoveParasiticLoaded.value, paper::kRotationMoveErrorLoaded.value}
                : PaperBound{paper::kRotationMoveParasitic.value, paper::kRotationMoveError.value};
}

MoveResult summarize(const StaticSolution& s, const kinematics::Pose& desired, int axis) {
  MoveResult r;
  r.converged = s.converged();
  if (!r.converged) {
    r.status = std::string(toString(s.status)) + ": " + s.message;
    return r;
  }
  r.status = "ok";
  r.error = kinematics::poseError(s.pose, desired);
  for (int k = 0; k < 6; ++k) {
    const double v = std::abs(r.error[k]) / units::poseAxisUnit(k).to_si;
    if (k == axis) (k < 3 ? r.error_um : r.error_arcsec) = v;
    else (k < 3 ? r.parasitic_um : r.parasitic_arcsec) = std::max(k < 3 ? r.parasitic_um : r.parasitic_arcsec, v);
  }
  r.min_safety_factor = std::numeric_limits<double>::infinity();
  r.max_stress = 0.0;
  for (const auto& h : s.hinges) {
    r.min_safety_factor = std::min(r.min_safety_factor, h.safety_factor);
    r.max_stress = std::max(r.max_stress, h.von_mises);
    r.stop_engaged = r.stop_engaged || h.stop_engaged;
  }
  if (r.stop_engaged) r.status = "a hinge is on its mechanical stop";
  return r;
}

void Table3Worst::add(int axis, const MoveResult& move) {
  assert(move.converged && axis >= 0 && axis < 6);
  if (axis < 3) {
    translation_error_um = std::max(translation_error_um, move.error_um);
    parasitic_rotation_arcsec = std::max(parasitic_rotation_arcsec, move.parasitic_arcsec);
  } else {
    rotation_error_arcsec = std::max(rotation_error_arcsec, move.error_arcsec);
    parasitic_translation_um = std::max(parasitic_translation_um, move.parasitic_um);
  }
  min_safety_factor = std::min(min_safety_factor, move.min_safety_factor);
}

MoveResult solveMove(ModelWorkspace& workspace, int axis, double amount, bool corrected) {
  const CompliantModel& model = workspace.model();
  kinematics::Pose desired = model.geometry().homePose();
  if (axis >= 0) desired[axis] += amount;
  return summarize(workspace.solve(model.motorAngles(desired, corrected), desired), desired, axis);
}

std::string hexapodTitle(const HexapodConfig& config) {
  std::string name = std::filesystem::path(config.source).filename().string();
  for (char& ch : name)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_' || ch == '-')) ch = '_';
  return "hexapod " + name;
}

FirstModes firstModesAtHome(ModelWorkspace& workspace) {
  FirstModes first;
  if (!solveMove(workspace, -1, 0.0, true).converged) return first;
  const ModalAnalysis modal = modalAnalysis(workspace.linearize(), workspace.model().geometry().characteristicLength());
  first.frequency = modal.modes.front().frequency;
  first.name = modal.modes.front().name;
  for (const Mode& m : modal.modes)
    if (m.platformMode()) {
      first.platform_frequency = m.frequency;
      first.platform_name = m.name;
      break;
    }
  return first;
}

void tally(ResultSet& result, const ModelWorkspace::Counters& counters) {
  result.solves += int(counters.solves);
  result.failed_solves += int(counters.failed_solves);
}

double pushStiffness(ModelWorkspace& workspace, int axis, double force) {
  const CompliantModel& model = workspace.model();
  const kinematics::Pose home = model.geometry().homePose();
  const kinematics::Vector6d motors = model.motorAngles(home, true);
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  workspace.setExternalLoad(none, none, none);
  const StaticSolution rest = workspace.solve(motors, home);
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  f[axis] = force;
  workspace.setExternalLoad(f, none, none);
  const StaticSolution pushed = workspace.solve(motors, home);
  workspace.setExternalLoad(none, none, none);
  if (!rest.converged() || !pushed.converged()) return std::numeric_limits<double>::quiet_NaN();
  return force / (pushed.pose[axis] - rest.pose[axis]) / units::kNPerUm;
}

}  // namespace hexbench::sim
