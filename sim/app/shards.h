// Merging the shards of a sampled scenario (run --shard K/N) into the results one unsharded run
// writes, and writing the Slurm job array that computes them.
#pragma once

#include <string>
#include <vector>

#include "sim/app/runner.h"

namespace hexbench::sim {

/// Reads the shard folders (each with shard.json and record.json), checks that they are of one
/// scenario document, one hexbench build and one shard count, and that every shard is there once,
/// then writes <out>/<scenario>/ from their rows (the tables and plots one unsharded run
/// writes). Throws ConfigError naming the shard and the problem before writing anything.
ScenarioOutcome mergeShards(const std::vector<std::string>& folders, const RunOptions& options);

struct SlurmOptions {
  std::string scenario;  // the scenario file
  int shards = 0;
  std::string out;        // where the shards, the merged result and the scripts go
  std::string partition;  // the cluster's default when not given
  std::string time;       // per task, Slurm's format (e.g. 00:30:00); the partition's default when not given
  bool partition_given = false, time_given = false;
  int cpus_per_task = 1;
  bool submit = false;
  std::string hexbench;   // this program's absolute path
};

struct SlurmJobs {
  std::string folder;  // <out>/<scenario>.slurm: the two scripts
  std::string array_script, merge_script;
  std::string array_job, merge_job;  // job ids when submitted
};

/// Writes <out>/<scenario>.slurm/array.sbatch (one task per shard, shard K from
/// SLURM_ARRAY_TASK_ID) and merge.sbatch (hexbench merge of every shard), and with `submit` submits
/// both with sbatch (the merge with --dependency=afterok on the array), sbatch run without a shell.
/// Checks the scenario first (a sampled kind, no more shards than samples). Throws ConfigError for
/// bad input, std::runtime_error when sbatch fails.
SlurmJobs writeSlurmJobs(const SlurmOptions& options);

}  // namespace hexbench::sim
