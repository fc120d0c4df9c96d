// hexbench run: scenarios into result folders, or one shard of a monte_carlo scenario.
//
// Tests: tests/sim/app/cli_test.cc, runner_test.cc, reliability_test.cc, signals_test.cc.
#include <filesystem>
#include <iostream>
#include <tuple>

#include "common/config_error.h"
#include "sim/app/commands/command.h"
#include "sim/app/runner.h"
#include "sim/config/hexapod_reader.h"

#include <unistd.h>

namespace hexbench::sim::commands {
namespace {

namespace fs = std::filesystem;

// --shard K/N: 1 <= K <= N. Throws ConfigError naming the value.
std::pair<int, int> parseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  const auto whole = [](const std::string& part) {
    if (part.empty() || part.size() > 6 || part.find_first_not_of("0123456789") != std::string::npos) return -1;
    return std::stoi(part);
  };
  const int k = slash == std::string::npos ? -1 : whole(text.substr(0, slash));
  const int n = slash == std::string::npos ? -1 : whole(text.substr(slash + 1));
  if (k < 1 || n < 1)
    throw ConfigError({{"--shard", 0, 0, "--shard", text,
                        "give the shard as K/N, whole numbers of at most six digits, e.g. 2/4 (shard 2 of 4)"}});
  if (k > n)
    throw ConfigError({{"--shard", 0, 0, "--shard", text,
                        "shard " + std::to_string(k) + " is out of range: there are shards 1 to " + std::to_string(n)}});
  return {k, n};
}

class RunCommand : public Command {
 public:
  CLI::App* define(CLI::App& program) override {
    run_ = program.add_subcommand("run", "Run scenarios and write their results (a folder means every scenario in it)");
    run_->add_option("paths", paths_, "scenario files or folders")->required();
    run_->add_option("--out", out_,
                     "results folder (with --hexapod FILE the default is results-<FILE's name>, never the default suite's)")
        ->capture_default_str();
    run_->add_option("--hexapod", hexapod_, "run every scenario on this hexapod instead of its own (record.json says so)");
    run_->add_option("--jobs", jobs_, "scenarios run in parallel (1 to 256)")
        ->check(kWholeNumber)
        ->check(CLI::Range(1, 256))
        ->capture_default_str();
    run_->add_flag("--update-golden", update_golden_,
                   "make this run's tables the new golden references (and say what changed)");
    run_->add_option("--golden", golden_, "golden reference folder")->capture_default_str();
    run_->add_flag("--quiet", quiet_,
                   "no progress line, and no line for a scenario that ran cleanly (failures, warnings and the count stay)");
    run_->add_option("--shard", shard_,
                     "K/N: only shard K of N of a monte_carlo scenario's samples, into <out>/<scenario>.shard-K-of-N "
                     "(hexbench merge puts the shards together)");
    return run_;
  }

  int run(const Invocation& invocation) override {
    RunOptions options;
    options.out_dir = out_;
    options.jobs = jobs_;
    // The progress line only on a terminal, and not with --quiet.
    options.progress = isatty(2) != 0 && !quiet_;
    options.update_golden = update_golden_;
    options.golden_dir = golden_;
    options.command_line = invocation.command_line;
    if (run_->count("--shard") > 0) {
      std::tie(options.shard, options.shards) = parseShard(shard_);
      if (paths_.size() != 1)
        throw ConfigError({{"--shard", 0, 0, "--shard", shard_, "a shard is of one scenario: name one scenario file"}});
      if (update_golden_)
        throw ConfigError({{"--shard", 0, 0, "--update-golden", "",
                            "a shard is not a result: update the golden references from a whole run or a merge"}});
    }
    if (!hexapod_.empty()) {
      (void)loadHexapodConfig(hexapod_);  // a bad file is said once, before any scenario
      options.hexapod = hexapod_;
      // A suite on another hexapod goes to a folder of its own unless told otherwise, and never
      // makes its tables the default suite's references unless a golden folder is named.
      if (run_->count("--out") == 0) options.out_dir = "results-" + fs::path(hexapod_).stem().string();
      if (update_golden_ && run_->count("--golden") == 0)
        throw ConfigError({{hexapod_, 0, 0, "--update-golden", "",
                            "with --hexapod the references would replace the default suite's in " + golden_ +
                                "; name a folder for this hexapod's references with --golden DIR"}});
    }
    const auto files = expandScenarioPaths(paths_);
    installStopHandlers();
    const int code = reportOutcomes(runScenarios(files, options), true, quiet_);
    if (const int signal_number = stopSignal(); signal_number != 0) {
      std::cerr << "hexbench: stopped by " << signalName(signal_number) << "; results of unfinished scenarios not written\n";
      return 128 + signal_number;
    }
    return code;
  }

 private:
  CLI::App* run_ = nullptr;
  std::vector<std::string> paths_;
  std::string hexapod_;
  std::string out_ = "results";
  int jobs_ = 1;
  bool update_golden_ = false;
  bool quiet_ = false;
  std::string golden_ = "results/golden";
  std::string shard_;  // "K/N"
};

}  // namespace

std::unique_ptr<Command> makeRunCommand() { return std::make_unique<RunCommand>(); }

}  // namespace hexbench::sim::commands
