// hexbench slurm: the job array that runs a monte_carlo scenario in shards on a Slurm cluster,
// and its merge; with --submit, submitted.
//
// Tests: tests/sim/app/shards_test.cc and tests/slurm/slurm_test.sh (a real one-node cluster).
#include <filesystem>
#include <iostream>

#include "sim/app/commands/command.h"
#include "sim/app/exit_codes.h"
#include "sim/app/shards.h"

namespace hexbench::sim::commands {
namespace {

namespace fs = std::filesystem;

class SlurmCommand : public Command {
 public:
  CLI::App* define(CLI::App& program) override {
    o_.out = "results";
    slurm_ = program.add_subcommand(
        "slurm", "Write (and with --submit submit) a Slurm job array that runs a monte_carlo scenario in shards, and its merge");
    slurm_->add_option("scenario", o_.scenario, "the monte_carlo scenario file")->required();
    slurm_->add_option("--shards", o_.shards, "array tasks, one shard each (1 to 10000)")
        ->required()
        ->check(kWholeNumber)
        ->check(CLI::Range(1, 10000));
    slurm_->add_option("--out", o_.out,
                       "results folder: the scripts go to <out>/<scenario>.slurm, the shards to <out>/<scenario>.shards, "
                       "the merged result to <out>/<scenario>")
        ->capture_default_str();
    slurm_->add_option("--partition", o_.partition, "Slurm partition (default: the cluster's default)");
    slurm_->add_option("--time", o_.time, "time limit per task, in Slurm's format (e.g. 00:30:00)");
    slurm_->add_option("--cpus-per-task", o_.cpus_per_task, "CPUs per array task, used as --jobs (1 to 256)")
        ->check(kWholeNumber)
        ->check(CLI::Range(1, 256))
        ->capture_default_str();
    slurm_->add_flag("--submit", o_.submit, "submit the array and the merge (afterok) with sbatch");
    return slurm_;
  }

  void checkParsed() override {
    o_.partition_given = slurm_->count("--partition") > 0;
    o_.time_given = slurm_->count("--time") > 0;
  }

  int run(const Invocation& invocation) override {
    installStopHandlers();
    // The scripts run this very program, by its absolute path.
    std::error_code error;
    o_.hexbench = fs::read_symlink("/proc/self/exe", error).string();
    if (error) o_.hexbench = fs::absolute(invocation.program).string();
    const SlurmJobs jobs = writeSlurmJobs(o_);
    if (const int signal_number = stopSignal(); signal_number != 0) {
      std::cerr << "hexbench: stopped by " << signalName(signal_number) << " after the scripts in " << jobs.folder
                << " were written" << (o_.submit ? " (see squeue for what was submitted)" : "") << "\n";
      return 128 + signal_number;
    }
    std::cout << "wrote " << jobs.folder << "/array.sbatch (" << o_.shards << " tasks) and " << jobs.folder
              << "/merge.sbatch\n";
    if (o_.submit)
      std::cout << "submitted: array job " << jobs.array_job << ", merge job " << jobs.merge_job << " (afterok:" << jobs.array_job
                << ")\n";
    else
      std::cout << "submit with: sbatch " << jobs.folder << "/array.sbatch, then sbatch --dependency=afterok:<its job id> "
                << jobs.folder << "/merge.sbatch (or run hexbench slurm again with --submit)\n";
    return kExitOk;
  }

 private:
  CLI::App* slurm_ = nullptr;
  SlurmOptions o_;
};

}  // namespace

std::unique_ptr<Command> makeSlurmCommand() { return std::make_unique<SlurmCommand>(); }

}  // namespace hexbench::sim::commands
