#include "sim/app/shards.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>

#include "common/config_error.h"
#include "common/files.h"
#include "common/process.h"
#include "sim/app/result_folder.h"
#include "sim/config/yaml_reader.h"

namespace hexbench::sim {
namespace {

namespace fs = std::filesystem;

// The largest shard.json read: rows of 1e6 samples of about a hundred numbers.
constexpr std::uintmax_t kMaxShardSize = std::uintmax_t(4) << 30;

struct Shard {
  std::string folder;
  Json json;
};

[[noreturn]] void refuse(const std::string& where, const std::string& key, const std::string& value, const std::string& why) {
  throw ConfigError({{where, 0, 0, key, value, why}});
}

std::string describe(const Json& j) { return j.is_string() ? j.get<std::string>() : j.dump(); }

Shard readShard(const std::string& folder) {
  const std::string path = (fs::path(folder) / "shard.json").string();
  std::string problem;
  const std::optional<std::string> text = readRegularFile(path, kMaxShardSize, "a shard", problem);
  if (!text) refuse(folder, "", "", "is not a shard folder of hexbench's: " + problem);
  Json json = Json::parse(*text, nullptr, false);
  const auto field = [&](const char* key) { return json.is_object() && json.contains(key) ? json[key] : Json(); };
  if (json.is_discarded() || field("format") != Json(kShardFormat))
    refuse(path, "format", "", std::string("is not a shard hexbench wrote (format '") + kShardFormat + "')");
  for (const char* key : {"scenario", "document", "build", "shard", "shards", "samples", "first_sample", "end_sample", "rows",
                          "rows_checksum"})
    if (!json.contains(key)) refuse(path, key, "", "is not a complete shard: it has no '" + std::string(key) + "'");
  for (const char* key : {"shard", "shards", "samples", "first_sample", "end_sample"})
    if (!json[key].is_number_unsigned() || (std::string(key) != "first_sample" && json[key].get<std::size_t>() == 0))
      refuse(path, key, json[key].dump(), "is damaged: " + std::string(key) + " must be a positive whole number");
  if (!json["scenario"].is_string() || !json["document"].is_string() || !json["rows"].is_array())
    refuse(path, "", "", "is damaged: scenario and document must be text, rows a list");
  if (json["shard"].get<std::size_t>() > json["shards"].get<std::size_t>() || json["shards"].get<std::size_t>() > 100000)
    refuse(path, "shard", json["shard"].dump() + "/" + json["shards"].dump(), "is damaged: no such shard");
  if (json["rows_checksum"] != Json(rowsChecksum(json["rows"])))
    refuse(path, "rows_checksum", describe(json["rows_checksum"]),
           "does not match its rows: the shard was changed after hexbench wrote it");
  return {folder, std::move(json)};
}

}  // namespace

ScenarioOutcome mergeShards(const std::vector<std::string>& folders, const RunOptions& options) {
  if (folders.empty()) refuse("merge", "SHARD", "", "name the shard folders to merge");
  std::vector<Shard> shards;
  for (const std::string& f : folders) shards.push_back(readShard(f));
  const Json& first = shards.front().json;
  const std::string& first_folder = shards.front().folder;
  // The merge recomputes the nominal hexapod and draws the plots: it must be the shards' build.
  if (first["build"] != buildIdentity())
    refuse(first_folder, "build", first["build"].is_object() && first["build"].contains("git_revision") ? describe(first["build"]["git_revision"]) : "",
           "was computed by another hexbench build (" + first["build"].dump() + ") than this merge's (" +
               buildIdentity().dump() + "): merge with the build that computed the shards");
  // One scenario, one build, one way of sharding.
  for (const Shard& s : shards) {
    for (const char* key : {"scenario", "build", "shards", "samples"})
      if (s.json[key] != first[key])
        refuse(s.folder, key, describe(s.json[key]),
               "does not belong with " + first_folder + ": its " + key + " is " + describe(s.json[key]) + ", that one's " +
                   describe(first[key]) + (std::string(key) == "build" ? " (shards must come from one hexbench build)" : ""));
    if (s.json["document"] != first["document"])
      refuse(s.folder, "document", "",
             "was computed from another version of scenario " + describe(first["scenario"]) + " than " + first_folder +
                 " (the scenario documents they record differ)");
  }
  const int count = first["shards"].get<int>();
  std::map<int, const Shard*> by_index;
  for (const Shard& s : shards) {
    const int k = s.json["shard"].get<int>();
    if (by_index.count(k))
      refuse(s.folder, "shard", std::to_string(k),
             "shard " + std::to_string(k) + " of " + std::to_string(count) + " is given twice (also " + by_index[k]->folder + ")");
    by_index[k] = &s;
  }
  std::string missing;
  for (int k = 1; k <= count; ++k)
    if (!by_index.count(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
  if (!missing.empty())
    refuse(first_folder, "shard", missing,
           "shard(s) " + missing + " of " + std::to_string(count) + " are missing: merge every shard of the run");
  // The rows, in sample order, each shard's range complete.
  const std::size_t samples = first["samples"].get<std::size_t>();
  Json rows = Json::array();
  for (const auto& [k, s] : by_index) {
    const auto [begin, end] = shardRange(k, count, samples);
    const Json& r = s->json["rows"];
    if (s->json["first_sample"].get<std::size_t>() != begin || s->json["end_sample"].get<std::size_t>() != end ||
        !r.is_array() || r.size() != end - begin)
      refuse(s->folder, "rows", "", "does not hold the samples of shard " + std::to_string(k) + " (" + std::to_string(begin) +
                                        " to " + std::to_string(end - 1) + "): the shard is damaged");
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (!r[i].is_object() || !r[i].contains("index") || r[i]["index"] != Json(begin + i) || !r[i].contains("values") ||
          !r[i].contains("status") || !r[i].contains("solves") || !r[i].contains("failed_solves"))
        refuse(s->folder, "rows", std::to_string(i), "row " + std::to_string(i) + " is not sample " + std::to_string(begin + i));
      rows.push_back(r[i]);
    }
  }
  // The scenario, rebuilt from the record of the first shard (its document, which every shard shares).
  const Scenario scenario = loadScenario((fs::path(first_folder) / "record.json").string());
  if (scenario.context.resolved_document != first["document"].get<std::string>() || scenario.context.name != describe(first["scenario"]))
    refuse(first_folder, "record.json", "", "its record.json does not record the scenario of its shard.json");
  const auto* sampled = dynamic_cast<const SampledJob*>(scenario.job.get());
  if (sampled == nullptr || sampled->sampleCount() != samples)
    refuse(first_folder, "record.json", "", "its record is not of the sampled scenario its shard.json holds");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Json& row = rows[i];
    // Counts are whole numbers, none negative, no more failed solves than solves.
    bool good = row["values"].is_array() && row["values"].size() == sampled->valuesPerRow() && row["status"].is_string() &&
                row["solves"].is_number_unsigned() && row["failed_solves"].is_number_unsigned() &&
                row["failed_solves"].get<std::size_t>() <= row["solves"].get<std::size_t>();
    if (good)
      for (const Json& v : row["values"]) good = good && (v.is_number() || v.is_null());
    if (!good) refuse(first_folder, "rows", std::to_string(i), "sample " + std::to_string(i) + "'s row is damaged");
    if (const std::string problem = sampled->rowProblem(row); !problem.empty())
      refuse(first_folder, "rows", std::to_string(i), "sample " + std::to_string(i) + "'s row is damaged: " + problem);
  }
  const auto start = std::chrono::steady_clock::now();
  ScenarioOutcome o;
  o.file = first_folder;
  o.name = scenario.context.name;
  const OutputFolder out(options.out_dir, [] { return stopSignal() != 0; });
  out.checkNames({o.name}, {first_folder});
  ResultSet results = sampled->assemble(rows);
  applyDeclaredTolerances(scenario.context, results);
  Json merged = Json::array();
  for (const auto& [k, s] : by_index) merged.push_back(s->folder);
  o.warnings = out.write({o.name, reportDescription(scenario), recordJson(scenario, results, options.command_line, {{"merged_from", merged}}),
                          &results, plotHeading(scenario)},
                         [] { return stopSignal() != 0; });
  if (stopSignal() != 0) {  // nothing was replaced
    o.interrupted = true;
    o.summary = "not written: the merge was stopped";
    return o;
  }
  o.ok = true;
  o.summary = results.fullSummary() + " (merged from " + std::to_string(count) + " shards)";
  o.solves = results.solves;
  o.failed_solves = results.failed_solves;
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return o;
}

namespace {

// What goes into an #SBATCH line or the scripts' comments is one word that Slurm and bash read as
// it is: only these characters (no white space of any kind, which sbatch splits options on, no
// quote, no '%' of Slurm's file name patterns, no '$', '\\' or non-ASCII byte).
constexpr const char* kSlurmWord = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-+/,=:@~";
const char* const kSlurmWordText = "letters A-Z and a-z, digits and _ . - + / , = : @ ~";

bool slurmWord(const std::string& text) { return text.find_first_not_of(kSlurmWord) == std::string::npos; }

// Slurm's time forms: minutes, minutes:seconds, hours:minutes:seconds, days-hours,
// days-hours:minutes, days-hours:minutes:seconds; the first part at most 7 digits, the others 2.
bool slurmTime(const std::string& t) {
  const std::size_t dash = t.find('-');
  std::vector<std::string> parts;
  const std::string rest = dash == std::string::npos ? t : t.substr(dash + 1);
  for (std::size_t at = 0;;) {
    const std::size_t colon = rest.find(':', at);
    parts.push_back(rest.substr(at, colon == std::string::npos ? std::string::npos : colon - at));
    if (colon == std::string::npos) break;
    at = colon + 1;
  }
  const auto digits = [](const std::string& p, std::size_t most) {
    return !p.empty() && p.size() <= most && p.find_first_not_of("0123456789") == std::string::npos;
  };
  if (dash != std::string::npos) {
    if (!digits(t.substr(0, dash), 7) || parts.size() > 3) return false;  // D-HH[:MM[:SS]]
    for (const std::string& p : parts)
      if (!digits(p, 2)) return false;
    return true;
  }
  if (parts.size() > 3 || !digits(parts[0], 7)) return false;  // M, M:SS, H:MM:SS
  for (std::size_t k = 1; k < parts.size(); ++k)
    if (!digits(parts[k], 2)) return false;
  return true;
}

// The paths, the scenario's name, the partition and the time each one word Slurm's scripts can
// hold; refused (ConfigError) otherwise.
void checkSlurmWords(const SlurmOptions& options, const fs::path& out, const fs::path& scenario_file, const std::string& name) {
  const std::string allowed = kSlurmWordText;
  if (!slurmWord(out.string()))
    refuse("--out", "--out", out.string(), "Slurm's #SBATCH lines can hold only " + allowed + ": choose another path");
  if (!slurmWord(name))
    refuse(options.scenario, "", name,
           "the scenario's name cannot go into Slurm's #SBATCH lines, which can hold only " + allowed + ": rename the file");
  if (!slurmWord(scenario_file.string()) || !slurmWord(options.hexbench))
    refuse(options.scenario, "", slurmWord(scenario_file.string()) ? options.hexbench : scenario_file.string(),
           "the scenario's or hexbench's path has characters Slurm's scripts cannot hold (only " + allowed + "): move it");
  const std::string& partition = options.partition;
  if (options.partition_given &&
      (partition.empty() ||
       partition.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.,-") != std::string::npos ||
       partition.front() == '-' || partition.front() == ','))
    refuse("--partition", "--partition", partition, "is not a partition name (letters, digits, _ . , -)");
  if (options.time_given && !slurmTime(options.time))
    refuse("--time", "--time", options.time, "is not a Slurm time (minutes, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS)");
}

// The tasks' output folders: only folders 1..N of earlier tasks may be there (each an output
// folder of hexbench's: its lock and shard folders), nothing of the user's.
void checkShardFolders(const SlurmOptions& options, const std::string& shards_dir, const std::string& name) {
  std::error_code error;
  if (!fs::exists(fs::symlink_status(shards_dir, error))) return;
  const auto refuse_shards = [&](const std::string& what) {
    refuse(options.scenario, "--out", shards_dir,
           "refusing to let the array write into " + shards_dir + ": it holds " + what +
               ", which hexbench did not write; move it away or choose another --out");
  };
  if (!fs::is_directory(fs::symlink_status(shards_dir, error))) refuse_shards("no folder but a file");
  for (const auto& task : fs::directory_iterator(shards_dir, error)) {
    const std::string k = task.path().filename().string();
    if (k.empty() || k.find_first_not_of("0123456789") != std::string::npos || !fs::is_directory(task.symlink_status()))
      refuse_shards(k);
    for (const auto& entry : fs::directory_iterator(task.path(), error)) {
      const std::string n = entry.path().filename().string();
      if (n != ".hexbench.lock" && n.rfind(name + ".shard-", 0) != 0) refuse_shards(k + "/" + n);
    }
  }
}

// One word for the scripts' shell.
std::string shellWord(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The array script (shard K from the array task) and the merge script.
void writeScripts(const SlurmOptions& options, const fs::path& out, const fs::path& scenario_file, const std::string& name,
                  const std::string& shards_dir, SlurmJobs& jobs) {
  const std::string scripts = name + ".slurm";
  const std::string n = std::to_string(options.shards);
  std::string header = "#!/bin/bash\n";
  if (!options.partition.empty()) header += "#SBATCH --partition=" + options.partition + "\n";
  if (!options.time.empty()) header += "#SBATCH --time=" + options.time + "\n";
  jobs.folder = (out / scripts).string();
  jobs.array_script = header + "#SBATCH --job-name=" + name + "-shards\n#SBATCH --array=1-" + n +
                      "\n#SBATCH --cpus-per-task=" + std::to_string(options.cpus_per_task) + "\n#SBATCH --output=" +
                      (out / scripts / "shard-%a.log").string() +
                      "\n# Shard K of " + n + " of " + name + ", K from the array task.\nset -u\nstatus=0\n" + shellWord(options.hexbench) +
                      " run " + shellWord(scenario_file.string()) + " --shard \"${SLURM_ARRAY_TASK_ID}/" + n + "\" --out " +
                      shellWord(shards_dir) + "/\"${SLURM_ARRAY_TASK_ID}\" --jobs " + std::to_string(options.cpus_per_task) +
                      " --quiet || status=$?\n"
                      "# 4: the shard is written and some samples' solves did not converge (they are failed rows of\n"
                      "# the study, which the merge counts): the task did its work.\n"
                      "if [ \"$status\" -eq 4 ]; then exit 0; fi\nexit \"$status\"\n";
  // Each task has an output folder of its own: a run holds its output folder's lock while it
  // computes, so tasks sharing one would run one after the other.
  std::string shard_list;
  for (int k = 1; k <= options.shards; ++k)
    shard_list += " " + shellWord((fs::path(shards_dir) / std::to_string(k) / shardFolderName(name, k, options.shards)).string());
  jobs.merge_script = header + "#SBATCH --job-name=" + name + "-merge\n#SBATCH --kill-on-invalid-dep=yes\n#SBATCH --output=" +
                      (out / scripts / "merge.log").string() +
                      "\n# The shards of " + name + " merged into " + (out / name).string() + ".\nset -eu\nexec " +
                      shellWord(options.hexbench) + " merge" + shard_list + " --out " + shellWord(out.string()) + "\n";
}

// sbatch --parsable prints "ID" or "ID;CLUSTER"; warnings may come on other lines (stderr and
// stdout arrive together), so the id is the line that is a number.
std::string submit(const std::vector<std::string>& argv, const std::string& folder) {
  const ProgramResult r = runProgram(argv, folder, 60.0);
  if (!r.started) throw std::runtime_error("sbatch could not be started: is Slurm installed (sbatch on PATH)?");
  if (!r.succeeded()) throw std::runtime_error("sbatch failed (exit " + std::to_string(r.exit_code) + "): " + r.output);
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);) {
    const std::string id = line.substr(0, line.find(';'));
    if (!id.empty() && id.find_first_not_of("0123456789") == std::string::npos) return id;
  }
  throw std::runtime_error("sbatch printed no job id: " + r.output);
}

}  // namespace

SlurmJobs writeSlurmJobs(const SlurmOptions& options) {
  const Scenario scenario = loadScenario(options.scenario);
  const auto* sampled = dynamic_cast<const SampledJob*>(scenario.job.get());
  if (sampled == nullptr)
    refuse(options.scenario, "kind", scenario.kind->name(),
           "is a " + scenario.kind->name() + " scenario: only a scenario of samples (monte_carlo) runs as a job array");
  if (std::size_t(options.shards) > sampled->sampleCount())
    refuse(options.scenario, "--shards", std::to_string(options.shards),
           "more shards than samples (" + std::to_string(sampled->sampleCount()) + "): each shard needs a sample at least");
  // Every path absolute: the tasks start in Slurm's working directory, on any node.
  std::error_code error;
  const fs::path out = fs::absolute(options.out, error).lexically_normal();
  const fs::path scenario_file = fs::absolute(options.scenario, error).lexically_normal();
  const std::string name = scenario.context.name;
  checkSlurmWords(options, out, scenario_file, name);
  const OutputFolder folder(out.string(), [] { return stopSignal() != 0; });
  const std::string scripts = name + ".slurm";
  folder.checkNames({scripts, name}, {options.scenario, options.scenario});
  const std::string shards_dir = (out / (name + ".shards")).string();
  checkShardFolders(options, shards_dir, name);
  SlurmJobs jobs;
  writeScripts(options, out, scenario_file, name, shards_dir, jobs);
  ResultSet files;
  files.files.push_back({"array.sbatch", jobs.array_script});
  files.files.push_back({"merge.sbatch", jobs.merge_script});
  files.summary = "Slurm job array of " + std::to_string(options.shards) + " shards and its merge";
  Json record = {{"slurm", {{"shards", options.shards}, {"partition", options.partition}, {"time", options.time}}}};
  (void)folder.write({scripts, "The Slurm scripts of " + name + ": sbatch array.sbatch, then sbatch --dependency=afterok:<array job> merge.sbatch.",
                      recordJson(scenario, files, {}, record), &files, plotHeading(scenario)});
  // The log files Slurm writes go beside the scripts: the folder is hexbench's, the logs are
  // Slurm's (a later run that finds them there refuses to replace the folder, as it should).
  if (!options.submit) return jobs;
  jobs.array_job = submit({"sbatch", "--parsable", (fs::path(jobs.folder) / "array.sbatch").string()}, jobs.folder);
  try {
    jobs.merge_job = submit({"sbatch", "--parsable", "--dependency=afterok:" + jobs.array_job,
                             (fs::path(jobs.folder) / "merge.sbatch").string()},
                            jobs.folder);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("the array was submitted as job " + jobs.array_job + ", but its merge was not: " + e.what() +
                             "; submit it with sbatch --dependency=afterok:" + jobs.array_job + " " + jobs.folder +
                             "/merge.sbatch, or cancel the array with scancel " + jobs.array_job);
  }
  return jobs;
}

}  // namespace hexbench::sim
