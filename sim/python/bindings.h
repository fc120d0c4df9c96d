// The Python module hexbench._core (pybind11): what the bindings' units share.
//
// Units: module.cc (the module and the translation of C++ errors into hexbench's Python ones,
// hexbench/_errors.py), hexapod_bindings.cc (Hexapod: the description and its rigid kinematics),
// model_bindings.cc (CompliantModel, Workspace: solves, compensation, modes, responses),
// run_bindings.cc (hexbench.run). The Python side of the package is hexbench/*.py beside them.
//
// Threads: a Hexapod never changes and may be used from any thread; its array functions release
// the GIL. A Workspace holds its own Simbody systems, which must not be used from two threads
// (docs/simbody-traps.md), so it belongs to the thread that made it: a call from any other
// raises hexbench.ThreadError. Its solves release the GIL, so that workspaces of other threads
// run at the same time.
#pragma once

#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "kinematics/geometry.h"
#include "sim/config/hexapod_config.h"

namespace hexbench::python {

namespace py = pybind11;

/// A hexapod as read: the description, its geometry (in the pivot frame C, as the model's poses
/// are) and the YAML tree it came from (includes resolved, aliases made values), which with_values
/// writes numbers into and to_yaml prints.
struct Hexapod {
  sim::HexapodConfig config;
  kinematics::HexapodGeometry geometry;
  YAML::Node tree;
  std::string name;  // the file as messages name it
};
using HexapodPtr = std::shared_ptr<Hexapod>;  // never changed once made (a const holder pybind11 does not take)

/// A solve, a compensation or a forward kinematics that did not converge: hexbench.NotConverged.
struct NotConverged : std::runtime_error {
  NotConverged(const std::string& message, std::string status_, int iterations_, double residual_, double last_step_ = 0.0,
               int jacobian_builds_ = 0)
      : std::runtime_error(message), status(std::move(status_)), iterations(iterations_), residual(residual_),
        last_step(last_step_), jacobian_builds(jacobian_builds_) {}
  std::string status;
  int iterations;
  double residual, last_step;  // SI: N or N·m (solves), m (forward kinematics and compensation)
  int jacobian_builds;
};

/// A commanded pose beyond the hexapod's strokes or hinge stops: hexbench.LimitError.
struct LimitExceeded : std::runtime_error {
  LimitExceeded(const std::string& message, std::vector<std::string> violations_)
      : std::runtime_error(message), violations(std::move(violations_)) {}
  std::vector<std::string> violations;
};

/// A workspace called from a thread other than the one that made it: hexbench.ThreadError.
struct ThreadError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void bindErrors(py::module_& m);
void bindHexapod(py::module_& m);
void bindModel(py::module_& m);
void bindRun(py::module_& m);

}  // namespace hexbench::python
