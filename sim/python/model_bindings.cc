// hexbench.CompliantModel and hexbench.Workspace: static solves, compensated commands, modes and
// frequency responses of the compliant model (bindings.h).
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "common/text.h"
#include "common/units.h"
#include "kinematics/limits.h"
#include "sim/model/compensation.h"
#include "sim/model/compliant_model.h"
#include "sim/model/modal.h"
#include "sim/python/bindings.h"
#include "sim/python/numpy_rows.h"

namespace hexbench::python {
namespace {

using kinematics::Pose;
using kinematics::Vector6d;

/// A force (N, in B) at a platform point (m, from the pivot, in the platform frame C) and a moment
/// (N·m, in B).
struct Load {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

/// What a converged static solve gives.
struct Solution {
  Pose pose = Pose::Zero();
  Pose commanded = Pose::Constant(std::nan(""));
  Vector6d deflection = Vector6d::Constant(std::nan(""));
  Vector6d motor_angles = Vector6d::Zero();
  double elevation_deg = 90.0;
  bool payload = true;
  int iterations = 0, jacobian_builds = 0;
  double residual = 0.0, last_step = 0.0;
  Vector6d leg_force = Vector6d::Zero(), motor_torque = Vector6d::Zero();
  Eigen::Matrix<double, 12, 2, Eigen::RowMajor> hinge_bending = Eigen::Matrix<double, 12, 2, Eigen::RowMajor>::Zero();
  Eigen::Matrix<double, 12, 1> hinge_torsion = Eigen::Matrix<double, 12, 1>::Zero();
  Eigen::Matrix<double, 12, 1> von_mises = Eigen::Matrix<double, 12, 1>::Zero();
  Eigen::Matrix<double, 12, 1> safety_factor = Eigen::Matrix<double, 12, 1>::Zero();
  std::vector<bool> stop_engaged;
  std::vector<std::string> limit_violations;
};

struct Compensation {
  Vector6d motor_angles = Vector6d::Zero(), rigid_motor_angles = Vector6d::Zero(), residual = Vector6d::Zero();
  int iterations = 0;
  Solution solution;
  std::vector<std::string> limit_violations;
  Vector6d correction() const { return motor_angles - rigid_motor_angles; }
  bool usable() const { return limit_violations.empty(); }
};

/// The modes at an equilibrium, with what the responses need. Plain data: any thread may use it.
struct Modes {
  sim::HexapodModes modes;
  Solution equilibrium;
  Pose pose = Pose::Zero();
};

Solution solutionOf(const sim::StaticSolution& s, const Vector6d& motor_angles, const std::optional<Pose>& commanded,
                    double elevation_deg, bool payload) {
  Solution out;
  out.pose = s.pose;
  if (commanded) {
    out.commanded = *commanded;
    out.deflection = kinematics::poseError(s.pose, *commanded);
  }
  out.motor_angles = motor_angles;
  out.elevation_deg = elevation_deg;
  out.payload = payload;
  out.iterations = s.iterations;
  out.jacobian_builds = s.jacobian_builds;
  out.residual = s.residual;
  out.last_step = s.last_step;
  for (int i = 0; i < 6; ++i) {
    out.leg_force[i] = s.leg_axial_force[std::size_t(i)];
    out.motor_torque[i] = s.motor_torque[std::size_t(i)];
  }
  for (int h = 0; h < 12; ++h) {
    const sim::StaticSolution::Hinge& hinge = s.hinges[std::size_t(h)];
    out.hinge_bending(h, 0) = hinge.bend_x;
    out.hinge_bending(h, 1) = hinge.bend_y;
    out.hinge_torsion[h] = hinge.torsion;
    out.von_mises[h] = hinge.von_mises;
    out.safety_factor[h] = hinge.safety_factor;
    out.stop_engaged.push_back(hinge.stop_engaged);
  }
  out.limit_violations = s.limit_violations;
  return out;
}

void throwUnlessConverged(const sim::StaticSolution& s, const std::string& what) {
  if (s.converged()) return;
  throw NotConverged(what + " did not converge: " + sim::toString(s.status) + ": " + s.message + " (" +
                         std::to_string(s.iterations) + " iterations, residual " + formatNumber(s.residual) + " N or N m)",
                     sim::toString(s.status), s.iterations, s.residual, s.last_step, s.jacobian_builds);
}

// Refuses a commanded pose beyond the strokes or hinge stops, as the command line does.
void checkLimits(const Hexapod& h, const Pose& pose, const char* what) {
  std::vector<std::string> violations;
  std::string text = std::string(what) + " is beyond the hexapod's limits (check_limits=False solves it anyway):";
  for (const kinematics::LimitCheck& c : kinematics::checkLimits(h.geometry, pose).violations) {
    violations.push_back(c.describe());
    text += "\n  " + c.describe();
  }
  if (!violations.empty()) throw LimitExceeded(text, violations);
}

/// The conditions of a model: elevation, payload, gravity.
struct Conditions {
  double elevation_deg = 90.0;
  bool payload = true;
  bool gravity = true;
  auto key() const { return std::make_tuple(elevation_deg, payload, gravity); }
};

using Counters = sim::ModelWorkspace::Counters;

/// Adds the work of one model's workspace to `sum`.
void add(Counters& sum, const Counters& c) {
  sum.solves += c.solves;
  sum.failed_solves += c.failed_solves;
  sum.iterations += c.iterations;
  sum.jacobian_builds += c.jacobian_builds;
  sum.residual_evaluations += c.residual_evaluations;
}

class Workspace {
 public:
  Workspace(HexapodPtr hexapod, const sim::StaticOptions& solver)
      : hexapod_(std::move(hexapod)), solver_(solver), owner_(std::this_thread::get_id()) {}

  Solution solve(const std::optional<Pose>& command, const std::optional<Vector6d>& motor_angles,
                 const std::optional<Pose>& guess, const Conditions& c, const std::optional<Load>& load, bool check_limits) {
    return solveIn(entry(c, load), command, motor_angles, guess, c, check_limits);
  }
  Compensation compensate(const Pose& target, const Conditions& c, const std::optional<Load>& load,
                          double temperature_K, int max_iterations, bool check_limits) {
    Entry& e = entry(c, load);
    finitePose(target, "the target pose");
    if (check_limits) checkLimits(*hexapod_, target, "the target pose");
    if (!std::isfinite(temperature_K)) throw py::value_error("temperature_K must be a finite number (K)");
    if (max_iterations < 1) throw py::value_error("max_iterations must be at least 1");
    sim::CompensationOptions options;
    options.temperature_offset = temperature_K;
    options.max_iterations = max_iterations;
    sim::CompensatedCommand command;
    {
      py::gil_scoped_release release;
      command = sim::compensate(*e.workspace, target, options);
    }
    if (!command.converged)
      throw NotConverged("the compensation did not converge: " + command.message + " (the reached pose " +
                             formatNumber(command.residual.head<3>().norm(), 3) + " m and " +
                             formatNumber(command.residual.tail<3>().norm(), 3) + " rad from the target)",
                         command.iterations >= max_iterations ? "not converged (iteration limit)" : "not converged",
                         command.iterations, command.residual.head<3>().norm(), std::nan(""),
                         command.solution.jacobian_builds);
    Compensation out;
    out.motor_angles = command.motor_angles;
    out.rigid_motor_angles = command.rigid_motor_angles;
    out.residual = command.residual;
    out.iterations = command.iterations;
    out.solution = solutionOf(command.solution, command.motor_angles, target, c.elevation_deg, c.payload);
    out.limit_violations = command.limit_violations;
    return out;
  }

  std::shared_ptr<Modes> modes(const std::optional<Pose>& command, const Conditions& c, const std::optional<Load>& load,
                               const std::string& damping, bool check_limits) {
    sim::ModalDamping::Kind kind = sim::ModalDamping::Kind::kModal;
    if (damping == "stiffness_proportional") kind = sim::ModalDamping::Kind::kStiffnessProportional;
    else if (damping != "modal")
      throw py::value_error("damping must be 'modal' or 'stiffness_proportional', not '" + damping + "'");
    const Pose pose = command.value_or(hexapod_->geometry.homePose());
    Entry& e = entry(c, load);
    auto out = std::make_shared<Modes>();
    out->equilibrium = solveIn(e, pose, std::nullopt, std::nullopt, c, check_limits);
    out->pose = pose;
    py::gil_scoped_release release;
    out->modes = sim::modesWithHingeDamping(*e.workspace, kind);
    return out;
  }

  py::dict counters() {
    check();
    Counters sum = retired_;
    for (const auto& [key, e] : entries_) add(sum, e.workspace->counters());
    py::dict d;
    d["solves"] = sum.solves;
    d["failed_solves"] = sum.failed_solves;
    d["iterations"] = sum.iterations;
    d["jacobian_builds"] = sum.jacobian_builds;
    d["residual_evaluations"] = sum.residual_evaluations;
    d["models"] = entries_.size();
    return d;
  }

  const HexapodPtr& hexapod() const { return hexapod_; }

 private:
  struct Entry {
    std::unique_ptr<sim::CompliantModel> model;
    std::unique_ptr<sim::ModelWorkspace> workspace;
    long used = 0;  // when it was last used (the workspace's use count)
  };
  /// Models kept (each about 0.3 MB): a sweep over many elevations builds one per elevation, and
  /// the least recently used go beyond this many (building one again costs under a millisecond).
  static constexpr std::size_t kKeptModels = 16;

  // A solve in the model of `e`, whose load entry() has set.
  Solution solveIn(Entry& e, const std::optional<Pose>& command, const std::optional<Vector6d>& motor_angles,
                   const std::optional<Pose>& guess, const Conditions& c, bool check_limits) {
    if (command.has_value() == motor_angles.has_value())
      throw py::value_error("solve: give a commanded pose or motor_angles (screw angles, rad), one of the two");
    Vector6d angles;
    Pose start;
    std::optional<Pose> commanded;
    if (command) {
      commanded = finitePose(*command, "the commanded pose");
      if (check_limits) checkLimits(*hexapod_, *commanded, "the commanded pose");
      angles = e.model->motorAngles(*commanded, true);
      start = guess ? finitePose(*guess, "guess") : *commanded;
    } else {
      if (!motor_angles->allFinite()) throw py::value_error("motor_angles must be 6 finite numbers (rad)");
      angles = *motor_angles;
      // The pose the rigid kinematics give the angles (from the guess, or from home): where Newton
      // starts unless guessed, and where the limits are checked.
      const Pose near = guess ? finitePose(*guess, "guess") : hexapod_->geometry.homePose();
      std::optional<Pose> rigid;
      if (!guess || check_limits) rigid = sim::rigidPoseOf(*e.model, angles, near);
      start = guess ? near : *rigid;
      if (check_limits) checkLimits(*hexapod_, *rigid, "the pose the screw angles command");
    }
    sim::StaticSolution s;
    {
      py::gil_scoped_release release;
      s = e.workspace->solve(angles, start);
    }
    throwUnlessConverged(s, "the static solve");
    return solutionOf(s, angles, commanded, c.elevation_deg, c.payload);
  }

  void check() const {
    if (std::this_thread::get_id() != owner_)
      throw ThreadError(
          "this Workspace belongs to the thread that made it (its Simbody systems must not be used from two threads); "
          "make one in this thread with model.workspace()");
  }

  // The model and workspace of conditions `c` (built on first use, under a millisecond), with
  // `load` set for the next solve.
  Entry& entry(const Conditions& c, const std::optional<Load>& load) {
    check();
    if (!std::isfinite(c.elevation_deg) || c.elevation_deg < -90.0 || c.elevation_deg > 180.0)
      throw py::value_error("elevation_deg must be between -90 and 180 deg, not " + formatNumber(c.elevation_deg));
    const Load l = load.value_or(Load{});
    if (!l.force.allFinite() || !l.moment.allFinite() || !l.point.allFinite())
      throw py::value_error("the load's force (N), moment (N m) and point (m) must be finite numbers");
    auto found = entries_.find(c.key());
    if (found == entries_.end()) {
      if (entries_.size() >= kKeptModels) {
        auto oldest = entries_.begin();
        for (auto it = entries_.begin(); it != entries_.end(); ++it)
          if (it->second.used < oldest->second.used) oldest = it;
        add(retired_, oldest->second.workspace->counters());
        entries_.erase(oldest);
      }
      sim::ModelOptions options;
      options.elevation = c.elevation_deg * units::kDeg;
      options.payload = c.payload;
      options.gravity = c.gravity;
      Entry e;
      e.model = std::make_unique<sim::CompliantModel>(hexapod_->config, options);
      e.workspace = std::make_unique<sim::ModelWorkspace>(*e.model, solver_);
      found = entries_.emplace(c.key(), std::move(e)).first;
    }
    found->second.used = ++uses_;
    found->second.workspace->setExternalLoad(l.force, l.moment, l.point);
    return found->second;
  }

  HexapodPtr hexapod_;
  sim::StaticOptions solver_;
  std::thread::id owner_;
  std::map<std::tuple<double, bool, bool>, Entry> entries_;
  long uses_ = 0;
  Counters retired_;  // the work of models let go
};

/// The Python CompliantModel: a hexapod and the solver settings its workspaces start with.
struct Model {
  HexapodPtr hexapod;
  sim::StaticOptions solver;
};

// Per frequency, a 6x6 complex matrix: shape (n, 6, 6).
py::array_t<std::complex<double>> responses(const Modes& m, const std::vector<double>& frequencies,
                                            const std::optional<double>& damping_ratio, bool compliance,
                                            const Eigen::Vector3d& point) {
  for (double f : frequencies)
    if (!std::isfinite(f) || f < 0.0) throw py::value_error("frequencies must be finite and not negative (Hz)");
  if (!point.allFinite()) throw py::value_error("the point must be 3 finite numbers (m, from the pivot, in the platform frame)");
  sim::ModalDamping damping = m.modes.damping;
  if (damping_ratio) {
    if (!std::isfinite(*damping_ratio) || *damping_ratio < 0.0 || *damping_ratio >= 1.0)
      throw py::value_error("damping_ratio must be in [0, 1)");
    damping = sim::ModalDamping{};
    damping.ratio = *damping_ratio;
  }
  const Eigen::Vector3d p_CQ_B = kinematics::transformFromPose(m.pose).R_BP * point;
  py::array_t<std::complex<double>> out({py::ssize_t(frequencies.size()), py::ssize_t(6), py::ssize_t(6)});
  std::complex<double>* at = out.mutable_data();
  py::gil_scoped_release release;
  for (std::size_t n = 0; n < frequencies.size(); ++n) {
    const sim::Matrix6c H = compliance ? sim::complianceAt(m.modes.modal, damping, frequencies[n], p_CQ_B)
                                       : sim::transmissibility(m.modes.modal, damping, frequencies[n]);
    for (int r = 0; r < 6; ++r)
      for (int k = 0; k < 6; ++k) at[n * 36 + std::size_t(r * 6 + k)] = H(r, k);
  }
  return out;
}

template <typename Get>
py::array_t<double> perMode(const Modes& m, int width, const Get& get) {
  const std::vector<sim::Mode>& modes = m.modes.modal.modes;
  py::array_t<double> out = width == 1 ? py::array_t<double>(py::ssize_t(modes.size()))
                                       : py::array_t<double>({py::ssize_t(modes.size()), py::ssize_t(width)});
  double* at = out.mutable_data();
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const Eigen::VectorXd v = get(modes[i]);
    for (int k = 0; k < width; ++k) at[i * std::size_t(width) + std::size_t(k)] = v[k];
  }
  return out;
}

template <typename Get>
std::vector<std::string> perModeText(const Modes& m, const Get& get) {
  std::vector<std::string> out;
  for (const sim::Mode& mode : m.modes.modal.modes) out.push_back(get(mode));
  return out;
}

const char* kConditionsDoc =
    "elevation_deg: the telescope's elevation, -90 to 180 deg (90 = zenith, gravity along -z of B); payload:\n"
    "the hexapod file's payload (the 1.2 t mirror and cell) on the platform; gravity: False for a weightless\n"
    "structure; load: a hexbench.Load on the platform. The workspace keeps a model per elevation, payload and\n"
    "gravity, the 16 most recently used.";

}  // namespace

void bindModel(py::module_& m) {
  py::class_<Load>(m, "Load", "A force (N, in B) at a platform point (m, from the pivot, in the platform frame) and a moment (N m, in B).")
      .def(py::init([](const Eigen::Vector3d& force, const Eigen::Vector3d& moment, const Eigen::Vector3d& point) {
             return Load{force, moment, point};
           }),
           py::arg("force") = Eigen::Vector3d::Zero(), py::arg("moment") = Eigen::Vector3d::Zero(),
           py::arg("point") = Eigen::Vector3d::Zero())
      .def_readwrite("force", &Load::force)
      .def_readwrite("moment", &Load::moment)
      .def_readwrite("point", &Load::point)
      .def("__repr__", [](const Load& l) {
        const auto v = [](const Eigen::Vector3d& x) {
          return "[" + formatNumber(x[0]) + ", " + formatNumber(x[1]) + ", " + formatNumber(x[2]) + "]";
        };
        return "hexbench.Load(force=" + v(l.force) + ", moment=" + v(l.moment) + ", point=" + v(l.point) + ")";
      })
      .def(py::pickle([](const Load& l) { return py::make_tuple(l.force, l.moment, l.point); },
                      [](const py::tuple& t) {
                        if (t.size() != 3) throw py::value_error("not a pickled hexbench.Load");
                        return Load{t[0].cast<Eigen::Vector3d>(), t[1].cast<Eigen::Vector3d>(), t[2].cast<Eigen::Vector3d>()};
                      }));

  py::class_<Solution>(m, "Solution", R"doc(
A converged static equilibrium (a solve that does not converge raises NotConverged instead).

pose: the pivot's pose reached (m, rad); commanded: the pose commanded (NaN when screw angles were
given); deflection: the reached pose's error against the commanded one, translation (m) and
rotation vector in B (rad); motor_angles: the six screw angles held (rad); leg_force: each leg's
axial force, N, tension positive; motor_torque: N m each motor holds on its screw; per hinge (base
hinges of legs 1..6, then platform hinges 1..6): hinge_bending (12, 2) about its two axes (rad),
hinge_torsion (rad), von_mises (Pa) and safety_factor (eq. 2), stop_engaged; limit_violations:
the strokes and stops the reached pose goes beyond; iterations, jacobian_builds, residual (N or
N m), last_step (m or rad).
)doc")
      .def_readonly("pose", &Solution::pose)
      .def_readonly("commanded", &Solution::commanded)
      .def_readonly("deflection", &Solution::deflection)
      .def_readonly("motor_angles", &Solution::motor_angles)
      .def_readonly("elevation_deg", &Solution::elevation_deg)
      .def_readonly("payload", &Solution::payload)
      .def_readonly("iterations", &Solution::iterations)
      .def_readonly("jacobian_builds", &Solution::jacobian_builds)
      .def_readonly("residual", &Solution::residual)
      .def_readonly("last_step", &Solution::last_step)
      .def_readonly("leg_force", &Solution::leg_force)
      .def_readonly("motor_torque", &Solution::motor_torque)
      .def_readonly("hinge_bending", &Solution::hinge_bending)
      .def_readonly("hinge_torsion", &Solution::hinge_torsion)
      .def_readonly("von_mises", &Solution::von_mises)
      .def_readonly("safety_factor", &Solution::safety_factor)
      .def_readonly("stop_engaged", &Solution::stop_engaged)
      .def_readonly("limit_violations", &Solution::limit_violations)
      .def("__repr__", [](const Solution& s) {
        return "<hexbench.Solution deflection " + formatNumber(s.deflection.head<3>().norm() / units::kUm, 4) + " um, " +
               formatNumber(s.deflection.tail<3>().norm() / units::kArcsec, 4) + " arcsec; " +
               std::to_string(s.iterations) + " iterations>";
      });

  py::class_<Compensation>(m, "Compensation", R"doc(
A compensated command: the screw angles whose equilibrium in the compliant model is the target.

motor_angles: the six screw angles to command (rad); rigid_motor_angles: the rigid inverse
kinematics' (with the passive-spiral correction); correction: their difference; residual: the
reached pose's error against the target (m, rad); solution: the equilibrium it reaches;
limit_violations: the strokes and hinge stops the command goes beyond (then usable is False and it
is not a command to send).
)doc")
      .def_readonly("motor_angles", &Compensation::motor_angles)
      .def_readonly("rigid_motor_angles", &Compensation::rigid_motor_angles)
      .def_property_readonly("correction", &Compensation::correction)
      .def_readonly("residual", &Compensation::residual)
      .def_readonly("iterations", &Compensation::iterations)
      .def_readonly("solution", &Compensation::solution)
      .def_readonly("limit_violations", &Compensation::limit_violations)
      .def_property_readonly("usable", &Compensation::usable)
      .def("__repr__", [](const Compensation& c) {
        return "<hexbench.Compensation " + std::to_string(c.iterations) + " iterations, correction up to " +
               formatNumber(c.correction().cwiseAbs().maxCoeff(), 4) + " rad of screw" + (c.usable() ? "" : ", NOT usable") + ">";
      });

  py::class_<Modes, std::shared_ptr<Modes>>(m, "Modes", R"doc(
The natural frequencies and mode shapes at a static equilibrium, the screws held, in ascending
frequency. Plain data: it may be used from any thread.

frequency (n,) Hz; names, character ('platform', 'coupled', 'leg-local') and description (which
bodies move, how) per mode; pivot_shape (n, 6): the pivot's motion in each M-orthonormal mode
[x, y, z (m), rx, ry, rz (rad)] per unit modal coordinate; shape (n, dof): the whole shape in the
model's generalized speeds; effective_mass (n, 6): kg along x, y, z and kg m^2 about the pivot,
every body moving with the base (the finite-element convention); platform_effective_mass: the
platform alone moving; total_mass (6,): what effective masses of all modes add up to;
damping_ratio (n,): each mode's ratio from the hinges' damping; equilibrium: the Solution.
)doc")
      .def_property_readonly("frequency", [](const Modes& x) { return perMode(x, 1, [](const sim::Mode& o) { return Eigen::VectorXd::Constant(1, o.frequency); }); })
      .def_property_readonly("names", [](const Modes& x) { return perModeText(x, [](const sim::Mode& o) { return o.name; }); })
      .def_property_readonly("character", [](const Modes& x) { return perModeText(x, [](const sim::Mode& o) { return std::string(o.character()); }); })
      .def_property_readonly("description", [](const Modes& x) { return perModeText(x, [](const sim::Mode& o) { return o.description; }); })
      .def_property_readonly("pivot_shape", [](const Modes& x) { return perMode(x, 6, [](const sim::Mode& o) { return Eigen::VectorXd(o.pivot); }); })
      .def_property_readonly("effective_mass", [](const Modes& x) { return perMode(x, 6, [](const sim::Mode& o) { return Eigen::VectorXd(o.effective_mass); }); })
      .def_property_readonly("platform_effective_mass", [](const Modes& x) { return perMode(x, 6, [](const sim::Mode& o) { return Eigen::VectorXd(o.platform_effective_mass); }); })
      .def_property_readonly("platform_energy", [](const Modes& x) { return perMode(x, 1, [](const sim::Mode& o) { return Eigen::VectorXd::Constant(1, o.platform_energy); }); })
      .def_property_readonly("shape", [](const Modes& x) {
        const std::vector<sim::Mode>& modes = x.modes.modal.modes;
        const Eigen::Index dof = modes.empty() ? 0 : modes.front().shape.size();
        Eigen::MatrixXd s(Eigen::Index(modes.size()), dof);
        for (std::size_t i = 0; i < modes.size(); ++i) s.row(Eigen::Index(i)) = modes[i].shape.transpose();
        return s;
      })
      .def_property_readonly("total_mass", [](const Modes& x) { return Vector6d(x.modes.modal.total_mass); })
      .def_property_readonly("damping_ratio", [](const Modes& x) {
        std::vector<double> r;
        for (std::size_t i = 0; i < x.modes.modal.modes.size(); ++i) r.push_back(x.modes.damping.of(i, x.modes.modal.modes[i]));
        return r;
      })
      .def_readonly("equilibrium", &Modes::equilibrium)
      .def("__len__", [](const Modes& x) { return x.modes.modal.modes.size(); })
      .def("__repr__", [](const Modes& x) {
        const auto& modes = x.modes.modal.modes;
        return "<hexbench.Modes " + std::to_string(modes.size()) + " modes" +
               (modes.empty() ? "" : ", the first at " + formatNumber(modes.front().frequency, 5) + " Hz") + ">";
      })
      .def(
          "compliance",
          [](const Modes& x, const std::vector<double>& f, const Eigen::Vector3d& point, const std::optional<double>& ratio) {
            return responses(x, f, ratio, true, point);
          },
          py::arg("frequencies"), py::arg("point") = Eigen::Vector3d::Zero(), py::arg("damping_ratio") = py::none(),
          "(n, 6, 6) complex: per frequency (Hz), the pivot's motion [x, y, z (m), rx, ry, rz (rad)] per unit force\n"
          "[Fx, Fy, Fz] (N, in B) at `point` (m from the pivot, in the platform frame) and per unit moment (N m).\n"
          "The hinges' damping unless damping_ratio is given (one ratio for every mode). At 0 Hz: K^-1.")
      .def(
          "transmissibility",
          [](const Modes& x, const std::vector<double>& f, const std::optional<double>& ratio) {
            return responses(x, f, ratio, false, Eigen::Vector3d::Zero());
          },
          py::arg("frequencies"), py::arg("damping_ratio") = py::none(),
          "(n, 6, 6) complex: per frequency (Hz), the pivot's absolute motion per unit rigid motion of the base\n"
          "[x, y, z (m), rx, ry, rz (rad)] about B's origin.");

  py::class_<Model>(m, "CompliantModel", R"doc(
The compliant hexapod (Simbody): twelve flexure hinges with their full stiffness, roller-screw legs
with the passive spiral, the platform and payload under gravity. CompliantModel(hexapod) keeps the
hexapod and the solver settings; model.workspace() makes a Workspace, which solves.
)doc")
      .def(py::init([](HexapodPtr hexapod, int max_iterations, double residual_tolerance, double step_tolerance) {
             if (max_iterations < 1) throw py::value_error("max_iterations must be at least 1");
             if (!(residual_tolerance > 0.0) || !(step_tolerance > 0.0) || !std::isfinite(residual_tolerance) ||
                 !std::isfinite(step_tolerance))
               throw py::value_error("residual_tolerance (N, N m) and step_tolerance (m, rad) must be positive and finite");
             sim::StaticOptions solver;
             solver.max_iterations = max_iterations;
             solver.residual_tolerance = residual_tolerance;
             solver.step_tolerance = step_tolerance;
             return Model{std::move(hexapod), solver};
           }),
           py::arg("hexapod").none(false), py::arg("max_iterations") = sim::StaticOptions{}.max_iterations,
           py::arg("residual_tolerance") = sim::StaticOptions{}.residual_tolerance,
           py::arg("step_tolerance") = sim::StaticOptions{}.step_tolerance)
      .def_readonly("hexapod", &Model::hexapod)
      .def("__repr__", [](const Model& model) { return "<hexbench.CompliantModel of " + model.hexapod->config.source + ">"; })
      .def(
          "workspace", [](const Model& model) { return std::make_unique<Workspace>(model.hexapod, model.solver); },
          "A new Workspace: where solves happen. It belongs to the thread that calls this (a call from any\n"
          "other raises ThreadError); make one per thread.");

  py::class_<Workspace>(m, "Workspace", R"doc(
Everything a solve changes: the Simbody systems (one per elevation, payload and gravity, built on
first use), their states and the factored Jacobian kept between solves (the next solve near the
last is a few chord-Newton steps). A Workspace belongs to the thread that made it: a call from any
other thread raises ThreadError. Its solves release the GIL, so workspaces of different threads
run in parallel.
)doc")
      .def(
          "solve",
          [](Workspace& w, const std::optional<Pose>& command, const std::optional<Vector6d>& motor_angles,
             double elevation_deg, bool payload, bool gravity, const std::optional<Load>& load, const std::optional<Pose>& guess,
             bool check_limits) {
            return w.solve(command, motor_angles, guess, {elevation_deg, payload, gravity}, load, check_limits);
          },
          py::arg("command") = py::none(), py::kw_only(), py::arg("motor_angles") = py::none(), py::arg("elevation_deg") = 90.0,
          py::arg("payload").noconvert() = true, py::arg("gravity").noconvert() = true, py::arg("load") = py::none(),
          py::arg("guess") = py::none(), py::arg("check_limits").noconvert() = true,
          (std::string("The static equilibrium for a commanded pose (6,) of the pivot, [x, y, z (m), alpha, beta, gamma (rad)],\n"
                       "commanded by the rigid inverse kinematics with the passive-spiral correction, or for six screw angles (motor_angles, rad). Returns a Solution;\n"
                       "raises NotConverged (with its counts) when the solve does not converge, and LimitError for a\n"
                       "command beyond the strokes or hinge stops (check_limits=False solves it; the Solution's\n"
                       "limit_violations then say where). guess: where Newton starts (the command by default); far from\n"
                       "the command it may find another equilibrium, which limit_violations show.\n") +
           kConditionsDoc)
              .c_str())
      .def(
          "compensate",
          [](Workspace& w, const Pose& target, double elevation_deg, bool payload, bool gravity, const std::optional<Load>& load,
             double temperature_K, int max_iterations, bool check_limits) {
            return w.compensate(target, {elevation_deg, payload, gravity}, load, temperature_K, max_iterations, check_limits);
          },
          py::arg("target"), py::kw_only(), py::arg("elevation_deg") = 90.0, py::arg("payload").noconvert() = true,
          py::arg("gravity").noconvert() = true, py::arg("load") = py::none(), py::arg("temperature_K") = 0.0,
          py::arg("max_iterations") = sim::CompensationOptions{}.max_iterations, py::arg("check_limits").noconvert() = true,
          (std::string("The compensated command: the screw angles (rad) whose equilibrium is the target pose (6,) of the pivot,\n"
                       "[x, y, z (m), alpha, beta, gamma (rad)], to 1 nm and\n"
                       "0.001 arcsec. temperature_K: the legs above their reference (their thermal expansion is taken\n"
                       "back). Returns a Compensation; raises NotConverged, and LimitError for a target beyond the limits.\n") +
           kConditionsDoc)
              .c_str())
      .def(
          "modes",
          [](Workspace& w, const std::optional<Pose>& command, double elevation_deg, bool payload, bool gravity,
             const std::optional<Load>& load, const std::string& damping, bool check_limits) {
            return w.modes(command, {elevation_deg, payload, gravity}, load, damping, check_limits);
          },
          py::arg("command") = py::none(), py::kw_only(), py::arg("elevation_deg") = 90.0, py::arg("payload").noconvert() = true,
          py::arg("gravity").noconvert() = true, py::arg("load") = py::none(), py::arg("damping") = "modal",
          py::arg("check_limits").noconvert() = true,
          (std::string("The modes at the equilibrium of a commanded pose (home when None), the screws held. damping:\n"
                       "'modal' (each hinge's damping_ratio) or 'stiffness_proportional'. Returns Modes; raises\n"
                       "NotConverged, or UnstableEquilibrium when the equilibrium is not stable.\n") +
           kConditionsDoc)
              .c_str())
      .def(
          "frequency_response",
          [](Workspace& w, const std::vector<double>& frequencies, const std::string& kind, const Eigen::Vector3d& point,
             const std::optional<Pose>& command, double elevation_deg, bool payload, bool gravity, const std::optional<Load>& load,
             const std::string& damping, const std::optional<double>& damping_ratio, bool check_limits) {
            if (kind != "compliance" && kind != "transmissibility")
              throw py::value_error("kind must be 'compliance' or 'transmissibility', not '" + kind + "'");
            const std::shared_ptr<Modes> modes = w.modes(command, {elevation_deg, payload, gravity}, load, damping, check_limits);
            return responses(*modes, frequencies, damping_ratio, kind == "compliance", point);
          },
          py::arg("frequencies"), py::kw_only(), py::arg("kind") = "compliance", py::arg("point") = Eigen::Vector3d::Zero(),
          py::arg("command") = py::none(), py::arg("elevation_deg") = 90.0, py::arg("payload").noconvert() = true,
          py::arg("gravity").noconvert() = true, py::arg("load") = py::none(), py::arg("damping") = "modal",
          py::arg("damping_ratio") = py::none(), py::arg("check_limits").noconvert() = true,
          "ws.modes(...) then Modes.compliance(frequencies, point) or Modes.transmissibility(frequencies):\n"
          "(n, 6, 6) complex per frequency (Hz).")
      .def_property_readonly("counters", &Workspace::counters, "Work done so far: solves, failed solves, iterations, Jacobian builds, models.")
      .def_property_readonly("hexapod", &Workspace::hexapod)
      .def("__repr__", [](const Workspace& w) { return "<hexbench.Workspace of " + w.hexapod()->config.source + ">"; });
}

}  // namespace hexbench::python
