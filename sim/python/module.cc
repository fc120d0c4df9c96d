// hexbench._core: the C++ side of `import hexbench` (bindings.h). The package's __init__.py
// re-exports it with the Python parts (reading results, the errors).
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <utility>

#include "common/units.h"
#include "sim/app/build_info.h"
#include "sim/python/bindings.h"

PYBIND11_MODULE(_core, m) {
  m.doc() = "hexbench's compliant hexapod model and rigid kinematics (C++, pybind11). Units are SI.";
  m.attr("__version__") = hexbench::sim::hexbenchVersion();
  m.attr("revision") = hexbench::sim::gitRevision();
  hexbench::python::bindErrors(m);
  hexbench::python::bindHexapod(m);
  hexbench::python::bindModel(m);
  hexbench::python::bindRun(m);
  m.def(
      "unit_of",
      [](const std::string& name) -> std::optional<std::pair<std::string, double>> {
        const std::optional<hexbench::units::UnitSuffix> u = hexbench::units::unitOfKey(name);
        if (!u) return std::nullopt;
        return std::make_pair(std::string(u->symbol), u->to_si);
      },
      pybind11::arg("name"),
      "The unit a key or column name carries in its suffix, as (symbol, factor to SI): unit_of('x_um')\n"
      "-> ('µm', 1e-06); None for a name without one.");
}
