// The exit codes of every hexbench command, in one place (README and --help print this table).
#pragma once

namespace hexbench::sim {

enum ExitCode : int {
  kExitOk = 0,            // everything ran and every solve converged
  kExitInternal = 1,      // an internal error (a bug, or the machine: a file that cannot be written)
  kExitBadInput = 2,      // bad input: arguments, YAML, a pose outside the limits, lengths no pose has, an --out that cannot be written
  kExitDifferences = 3,   // compare: differences beyond tolerance, a missing table or one without a reference
  kExitFailedSolves = 4,  // a scenario ran but some of its solves did not converge (their cells are empty); fk out of iterations; a hinge's FEA failed
};

/// The table above as one line for --help.
inline constexpr const char* kExitCodeHelp =
    "Exit codes: 0 success; 1 internal error; 2 bad input (arguments, YAML, limits, no solution, an --out that cannot "
    "be written); 3 compare found differences; 4 a scenario ran but some solves did not converge (their outputs are "
    "empty), or fk ran out of iterations.";

}  // namespace hexbench::sim
