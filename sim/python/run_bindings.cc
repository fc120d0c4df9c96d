// hexbench.run: scenarios run as `hexbench run` runs them (sim/app/runner.h), from Python.
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "sim/app/runner.h"
#include "sim/python/bindings.h"

namespace hexbench::python {

void bindRun(py::module_& m) {
  m.def(
      "_run",
      [](const std::vector<std::string>& paths, const std::string& out, int jobs, const std::string& hexapod,
         const std::vector<std::string>& command_line) {
        if (jobs < 1) throw py::value_error("jobs must be at least 1");
        sim::RunOptions options;
        options.out_dir = out;
        options.jobs = jobs;
        options.hexapod = hexapod;
        options.command_line = command_line;
        std::vector<sim::ScenarioOutcome> outcomes;
        {
          py::gil_scoped_release release;
          outcomes = sim::runScenarios(sim::expandScenarioPaths(paths), options);
        }
        py::list list;
        for (const sim::ScenarioOutcome& o : outcomes) {
          const sim::IndexRow row = sim::indexRow(o);
          py::dict d;
          d["file"] = o.file;
          d["name"] = o.name;
          d["status"] = row.status;
          d["exit_code"] = row.exit_code;
          d["summary"] = o.summary;
          d["seconds"] = o.seconds;
          d["solves"] = o.solves;
          d["failed_solves"] = o.failed_solves;
          d["written"] = o.page != nullptr;
          list.append(d);
        }
        return list;
      },
      py::arg("paths"), py::arg("out"), py::arg("jobs"), py::arg("hexapod"), py::arg("command_line"),
      "The runner behind hexbench.run (which see).");
}

}  // namespace hexbench::python
