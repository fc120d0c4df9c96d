#include "sim/app/result_folder.h"

#include <unistd.h>

#include <filesystem>
#include <functional>
#include <thread>

#include "common/files.h"
#include "sim/report/plot.h"

namespace hexbench::sim {

namespace fs = std::filesystem;

std::vector<std::string> writeResultFolder(const ResultFiles& files, const std::string& out_dir) {
  std::vector<std::string> plot_problems;
  fs::create_directories(out_dir);
  const fs::path out(out_dir);
  const fs::path final_dir = out / files.scenario;
  const fs::path staging = out / ("." + files.scenario + ".staging." + std::to_string(getpid()) + "." +
                                  std::to_string(std::hash<std::thread::id>()(std::this_thread::get_id())));
  fs::remove_all(staging);
  fs::create_directories(staging);
  try {
    for (const ResultTable& t : files.results->tables) writeFileAtomically((staging / (t.name + ".csv")).string(), toCsv(t));
    writeFileAtomically((staging / "report.md").string(), toMarkdown(files.scenario, files.description, files.results->tables));
    writeFileAtomically((staging / "record.json").string(), files.record_json);
    if (gnuplotAvailable()) {
      for (const Plot& p : files.results->plots) {
        // gnuplot instances started at the same moment can trip over each other (font cache);
        // a second attempt nearly always succeeds.
        std::string problem = renderPlot(p, staging.string());
        for (int attempt = 1; attempt < 3 && !problem.empty(); ++attempt) problem = renderPlot(p, staging.string());
        if (!problem.empty()) plot_problems.push_back(problem);
      }
    }
    const fs::path old = out / ("." + files.scenario + ".old." + std::to_string(getpid()));
    if (fs::exists(final_dir)) fs::rename(final_dir, old);
    fs::rename(staging, final_dir);
    fs::remove_all(old);
  } catch (...) {
    fs::remove_all(staging);
    throw;
  }
  return plot_problems;
}

}  // namespace hexbench::sim
