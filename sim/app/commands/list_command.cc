// hexbench list: the scenario kinds, a line each.
//
// Tests: tests/sim/app/cli_test.cc.
#include <iomanip>
#include <iostream>

#include "sim/app/commands/command.h"
#include "sim/app/exit_codes.h"
#include "sim/kinds/scenario.h"

namespace hexbench::sim::commands {
namespace {

class ListCommand : public Command {
 public:
  CLI::App* define(CLI::App& program) override { return program.add_subcommand("list", "List the scenario kinds"); }

  int run(const Invocation&) override {
    for (const ScenarioKind& kind : scenarioKinds())
      std::cout << std::left << std::setw(18) << kind.name() << " " << kind.summary() << "\n";
    return kExitOk;
  }
};

}  // namespace

std::unique_ptr<Command> makeListCommand() { return std::make_unique<ListCommand>(); }

}  // namespace hexbench::sim::commands
