// hexbench.Hexapod: a hexapod description read by the strict reader, and its rigid kinematics
// with numpy arrays in and out (bindings.h).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "kinematics/forward_kinematics.h"
#include "kinematics/inverse_kinematics.h"
#include "kinematics/jacobian.h"
#include "kinematics/limits.h"
#include "kinematics/stiffness.h"
#include "sim/config/hexapod_reader.h"
#include "sim/config/hexapod_variation.h"
#include "sim/python/bindings.h"
#include "sim/python/numpy_rows.h"

namespace hexbench::python {
namespace {

using kinematics::kNumLegs;
using kinematics::Pose;
using kinematics::Vector6d;

HexapodPtr read(sim::YamlDocument& document) {
  sim::YamlMap root = document.root();
  sim::HexapodConfig config = sim::readHexapodConfig(document, root);
  document.throwIfProblems();
  kinematics::HexapodGeometry geometry = config.geometry();
  return std::make_shared<Hexapod>(
      Hexapod{std::move(config), std::move(geometry), sim::withoutAliases(document.resolved()), document.file()});
}

HexapodPtr withValues(const Hexapod& h, const std::map<std::string, double>& values) {
  YAML::Node tree = YAML::Clone(h.tree);
  for (const auto& [path, value] : values) {
    const sim::Addressed addressed = sim::addressValues(tree, path);
    if (!addressed.problem.empty()) throw ConfigError({{h.name, 0, 0, path, "", addressed.problem}});
    if (addressed.values.size() != 1 || addressed.values.front().path != path)
      throw ConfigError({{h.name, 0, 0, path, "",
                          "names " + std::to_string(addressed.values.size()) +
                              " numbers; with_values takes one number's path (values() lists them)"}});
    if (!std::isfinite(value)) throw ConfigError({{h.name, 0, 0, path, formatNumber(value), "must be a finite number"}});
    sim::writeValue(tree, path, value);
  }
  sim::HexapodConfig config;
  try {
    config = sim::readWithValues(tree, {}, h.name, h.config.source);
  } catch (const ConfigError& e) {
    // A value written by with_values has no line of its own in the file: said as the value given.
    std::vector<ConfigProblem> problems = e.problems();
    for (ConfigProblem& p : problems)
      if (values.count(p.key)) {
        p.line = p.column = 0;
        p.message += " (the value given to with_values)";
      }
    throw ConfigError(problems);
  }
  kinematics::HexapodGeometry geometry = config.geometry();
  return std::make_shared<Hexapod>(Hexapod{std::move(config), std::move(geometry), tree, h.name});
}

std::string toYaml(const Hexapod& h) {
  YAML::Emitter out;
  out << h.tree;
  return std::string(out.c_str()) + "\n";
}

// Per leg (rows of 6) for every pose.
py::dict legStates(const Hexapod& h, const Array& poses) {
  const Rows rows = rowsOf(poses, 6, "pose");
  const char* names[] = {"length",         "delta_length",          "active_length",           "passive_length",
                         "passive_rotation", "base_about_first_axis", "base_about_second_axis", "platform_about_first_axis",
                         "platform_about_second_axis"};
  std::vector<py::array_t<double>> out;
  for (std::size_t k = 0; k < std::size(names); ++k) out.push_back(rowsLike(rows, 6));
  std::vector<double*> at;
  for (auto& a : out) at.push_back(a.mutable_data());
  {
    py::gil_scoped_release release;
    for (py::ssize_t r = 0; r < rows.count; ++r) {
      const Pose pose = rows.row6(r);
      const kinematics::InverseKinematics ik = kinematics::solveInverseKinematics(h.geometry, pose);
      const auto angles = kinematics::hingeAngles(h.geometry, pose);
      for (int i = 0; i < kNumLegs; ++i) {
        const std::size_t c = std::size_t(r * 6 + i), leg = std::size_t(i);
        const kinematics::LegState& s = ik.legs[leg];
        const double values[] = {s.length,
                                 s.delta_length,
                                 s.active_length,
                                 s.passive_length,
                                 s.passive_rotation,
                                 angles[leg].base.about_first_axis,
                                 angles[leg].base.about_second_axis,
                                 angles[leg].platform.about_first_axis,
                                 angles[leg].platform.about_second_axis};
        for (std::size_t k = 0; k < std::size(names); ++k) at[k][c] = values[k];
      }
    }
  }
  py::dict d;
  for (std::size_t k = 0; k < std::size(names); ++k) d[names[k]] = out[k];
  return d;
}

py::array_t<double> legLengths(const Hexapod& h, const Array& poses) {
  const Rows rows = rowsOf(poses, 6, "pose");
  py::array_t<double> out = rowsLike(rows, 6);
  double* at = out.mutable_data();
  const auto fill = [&] {
    for (py::ssize_t r = 0; r < rows.count; ++r) {
      const Vector6d lengths = kinematics::legLengths(h.geometry, rows.row6(r));
      for (int i = 0; i < 6; ++i) at[r * 6 + i] = lengths[i];
    }
  };
  if (rows.count > 64) {  // releasing the GIL costs more than one pose's lengths
    py::gil_scoped_release release;
    fill();
  } else {
    fill();
  }
  return out;
}

Pose forwardKinematics(const Hexapod& h, const Vector6d& lengths, const std::optional<Pose>& guess) {
  if (!lengths.allFinite()) throw py::value_error("fk: the leg lengths must be finite numbers (m)");
  const kinematics::ForwardKinematicsResult r =
      kinematics::solveForwardKinematics(h.geometry, lengths, guess.value_or(h.geometry.homePose()));
  if (!r.converged())
    throw NotConverged("fk: " + std::string(kinematics::toString(r.status)) + ": " + r.message,
                       kinematics::toString(r.status), r.iterations, r.residual);
  return r.pose();
}

Pose poseOr(const Hexapod& h, const std::optional<Pose>& pose) {
  return finitePose(pose.value_or(h.geometry.homePose()), "the pose");
}

py::array_t<double> jointsArray(const Hexapod& h, bool base) {
  py::array_t<double> out({6, 3});
  double* at = out.mutable_data();
  for (int i = 0; i < kNumLegs; ++i)
    for (int k = 0; k < 3; ++k) at[i * 3 + k] = (base ? h.geometry.p_BoBi_B(i) : h.geometry.p_PoAi_P(i))[k];
  return out;
}

}  // namespace

void bindHexapod(py::module_& m) {
  py::class_<Hexapod, HexapodPtr>(m, "Hexapod", R"doc(
A hexapod description, read and checked by hexbench's strict reader; it never changes.

Poses are those of the pivot frame C in the base frame B: [x, y, z, alpha, beta, gamma] with x, y, z
in m and the angles in rad, R = Rz(gamma) Ry(beta) Rx(alpha) about B's fixed axes (the paper's
eq. 4). They are absolute: home is ``home_pose``. Every number in and out is SI (m, rad, N, N/m).
A Hexapod may be used from any thread; its array functions release the GIL.
)doc")
      .def_static(
          "load",
          [](const py::object& path) {
            sim::YamlDocument document = sim::YamlDocument::load(py::str(py::module_::import("os").attr("fspath")(path)));
            return read(document);
          },
          py::arg("path"),
          "Reads a hexapod file (the strict reader, includes followed). Raises ConfigError with the file,\n"
          "line, key and message of every problem, as the command line prints them.")
      .def_static(
          "from_yaml",
          [](const std::string& text, const std::string& name) {
            sim::YamlDocument document = sim::YamlDocument::parse(text, name);
            return read(document);
          },
          py::arg("text"), py::arg("name") = "<yaml>",
          "Reads a hexapod description from YAML text, as if it were the file `name` (which messages\n"
          "name, and which includes are relative to). Raises ConfigError.")
      .def("to_yaml", &toYaml,
           "The description as YAML (includes resolved): Hexapod.from_yaml(h.to_yaml()) is the same hexapod.")
      .def("with_values", &withValues, py::arg("values"),
           "A new Hexapod with numbers replaced, {key path: value in the key's unit}, e.g.\n"
           "{'hinge.axial_stiffness_N_per_m': 2.5e8, 'legs[3].actuator.length_offset_mm': 0.01}\n"
           "(key paths as the monte_carlo and calibration kinds name them, docs/reference.md). The result\n"
           "is read by the strict reader: a value out of range raises ConfigError.")
      .def(
          "values",
          [](const Hexapod& h, const std::string& pattern) {
            const sim::Addressed addressed = sim::addressValues(h.tree, pattern);
            if (!addressed.problem.empty()) throw ConfigError({{h.name, 0, 0, pattern, "", addressed.problem}});
            std::map<std::string, double> out;
            for (const sim::AddressedValue& v : addressed.values) out[v.path] = v.nominal;
            return out;
          },
          py::arg("pattern"),
          "The numbers a key path addresses ([*] for every entry) with their values in the key's unit:\n"
          "values('hinge.axial_stiffness_N_per_m') -> {'hinge.axial_stiffness_N_per_m': 315000000.0}.")
      .def_property_readonly("source", [](const Hexapod& h) { return h.config.source; }, "The file it was read from.")
      .def_property_readonly("home_pose", [](const Hexapod& h) { return Pose(h.geometry.homePose()); },
                             "The pivot's pose at home, [m, m, m, rad, rad, rad].")
      .def_property_readonly("pivot", [](const Hexapod& h) { return Eigen::Vector3d(h.config.pivot); },
                             "The pivot C in the platform frame P, m: the point poses are of.")
      .def_property_readonly("base_joints", [](const Hexapod& h) { return jointsArray(h, true); },
                             "(6, 3): the base hinge centres B_i in B, m.")
      .def_property_readonly("platform_joints", [](const Hexapod& h) { return jointsArray(h, false); },
                             "(6, 3): the platform hinge centres A_i in the pivot frame C, m.")
      .def_property_readonly("home_lengths",
                             [](const Hexapod& h) {
                               Vector6d l;
                               for (int i = 0; i < kNumLegs; ++i) l[i] = h.geometry.homeLength(i);
                               return l;
                             },
                             "(6,): the legs' lengths between their hinge centres at home, m.")
      .def_property_readonly("screw_pitch",
                             [](const Hexapod& h) {
                               Vector6d p;
                               for (int i = 0; i < kNumLegs; ++i) p[i] = kinematics::signedPitch(h.geometry.actuator(i));
                               return p;
                             },
                             "(6,): each roller screw's signed pitch, lead/2pi, m per rad (negative: a left-hand thread).\n"
                             "A screw angle theta makes the active length -pitch*theta (eq. 6): active_length(angles).")
      .def(
          "active_length",
          [](const Hexapod& h, const Vector6d& screw_angles) {
            Vector6d l;
            for (int i = 0; i < kNumLegs; ++i) l[i] = -kinematics::signedPitch(h.geometry.actuator(i)) * screw_angles[i];
            return l;
          },
          py::arg("screw_angles"),
          "(6,): the active leg lengths (m) six screw angles (rad, as Workspace.compensate gives them) make: -pitch*theta\n"
          "(eq. 6), what the drives count.")
      .def_property_readonly("leg_stiffness", [](const Hexapod& h) { return Vector6d(h.config.legAxialStiffness()); },
                             "(6,): each leg's axial stiffness, its two hinges in series with its actuator, N/m.")
      .def_property_readonly("characteristic_length", [](const Hexapod& h) { return h.geometry.characteristicLength(); },
                             "The mean distance of the platform hinges from the pivot, m.")
      .def("ik", &legLengths, py::arg("poses"),
           "Rigid inverse kinematics (eqs. 3-5): the six leg lengths |l_i| (m) of a pose (6,) -> (6,), or of\n"
           "every row of an (n, 6) array -> (n, 6).")
      .def("leg_states", &legStates, py::arg("poses"),
           "The rigid inverse kinematics in full (eqs. 3-13), a dict of arrays shaped as ik's: length,\n"
           "delta_length (from home), active_length (what the motor produces, eq. 6), passive_length\n"
           "(the passive spiral, eq. 13), passive_rotation (rad, eq. 12), and each hinge's bending\n"
           "(rad): base_about_first_axis (n_i), base_about_second_axis (m_i), platform_about_first_axis\n"
           "(j_i), platform_about_second_axis (k_i). Lengths in m.")
      .def("fk", &forwardKinematics, py::arg("lengths"), py::arg("guess") = py::none(),
           "Forward kinematics: the pose (6,) whose rigid leg lengths are `lengths` (6,), m, by Newton from\n"
           "`guess` (home when None; of a hexapod's assembly modes, the one nearest it). Raises\n"
           "NotConverged with its counts when it does not converge.")
      .def(
          "jacobian",
          [](const Hexapod& h, const std::optional<Pose>& pose, const std::string& form) {
            const Pose p = poseOr(h, pose);
            if (form == "pose") return kinematics::poseJacobian(h.geometry, p);
            if (form == "twist") return kinematics::twistJacobian(h.geometry, p);
            throw py::value_error("jacobian: form must be 'pose' or 'twist', not '" + form + "'");
          },
          py::arg("pose") = py::none(), py::arg("form") = "pose",
          "The 6x6 Jacobian of the leg lengths at a pose (home when None). form='pose': dL/d[x, y, z,\n"
          "alpha, beta, gamma] (m/m, m/rad); form='twist': J_t with dL/dt = J_t [v; omega], both in B,\n"
          "whose transpose maps leg forces to the wrench at the pivot.")
      .def(
          "stiffness",
          [](const Hexapod& h, const std::optional<Pose>& pose) {
            return kinematics::stiffnessMatrix(h.geometry, poseOr(h, pose), h.config.legAxialStiffness());
          },
          py::arg("pose") = py::none(),
          "The analytic 6x6 stiffness K = J_t^T diag(leg_stiffness) J_t at a pose (home when None), about\n"
          "the pivot, in B: [F (N); M (N m)] per [displacement (m); rotation (rad)]. Hinge bending and\n"
          "torsion are left out; the compliant model (Workspace) has them.")
      .def(
          "limit_violations",
          [](const Hexapod& h, const Pose& pose) {
            std::vector<std::string> out;
            for (const kinematics::LimitCheck& c : kinematics::checkLimits(h.geometry, poseOr(h, pose)).violations)
              out.push_back(c.describe());
            return out;
          },
          py::arg("pose"), "The strokes and hinge stops a pose goes beyond (rigid kinematics), as sentences; [] inside.")
      .def("__repr__", [](const Hexapod& h) { return "<hexbench.Hexapod from " + h.config.source + ">"; })
      // Pickled as its description (includes resolved) and names: another process reads it again
      // strictly (multiprocessing, a cluster's workers).
      .def(py::pickle(
          [](const Hexapod& h) { return py::make_tuple(toYaml(h), h.name, h.config.source); },
          [](const py::tuple& state) {
            if (state.size() != 3) throw py::value_error("not a pickled hexbench.Hexapod");
            sim::YamlDocument document =
                sim::YamlDocument::parse(state[0].cast<std::string>(), state[1].cast<std::string>());
            HexapodPtr h = read(document);
            h->config.source = state[2].cast<std::string>();
            return h;
          }));
}

}  // namespace hexbench::python
