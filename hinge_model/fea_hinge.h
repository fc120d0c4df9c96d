// A hinge's stiffness and stress from its geometry by finite elements: gmsh meshes the part and
// CalculiX (ccx) solves it, each run as a separate program (common/process.h, no shell) in a
// temporary folder of its own, with a timeout. gmsh and CalculiX are GPL; hexbench only writes
// their input and reads their output (fea_files.h).
//
// Nothing ccx says is trusted unchecked (it exits 0 on a missing include and on a singular model,
// whose displacements come out near 1e10): its exit code, the log's *ERROR lines, the six
// displacement and stress blocks, a symmetric and positive definite compliance, and agreement
// with the beam model of the same part (hinge_geometry.h) within a factor of 2 on the bending,
// axial and shear terms. A failure throws FeaFailed with the log's tail; no stiffness comes out.
//
// Every result comes with its mesh convergence: the same part at three or more levels (elements
// through the throat), the observed order and an extrapolation of each stiffness term and the
// stress, from which their discretisation error is estimated. Results are cached by a SHA-256 of what they depend on.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hinge_model/fea_files.h"
#include "hinge_model/hinge_geometry.h"
#include "hinge_model/hinge_stiffness.h"
#include "hinge_model/material.h"

namespace hexbench::hinge {

/// gmsh or ccx is not installed: the message names the Debian packages (the command line exits 2).
class FeaUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The mesher or the solver failed, or what it wrote fails a check (the command line exits 4).
class FeaFailed : public std::runtime_error {
 public:
  FeaFailed(const std::string& what, std::string log_tail) : std::runtime_error(what), log_tail_(std::move(log_tail)) {}
  const std::string& logTail() const { return log_tail_; }

 private:
  std::string log_tail_;
};

/// The default level (elements through the throat): the coarsest that keeps bending, axial and
/// torsion within 0.3 % and the peak stress within 1 % of their extrapolation, measured on the
/// default notch (levels 1 to 8) and the tests' two-axis rod (1 to 7; docs/physics.md): at level 4 the
/// notch's torsion is 0.31 % off, at 5 it is 0.24 % and its bending 0.13 %; the rod's stiffness
/// terms are within 0.2 % at 5 and its stress 0.53 %.
inline constexpr int kDefaultFeaLevel = 5;

struct FeaSettings {
  int level = kDefaultFeaLevel;  // the result's level
  int coarser_levels = 3;        // the convergence study: levels max(1, level − k) … level (at least 3)
  int processes = 2;             // ccx processes at once, the decks (fea_files.h, deckGroups) split between them
  bool quarter = true;           // the quarter model (fea_files.h); false: its mesh mirrored and solved whole, to check it
  double load = 1.0;             // N, N·m: each load case's; compliance and stress are per unit load whatever it is
  double mesh_timeout = 600.0;   // s, per gmsh run
  double solve_timeout = 1800.0;  // s, per ccx run
  double max_nodes = 80000.0;    // a quarter whose estimated node count is larger is refused (ccx takes
                                 // about 4 GB per process at 80000 nodes)
  std::string cache_folder;      // where results are kept by their key; empty: none
  std::string work_folder;       // where the temporary folders go; empty: the system's
};

/// The programs and their versions (part of a result's key).
struct FeaTools {
  std::string gmsh_version, ccx_version;
};
/// Finds gmsh and ccx on PATH and asks their versions; throws FeaUnavailable.
FeaTools findFeaTools();

/// One level's solve.
struct FeaLevelResult {
  int level = 0;
  Matrix6d compliance = Matrix6d::Zero();  // at O, [θx, θy, θz, ux, uy, uz] per [Mx, My, Mz, Fx, Fy, Fz]
  Eigen::Vector3d unit_moment_stress = Eigen::Vector3d::Zero();  // Pa: peak von Mises in the notches per N·m about x, y, z
  double nodes = 0.0, tetrahedra = 0.0, estimated_nodes = 0.0;
  int straightened = 0;  // curved elements that inverted and were made straight (fea_files.h)
  double asymmetry = 0.0;  // max |C_ij − C_ji| / √(C_ii·C_jj)
  double mesh_seconds = 0.0, solve_seconds = 0.0;
};

/// One quantity over the levels (a stiffness term as 1/C_kk: the load over the displacement it
/// alone makes): its values, the extrapolation f∞ of a least-squares fit f = f∞ + a·h² over all
/// the levels (h = 1/level; fea_hinge.cc says why not Richardson's from the last three), the
/// result's relative error |f − f∞| / |f∞| and the fit's rms scatter relative to f∞. `order` is
/// the observed order of the last three; `converging` is false where they do not approach
/// monotonically (order NaN then).
struct FeaConvergence {
  std::string quantity;  // "bending x stiffness", "peak stress, bend about x" …
  std::string unit;
  std::vector<double> values;
  double order = 0.0, extrapolated = 0.0, error = 0.0, scatter = 0.0;
  bool converging = false;
};

struct FeaHingeResult {
  HingeGeometry geometry;
  Material material;
  double stop_angle = 0.0;           // rad
  std::vector<FeaLevelResult> levels;  // coarse to fine; the last is the result
  Matrix6d compliance = Matrix6d::Zero(), stiffness = Matrix6d::Zero();  // the result's, symmetrised
  /// Peak von Mises in the notches with the hinge bent to the stop angle about x and about y by a
  /// pure moment, Pa: linear (the unit moment's stress times stop / C_θθ), no plasticity.
  double stop_stress_x = 0.0, stop_stress_y = 0.0;
  /// The same over beam theory's throat stress at that bend (hinge_geometry.h): the notch's
  /// stress concentration.
  double stress_concentration_x = 0.0, stress_concentration_y = 0.0;
  /// Where on the axis each bend turns about: z of the point a pure moment about x (y) leaves in
  /// place, m (at the notch for a two-axis hinge).
  double bending_centre_x = 0.0, bending_centre_y = 0.0;
  /// The elastic centre: the point whose compliance has the least rotation–force coupling, m in H.
  Eigen::Vector3d elastic_centre = Eigen::Vector3d::Zero();
  /// O's translation per radian of bend under a pure moment about x (column 0) and y (column 1):
  /// the drift of the centre the compliant model's hinge frame assumes fixed, m/rad.
  Eigen::Matrix<double, 3, 2> centre_drift = Eigen::Matrix<double, 3, 2>::Zero();
  Matrix6d beam_compliance = Matrix6d::Zero();
  std::vector<FeaConvergence> convergence;
  FeaTools tools;
  std::string cache_key;
  bool from_cache = false;
};

/// The canonical text of what a result depends on (geometry, material, levels, the tools'
/// versions, the pipeline's own version), whose SHA-256 is the cache key.
std::string feaCacheText(const HingeGeometry& geometry, const Material& material, const FeaSettings& settings,
                         const FeaTools& tools);

/// Meshes and solves the hinge at every level of the study, or reads the result from the cache.
/// Throws InvalidHinge (a geometry that cannot be meshed, or whose estimated node count is over
/// the limit), FeaUnavailable or FeaFailed.
FeaHingeResult analyseHinge(const HingeGeometry& geometry, const Material& material, double stop_angle,
                            const FeaSettings& settings);

/// The same result with the stresses at another stop angle (the stress is linear in the bend).
FeaHingeResult withStopAngle(FeaHingeResult result, double stop_angle);

/// One level, without the cache (the benchmark's and the checks' unit of work).
FeaLevelResult solveLevel(const HingeGeometry& geometry, const Material& material, int level, const FeaSettings& settings);

/// The convergence of values at meshes of size ∝ 1/levels (FeaConvergence).
FeaConvergence convergenceOf(std::string quantity, std::string unit, const std::vector<int>& levels,
                             const std::vector<double>& values);

}  // namespace hexbench::hinge
