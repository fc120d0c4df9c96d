// The hexbench program: puts the commands (sim/app/commands/, one file each) into one command
// line, parses it, runs the chosen command and turns what it throws into an exit code.
//
// Exit codes: sim/app/exit_codes.h.
//
// Tests: tests/sim/app/cli_test.cc (the program itself, run as a process, as users run it).
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "common/config_error.h"
#include "common/terminal.h"
#include "kinematics/geometry.h"
#include "sim/app/commands/command.h"
#include "sim/app/exit_codes.h"
#include "sim/config/fea_hinges.h"
#include "sim/app/result_folder.h"
#include "sim/app/runner.h"

#include <signal.h>

namespace {

using hexbench::sim::commands::Command;

// Output that could not be written (a full disk, a closed descriptor) is a failure: the exit
// code must not say success when the answer was lost.
// A reader that closed the pipe (`| head`) wanted no more: the run ends quietly, with the code of
// a process SIGPIPE ends (SIGPIPE itself is ignored, so that whoever started hexbench with it
// ignored or not sees the same).
int checkedOutput(int code) {
  errno = 0;
  std::cout.flush();
  const bool failed = !std::cout.good() || std::fflush(stdout) != 0 || std::ferror(stdout) != 0;
  if (!failed) return code;
  const int error = errno;
  if (error == EPIPE) return 128 + SIGPIPE;
  std::cerr << "hexbench: cannot write the output" << (error != 0 ? std::string(": ") + std::strerror(error) : "") << "\n";
  return code == hexbench::sim::kExitOk ? hexbench::sim::kExitInternal : code;
}

// Before a command only --help is known, and the first word must be a command; CLI11 alone would
// read anything else as "no command".
void checkFirstWord(int argc, char** argv, const std::vector<CLI::App*>& commands) {
  if (argc < 2) return;
  const std::string first = argv[1];
  std::string names;
  bool known = first[0] == '-';
  for (const CLI::App* c : commands) {
    names += (names.empty() ? "" : ", ") + c->get_name();
    known = known || c->get_name() == first;
  }
  if (!known)
    throw CLI::ExtrasError("unknown command '" + first + "' (commands: " + names + ")", CLI::ExitCodes::ExtrasError);
  if (first[0] == '-' && first != "--help" && first != "-h")
    throw CLI::ExtrasError("unknown option '" + first + "' (options follow a command: " + names + ")",
                           CLI::ExitCodes::ExtrasError);
}

// The chosen command's exit code; what it throws, said and turned into one.
int runCommand(Command& command, const hexbench::sim::commands::Invocation& invocation) {
  try {
    return command.run(invocation);
  } catch (const hexbench::sim::StoppedWaiting& e) {
    const int signal_number = hexbench::sim::stopSignal();
    std::cerr << "hexbench: " << e.what() << ", by " << hexbench::sim::commands::signalName(signal_number)
              << "; nothing was written\n";
    return 128 + signal_number;
  } catch (const hexbench::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return hexbench::sim::kExitBadInput;
  } catch (const hexbench::kinematics::InvalidGeometry& e) {
    std::cerr << e.what() << "\n";
    return hexbench::sim::kExitBadInput;
  } catch (const hexbench::sim::FeaHingeFailed& e) {
    std::cerr << e.what() << "\nhexbench: no stiffness was taken from it; nothing was written\n";
    return hexbench::sim::kExitFailedSolves;
  } catch (const std::exception& e) {
    std::cerr << "hexbench: internal error: " << e.what() << "\n";
    return hexbench::sim::kExitInternal;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Every byte for the terminal passes the escaping filter (common/terminal.h); a closed pipe is
  // an EPIPE error (checkedOutput), not a signal.
  hexbench::filterTerminalOutput();
  signal(SIGPIPE, SIG_IGN);
  CLI::App program{"hexbench: simulation testbench for the flexure-jointed M2 hexapod"};
  program.require_subcommand(1);
  program.footer(hexbench::sim::kExitCodeHelp);
  const std::vector<std::unique_ptr<Command>> commands = hexbench::sim::commands::allCommands();
  std::vector<CLI::App*> apps;
  for (const auto& command : commands) apps.push_back(command->define(program));

  Command* chosen = nullptr;
  try {
    checkFirstWord(argc, argv, apps);
    program.parse(argc, argv);
    for (std::size_t i = 0; i < commands.size(); ++i)
      if (apps[i]->parsed()) chosen = commands[i].get();
    if (chosen != nullptr) chosen->checkParsed();
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return checkedOutput(program.exit(e));  // --help into a closed pipe: 141 too
    std::cerr << "hexbench: " << hexbench::terminalEscaped(e.what(), false, false) << "\nRun with --help for usage.\n";
    return hexbench::sim::kExitBadInput;
  }
  if (chosen == nullptr) return checkedOutput(hexbench::sim::kExitOk);  // require_subcommand(1) makes this unreachable
  const hexbench::sim::commands::Invocation invocation{std::vector<std::string>(argv, argv + argc), argv[0]};
  return checkedOutput(runCommand(*chosen, invocation));
}
