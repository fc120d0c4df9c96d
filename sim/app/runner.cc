#include "sim/app/runner.h"

#include <unistd.h>

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>

#include "common/files.h"
#include "sim/report/golden.h"
#include "sim/report/json_writer.h"
#include "sim/kinds/scenario.h"

#ifndef HEXBENCH_SOURCE_DIR
#define HEXBENCH_SOURCE_DIR "."
#endif
#ifndef HEXBENCH_VERSION
#define HEXBENCH_VERSION "unknown"
#endif
#ifndef HEXBENCH_YAML_CPP_VERSION
#define HEXBENCH_YAML_CPP_VERSION "unknown"
#endif

namespace hexbench::sim {
namespace {

namespace fs = std::filesystem;

std::string commandOutput(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[256];
  while (fgets(buffer, sizeof buffer, pipe) != nullptr) out += buffer;
  pclose(pipe);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

std::string gnuplotVersion() {
  static const std::string version = gnuplotAvailable() ? commandOutput("gnuplot --version 2>/dev/null") : "not installed";
  return version;
}

std::string jsonRecord(const Scenario& scenario, const ResultSet& results) {
  JsonWriter j;
  j.beginObject();
  j.field("scenario", scenario.context.name).field("kind", scenario.kind->name());
  j.field("source", scenario.context.source).field("description", scenario.context.description);
  j.field("seed", static_cast<double>(scenario.context.seed));
  j.key("versions").beginObject();
  j.field("hexbench", hexbenchVersion()).field("git_revision", gitRevision());
  j.field("eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                       std::to_string(EIGEN_MINOR_VERSION));
  j.field("yaml_cpp", HEXBENCH_YAML_CPP_VERSION).field("gnuplot", gnuplotVersion());
  j.endObject();
  j.key("inputs").beginObject();
  const HexapodConfig& h = scenario.context.hexapod;
  j.key("hexapod").beginObject();
  j.field("source", h.source);
  j.field("base_radius_mm", h.symmetric.base_radius * 1e3).field("platform_radius_mm", h.symmetric.platform_radius * 1e3);
  j.field("height_mm", h.symmetric.height * 1e3);
  j.field("screw_lead_mm", h.actuator.screw_lead * 1e3).field("hinge_rotation_limit_rad", h.actuator.hinge_angle_limit);
  j.key("hinge_stiffness_SI").beginArray();
  for (int r = 0; r < 6; ++r) {
    j.beginArray();
    for (int c = 0; c < 6; ++c) j.value(h.hinge.parameters().stiffness(r, c));
    j.endArray();
  }
  j.endArray();
  j.field("hinge_material", h.hinge.parameters().material.name);
  j.field("hinge_stress_at_limit_MPa", h.hinge.vonMisesAtStop() / 1e6);
  j.field("payload_mass_kg", h.payload.mass).field("platform_mass_kg", h.platform.mass);
  j.endObject();
  j.key("parameters").beginObject();
  scenario.job->describeInputs(j);
  j.endObject();
  j.endObject();
  j.key("assumptions").beginArray();
  for (const Assumption& a : scenario.assumptions) j.beginObject().field("key", a.key).field("reason", a.reason).endObject();
  j.endArray();
  j.key("tables").beginArray();
  for (const ResultTable& t : results.tables) {
    j.beginObject().field("name", t.name).field("title", t.title);
    j.key("columns").beginArray();
    for (const Column& c : t.columns) j.value(c.name);
    j.value("status").endArray();
    j.key("rows").beginArray();
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      j.beginArray();
      for (const Cell& cell : t.rows[r]) cell.is_text ? j.value(cell.text) : j.value(cell.number);
      j.value(t.status[r]).endArray();
    }
    j.endArray().field("notes", t.notes).endObject();
  }
  j.endArray();
  j.field("summary", results.summary);
  j.endObject();
  return j.str() + "\n";
}

bool isPng(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  char signature[8] = {};
  in.read(signature, 8);
  return in.gcount() == 8 && std::string(signature, 8) == std::string("\x89PNG\r\n\x1a\n", 8);
}

// Renders one plot into `folder`; returns what went wrong, or "" on success.
std::string renderPlot(const Plot& plot, const fs::path& folder) {
  const fs::path data = folder / (plot.name + ".dat");
  const fs::path script = folder / (plot.name + ".gp");
  const fs::path png = folder / (plot.name + ".png");
  {
    std::ofstream(data) << plot.data;
    std::string body = plot.script;
    for (std::size_t at = body.find("'DATA'"); at != std::string::npos; at = body.find("'DATA'", at))
      body.replace(at, 6, "'" + data.string() + "'");
    std::ofstream(script) << "set terminal pngcairo noenhanced size 900,650\nset output '" << png.string() << "'\n" << body;
  }
  const std::string command = "gnuplot '" + script.string() + "' 2>&1";
  const std::string output = commandOutput(command);
  fs::remove(data);
  fs::remove(script);
  if (!isPng(png)) {
    fs::remove(png);
    return "gnuplot did not produce " + png.filename().string() + (output.empty() ? "" : ": " + output);
  }
  return "";
}

// Writes the scenario's files; returns the plots that could not be drawn (the tables are written
// regardless: a plot is a view of them).
std::vector<std::string> writeResults(const Scenario& scenario, const ResultSet& results, const fs::path& out_dir) {
  std::vector<std::string> plot_problems;
  fs::create_directories(out_dir);
  const fs::path final_dir = out_dir / scenario.context.name;
  const fs::path staging = out_dir / ("." + scenario.context.name + ".staging." + std::to_string(getpid()) + "." +
                                      std::to_string(std::hash<std::thread::id>()(std::this_thread::get_id())));
  fs::remove_all(staging);
  fs::create_directories(staging);
  try {
    for (const ResultTable& t : results.tables) writeFileAtomically((staging / (t.name + ".csv")).string(), toCsv(t));
    writeFileAtomically((staging / "report.md").string(),
                        toMarkdown(scenario.context.name, scenario.context.description, results.tables));
    writeFileAtomically((staging / "record.json").string(), jsonRecord(scenario, results));
    if (gnuplotAvailable()) {
      for (const Plot& p : results.plots) {
        // gnuplot instances started at the same moment can trip over each other (font cache);
        // a second attempt nearly always succeeds.
        std::string problem = renderPlot(p, staging);
        for (int attempt = 1; attempt < 3 && !problem.empty(); ++attempt) problem = renderPlot(p, staging);
        if (!problem.empty()) plot_problems.push_back(problem);
      }
    }
    const fs::path old = out_dir / ("." + scenario.context.name + ".old." + std::to_string(getpid()));
    if (fs::exists(final_dir)) fs::rename(final_dir, old);
    fs::rename(staging, final_dir);
    fs::remove_all(old);
  } catch (...) {
    fs::remove_all(staging);
    throw;
  }
  return plot_problems;
}

}  // namespace

bool gnuplotAvailable() {
  static const bool available = std::system("gnuplot --version >/dev/null 2>&1") == 0;
  return available;
}

std::string hexbenchVersion() { return HEXBENCH_VERSION; }

std::string gitRevision() {
  static const std::string revision = [] {
    const std::string r = commandOutput(std::string("git -C '") + HEXBENCH_SOURCE_DIR + "' rev-parse --short HEAD 2>/dev/null");
    if (r.empty()) return std::string("unknown");
    const std::string dirty = commandOutput(std::string("git -C '") + HEXBENCH_SOURCE_DIR + "' status --porcelain --untracked-files=no 2>/dev/null");
    return dirty.empty() ? r : r + "-dirty";
  }();
  return revision;
}

std::vector<std::string> expandScenarioPaths(const std::vector<std::string>& arguments) {
  std::vector<std::string> files;
  std::vector<ConfigProblem> problems;
  for (const std::string& argument : arguments) {
    if (fs::is_directory(argument)) {
      std::vector<std::string> found;
      for (const auto& entry : fs::directory_iterator(argument)) {
        const std::string ext = entry.path().extension().string();
        if (entry.is_regular_file() && (ext == ".yaml" || ext == ".yml") && isScenarioFile(entry.path().string()))
          found.push_back(entry.path().string());
      }
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::exists(argument)) {
      files.push_back(argument);
    } else {
      problems.push_back({argument, 0, 0, "", "", "no such file or folder"});
    }
  }
  if (!problems.empty()) throw ConfigError(problems);
  return files;
}

std::vector<ScenarioOutcome> runScenarios(const std::vector<std::string>& files, const RunOptions& options) {
  std::vector<ScenarioOutcome> outcomes(files.size());
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  // gnuplot is probed once, before the workers start, and said once when it is missing.
  if (!gnuplotAvailable()) std::cerr << "hexbench: gnuplot not found; writing every result but the plots\n";
  auto worker = [&] {
    for (std::size_t i = next++; i < files.size(); i = next++) {
      ScenarioOutcome& o = outcomes[i];
      o.file = files[i];
      o.name = fs::path(files[i]).stem().string();
      const auto start = std::chrono::steady_clock::now();
      try {
        const Scenario scenario = loadScenario(files[i]);
        o.name = scenario.context.name;
        const ResultSet results = scenario.job->run();
        o.warnings = writeResults(scenario, results, options.out_dir);
        if (!options.golden_dir.empty()) o.golden_changes = updateGolden(options.golden_dir, o.name, results.tables);
        o.ok = true;
        o.summary = results.summary;
      } catch (const ConfigError& e) {
        o.user_error = true;
        o.summary = e.what();
      } catch (const std::exception& e) {
        o.summary = std::string("internal error: ") + e.what();
      }
      o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::size_t finished = ++done;
      if (options.progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        std::cerr << "\r[" << finished << "/" << files.size() << "] " << fs::path(files[i]).stem().string()
                  << "                    " << std::flush;
      }
    }
  };
  const int workers = std::max(1, std::min<int>(options.jobs, static_cast<int>(files.size())));
  std::vector<std::thread> threads;
  for (int k = 1; k < workers; ++k) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (options.progress) std::cerr << "\r" << std::string(60, ' ') << "\r";
  return outcomes;
}

}  // namespace hexbench::sim
