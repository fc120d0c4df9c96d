// hexbench check: each scenario as `run` would read it, and the result folders it would write.
//
// Tests: tests/sim/app/bad_scenarios_test.cc (every bad scenario through hexbench check and run).
#include "common/config_error.h"
#include "sim/app/commands/command.h"
#include "sim/app/result_folder.h"
#include "sim/kinds/scenario.h"

namespace hexbench::sim::commands {
namespace {

class CheckCommand : public Command {
 public:
  CLI::App* define(CLI::App& program) override {
    CLI::App* check = program.add_subcommand("check", "Validate scenario files without running them");
    check->add_option("paths", paths_, "scenario files or folders")->required();
    check->add_option("--out", out_, "the results folder a run would write: its result folders' names are checked")
        ->capture_default_str();
    return check;
  }

  int run(const Invocation&) override {
    checkOutputFolderPlace(out_);
    const std::vector<std::string> files = expandScenarioPaths(paths_);
    std::vector<std::string> names;
    for (const std::string& file : files) names.push_back(scenarioNameOf(file));
    std::vector<ConfigProblem> name_problems;
    try {
      checkScenarioNames(names, files);
    } catch (const ConfigError& e) {
      name_problems = e.problems();
    }
    try {
      checkResultNames(out_, names, files);
    } catch (const ConfigError& e) {
      name_problems.insert(name_problems.end(), e.problems().begin(), e.problems().end());
    }
    std::vector<ScenarioOutcome> outcomes;
    for (std::size_t i = 0; i < files.size(); ++i) {
      ScenarioOutcome o;
      o.file = files[i];
      o.name = names[i];
      std::vector<ConfigProblem> problems;
      for (const ConfigProblem& p : name_problems)
        if (p.file == files[i]) problems.push_back(p);
      try {
        const Scenario scenario = loadScenario(files[i]);
        if (!problems.empty()) throw ConfigError(problems);
        o.ok = true;
        o.summary = scenario.kind->name() + " scenario, valid";
      } catch (const ConfigError& e) {
        o.user_error = true;
        o.summary = e.what();
      } catch (const std::exception& e) {  // a bug: said, and the other files are still checked
        o.summary = files[i] + ": internal error: " + e.what();
      }
      outcomes.push_back(std::move(o));
    }
    return reportOutcomes(outcomes, false);
  }

 private:
  std::vector<std::string> paths_;
  std::string out_ = "results";
};

}  // namespace

std::unique_ptr<Command> makeCheckCommand() { return std::make_unique<CheckCommand>(); }

}  // namespace hexbench::sim::commands
