// hexbench merge: the shards of a monte_carlo scenario into the result one unsharded run writes.
//
// Tests: tests/sim/app/shards_test.cc (hexbench merge, run as a process).
#include <iostream>

#include "common/config_error.h"
#include "sim/app/commands/command.h"
#include "sim/app/exit_codes.h"
#include "sim/app/shards.h"

namespace hexbench::sim::commands {
namespace {

class MergeCommand : public Command {
 public:
  CLI::App* define(CLI::App& program) override {
    CLI::App* merge = program.add_subcommand(
        "merge", "Merge the shards of a monte_carlo scenario (run --shard K/N) into the results one unsharded run writes");
    merge->add_option("shards", paths_, "shard folders (<scenario>.shard-K-of-N), every one of the run")->required();
    merge->add_option("--out", out_, "results folder")->capture_default_str();
    return merge;
  }

  int run(const Invocation& invocation) override {
    installStopHandlers();
    RunOptions options;
    options.out_dir = out_;
    options.command_line = invocation.command_line;
    std::vector<ScenarioOutcome> outcomes;
    try {
      outcomes.push_back(mergeShards(paths_, options));
    } catch (const ConfigError& e) {
      std::cerr << "hexbench merge: " << e.what() << "\n";
      return kExitBadInput;
    }
    const int merged = reportOutcomes(outcomes, true);
    if (const int signal_number = stopSignal(); signal_number != 0) {
      std::cerr << "hexbench: stopped by " << signalName(signal_number) << "; the merged result was not written\n";
      return 128 + signal_number;
    }
    return merged;
  }

 private:
  std::vector<std::string> paths_;
  std::string out_ = "results";
};

}  // namespace

std::unique_ptr<Command> makeMergeCommand() { return std::make_unique<MergeCommand>(); }

}  // namespace hexbench::sim::commands
