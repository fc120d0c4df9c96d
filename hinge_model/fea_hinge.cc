// Tests: tests/hinge_model/fea_hinge_test.cc (runs gmsh and ccx; skipped, saying so, where they
//  are not installed).
#include "hinge_model/fea_hinge.h"

#include <stdlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>

#include "common/files.h"
#include "common/parallel.h"
#include "common/process.h"
#include "common/sha256.h"
#include "common/text.h"
#include "common/units.h"

namespace hexbench::hinge {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Bumped whenever the model the files describe changes (mesh, deck, checks), so that no cached
// result of an older pipeline is read as this one's.
constexpr int kPipelineVersion = 2;  // 2: the quarter model, inverted elements straightened
// The order of convergence the extrapolation assumes: the default notch's torsion converges as
// h^2.0 over levels 6 to 8 and its bending as h^3 (the slower of the two, so that the estimate errs
// large for bending).
constexpr double kAssumedOrder = 2.0;
constexpr const char* kPackages = "Debian's gmsh and calculix-ccx packages (apt-get install gmsh calculix-ccx)";

// A folder of our own under the system's temporary folder (or `under`), removed with all it holds
// when done: nothing else is ever deleted.
class TemporaryFolder {
 public:
  explicit TemporaryFolder(const std::string& under) {
    const fs::path root = under.empty() ? fs::temp_directory_path() : fs::path(under);
    std::string name = (root / "hexbench-fea-XXXXXX").string();
    if (mkdtemp(name.data()) == nullptr) throw FeaFailed("cannot make a temporary folder in " + root.string(), "");
    path_ = name;
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// "exit 3" or "signal 9": how a program that failed ended.
std::string howItEnded(const ProgramResult& r) {
  return r.end_signal != 0 ? "signal " + std::to_string(r.end_signal) : "exit " + std::to_string(r.exit_code);
}

// The last lines of a program's output, for a failure's message.
std::string tail(const std::string& output, std::size_t lines = 15) {
  std::size_t at = output.size(), found = 0;
  while (at > 0) {
    const std::size_t newline = output.rfind('\n', at - 1);
    if (newline == std::string::npos) break;
    if (++found > lines) return output.substr(newline + 1);
    at = newline;
  }
  return output;
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

std::string readOrFail(const fs::path& path, const std::string& log) {
  const std::optional<std::string> text = readFile(path.string());
  if (!text) throw FeaFailed("no " + path.filename().string() + " was written", tail(log));
  return *text;
}

// The mesh fills the part: its volume is within 3 % of the beam model's ∫A dz. Measured within
// 0.05 % on the default notch at levels 2 to 4, and 1.2 % over at level 1 for a notch of R = 50 mm
// in a 103 × 33 mm blank, where the straight edges of the coarse elements that had to be
// straightened cut across the concave notch. A mesh with a missing piece (a land is 5 to 10 % of
// a part) or a doubled one is far outside.
void checkVolume(const HingeGeometry& g, const FeaMesh& mesh, const std::string& log) {
  const double ratio = meshVolume(mesh) * (mesh.quarter() ? 4.0 : 1.0) / partVolume(g);
  if (!(std::abs(ratio - 1.0) < 0.03))
    throw FeaFailed("the mesh's volume is " + formatNumber(ratio, 4) + " times the part's: gmsh did not mesh the part as drawn",
                    tail(log));
}

// Meshes the part in `folder`: gmsh, then the Jacobian check; curved elements that invert are
// made straight (fea_files.h, straightenInverted).
FeaMesh meshPart(const HingeGeometry& g, const MeshLevel& level, const FeaSettings& settings, const fs::path& folder,
                 int& straightened) {
  writeFileAtomically((folder / "hinge.geo").string(), gmshScript(g, level));
  const ProgramResult r = runProgram({"gmsh", "hinge.geo", "-3", "-nt", "1", "-format", "msh2", "-o", "hinge.msh"},
                                     folder.string(), settings.mesh_timeout);
  if (!r.started) throw FeaUnavailable(std::string("gmsh could not be started: install ") + kPackages);
  if (r.timed_out)
    throw FeaFailed("gmsh ran past its timeout of " + formatNumber(settings.mesh_timeout) + " s meshing the " + g.kindName() +
                        " at level " + std::to_string(level.level),
                    tail(r.output));
  const std::size_t own = r.output.find("Error   : hexbench: ");
  if (own != std::string::npos)
    throw FeaFailed("gmsh: " + r.output.substr(own + 20, r.output.find('\n', own) - own - 20), tail(r.output));
  if (r.exit_code != 0) throw FeaFailed("gmsh failed (" + howItEnded(r) + ")", tail(r.output));
  FeaMesh mesh;
  try {
    mesh = readGmshMesh(readOrFail(folder / "hinge.msh", r.output), "hinge.msh");
  } catch (const FeaFileError& e) {
    throw FeaFailed(std::string("gmsh's mesh does not read: ") + e.what(), tail(r.output));
  }
  if (!mesh.quarter()) throw FeaFailed("gmsh's mesh has no planes of symmetry (SYMX, SYMY)", tail(r.output));
  straightened = straightenInverted(mesh);
  const std::size_t inverted = invertedTetrahedra(mesh).size();
  if (inverted > 0)
    throw FeaFailed(std::to_string(inverted) + " elements stay inverted with straight edges: their corners are", tail(r.output));
  checkVolume(g, mesh, r.output);
  return mesh;
}

// The compliance's checks that need no beam model.
void checkCompliance(const Matrix6d& C, double& asymmetry, const std::string& log) {
  if (!C.allFinite()) throw FeaFailed("the compliance has entries that are not numbers", tail(log));
  asymmetry = 0.0;
  for (int r = 0; r < 6; ++r) {
    if (!(C(r, r) > 0.0)) throw FeaFailed("the compliance's diagonal term " + std::to_string(r) + " is not positive", tail(log));
    // The .dat prints seven significant digits: the two entries' rounding (up to 5e-7 of each) is
    // taken off before the asymmetry is held to 1e-6 of √(C_ii·C_jj).
    for (int c = 0; c < r; ++c)
      asymmetry = std::max(asymmetry, std::max(0.0, std::abs(C(r, c) - C(c, r)) - 5e-7 * (std::abs(C(r, c)) + std::abs(C(c, r)))) /
                                          std::sqrt(C(r, r) * C(c, c)));
  }
  constexpr double kSymmetry = 1e-6;
  if (asymmetry > kSymmetry)
    throw FeaFailed("the compliance is not symmetric: " + formatNumber(asymmetry, 3) + " of the diagonal, over " +
                        formatNumber(kSymmetry) + " (a solver that did not converge, or a constraint missing)",
                    tail(log));
  const Vector6d d = C.diagonal().cwiseSqrt().cwiseInverse();
  const Matrix6d scaled = d.asDiagonal() * (0.5 * (C + C.transpose())) * d.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(scaled);
  if (!(eigen.eigenvalues().minCoeff() > 1e-9))
    throw FeaFailed("the compliance is not positive definite (smallest scaled eigenvalue " +
                        formatNumber(eigen.eigenvalues().minCoeff(), 3) + ")",
                    tail(log));
}

// Against the beam model: a part held as it should be is within a factor of 2 of it in every
// term (a singular model comes out many orders of magnitude off). Measured within 0.93 to 1.28
// (docs/physics.md), torsion included now that the beam holds the throat's warping.
void checkAgainstBeam(const Matrix6d& C, const Matrix6d& beam, const std::string& log) {
  for (int k = 0; k < 6; ++k) {
    const double ratio = C(k, k) / beam(k, k);
    if (!(ratio > 0.5 && ratio < 2.0))
      throw FeaFailed(std::string("the ") + coordinateName(k) + " compliance is " + formatNumber(ratio, 3) +
                          " times the beam model's, outside a factor of 2: the model is not held as meant",
                      tail(log));
  }
}

// Every check of a level's result, a solve's or the cache's: the stresses, then the compliance
// alone and against the beam model. Sets the level's asymmetry.
void checkLevel(const HingeGeometry& g, const Material& m, FeaLevelResult& level, const std::string& log) {
  // A moment that stresses no node of the notches is a result that did not come out.
  for (int k = 0; k < 3; ++k)
    if (!(level.unit_moment_stress(k) > 0.0))
      throw FeaFailed(std::string("no stress in the notches under the unit moment about ") + "xyz"[k], "");
  checkCompliance(level.compliance, level.asymmetry, log);
  checkAgainstBeam(level.compliance, beamCompliance(g, m), log);
}

// The estimated node count at `level`; InvalidHinge when it is over the settings' limit.
double checkedNodeEstimate(const HingeGeometry& g, int level, const FeaSettings& settings) {
  const double nodes = estimatedNodes(g, MeshLevel{level, 0.0});
  if (nodes > settings.max_nodes)
    throw InvalidHinge({"the " + std::string(g.kindName()) + " at FEA level " + std::to_string(level) + " would need about " +
                        formatNumber(nodes, 3) + " nodes, over the limit of " + formatNumber(settings.max_nodes, 3) +
                        " (a thicker throat, a smaller part or a coarser level)"});
  return nodes;
}

FeaLevelResult solveWith(const HingeGeometry& g, const Material& m, int level_number, const FeaSettings& settings) {
  validate(g);
  if (level_number < 1) throw std::invalid_argument("an FEA level below 1");
  const MeshLevel level{level_number, 0.0};
  FeaLevelResult result;
  result.level = level_number;
  result.estimated_nodes = checkedNodeEstimate(g, level_number, settings);
  const TemporaryFolder folder(settings.work_folder);
  auto start = std::chrono::steady_clock::now();
  FeaMesh mesh = meshPart(g, level, settings, folder.path(), result.straightened);
  if (!settings.quarter) mesh = mirroredQuarter(mesh);
  result.mesh_seconds = seconds(start);
  result.nodes = double(mesh.positions.size());
  result.tetrahedra = double(mesh.tetrahedra.size());
  // The stress counts in the notches only (a plain bar's middle half): the clamp's edges carry a
  // singular stress.
  std::vector<char> in_notch(std::size_t(mesh.largestNodeId()) + 1, 0);
  for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
    const double z = mesh.positions[k].z();
    bool counted = g.plain() && std::abs(z) <= 0.25 * g.length();
    for (const double zc : g.notchCentres()) counted = counted || std::abs(z - zc) <= g.radius;
    if (counted) in_notch[std::size_t(mesh.node_ids[k])] = 1;
  }
  const ReferenceNodes refs = referenceNodes(mesh);
  // The decks (the whole part's six load cases, or a quarter's four symmetry classes) split
  // between the processes, each single-threaded when there are several.
  const std::vector<std::vector<int>> groups = deckGroups(mesh);
  const int processes = std::clamp(settings.processes, 1, int(groups.size()));
  const std::string threads = std::to_string(processes == 1 ? 2 : 1);
  std::vector<std::vector<Eigen::Matrix<double, 6, 1>>> columns(groups.size());
  std::vector<std::vector<PeakStress>> stresses(groups.size());
  std::vector<std::string> logs(groups.size());
  start = std::chrono::steady_clock::now();
  parallelFor(0, groups.size(), processes, [&](std::size_t k, int) {
    const fs::path job = folder.path() / ("ccx" + std::to_string(k));
    std::error_code made;
    fs::create_directory(job, made);
    if (made) throw FeaFailed("cannot make the solver's folder " + job.string() + ": " + made.message(), "");
    writeFileAtomically((job / "job.inp").string(), calculixDeck(mesh, m, groups[k], settings.load));
    const ProgramResult r = runProgram({"ccx", "-i", "job"}, job.string(), settings.solve_timeout, SIGKILL, 30.0,
                                       {"OMP_NUM_THREADS=" + threads, "CCX_NPROC_STIFFNESS=" + threads,
                                        "CCX_NPROC_EQUATION_SOLVER=" + threads});
    logs[k] = r.output;
    if (!r.started) throw FeaUnavailable(std::string("ccx could not be started: install ") + kPackages);
    if (r.timed_out)
      throw FeaFailed("ccx ran past its timeout of " + formatNumber(settings.solve_timeout) + " s at level " +
                          std::to_string(level_number) + " (" + formatNumber(result.nodes) + " nodes)",
                      tail(r.output));
    // ccx exits 0 on some errors (a missing include) and 201 on its error path: its log is read
    // as well. A program ended by a signal says which.
    if (r.exit_code != 0 || r.output.find("*ERROR") != std::string::npos)
      throw FeaFailed("ccx failed (" + howItEnded(r) + ")", tail(r.output));
    try {
      columns[k] = readCalculixDisplacements(readOrFail(job / "job.dat", r.output), refs, "job.dat");
      stresses[k] = readCalculixPeakStresses(readOrFail(job / "job.frd", r.output),
                                             [&](int node) { return node > 0 && node < int(in_notch.size()) && in_notch[std::size_t(node)]; },
                                             "job.frd");
    } catch (const FeaFileError& e) {
      throw FeaFailed(std::string("ccx's output does not read: ") + e.what(), tail(r.output));
    }
    if (columns[k].size() != groups[k].size() || stresses[k].size() != groups[k].size())
      throw FeaFailed("ccx wrote " + std::to_string(columns[k].size()) + " displacement and " + std::to_string(stresses[k].size()) +
                          " stress blocks for " + std::to_string(groups[k].size()) + " load steps",
                      tail(r.output));
  });
  result.solve_seconds = seconds(start);
  for (std::size_t k = 0; k < groups.size(); ++k)
    for (std::size_t j = 0; j < groups[k].size(); ++j) {
      const int step = groups[k][j];
      result.compliance.col(step) = columns[k][j] / settings.load;
      if (step < 3) result.unit_moment_stress(step) = stresses[k][j].von_mises / settings.load;
    }
  std::string log;
  for (const std::string& l : logs) log += l;
  checkLevel(g, m, result, log);
  return result;
}

std::vector<int> studyLevels(const FeaSettings& settings) {
  const int first = std::max(1, settings.level - std::max(2, settings.coarser_levels));
  if (settings.level - first < 2)
    throw std::invalid_argument("an FEA convergence study needs three levels: level " + std::to_string(settings.level) + " has " +
                                std::to_string(std::max(0, settings.level - first + 1)));
  std::vector<int> levels;
  for (int l = first; l <= settings.level; ++l) levels.push_back(l);
  return levels;
}

// The quantities derived from the levels' solves.
void derive(FeaHingeResult& r) {
  const FeaLevelResult& last = r.levels.back();
  r.compliance = 0.5 * (last.compliance + last.compliance.transpose());
  r.stiffness = r.compliance.inverse();
  r.stiffness = 0.5 * (r.stiffness + r.stiffness.transpose());
  const Matrix6d& C = r.compliance;
  r.beam_compliance = beamCompliance(r.geometry, r.material);
  // Bent to the stop by a pure moment about x: M = stop / C_θxθx; the stress is linear in M.
  r.stop_stress_x = last.unit_moment_stress(0) * r.stop_angle / C(0, 0);
  const HingeSection first = hingeSection(r.geometry, r.geometry.thinnestAboutX());
  r.stress_concentration_x = last.unit_moment_stress(0) / (0.5 * first.extent_y / first.inertia_x);
  if (r.geometry.bendsAboutY()) {
    const HingeSection second = hingeSection(r.geometry, r.geometry.thinnestAboutY());
    r.stop_stress_y = last.unit_moment_stress(1) * r.stop_angle / C(1, 1);
    r.stress_concentration_y = last.unit_moment_stress(1) / (0.5 * second.extent_x / second.inertia_y);
  } else {
    r.stop_stress_y = r.stress_concentration_y = kNaN;  // a single notch does not bend about y
  }
  // Under a pure moment about x, O moves by u and the part turns by θ; the axis point (0, 0, c)
  // stays where u + θ × (0, 0, c) = 0: c = u_y/θx (about y: c = −u_x/θy).
  r.bending_centre_x = C(kShearY, kBendX) / C(kBendX, kBendX);
  r.bending_centre_y = -C(kShearX, kBendY) / C(kBendY, kBendY);
  r.centre_drift.col(0) = C.col(kBendX).tail<3>() / C(kBendX, kBendX);
  r.centre_drift.col(1) = C.col(kBendY).tail<3>() / C(kBendY, kBendY);
  // The elastic centre: the point r whose compliance's rotation–force block, C_θF + C_θθ·[r]×
  // (the compliance referred to r), is least in the Frobenius norm: linear least squares in r.
  const Eigen::Matrix3d C_tt = C.topLeftCorner<3, 3>(), C_tf = C.topRightCorner<3, 3>();
  Eigen::Matrix<double, 9, 3> M;
  for (int k = 0; k < 3; ++k) {
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(k);
    S << 0, -e.z(), e.y(), e.z(), 0, -e.x(), -e.y(), e.x(), 0;
    const Eigen::Matrix3d column = C_tt * S;
    M.col(k) = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(column.data());
  }
  const Eigen::Matrix<double, 9, 1> b = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(C_tf.data());
  r.elastic_centre = -(M.transpose() * M).ldlt().solve(M.transpose() * b);
  // Convergence of each stiffness term and of the stresses over the levels.
  std::vector<int> levels;
  for (const FeaLevelResult& l : r.levels) levels.push_back(l.level);
  r.convergence.clear();
  // Each term as an engineer quotes it: the load over the displacement it makes alone (1/C_kk, a
  // pure moment's bending stiffness), not K_kk, which holds the other five still and, for a
  // two-axis hinge whose bends are centred at its notches, is several times stiffer.
  for (int k = 0; k < 6; ++k) {
    std::vector<double> values;
    for (const FeaLevelResult& l : r.levels) values.push_back(1.0 / l.compliance(k, k));
    r.convergence.push_back(convergenceOf(std::string(coordinateName(k)) + " stiffness", k < 3 ? "N m/rad" : "N/m", levels, values));
  }
  for (int k = 0; k < (r.geometry.bendsAboutY() ? 2 : 1); ++k) {
    std::vector<double> values;
    for (const FeaLevelResult& l : r.levels) values.push_back(l.unit_moment_stress(k) * r.stop_angle / l.compliance(k, k));
    r.convergence.push_back(convergenceOf(std::string("peak stress at the stop, bend about ") + (k == 0 ? "x" : "y"), "Pa", levels, values));
  }
}

// The cache file: a line per level, its numbers at full precision.
std::string cacheText(const FeaHingeResult& r, const std::string& key_text) {
  std::ostringstream out;
  out << "hexbench FEA cache " << kPipelineVersion << "\n" << key_text << "levels " << r.levels.size() << "\n";
  const auto put = [&](double v) { out << " " << formatNumber(v, 17); };
  for (const FeaLevelResult& l : r.levels) {
    out << "level " << l.level;
    for (int k = 0; k < 36; ++k) put(l.compliance(k % 6, k / 6));
    for (int k = 0; k < 3; ++k) put(l.unit_moment_stress(k));
    for (const double v : {l.nodes, l.tetrahedra, l.estimated_nodes, double(l.straightened), l.asymmetry, l.mesh_seconds, l.solve_seconds})
      put(v);
    out << "\n";
  }
  return out.str();
}

// The levels a cache file holds; nothing when it is not one this pipeline wrote for this key.
std::optional<std::vector<FeaLevelResult>> readCache(const std::string& text, const std::string& key_text) {
  const std::string head = "hexbench FEA cache " + std::to_string(kPipelineVersion) + "\n" + key_text;
  if (text.compare(0, head.size(), head) != 0) return std::nullopt;
  std::istringstream in(text.substr(head.size()));
  std::string word;
  std::size_t count = 0;
  if (!(in >> word >> count) || word != "levels" || count == 0 || count > 20) return std::nullopt;
  std::vector<FeaLevelResult> levels(count);
  for (FeaLevelResult& l : levels) {
    if (!(in >> word >> l.level) || word != "level") return std::nullopt;
    for (int k = 0; k < 36; ++k)
      if (!(in >> l.compliance(k % 6, k / 6))) return std::nullopt;
    for (int k = 0; k < 3; ++k)
      if (!(in >> l.unit_moment_stress(k))) return std::nullopt;
    double straightened = 0.0;
    if (!(in >> l.nodes >> l.tetrahedra >> l.estimated_nodes >> straightened >> l.asymmetry >> l.mesh_seconds >> l.solve_seconds))
      return std::nullopt;
    l.straightened = int(straightened);
    if (!l.compliance.allFinite()) return std::nullopt;
  }
  return levels;
}

std::string versionIn(const std::string& output, const std::string& after) {
  const std::size_t at = after.empty() ? 0 : output.find(after);
  if (at == std::string::npos) return "";
  std::size_t start = at + after.size();
  while (start < output.size() && output[start] == ' ') ++start;
  std::size_t end = start;
  while (end < output.size() && (std::isdigit(static_cast<unsigned char>(output[end])) || output[end] == '.')) ++end;
  return output.substr(start, end - start);
}

}  // namespace

FeaTools findFeaTools() {
  FeaTools tools;
  const ProgramResult gmsh = runProgram({"gmsh", "--version"}, "", 30.0);
  if (!gmsh.started) throw FeaUnavailable(std::string("gmsh is not installed: a hinge given by its geometry needs ") + kPackages);
  tools.gmsh_version = versionIn(gmsh.output, "");
  // ccx -v prints "This is Version 2.20".
  const ProgramResult ccx = runProgram({"ccx", "-v"}, "", 30.0);
  if (!ccx.started) throw FeaUnavailable(std::string("ccx is not installed: a hinge given by its geometry needs ") + kPackages);
  tools.ccx_version = versionIn(ccx.output, "Version");
  if (tools.gmsh_version.empty() || tools.ccx_version.empty())
    throw FeaUnavailable("gmsh or ccx did not say its version (gmsh: " + tail(gmsh.output, 2) + "; ccx: " + tail(ccx.output, 2) +
                         "); " + kPackages + " are the ones hexbench knows");
  return tools;
}

FeaConvergence convergenceOf(std::string quantity, std::string unit, const std::vector<int>& levels, const std::vector<double>& values) {
  FeaConvergence c;
  c.quantity = std::move(quantity);
  c.unit = std::move(unit);
  c.values = values;
  c.order = c.extrapolated = c.scatter = kNaN;
  const std::size_t n = values.size();
  if (n < 2 || levels.size() != n) return c;
  c.error = std::abs(values[n - 1] - values[n - 2]) / std::abs(values[n - 1]);
  if (n < 3) return c;
  // f∞ and a from the least-squares fit f = f∞ + a·h^2 over every level, h = 1/level: unstructured
  // meshes scatter about their trend by some 0.1 % from one level to the next, more than three
  // levels' Richardson extrapolation can tell from convergence (it took the default notch's
  // torsion at levels 3 to 5 to be of order 9, its error 0.01 %; it is 0.24 % against levels 6 to 8).
  Eigen::MatrixXd A(Eigen::Index(n), 2);
  Eigen::VectorXd f(static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) {
    A(Eigen::Index(k), 0) = 1.0;
    A(Eigen::Index(k), 1) = std::pow(1.0 / levels[k], kAssumedOrder);
    f(Eigen::Index(k)) = values[k];
  }
  const Eigen::Vector2d fit = A.colPivHouseholderQr().solve(f);
  c.extrapolated = fit(0);
  c.error = std::abs(values[n - 1] - c.extrapolated) / std::abs(c.extrapolated);
  c.scatter = std::sqrt((A * fit - f).squaredNorm() / double(n)) / std::abs(c.extrapolated);
  // The observed order of the last three, reported beside it: (f1 − f2)/(f2 − f3) =
  // (h1^p − h2^p)/(h2^p − h3^p), solved for p by bisection.
  const double h1 = 1.0 / levels[n - 3], h2 = 1.0 / levels[n - 2], h3 = 1.0 / levels[n - 1];
  const double ratio = (values[n - 3] - values[n - 2]) / (values[n - 2] - values[n - 1]);
  if (!(std::isfinite(ratio) && ratio > 0.0)) return c;  // not monotone, or no change at all
  const auto g = [&](double p) { return (std::pow(h1, p) - std::pow(h2, p)) / (std::pow(h2, p) - std::pow(h3, p)) - ratio; };
  double lo = 0.05, hi = 12.0;
  if (!(g(lo) * g(hi) < 0.0)) return c;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (g(lo) * g(mid) <= 0.0 ? hi : lo) = mid;
  }
  c.order = 0.5 * (lo + hi);
  c.converging = true;
  return c;
}

std::string feaCacheText(const HingeGeometry& g, const Material& m, const FeaSettings& settings, const FeaTools& tools) {
  std::ostringstream out;
  const auto put = [&](const char* name, double v) { out << name << " " << formatNumber(v, 17) << "\n"; };
  out << "pipeline " << kPipelineVersion << "\nkind " << g.kindName() << "\nmodel " << (settings.quarter ? "quarter" : "whole") << "\n";
  put("radius_m", g.radius);
  put("throat_m", g.throat);
  put("width_m", g.width);
  put("thickness_m", g.thickness);
  put("notch_distance_m", g.notch_distance);
  put("land_m", g.land);
  put("youngs_modulus_Pa", m.youngs_modulus);
  put("poisson_ratio", m.poisson_ratio);
  out << "levels";
  for (const int l : studyLevels(settings)) out << " " << l;
  out << "\ngmsh " << tools.gmsh_version << "\nccx " << tools.ccx_version << "\n";
  return out.str();
}

FeaLevelResult solveLevel(const HingeGeometry& g, const Material& m, int level, const FeaSettings& settings) {
  (void)findFeaTools();
  return solveWith(g, m, level, settings);
}

FeaHingeResult analyseHinge(const HingeGeometry& g, const Material& m, double stop_angle, const FeaSettings& settings) {
  validate(g);
  FeaHingeResult r;
  r.geometry = g;
  r.material = m;
  r.stop_angle = stop_angle;
  r.tools = findFeaTools();
  const std::string key_text = feaCacheText(g, m, settings, r.tools);
  r.cache_key = sha256Hex(key_text);
  const fs::path cached = settings.cache_folder.empty() ? fs::path() : fs::path(settings.cache_folder) / ("fea-" + r.cache_key + ".txt");
  if (!cached.empty()) {
    if (const std::optional<std::string> text = readFile(cached.string())) {
      if (std::optional<std::vector<FeaLevelResult>> levels = readCache(*text, key_text)) {
        // What the cache holds is checked again as a solve's result is (a file edited or cut).
        bool sound = true;
        for (FeaLevelResult& l : *levels) {
          try {
            checkLevel(g, m, l, "");
          } catch (const FeaFailed&) {
            sound = false;
          }
        }
        if (sound) {
          r.levels = std::move(*levels);
          r.from_cache = true;
          derive(r);
          return r;
        }
      }
    }
  }
  // Each level checks its own estimate before meshing; the finest first, so that a part over
  // the limit is refused before any time is spent.
  const std::vector<int> levels = studyLevels(settings);
  (void)checkedNodeEstimate(g, levels.back(), settings);
  for (const int level : levels) r.levels.push_back(solveWith(g, m, level, settings));
  derive(r);
  if (!cached.empty()) {
    // A file of that name that this pipeline did not write is left as it is, and nothing cached.
    const std::optional<std::string> there = readFile(cached.string());
    if (!there || there->rfind("hexbench FEA cache ", 0) == 0) {
      std::error_code ignored;
      fs::create_directories(settings.cache_folder, ignored);
      try {
        writeFileAtomically(cached.string(), cacheText(r, key_text));
      } catch (const std::exception&) {
        // A cache that cannot be written costs time, not results.
      }
    }
  }
  return r;
}

FeaHingeResult withStopAngle(FeaHingeResult result, double stop_angle) {
  result.stop_angle = stop_angle;
  derive(result);
  return result;
}

}  // namespace hexbench::hinge
