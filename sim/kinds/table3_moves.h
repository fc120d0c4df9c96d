// The paper's Table 3 moves on the compliant model, as every kind that reports them shares them:
// one commanded move solved and summarised as Table 3 reports it, the four worst errors over
// the six moves, and the paper's Table 3 bounds; also what those kinds share beside them (a
// lateral push, the first modes at home, the solve counts).
#pragma once

#include <limits>
#include <string>

#include "kinematics/pose.h"
#include "sim/model/compliant_model.h"
#include "sim/report/results.h"

namespace hexbench::sim {

/// The paper's Table 3 bounds (section 5) for a move: translation moves bound the error (µm)
/// and the parasitic rotation (arcsec); rotation moves the parasitic translation (µm) and the
/// error (arcsec).
struct PaperBound {
  double um, arcsec;
};
PaperBound paperBound(bool loaded, bool translation_move);

/// How a note introduces the paper's figures: always as the paper's own hexapod's, whatever
/// hexapod a scenario runs (which file describes the paper's is not the code's to guess).
std::string paperFigures();

/// One commanded move on one axis, solved: the errors as the paper's Table 3 reports them.
struct MoveResult {
  bool converged = false;
  std::string status;  // "ok", or what went wrong
  /// kinematics::poseError(reached, desired): translation and rotation vector, both in B (m, rad).
  kinematics::Vector6d error = kinematics::Vector6d::Zero();
  double error_um = std::numeric_limits<double>::quiet_NaN();      // along the commanded axis
  double error_arcsec = std::numeric_limits<double>::quiet_NaN();  // (the other one stays NaN)
  double parasitic_um = 0.0, parasitic_arcsec = 0.0;  // largest of the other axes
  double min_safety_factor = std::numeric_limits<double>::quiet_NaN();
  double max_stress = std::numeric_limits<double>::quiet_NaN();  // Pa
  bool stop_engaged = false;
};

/// The errors of a solved command against `desired`, `axis` the commanded one (−1: none).
MoveResult summarize(const StaticSolution& s, const kinematics::Pose& desired, int axis);

/// The four Table 3 figures over a set of moves, each the worst one: translation moves give the
/// error along their axis (µm) and the parasitic rotation (arcsec); rotation moves the error
/// (arcsec) and the parasitic translation (µm). Also the smallest hinge safety factor.
struct Table3Worst {
  double translation_error_um = 0.0;
  double parasitic_rotation_arcsec = 0.0;
  double rotation_error_arcsec = 0.0;
  double parasitic_translation_um = 0.0;
  double min_safety_factor = std::numeric_limits<double>::infinity();
  /// Takes in a converged move on `axis` (0 to 5).
  void add(int axis, const MoveResult& move);
};

/// Commands home + `amount` on `axis` (−1: home itself) with the rigid IK, with or without the
/// passive-spiral correction, and solves it.
MoveResult solveMove(ModelWorkspace& workspace, int axis, double amount, bool corrected);

/// Adds a workspace's solves and failed solves to the result's counts.
void tally(ResultSet& result, const ModelWorkspace::Counters& counters);
inline void tally(ResultSet& result, const ModelWorkspace& workspace) { tally(result, workspace.counters()); }

/// The lowest mode and the lowest platform mode (half its energy or more in the platform,
/// Mode::platformMode) at the equilibrium of the home
/// command (sim/model/modal.h), for the studies' tables; NaN and "" when it did not converge.
struct FirstModes {
  double frequency = std::numeric_limits<double>::quiet_NaN();           // Hz
  std::string name;
  double platform_frequency = std::numeric_limits<double>::quiet_NaN();  // Hz
  std::string platform_name;
};
FirstModes firstModesAtHome(ModelWorkspace& workspace);

/// "hexapod FILE" with the file's name reduced to letters, digits and . _ - (plot titles are
/// gnuplot strings).
std::string hexapodTitle(const HexapodConfig& config);

/// Lateral stiffness along x (axis 0) or y (1) at the pivot (the platform origin when the hexapod
/// has none) from one push of `force`
/// (N), in N/µm; NaN when a solve fails. Leaves the workspace without external load.
double pushStiffness(ModelWorkspace& workspace, int axis, double force);

}  // namespace hexbench::sim
