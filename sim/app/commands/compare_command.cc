// hexbench compare: result tables against their golden references, within tolerance.
//
// Tests: tests/sim/app/cli_test.cc and the golden_regression test
//  (tests/sim/app/golden_regression.cmake).
#include <filesystem>
#include <iostream>
#include <map>

#include "common/files.h"
#include "common/terminal.h"
#include "sim/app/commands/command.h"
#include "sim/app/exit_codes.h"
#include "sim/app/record_diff.h"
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
    compare->add_flag("--columns", columns_, "give every column that differs, with its largest differences, per table");
    compare->add_flag("--cells", cells_, "list every cell beyond tolerance, not only the per-table summary");
    return compare;
  }

  // What differs in the inputs and the build, from the records of the results and of the references
  // (each scenario's record.json): one line per difference, with the scenarios it is in, then what
  // that means for the differences below.
  void printInputDifferences(bool tables_differ) const {
    namespace fs = std::filesystem;
    std::map<std::string, std::vector<std::string>> where;  // a difference's text -> its scenarios
    std::vector<std::string> order;
    std::vector<std::string> without_record;
    bool inputs = false, build = false, texts = false;
    std::size_t compared = 0;
    std::error_code error;
    std::vector<fs::path> folders;
    for (auto it = fs::directory_iterator(golden_, error); !error && it != fs::directory_iterator(); it.increment(error))
      if (fs::is_directory(it->symlink_status(error))) folders.push_back(it->path());
    std::sort(folders.begin(), folders.end());
    for (const fs::path& folder : folders) {
      const std::string name = folder.filename().string();
      const fs::path mine = fs::path(results_) / name / "record.json";
      if (!fs::is_regular_file(mine, error)) continue;  // a missing result folder is a table line below
      const auto theirs = readFile((folder / kGoldenRecord).string());
      if (!theirs) {
        without_record.push_back(name);
        continue;
      }
      Json a, b;
      try {
        a = Json::parse(readFile(mine.string()).value_or(""));
        b = Json::parse(*theirs);
      } catch (const Json::exception& e) {
        std::cout << "inputs of " << terminalEscaped(name) << " not compared: a record is not JSON (" << e.what() << ")\n";
        continue;
      }
      ++compared;
      for (const InputDifference& d : inputDifferences(a, b)) {
        (d.kind == InputDifference::Kind::kBuild ? build : d.kind == InputDifference::Kind::kText ? texts : inputs) = true;
        const std::string text = d.text();
        if (where.count(text) == 0) order.push_back(text);
        where[text].push_back(name);
      }
    }
    const std::string records = "(the records of " + std::to_string(compared) + (compared == 1 ? " scenario" : " scenarios") + " compared)";
    if (compared > 0) {
      if (order.empty()) {
        std::cout << "inputs and build: the same as the references' " << records << "\n";
      } else {
        std::cout << "what differs from the references' inputs and build " << records << ":\n";
        for (const std::string& text : order) {
          const std::vector<std::string>& in = where[text];
          std::string scenarios = in.size() == compared ? "every scenario" : std::to_string(in.size()) + " of " + std::to_string(compared) + ": ";
          if (in.size() != compared)
            for (std::size_t k = 0; k < in.size() && k < 4; ++k) scenarios += (k > 0 ? ", " : "") + in[k];
          if (in.size() != compared && in.size() > 4) scenarios += ", ...";
          std::cout << "  " << terminalEscaped(text) << "  (" << terminalEscaped(scenarios) << ")\n";
        }
        const std::string below = tables_differ ? ": a difference below comes from " : " (and no table differs beyond tolerance)";
        const std::string texts_too = texts ? "; texts that describe the inputs (assumptions, sources) differ too" : "";
        if (!inputs && build)
          std::cout << "only the build differs, the inputs' values are the same" << below
                    << (tables_differ ? "the code or its libraries" : "") << texts_too << "\n";
        else if (inputs && !build)
          std::cout << "the inputs differ, the build is the same" << below << (tables_differ ? "the inputs" : "") << texts_too << "\n";
        else if (inputs && build)
          std::cout << "both the inputs and the build differ" << texts_too << "\n";
        else
          std::cout << "only texts that describe the inputs differ (assumptions, sources), no value, file or build\n";
      }
    }
    if (!without_record.empty())
      std::cout << without_record.size() << (without_record.size() == 1 ? " reference folder keeps" : " reference folders keep")
                << " no record.json (--update-golden writes one), so " << (without_record.size() == 1 ? "its" : "their")
                << " inputs were not compared\n";
  }

  int run(const Invocation&) override {
    std::vector<std::string> notes;
    std::vector<TableComparison> summary;
    const std::vector<std::string> differences = compareWithGolden(results_, golden_, &notes, &summary, present_only_);
    printInputDifferences(!differences.empty());
    for (const std::string& n : notes) std::cout << n << "\n";
    std::cout << (columns_ ? comparisonSummary(summary) : comparisonLines(summary));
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
  bool present_only_ = false, columns_ = false, cells_ = false;
};

}  // namespace

std::unique_ptr<Command> makeCompareCommand() { return std::make_unique<CompareCommand>(); }

}  // namespace hexbench::sim::commands
