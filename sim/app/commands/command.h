// One hexbench command (ik, fk, run, merge, slurm, check, list, compare, init): its options, the checks
// across them, and what it does. hexbench_main.cc only puts the commands into one program, parses
// and dispatches; each command lives in its own file here.
#pragma once

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "sim/app/runner.h"
#include "sim/report/results.h"

namespace hexbench::sim::commands {

/// What a command may need of the program's invocation.
struct Invocation {
  std::vector<std::string> command_line;  // argv, for record.json
  std::string program;                    // argv[0]
};

class Command {
 public:
  virtual ~Command() = default;
  /// Adds the command with its options and their per-option checks to the program.
  virtual CLI::App* define(CLI::App& program) = 0;
  /// After a parse that chose this command: the checks across options that CLI11 cannot state.
  /// Throws CLI::ParseError (said like CLI11's own errors, exit 2).
  virtual void checkParsed() {}
  /// Runs the parsed command and returns its exit code (sim/app/exit_codes.h). A user error is a
  /// hexbench::ConfigError or kinematics::InvalidGeometry; the dispatcher says it and exits 2.
  virtual int run(const Invocation& invocation) = 0;
};

/// Every command, in the order --help lists them.
std::vector<std::unique_ptr<Command>> allCommands();

std::unique_ptr<Command> makeIkCommand();
std::unique_ptr<Command> makeFkCommand();
std::unique_ptr<Command> makeRunCommand();
std::unique_ptr<Command> makeMergeCommand();
std::unique_ptr<Command> makeSlurmCommand();
std::unique_ptr<Command> makeCheckCommand();
std::unique_ptr<Command> makeListCommand();
std::unique_ptr<Command> makeCompareCommand();
std::unique_ptr<Command> makeInitCommand();

// ---- What several commands share (command_support.cc) ----

/// A whole number (stol reads all of it).
extern const CLI::Validator kWholeNumber;
/// A finite number.
extern const CLI::Validator kFinite;
/// |value| <= limit, said in `unit`. A pose offset beyond such limits is no command for any
/// hexapod (and its kinematics overflow).
CLI::Validator withinMagnitude(double limit, const std::string& unit);
/// lower <= value <= upper, said in `unit`.
CLI::Validator withinRange(double lower, double upper, const std::string& unit);

/// --hexapod and --format of ik and fk.
struct TableOptions {
  std::string hexapod;
  std::string format = "table";
  bool csv() const { return format == "csv"; }
};
void addTableOptions(CLI::App* command, TableOptions& options);
/// The table as text or CSV, to standard output.
void print(const ResultTable& table, const TableOptions& options);

/// The hexapod file: the one given, else the default hexapod of the source tree this program was
/// built from. Never a file found through the working folder (whatever folder a user runs ik in,
/// a scenarios/hexapod.yaml there would silently change the answer). Throws ConfigError.
std::string hexapodPath(const std::string& given);

/// SIGINT, SIGTERM and SIGHUP (the terminal closed): no new scenario starts, no folder is
/// replaced, staging is removed, and a run waiting for the output folder's lock stops waiting.
/// SIGXFSZ is ignored, so that a file-size limit is a failed write, reported like a full disk.
void installStopHandlers();
/// "SIGINT", "SIGHUP (the terminal closed)", ...
std::string signalName(int signal_number);

/// One line per scenario (with `quiet`, only those that are not ok), then the count; returns the
/// exit code the outcomes make. `ran`: the scenarios ran (else they were checked).
int reportOutcomes(const std::vector<ScenarioOutcome>& outcomes, bool ran, bool quiet = false);

}  // namespace hexbench::sim::commands
