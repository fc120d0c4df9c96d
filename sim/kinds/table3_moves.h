// The paper's Table 3 moves on the compliant model, as every kind that reports them shares them:
// one commanded move solved and summarised as Table 3 reports it, the four worst errors over
// the six moves, and the requirements' verdict on a move; also what those kinds share beside them (a
// lateral push, the first modes at home, the solve counts).
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "kinematics/pose.h"
#include "sim/config/requirements.h"
#include "sim/model/compliant_model.h"
#include "sim/report/results.h"

namespace hexbench::sim {

/// The bounds the hexapod's requirements set the two figures a move's bar shows, in report
/// units (NaN where none is declared): in µm the error along the commanded translations, or for
/// a move commanding none the parasitic translation; in arcsec the error along the commanded
/// rotations, or for a move commanding none the parasitic rotation. Each the tightest over the
/// commanded axes. For a single-axis move: a translation move's error (µm) and parasitic rotation
/// (arcsec), a rotation move's parasitic translation (µm) and error (arcsec), as Table 3 bounds them.
struct AxisBounds {
  double um, arcsec;
};
AxisBounds moveBounds(const Requirements& requirements, LoadCase load, const kinematics::Vector6d& commanded);

/// One requirement checked on one move.
struct RequirementCheck {
  const Requirement* requirement;
  double measured;  // in the requirement's report unit
  bool met;
  int axis;  // the error component measured (the largest, for a parasitic one); −1 for the safety factor
};

/// A commanded move's errors against the requirements that apply to it.
struct MoveVerdict {
  std::vector<RequirementCheck> checks;
  bool declared() const { return !checks.empty(); }
  bool met() const;
  /// "yes", "no", or kNoRequirement.
  std::string text() const;
  /// What the failed checks were: "translation error of the z moves, with the payload 17.6 um > 17.2 um".
  std::string failures() const;
};

/// Checks `error` (kinematics::poseError, in B) of a move commanding `commanded` (the desired pose
/// minus home) at `load`. An axis is commanded when its component is not zero. Along each
/// commanded axis the error is bounded by that axis's error requirement; the uncommanded rotations
/// of a move commanding translations by the parasitic-rotation requirement of those translations
/// (the tightest of them), and the uncommanded translations of a move commanding rotations by the
/// parasitic-translation requirement. A single-axis move is checked exactly as Table 3 bounds it.
/// With a finite `safety_factor` (the smallest over the hinges at the move), the hinge safety
/// factor requirement is checked on it as well.
MoveVerdict checkMove(const Requirements& requirements, LoadCase load, const kinematics::Vector6d& commanded,
                      const kinematics::Vector6d& error,
                      double safety_factor = std::numeric_limits<double>::quiet_NaN());

/// Adds to `verdict` the checks of a compensated move's `error` against the requirements on what
/// compensation leaves (compensated_translation_max_um, compensated_rotation_max_arcsec): each
/// component against its axis's requirement, the largest of the components one requirement
/// covers against it.
void checkCompensated(const Requirements& requirements, LoadCase load, const kinematics::Vector6d& error, MoveVerdict& verdict);

/// The sentence a report gives its hexapod's requirements: "Requirements of this hexapod: ..." or
/// that it declares none.
std::string requirementsSentence(const Requirements& requirements, const std::vector<Quantity>& quantities);

/// One commanded move on one axis, solved: the errors as the paper's Table 3 reports them.
struct MoveResult {
  bool converged = false;
  std::string status;  // "ok", or what went wrong
  /// kinematics::poseError(reached, desired): translation and rotation vector, both in B (m, rad).
  kinematics::Vector6d error = kinematics::Vector6d::Zero();
  double error_um = std::numeric_limits<double>::quiet_NaN();      // along the commanded axes
  double error_arcsec = std::numeric_limits<double>::quiet_NaN();  // (NaN for a kind not commanded)
  double parasitic_um = 0.0, parasitic_arcsec = 0.0;  // largest of the other axes
  double min_safety_factor = std::numeric_limits<double>::quiet_NaN();
  double max_stress = std::numeric_limits<double>::quiet_NaN();  // Pa
  bool stop_engaged = false;
};

/// The errors of a solved command against `desired`, `axis` the commanded one (−1: none).
MoveResult summarize(const StaticSolution& s, const kinematics::Pose& desired, int axis);
/// The same for a move commanding `commanded` (the desired pose minus home; an axis is
/// commanded when its component is not zero): error_um is the largest error along a commanded
/// translation (NaN when none is), error_arcsec along a commanded rotation, parasitic_um and
/// parasitic_arcsec the largest of the uncommanded ones.
MoveResult summarize(const StaticSolution& s, const kinematics::Pose& desired, const kinematics::Vector6d& commanded);

/// "References: 139.71 N/um (paper section 5, simulated); ..." for those of `ids` the hexapod's
/// file declares, or "" when it declares none of them.
std::string referencesSentence(const Requirements& requirements, const std::vector<ReferenceId>& ids);

/// The references of a lateral stiffness, in the order reports quote them.
inline const std::vector<ReferenceId> kLateralReferences = {ReferenceId::kLateralStiffnessSimulated,
                                                            ReferenceId::kLateralStiffnessMeasuredX,
                                                            ReferenceId::kLateralStiffnessMeasuredY};
/// "; both meet the lateral stiffness requirement (at least 80 N/um, paper section 6.2)", or
/// that one does not, or "; no requirement declared", for a summary line after the figures (N/um).
std::string lateralVerdict(const Requirements& requirements, double x_N_per_um, double y_N_per_um);

/// The lateral stiffness columns every kind that reports one shares, after its own figure: the
/// references the file declares (simulated, measured along the row's axis), the requirement and
/// the verdict. Reference columns only when the file declares that reference.
struct LateralStiffnessColumns {
  bool simulated = false, measured = false;
  explicit LateralStiffnessColumns(const Requirements& requirements);
  std::vector<Column> columns() const;
  /// The cells for `value_N_per_um` along x (axis 0) or y (1); NaN value: no verdict.
  std::vector<Cell> cells(const Requirements& requirements, int axis, double value_N_per_um) const;
};

/// The Table 3 figures of the six single-axis moves, per commanded axis (NaN for a move not
/// added), and the worst of each over its axes: translation moves give the error along their
/// axis (µm) and the parasitic rotation (arcsec); rotation moves the error (arcsec) and the
/// parasitic translation (µm). Also the smallest hinge safety factor.
struct Table3Worst {
  std::array<double, 6> error;      // along the commanded axis: µm for 0 to 2, arcsec for 3 to 5
  std::array<double, 6> parasitic;  // arcsec for translation moves, µm for rotation moves
  double min_safety_factor = std::numeric_limits<double>::infinity();
  Table3Worst() { error.fill(std::numeric_limits<double>::quiet_NaN()), parasitic.fill(std::numeric_limits<double>::quiet_NaN()); }
  /// Takes in a converged move on `axis` (0 to 5).
  void add(int axis, const MoveResult& move);
  double translationError() const { return worst(error, 0); }
  double parasiticRotation() const { return worst(parasitic, 0); }
  double rotationError() const { return worst(error, 3); }
  double parasiticTranslation() const { return worst(parasitic, 3); }
  /// The figure a move quantity (kTranslationError to kParasiticTranslation) bounds, on `axis`
  /// (0 to 5, in the quantity's half) or the worst over the quantity's three axes (−1), in the
  /// quantity's report unit.
  double of(Quantity quantity, int axis) const;

 private:
  static double worst(const std::array<double, 6>& v, int first);
};

/// Commands home + `amount` on `axis` (−1: home itself) with the rigid IK, with or without the
/// passive-spiral correction, and solves it.
MoveResult solveMove(ModelWorkspace& workspace, int axis, double amount, bool corrected);

/// The smallest hinge safety factor at the stop (eq. 2 for a hinge bent to its stop about one
/// axis, no other load; hinge::HingeModel::vonMisesAtStop) over the twelve hinges: the design case.
double safetyFactorAtStop(const HexapodConfig& config);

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
