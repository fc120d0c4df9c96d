// hexbench compare: result tables against their golden references, within tolerance.
//
// Tests: tests/sim/app/cli_test.cc and the golden_regression test
//  (tests/sim/app/golden_regression.cmake).
#include <iostream>

#include "common/terminal.h"
#include "sim/app/commands/command.h"
#include "sim/app/exit_codes.h"
#include "sim/report/golden.h"

namespace hexbench::sim::commands {
namespace {

class CompareCommand : public Command {
 public:
  CLI::App* define(CLI::App& program) override {
    CLI::App* compare = program.add_subcommand(
        "compare", "Compare result tables with golden references, column by column, within their declared tolerances");
    compare->add_option("results", results_, "results folder")->required();
    compare->add_option("golden", golden_, "golden reference folder")->required();
    compare->add_flag("--present", present_only_,
                      "compare only the scenarios that have a folder in the results folder (a run of a few scenarios)");
    compare->add_flag("--cells", cells_, "list every cell beyond tolerance, not only the per-table summary");
    return compare;
  }

  int run(const Invocation&) override {
    std::vector<std::string> notes;
    std::vector<TableComparison> summary;
    const std::vector<std::string> differences = compareWithGolden(results_, golden_, &notes, &summary, present_only_);
    for (const std::string& n : notes) std::cout << n << "\n";
    std::cout << comparisonSummary(summary);
    // Each cell beyond tolerance with --cells; otherwise the per-table summary says where they
    // are, and only what is not a cell (a missing table, one without a reference) is listed.
    const auto isCell = [&](const std::string& d) {  // "<table> row <r> column <c>: ..." of a compared table
      for (const TableComparison& t : summary)
        if (t.problem.empty() && d.rfind(t.table + " row ", 0) == 0) return true;
      return false;
    };
    for (const std::string& d : differences)
      if (cells_ || !isCell(d)) std::cout << terminalEscaped(d, false, false) << "\n";  // one line each, whatever a name holds
    if (differences.empty()) {
      std::cout << "no differences beyond tolerance between " << results_ << " and " << golden_ << "\n";
      return kExitOk;
    }
    std::cout << differences.size() << " differences from the reference tables (beyond tolerance, missing or without a reference)\n";
    return kExitDifferences;
  }

 private:
  std::string results_, golden_;
  bool present_only_ = false, cells_ = false;
};

}  // namespace

std::unique_ptr<Command> makeCompareCommand() { return std::make_unique<CompareCommand>(); }

}  // namespace hexbench::sim::commands
