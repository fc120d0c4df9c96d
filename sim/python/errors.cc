// C++ errors as hexbench's Python exceptions (hexbench/_errors.py), with their data as
// attributes: a ConfigError's problems (file, line, column, key, value, message), a
// NotConverged's status and counts.
#include <pybind11/stl.h>

#include "common/config_error.h"
#include "common/text.h"
#include "kinematics/geometry.h"
#include "sim/config/fea_hinges.h"
#include "sim/model/modal.h"
#include "sim/python/bindings.h"

namespace hexbench::python {
namespace {

// Sets the Python error `name` of hexbench._errors, made with `args` and `kwargs`.
void raise(const char* name, const py::tuple& args, const py::dict& kwargs = py::dict()) {
  const py::object type = py::module_::import("hexbench._errors").attr(name);
  const py::object error = type(*args, **kwargs);
  PyErr_SetObject(type.ptr(), error.ptr());
}

py::list problemList(const std::vector<ConfigProblem>& problems) {
  const py::object problem = py::module_::import("hexbench._errors").attr("Problem");
  py::list out;
  for (const ConfigProblem& p : problems) out.append(problem(p.file, p.line, p.column, p.key, p.value, p.message));
  return out;
}

}  // namespace

void bindErrors(py::module_&) {
  py::register_exception_translator([](std::exception_ptr pointer) {
    try {
      if (pointer) std::rethrow_exception(pointer);
    } catch (const ConfigError& e) {
      raise("ConfigError", py::make_tuple(e.what(), problemList(e.problems())));
    } catch (const kinematics::InvalidGeometry& e) {
      py::list messages;
      for (const kinematics::GeometryProblem& p : e.details()) messages.append(p.message);
      raise("InvalidGeometry", py::make_tuple(e.what(), messages));
    } catch (const NotConverged& e) {
      py::dict counts;
      counts["status"] = e.status;
      counts["iterations"] = e.iterations;
      counts["residual"] = e.residual;
      counts["last_step"] = e.last_step;
      counts["jacobian_builds"] = e.jacobian_builds;
      raise("NotConverged", py::make_tuple(e.what()), counts);
    } catch (const LimitExceeded& e) {
      raise("LimitError", py::make_tuple(e.what(), py::cast(e.violations)));
    } catch (const ThreadError& e) {
      raise("ThreadError", py::make_tuple(e.what()));
    } catch (const sim::UnstableEquilibrium& e) {
      raise("UnstableEquilibrium", py::make_tuple(e.what()));
    } catch (const sim::FeaHingeFailed& e) {
      raise("FeaFailed", py::make_tuple(e.what()));
    } catch (const InvalidParameters& e) {
      raise("InvalidParameters", py::make_tuple(e.what(), py::cast(e.problems())));
    }
  });
}

}  // namespace hexbench::python
