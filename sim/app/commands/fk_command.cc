// hexbench fk: the pose six leg lengths give, by Newton-Raphson from home, and whether it is
// within the hexapod's limits.
//
// Tests: tests/sim/app/cli_test.cc (hexbench fk, run as a process).
#include <iostream>

#include "common/units.h"
#include "kinematics/forward_kinematics.h"
#include "kinematics/limits.h"
#include "sim/app/commands/command.h"
#include "sim/app/exit_codes.h"
#include "sim/config/hexapod_reader.h"
#include "sim/kinds/kinematics_report.h"

namespace hexbench::sim::commands {
namespace {

using kinematics::kNumLegs;

class FkCommand : public Command {
 public:
  CLI::App* define(CLI::App& program) override {
    fk_ = program.add_subcommand("fk", "Forward kinematics: the pose for six leg lengths, by Newton-Raphson from home");
    addTableOptions(fk_, table_);
    auto* lengths = fk_->add_option("--lengths-mm", lengths_mm_, "six leg lengths L1..L6")
                        ->expected(kNumLegs)
                        ->delimiter(',')
                        ->check(kFinite);
    auto* delta = fk_->add_option("--delta-mm", delta_mm_, "six leg length changes from home")
                      ->expected(kNumLegs)
                      ->delimiter(',')
                      ->check(kFinite);
    auto* delta_um = fk_->add_option("--delta-um", delta_um_, "six leg length changes from home, in um")
                         ->expected(kNumLegs)
                         ->delimiter(',')
                         ->check(kFinite);
    lengths->excludes(delta);
    delta_um->excludes(delta);
    delta_um->excludes(lengths);
    fk_->add_option("--max-iterations", max_iterations_, "Newton iteration limit")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    return fk_;
  }

  void checkParsed() override {
    if (lengths_mm_.empty() && delta_mm_.empty() && delta_um_.empty())
      throw CLI::RequiredError("--lengths-mm, --delta-mm or --delta-um");
  }

  int run(const Invocation&) override {
    const HexapodConfig config = loadHexapodConfig(hexapodPath(table_.hexapod));
    const kinematics::HexapodGeometry geometry = config.geometry();
    kinematics::Vector6d lengths;
    for (int i = 0; i < kNumLegs; ++i) {
      const auto k = static_cast<std::size_t>(i);
      lengths[i] = !delta_um_.empty()    ? geometry.homeLength(i) + delta_um_[k] * units::kUm
                   : lengths_mm_.empty() ? geometry.homeLength(i) + delta_mm_[k] * units::kMm
                                         : lengths_mm_[k] * units::kMm;
    }
    kinematics::ForwardKinematicsOptions options;
    options.max_iterations = max_iterations_;
    const auto result = kinematics::solveForwardKinematics(geometry, lengths, options);
    if (!result.converged()) {
      std::cerr << "hexbench fk: the forward kinematics found no pose for these leg lengths: "
                << kinematics::toString(result.status) << " after " << result.iterations << " iterations: " << result.message
                << (result.iterations >= max_iterations_ ? " (more --max-iterations may find one)" : "") << "\n";
      // Out of iterations is a solve that did not converge (4): more may find the pose. A singular
      // or diverging iteration says that the lengths are no pose's (2).
      return result.status == kinematics::ForwardKinematicsStatus::kMaxIterations ? kExitFailedSolves : kExitBadInput;
    }
    if (!table_.csv())
      std::cout << "hexapod: " << config.source << "\n"
                << (config.pivot.isZero() ? "pose X_BP" : "pose X_BC of the pivot (geometry.pivot_mm)")
                << " (R = Rz(gamma)*Ry(beta)*Rx(alpha), fixed axes of B):\n";
    // The pose exists, but lengths beyond the stroke or bends past a hinge stop are not a command
    // the hexapod can take: the status says which, and the exit code is 2, as for ik.
    ResultTable table = forwardKinematicsTable(geometry, result);
    const kinematics::LimitReport limits = kinematics::checkLimits(geometry, result.pose());
    if (!limits.withinLimits()) table.status[0] = "limit: " + limits.violations[0].describe();
    print(table, table_);
    if (!limits.withinLimits()) {
      std::cerr << "hexbench fk: the leg lengths are outside the hexapod's limits:\n";
      for (const auto& v : limits.violations) std::cerr << "  " << v.describe() << "\n";
      return kExitBadInput;
    }
    return kExitOk;
  }

 private:
  CLI::App* fk_ = nullptr;
  TableOptions table_;
  std::vector<double> lengths_mm_, delta_mm_, delta_um_;
  int max_iterations_ = 30;
};

}  // namespace

std::unique_ptr<Command> makeFkCommand() { return std::make_unique<FkCommand>(); }

}  // namespace hexbench::sim::commands
