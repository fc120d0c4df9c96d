#include "sim/app/runner.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <mutex>

#include "common/config_error.h"
#include "common/parallel.h"
#include "common/terminal.h"
#include "common/text.h"
#include "common/units.h"
#include "sim/app/build_info.h"
#include "sim/app/exit_codes.h"
#include "sim/config/fea_hinges.h"
#include "sim/app/result_folder.h"
#include "sim/kinds/table3_moves.h"
#include "sim/kinds/scenario.h"
#include "sim/report/golden.h"
#include "sim/report/plot.h"
#include "sim/report/progress.h"
#include "sim/report/record.h"

namespace hexbench::sim {

namespace fs = std::filesystem;

std::string recordJson(const Scenario& scenario, const ResultSet& results, const std::vector<std::string>& command_line,
                       const Json& extra) {
  Json record = scenario.record();
  std::error_code error;
  record["command_line"] = command_line;
  record["working_directory"] = fs::current_path(error).string();
  record["versions"] = versionsJson();
  record["tables"] = tablesJson(results.tables);
  // Every file of the result folder, so that a folder that lost its marker still says which of
  // its files hexbench wrote.
  record["files"] = resultFileNames(results);
  record["summary"] = results.summary;
  for (const auto& [key, value] : extra.items()) record[key] = value;
  return recordText(record);
}

std::string reportDescription(const Scenario& scenario) {
  const HexapodConfig& hexapod = scenario.context.hexapod;
  const std::string point =
      hexapod.pivot.isZero()
          ? std::string("Poses are those of the platform frame P (no pivot given).")
          : "Poses are those of the pivot C, at [" + formatNumber(hexapod.pivot.x() / units::kMm) + ", " +
                formatNumber(hexapod.pivot.y() / units::kMm) + ", " + formatNumber(hexapod.pivot.z() / units::kMm) +
                "] mm in P, with P's axes; rotations turn about it.";
  const std::string which = hexapod.source == scenario.context.source ? "the scenario's own (inline)" : hexapod.source;
  std::string text = scenario.context.description + "\n\n" + point + " Hexapod: " + which + ".";
  if (!hexapod.inherited.empty()) {
    text += "\n\nAssumptions inherited from the default hexapod, or whichever file this hexapod includes (it changes that "
            "hexapod but keeps these values, calibrated or declared for it):";
    for (const Assumption& a : hexapod.inherited) text += "\n- " + a.key + ": " + a.reason;
  }
  return text;
}

std::string plotHeading(const Scenario& scenario) {
  return "scenario " + scenario.context.name + ", " + hexapodTitle(scenario.context.hexapod);
}

std::string shardFolderName(const std::string& scenario, int shard, int shards) {
  return scenario + ".shard-" + std::to_string(shard) + "-of-" + std::to_string(shards);
}

std::pair<std::size_t, std::size_t> shardRange(int shard, int shards, std::size_t samples) {
  const auto edge = [&](int k) { return std::size_t(samples * std::size_t(k) / std::size_t(shards)); };
  return {edge(shard - 1), edge(shard)};
}

Json buildIdentity() {
  Json build = versionsJson();
  build.erase("gnuplot");  // plots are drawn by the merge, not by the shards
  return build;
}

std::string rowsChecksum(const Json& rows) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const char c : rows.dump()) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ull;
  }
  char text[24];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

namespace {

std::atomic<int> stop_signal{0};

// The progress line on stderr: scenarios finished of all, and each running scenario's share done
// with an estimate of its time left. Redrawn at most five times a second.
class ProgressLine {
 public:
  ProgressLine(bool enabled, std::size_t total, int workers) : enabled_(enabled), total_(total), slots_(std::size_t(workers)) {}

  // What one worker reports for the scenario it runs.
  class Slot : public ProgressSink {
   public:
    Slot(ProgressLine& line, std::size_t index) : line_(line), index_(index) {}
    void update(double fraction) override { line_.set(index_, fraction); }

   private:
    ProgressLine& line_;
    std::size_t index_;
  };

  void start(std::size_t slot, std::string name) {
    if (!enabled_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    slots_[slot] = {terminalEscaped(name), std::chrono::steady_clock::now(), 0.0, true};
    draw(true);
  }
  void set(std::size_t slot, double fraction) {
    if (!enabled_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    slots_[slot].fraction = fraction;
    draw(false);
  }
  void finish(std::size_t slot) {
    if (!enabled_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    slots_[slot].running = false;
    ++finished_;
    draw(true);
  }
  void clear() {
    if (!enabled_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    unfilteredStderr() << "\r" << std::string(width_, ' ') << "\r" << std::flush;
  }

 private:
  struct State {
    std::string name;
    std::chrono::steady_clock::time_point start;
    double fraction = 0.0;
    bool running = false;
  };

  void draw(bool force) {
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    std::string line = "[" + std::to_string(finished_) + " of " + std::to_string(total_) + " done]";
    for (const State& s : slots_) {
      if (!s.running) continue;
      line += " " + s.name;
      const double elapsed = std::chrono::duration<double>(now - s.start).count();
      if (s.fraction > 0.0) line += " " + std::to_string(int(100.0 * s.fraction)) + " %";
      // An estimate only once there is something to go on.
      if (s.fraction >= 0.02 && s.fraction < 1.0 && elapsed >= 1.0)
        line += ", about " + formatNumber(std::ceil(elapsed * (1.0 - s.fraction) / s.fraction), 3) + " s left";
      line += ";";
    }
    if (line.back() == ';') line.pop_back();
    if (line.size() > 118) line = line.substr(0, 115) + "...";
    const std::size_t previous = width_;
    width_ = line.size();
    unfilteredStderr() << "\r" << line << std::string(previous > line.size() ? previous - line.size() : 0, ' ') << std::flush;
  }

  bool enabled_;
  std::size_t total_;
  std::size_t finished_ = 0, width_ = 0;
  std::vector<State> slots_;
  std::chrono::steady_clock::time_point last_{};
  std::mutex mutex_;
};

// run --shard K/N: samples [b, e) of the scenario's, their rows in <out>/<scenario>.shard-K-of-N/
// shard.json beside the scenario's record, for hexbench merge.
void runShard(const Scenario& scenario, const SampledJob* sampled, const std::string& file, const std::string& folder,
              int threads, const RunOptions& options, const OutputFolder& out, ScenarioOutcome& o) {
  if (sampled == nullptr)
    throw ConfigError({{file, 0, 0, "--shard", std::to_string(options.shard) + "/" + std::to_string(options.shards),
                        "is a " + scenario.kind->name() + " scenario: only a scenario of samples (monte_carlo) runs in shards"}});
  const std::size_t samples = sampled->sampleCount();
  if (std::size_t(options.shards) > samples)
    throw ConfigError({{file, 0, 0, "--shard", std::to_string(options.shard) + "/" + std::to_string(options.shards),
                        "more shards (" + std::to_string(options.shards) + ") than samples (" + std::to_string(samples) +
                            "): each shard needs a sample at least"}});
  const auto [begin, end] = shardRange(options.shard, options.shards, samples);
  ResultSet shard;
  const Json rows = sampled->sampleRows(begin, end, threads);
  for (const Json& row : rows) {
    shard.solves += row["solves"].get<int>();
    shard.failed_solves += row["failed_solves"].get<int>();
  }
  if (stopSignal() != 0) {
    o.interrupted = true;
    o.summary = "not written: the run was stopped";
    return;
  }
  const Json identity = {{"format", kShardFormat},
                         {"scenario", scenario.context.name},
                         {"document", scenario.context.resolved_document},
                         {"build", buildIdentity()},
                         {"shard", options.shard},
                         {"shards", options.shards},
                         {"samples", samples},
                         {"first_sample", begin},
                         {"end_sample", end}};
  Json file_json = identity;
  file_json["rows"] = rows;
  file_json["rows_checksum"] = rowsChecksum(rows);
  shard.files.push_back({"shard.json", file_json.dump() + "\n"});
  shard.summary = "shard " + std::to_string(options.shard) + " of " + std::to_string(options.shards) + ": samples " +
                  std::to_string(begin) + " to " + std::to_string(end - 1) + " of " + std::to_string(samples);
  Json extra = {{"shard", identity}};
  extra["shard"].erase("document");
  o.warnings = out.write({folder, reportDescription(scenario) + "\n\n" + shard.summary + " (merge the shards with hexbench merge).",
                          recordJson(scenario, shard, options.command_line, extra), &shard, plotHeading(scenario)},
                         [] { return stopSignal() != 0; });
  if (stopSignal() != 0) {
    o.interrupted = true;
    o.summary = "not written: the run was stopped";
    return;
  }
  o.name = folder;
  o.ok = true;
  o.summary = shard.summary;
  o.solves = shard.solves;
  o.failed_solves = shard.failed_solves;
}

}  // namespace

std::vector<std::string> expandScenarioPaths(const std::vector<std::string>& arguments) {
  std::vector<std::string> files;
  std::vector<ConfigProblem> problems;
  for (const std::string& argument : arguments) {
    std::error_code status_error;
    const fs::file_status status = fs::status(argument, status_error);
    if (fs::is_directory(status)) {
      std::vector<std::string> found;
      std::error_code error;
      for (auto it = fs::directory_iterator(argument, error); !error && it != fs::directory_iterator(); it.increment(error)) {
        const std::string ext = it->path().extension().string();
        if (ext != ".yaml" && ext != ".yml") continue;
        // A regular file (a symlink to one counts) that is a scenario, or any entry that cannot
        // be read as one (a broken or looping link, a FIFO, a folder, no permission): that one
        // is reported when it is loaded, and the rest of the batch runs. A hexapod description
        // beside the scenarios is skipped.
        std::error_code entry_error;
        // (Only a regular file is opened: opening a FIFO would wait for a writer.)
        const bool regular = fs::is_regular_file(it->path(), entry_error);
        if (!regular || access(it->path().c_str(), R_OK) != 0 || isScenarioFile(it->path().string()))
          found.push_back(it->path().string());
      }
      if (error) problems.push_back({argument, 0, 0, "", "", "cannot read the folder: " + error.message()});
      else if (found.empty())
        problems.push_back({argument, 0, 0, "", "", "holds no scenario file (a .yaml or .yml file with a top-level kind)"});
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (status.type() != fs::file_type::not_found || fs::is_symlink(fs::symlink_status(argument, status_error))) {
      files.push_back(argument);  // loading says what is wrong with it (a broken link, a loop, …)
    } else {
      problems.push_back({argument, 0, 0, "", "", "no such file or folder"});
    }
  }
  if (!problems.empty()) throw ConfigError(problems);
  return files;
}

void checkGoldenFolder(const std::string& golden_dir, const std::string& out_dir, const std::vector<std::string>& names) {
  const auto refuse = [&](const std::string& why) { throw ConfigError({{golden_dir, 0, 0, "--golden", golden_dir, why}}); };
  if (golden_dir.empty()) refuse("--update-golden needs a folder for the references (--golden DIR)");
  std::error_code error;
  const fs::file_status status = fs::symlink_status(golden_dir, error);
  if (fs::exists(status) && !fs::is_directory(fs::status(golden_dir, error)))
    refuse("is not a folder: the references are written into a folder");
  // The references must not be where this run replaces folders: in <out> itself they would be
  // compared with the results they came from, inside <out>/<scenario> deleted by the next run.
  const fs::path golden = fs::weakly_canonical(golden_dir, error), out = fs::weakly_canonical(out_dir, error);
  if (golden == out) refuse("is the output folder; give the references a folder of their own (e.g. " + out_dir + "/golden)");
  for (const std::string& name : names) {
    const fs::path folder = out / name;
    const auto [end, ignored] = std::mismatch(folder.begin(), folder.end(), golden.begin(), golden.end());
    if (end == folder.end())
      refuse("lies inside the result folder " + (fs::path(out_dir) / name).string() + ", which runs replace");
  }
}

IndexRow indexRow(const ScenarioOutcome& o) {
  IndexRow row;
  row.name = o.name;
  row.file = o.file;
  row.seconds = o.seconds;
  row.summary = o.summary;
  row.page = o.page;
  if (o.ok && o.failed_solves > 0) row.status = "incomplete", row.exit_code = kExitFailedSolves;
  else if (o.ok) row.status = "ok", row.exit_code = kExitOk;
  else if (o.interrupted) row.status = "stopped", row.exit_code = 128 + std::max(1, stopSignal());
  else if (o.user_error) row.status = "bad input", row.exit_code = kExitBadInput;
  else if (o.fea_failed) row.status = "FEA failed", row.exit_code = kExitFailedSolves;
  else row.status = "internal error", row.exit_code = kExitInternal;
  return row;
}

namespace {

// <out>/index.html for the scenarios of this run. A run that could not write it still wrote its
// scenarios' folders: said on stderr, and the outcomes stand.
void writeRunIndex(const OutputFolder& out, const RunOptions& options, const std::vector<ScenarioOutcome>& outcomes) {
  RunInfo run;
  run.command_line = options.command_line;
  std::error_code error;
  run.working_directory = fs::current_path(error).string();
  run.out_dir = options.out_dir;
  run.versions = versionsJson();
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::strftime(stamp, sizeof stamp, "%Y-%m-%d %H:%M:%S UTC", &utc);
  run.finished_utc = stamp;
  std::vector<IndexRow> rows;
  for (const ScenarioOutcome& o : outcomes) rows.push_back(indexRow(o));
  for (const std::string& name : out.resultFolders())
    if (std::none_of(outcomes.begin(), outcomes.end(), [&](const ScenarioOutcome& o) { return o.name == name; }))
      run.earlier.push_back(name);
  try {
    out.writeIndex(indexHtml(run, rows));
  } catch (const std::exception& e) {
    std::cerr << "hexbench: " << out.path() << "/index.html not written: " << e.what() << "\n";
  }
}

}  // namespace

void requestStop(int signal_number) { stop_signal.store(signal_number); }
int stopSignal() { return stop_signal.load(); }

std::vector<ScenarioOutcome> runScenarios(const std::vector<std::string>& files, const RunOptions& options) {
  // A long job (the samples of a study) ends early when the run is asked to stop.
  setStopCheck([] { return stopSignal() != 0; });
  // The folder first (its lock, a killed run's leftovers), then every name it will receive.
  const OutputFolder out(options.out_dir, [] { return stopSignal() != 0; });
  std::vector<std::string> names, scenario_names;
  for (const std::string& file : files) scenario_names.push_back(scenarioNameOf(file));
  checkScenarioNames(scenario_names, files);
  for (const std::string& name : scenario_names)
    names.push_back(options.shards > 0 ? shardFolderName(name, options.shard, options.shards) : name);
  out.checkNames(names, files);
  if (options.update_golden) checkGoldenFolder(options.golden_dir, out.path(), names);
  const bool index = options.shards == 0;
  if (index) out.checkIndex();
  std::vector<ScenarioOutcome> outcomes(files.size());
  // gnuplot is probed once, before the workers start, and said once when it is missing.
  if (!gnuplotAvailable()) std::cerr << "hexbench: gnuplot not found; writing every result but the plots\n";
  const int workers = std::max(1, std::min<int>(options.jobs, static_cast<int>(files.size())));
  ProgressLine progress(options.progress, files.size(), workers);
  // Each scenario catches what it throws: one that fails never stops the others.
  parallelFor(0, files.size(), workers, [&](std::size_t i, int worker) {
    const auto slot = std::size_t(worker);
    ProgressLine::Slot sink(progress, slot);
    const ProgressScope scope(&sink);
    progress.start(slot, names[i]);
    // Finished on every way out of this scenario, the early ones included.
    const struct Finished {
      ProgressLine& line;
      std::size_t slot;
      ~Finished() { line.finish(slot); }
    } finished{progress, slot};
    ScenarioOutcome& o = outcomes[i];
    o.file = files[i];
    o.name = names[i];
    if (stopSignal() != 0) {
      o.interrupted = true;
      o.summary = "not run: the run was stopped";
      return;
    }
    const auto start = std::chrono::steady_clock::now();
    try {
      // The record of a shard reruns that shard, and only with --shard naming it.
      if (const auto recorded = recordedShard(files[i]);
          recorded && (options.shards == 0 || recorded->first != options.shard || recorded->second != options.shards)) {
        const std::string k = std::to_string(recorded->first) + "/" + std::to_string(recorded->second);
        throw ConfigError({{files[i], 0, 0, "shard", k,
                            "is the record of shard " + k + " of a study: it reruns that shard with --shard " + k +
                                " (the whole study runs from its scenario file or from the merged record)"}});
      }
      const Scenario scenario = loadScenario(files[i], options.hexapod);
      o.name = scenario.context.name;
      // A sampled job spreads its samples over the threads this worker may use.
      const auto* sampled = dynamic_cast<const SampledJob*>(scenario.job.get());
      const int threads = std::max(1, options.jobs / workers);
      if (options.shards > 0) {
        runShard(scenario, sampled, files[i], names[i], threads, options, out, o);
        o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return;
      }
      ResultSet results = sampled ? sampled->assemble(sampled->sampleRows(0, sampled->sampleCount(), threads)) : scenario.job->run();
      applyDeclaredTolerances(scenario.context, results);
      const std::string record = recordJson(scenario, results, options.command_line);
      o.warnings = out.write({scenario.context.name, reportDescription(scenario), record, &results, plotHeading(scenario),
                              scenario.kind->name(), scenario.context.hexapod.source},
                             [] { return stopSignal() != 0; }, &o.page);
      if (stopSignal() != 0) {
        o.interrupted = true;
        o.summary = "not written: the run was stopped";
        return;
      }
      if (options.update_golden) {
        try {
          // The residual of every column: the same scenario solved again, tighter, from the
          // document this run read (not the files again, which may have changed since).
          Scenario tighter = parseScenario(scenario.context.resolved_document, files[i], LoadOptions{"", true});
          tighter.context.hexapod.source = scenario.context.hexapod.source;
          const auto* tighter_sampled = dynamic_cast<const SampledJob*>(tighter.job.get());
          ResultSet resolved = tighter_sampled ? tighter_sampled->assemble(tighter_sampled->sampleRows(0, tighter_sampled->sampleCount(), threads))
                                               : tighter.job->run();
          applyDeclaredTolerances(tighter.context, resolved);
          if (stopSignal() != 0) {
            o.interrupted = true;
            o.summary = "written, but the golden references were not updated: the run was stopped";
            return;
          }
          // A failed solve in the second run leaves cells empty: residuals would be measured on
          // the rest only, so they are not measured at all.
          const bool measured = resolved.failed_solves == 0;
          // The references keep the record of the run they come from, without its tables (their CSV is beside it).
          Json kept = Json::parse(record);
          kept.erase("tables");
          kept.erase("files");
          const std::string kept_text = recordText(kept);
          o.golden_changes =
              updateGolden(options.golden_dir, o.name, results.tables, measured ? &resolved.tables : nullptr, &kept_text);
          if (!measured)
            o.golden_changes.push_back("residuals not measured: " + std::to_string(resolved.failed_solves) + " of " +
                                       std::to_string(resolved.solves) + " solves of the tighter re-solve did not converge");
        } catch (const ConfigError& e) {
          o.user_error = true;
          o.summary = files[i] + ": the results were written, but the golden references in " + options.golden_dir +
                      " could not be updated: " + e.what();
          return;
        } catch (const std::exception& e) {
          o.summary = files[i] + ": the results were written, but the golden references in " + options.golden_dir +
                      " could not be updated: " + e.what();
          return;
        }
      }
      o.ok = true;
      o.summary = results.fullSummary();
      o.solves = results.solves;
      o.failed_solves = results.failed_solves;
    } catch (const ConfigError& e) {
      o.user_error = true;
      o.summary = e.what();
    } catch (const FeaHingeFailed& e) {
      if (stopSignal() != 0) {  // gmsh or ccx ended with the run
        o.interrupted = true;
        o.summary = "not written: the run was stopped";
      } else {
        o.fea_failed = true;
        o.summary = e.what();
      }
    } catch (const std::exception& e) {
      if (stopSignal() != 0) {  // a job that ended early because the run was stopped
        o.interrupted = true;
        o.summary = "not written: the run was stopped";
      } else {
        o.summary = files[i] + ": internal error: " + e.what();
      }
    } catch (...) {
      o.summary = files[i] + ": internal error (an exception of unknown type)";
    }
    o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  });
  progress.clear();
  if (index) writeRunIndex(out, options, outcomes);
  return outcomes;
}

}  // namespace hexbench::sim
