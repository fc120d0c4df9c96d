// What several commands share: option checks, the default hexapod, stop signals and the
// per-scenario report.
//
// Tests: tests/sim/app/cli_test.cc and tests/sim/app/signals_test.cc (the commands run as a
//  process).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "common/config_error.h"
#include "common/terminal.h"
#include "common/text.h"
#include "sim/app/commands/command.h"
#include "sim/app/exit_codes.h"

#include <signal.h>

#ifndef HEXBENCH_SOURCE_DIR
#define HEXBENCH_SOURCE_DIR "."
#endif

namespace hexbench::sim::commands {

namespace fs = std::filesystem;

std::vector<std::unique_ptr<Command>> allCommands() {
  std::vector<std::unique_ptr<Command>> commands;
  commands.push_back(makeIkCommand());
  commands.push_back(makeFkCommand());
  commands.push_back(makeRunCommand());
  commands.push_back(makeMergeCommand());
  commands.push_back(makeSlurmCommand());
  commands.push_back(makeCheckCommand());
  commands.push_back(makeListCommand());
  commands.push_back(makeCompareCommand());
  commands.push_back(makeInitCommand());
  return commands;
}

const CLI::Validator kWholeNumber(
    [](const std::string& text) {
      std::size_t end = 0;
      try {
        (void)std::stol(text, &end);
      } catch (const std::exception&) {
        end = 0;
      }
      if (end == 0 || end != text.size()) return "'" + text + "' is not a whole number";
      return std::string();
    },
    "INT");

const CLI::Validator kFinite(
    [](const std::string& text) {
      std::istringstream in(text);
      double value = 0.0;
      in >> value;
      if (!in || !in.eof() || !std::isfinite(value)) return "'" + text + "' is not a finite number";
      return std::string();
    },
    "FINITE");

CLI::Validator withinMagnitude(double limit, const std::string& unit) {
  return CLI::Validator(
      [limit, unit](const std::string& text) {
        const double value = std::strtod(text.c_str(), nullptr);
        if (std::abs(value) <= limit) return std::string();
        return "'" + text + "' is beyond +-" + formatNumber(limit) + " " + unit;
      },
      "");
}

CLI::Validator withinRange(double lower, double upper, const std::string& unit) {
  return CLI::Validator(
      [lower, upper, unit](const std::string& text) {
        const double value = std::strtod(text.c_str(), nullptr);
        if (value >= lower && value <= upper) return std::string();
        return "'" + text + "' " + unit + " is outside [" + formatNumber(lower) + ", " + formatNumber(upper) + "] " + unit;
      },
      "");
}

void addTableOptions(CLI::App* command, TableOptions& options) {
  command->add_option("--hexapod", options.hexapod,
                      "hexapod YAML file (default: the default hexapod of the source tree hexbench was built from, "
                      HEXBENCH_SOURCE_DIR "/scenarios/hexapod.yaml; never one in the current folder)")
      ->check(CLI::ExistingFile);
  command->add_option("--format", options.format, "output format")
      ->check(CLI::IsMember({"table", "csv"}))
      ->capture_default_str();
}

void print(const ResultTable& table, const TableOptions& options) {
  std::cout << (options.csv() ? toCsv(table) : toText(table));
}

std::string hexapodPath(const std::string& given) {
  if (!given.empty()) return given;
  const std::string installed = (fs::path(HEXBENCH_SOURCE_DIR) / "scenarios" / "hexapod.yaml").string();
  std::error_code error;
  if (!fs::is_regular_file(installed, error))
    throw ConfigError({{"--hexapod", 0, 0, "--hexapod", "",
                        "no hexapod was given, and the default one, " + installed +
                            ", is not there: give the hexapod file with --hexapod FILE"}});
  return installed;
}

// The handlers are installed without SA_RESTART, so that a blocking wait returns EINTR.
void installStopHandlers() {
  struct sigaction stop {};
  stop.sa_handler = [](int signal_number) { requestStop(signal_number); };
  sigemptyset(&stop.sa_mask);
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) sigaction(s, &stop, nullptr);
  signal(SIGXFSZ, SIG_IGN);
}

std::string signalName(int signal_number) {
  switch (signal_number) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP (the terminal closed)";
    default: return "signal " + std::to_string(signal_number);
  }
}

int reportOutcomes(const std::vector<ScenarioOutcome>& outcomes, bool ran, bool quiet) {
  int failed_user = 0, failed_internal = 0, failed_fea = 0, partial = 0, stopped = 0;
  for (const auto& o : outcomes) {
    if (o.ok) {
      char seconds[32];
      std::snprintf(seconds, sizeof seconds, "%.2f s", o.seconds);
      // A scenario some of whose solves did not converge ran, but is not ok.
      partial += o.failed_solves > 0 ? 1 : 0;
      if (quiet && o.failed_solves == 0 && o.warnings.empty()) continue;
      std::cout << (o.failed_solves > 0 ? "PARTIAL " : "ok      ") << terminalEscaped(o.name)
                << (ran ? " (" + std::string(seconds) + "): " : ": ") << o.summary << "\n";
      for (const std::string& change : o.golden_changes) std::cout << "        golden " << change << "\n";
      for (const std::string& warning : o.warnings) std::cout << "        warning: " << warning << "\n";
    } else if (o.interrupted) {
      ++stopped;
      std::cout << "stopped " << terminalEscaped(o.name) << ": " << o.summary << "\n";
    } else {
      (o.user_error ? failed_user : o.fea_failed ? failed_fea : failed_internal)++;
      std::cout << "FAILED  " << terminalEscaped(o.name) << "\n";
      std::cerr << o.summary << "\n";
    }
  }
  std::cout << outcomes.size() - static_cast<std::size_t>(failed_user + failed_internal + failed_fea + stopped) << " of " << outcomes.size()
            << " scenarios " << (ran ? "ran" : "are valid");
  if (partial > 0) std::cout << ", " << partial << " of them with solves that did not converge";
  std::cout << "\n";
  if (failed_internal > 0) return kExitInternal;
  if (failed_user > 0) return kExitBadInput;
  return partial > 0 || failed_fea > 0 ? kExitFailedSolves : kExitOk;
}

}  // namespace hexbench::sim::commands
