// The hexbench command line.
//
// Exit codes: sim/app/exit_codes.h.
#include <CLI/CLI.hpp>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>
#include <tuple>

#include "kinematics/forward_kinematics.h"
#include "kinematics/geometry.h"
#include "kinematics/limits.h"
#include "common/terminal.h"
#include "common/text.h"
#include "common/units.h"
#include "sim/config/hexapod_reader.h"
#include "sim/report/golden.h"
#include "sim/config/hexapod_config.h"
#include "sim/kinds/kinematics_report.h"
#include "sim/app/exit_codes.h"
#include "sim/app/result_folder.h"
#include "sim/app/runner.h"
#include "sim/app/shards.h"
#include "sim/kinds/scenario.h"
#include "sim/model/compensation.h"

#include <signal.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
namespace units = hexbench::units;
using hexbench::kinematics::kNumLegs;
using hexbench::kinematics::Pose;


#ifndef HEXBENCH_SOURCE_DIR
#define HEXBENCH_SOURCE_DIR "."
#endif

/// The hexapod file: the one given, else the default hexapod of the source tree this program was
/// built from. Never a file found through the working folder (whatever folder a user runs ik in,
/// a scenarios/hexapod.yaml there would silently change the answer).
std::string hexapodPath(const std::string& given) {
  if (!given.empty()) return given;
  const std::string installed = (fs::path(HEXBENCH_SOURCE_DIR) / "scenarios" / "hexapod.yaml").string();
  std::error_code error;
  if (!fs::is_regular_file(installed, error))
    throw hexbench::ConfigError({{"--hexapod", 0, 0, "--hexapod", "",
                                  "no hexapod was given, and the default one, " + installed +
                                      ", is not there: give the hexapod file with --hexapod FILE"}});
  return installed;
}

const CLI::Validator kWholeNumber(
    [](const std::string& text) {
      std::size_t end = 0;
      try {
        (void)std::stol(text, &end);
      } catch (const std::exception&) {
        end = 0;
      }
      if (end == 0 || end != text.size()) return "'" + text + "' is not a whole number";
      return std::string();
    },
    "INT");

const CLI::Validator kFinite(
    [](const std::string& text) {
      std::istringstream in(text);
      double value = 0.0;
      in >> value;
      if (!in || !in.eof() || !std::isfinite(value)) return "'" + text + "' is not a finite number";
      return std::string();
    },
    "FINITE");

// A pose offset beyond these is no command for any hexapod (and its kinematics overflow).
CLI::Validator withinMagnitude(double limit, const std::string& unit) {
  return CLI::Validator(
      [limit, unit](const std::string& text) {
        const double value = std::strtod(text.c_str(), nullptr);
        if (std::abs(value) <= limit) return std::string();
        return "'" + text + "' is beyond +-" + hexbench::formatNumber(limit) + " " + unit;
      },
      "");
}
// A value within [lower, upper], said in its unit.
CLI::Validator withinRange(double lower, double upper, const std::string& unit) {
  return CLI::Validator(
      [lower, upper, unit](const std::string& text) {
        const double value = std::strtod(text.c_str(), nullptr);
        if (value >= lower && value <= upper) return std::string();
        return "'" + text + "' " + unit + " is outside [" + hexbench::formatNumber(lower) + ", " +
               hexbench::formatNumber(upper) + "] " + unit;
      },
      "");
}
const CLI::Validator kTranslationRange = withinMagnitude(1e5, "mm (100 m)");
const CLI::Validator kRotationRange = withinMagnitude(180.0, "deg");

struct CommonOptions {
  std::string hexapod;
  std::string format = "table";
};

void addCommonOptions(CLI::App* command, CommonOptions& options) {
  command->add_option("--hexapod", options.hexapod,
                      "hexapod YAML file (default: the default hexapod of the source tree hexbench was built from, "
                      HEXBENCH_SOURCE_DIR "/scenarios/hexapod.yaml; never one in the current folder)")
      ->check(CLI::ExistingFile);
  command->add_option("--format", options.format, "output format")
      ->check(CLI::IsMember({"table", "csv"}))
      ->capture_default_str();
}

void print(const hexbench::sim::ResultTable& table, const CommonOptions& o) {
  std::cout << (o.format == "csv" ? hexbench::sim::toCsv(table) : hexbench::sim::toText(table));
}

struct IkOptions {
  CommonOptions common;
  double x_mm = 0, y_mm = 0, z_mm = 0, alpha_deg = 0, beta_deg = 0, gamma_deg = 0;
  // The same offsets in the units a user of a micrometre-class hexapod types (exclusive per axis).
  double x_um = 0, y_um = 0, z_um = 0, alpha_arcsec = 0, beta_arcsec = 0, gamma_arcsec = 0;
  std::string length_unit = "mm";  // of the leg length column: mm or um
  bool motor = false;              // add the motor angle and encoder counts of each leg
  // Compensated for the compliant structure's deflection (sim/model/compensation.h).
  bool compensate = false;
  double elevation_deg = 90.0;
  std::string payload = "on";
  double temperature_K = 0.0;
};

// The compensated command beside the rigid one, per leg: the active length the motor produces
// (−pitch × screw angle, eqs. 6 and 13), the motor angle and the encoder counts; then the pose
// the compensated command reaches, against the desired one.
int printCompensation(const hexbench::sim::HexapodConfig& config, const Pose& pose, const IkOptions& o) {
  using hexbench::sim::Cell;
  hexbench::sim::ModelOptions options;
  options.elevation = o.elevation_deg * units::kDeg;
  options.payload = o.payload == "on";
  const hexbench::sim::CompliantModel model(config, options);
  hexbench::sim::ModelWorkspace workspace(model);
  hexbench::sim::CompensationOptions compensation;
  compensation.temperature_offset = o.temperature_K;
  const hexbench::sim::CompensatedCommand c = hexbench::sim::compensate(workspace, pose, compensation);
  if (!c.converged) {
    std::cerr << "hexbench ik: the compensated command did not converge: " << c.message
              << "\n  no compensated command is given; the rigid one above is uncompensated\n";
    return hexbench::sim::kExitFailedSolves;
  }
  if (!c.limit_violations.empty()) {
    std::cerr << "hexbench ik: the compensated command is outside the hexapod's limits:\n";
    for (const std::string& v : c.limit_violations) std::cerr << "  " << v << "\n";
    return hexbench::sim::kExitBadInput;
  }
  // What the rigid command reaches, from where the rigid kinematics put it for its own angles.
  const hexbench::kinematics::Vector6d thermal = hexbench::sim::thermalScrewAngles(model, o.temperature_K);
  const hexbench::sim::StaticSolution rigid_solution = workspace.solve(
      c.rigid_motor_angles + thermal, hexbench::sim::rigidPoseOf(model, c.rigid_motor_angles + thermal, pose));
  const hexbench::kinematics::Vector6d rigid_error =
      rigid_solution.converged() ? hexbench::kinematics::poseError(rigid_solution.pose, pose)
                                 : hexbench::kinematics::Vector6d::Constant(std::numeric_limits<double>::quiet_NaN());
  const bool csv = o.common.format == "csv";
  hexbench::sim::ResultTable t;
  t.name = "compensated";
  t.columns = {{"leg", 0},
               {"rigid_active_um", 4},
               {"compensated_active_um", 4},
               {"correction_um", 4},
               {"rigid_motor_deg", 4},
               {"compensated_motor_deg", 4},
               {"rigid_counts", 0},
               {"compensated_counts", 0}};
  // As CSV, one table a program can load: the conditions and the poses reached on every row.
  if (csv) {
    for (const char* name : {"elevation_deg", "payload", "temperature_K"}) t.columns.push_back({name, 3});
    for (const char* which : {"rigid", "compensated"})
      for (int k = 0; k < 6; ++k)
        t.columns.push_back({std::string(which) + "_error_" + hexbench::kinematics::kPoseAxisNames[std::size_t(k)] +
                                 (k < 3 ? "_um" : "_arcsec"),
                             6});
  }
  const auto plain = [](double v) { return Cell::of(v + 0.0); };  // no "-0"
  for (int i = 0; i < hexbench::kinematics::kNumLegs; ++i) {
    const hexbench::sim::DriveTrainParameters& drive = config.legDrive(i);
    const double pitch = hexbench::kinematics::signedPitch(model.geometry().actuator(i));
    const double rigid = c.rigid_motor_angles[i], compensated = c.motor_angles[i];  // screw angles
    const auto counts = [&](double screw) {
      if (drive.encoder_counts_per_rev <= 0) return Cell::of(std::numeric_limits<double>::quiet_NaN());
      return Cell::of(std::round(screw * drive.harmonic_ratio / (2.0 * units::kPi) * drive.encoder_counts_per_rev) + 0.0);
    };
    std::vector<Cell> cells{Cell::of(i + 1), plain(-pitch * rigid / units::kUm), plain(-pitch * compensated / units::kUm),
                            plain(-pitch * (compensated - rigid) / units::kUm), plain(rigid * drive.harmonic_ratio / units::kDeg),
                            plain(compensated * drive.harmonic_ratio / units::kDeg), counts(rigid), counts(compensated)};
    if (csv) {
      cells.push_back(Cell::of(o.elevation_deg));
      cells.push_back(Cell::of(o.payload));
      cells.push_back(Cell::of(o.temperature_K));
      for (const hexbench::kinematics::Vector6d* e : {&rigid_error, &c.residual})
        for (int k = 0; k < 6; ++k) cells.push_back(Cell::of((*e)[k] / (k < 3 ? units::kUm : units::kArcsec)));
    }
    t.addRow(std::move(cells));
  }
  if (!csv)
    std::cout << "\ncompensated for the compliant model at elevation " << o.elevation_deg << " deg, payload " << o.payload
              << (o.temperature_K != 0.0 ? ", legs " + hexbench::formatNumber(o.temperature_K) + " K above reference" : "")
              << " (" << c.iterations << " Newton steps on the screw angles):\n";
  print(t, o.common);
  if (!csv) {
    const auto line = [](const char* what, const hexbench::kinematics::Vector6d& e) {
      std::cout << what << ": x " << e[0] / units::kUm << " um, y " << e[1] / units::kUm << " um, z " << e[2] / units::kUm
                << " um, rx " << e[3] / units::kArcsec << " arcsec, ry " << e[4] / units::kArcsec << " arcsec, rz "
                << e[5] / units::kArcsec << " arcsec\n";
    };
    line("reached minus desired, rigid command      ", rigid_error);
    line("reached minus desired, compensated command", c.residual);
    std::cout << "(the residual's tolerance: 1 nm and 0.001 arcsec; rotations as the rotation vector in B)\n";
  }
  return 0;
}

// The leg table with the lengths in um instead of mm, and with each leg's motor angle and
// encoder counts from the drive parameters (motor = screw × harmonic ratio; the screw turns by
// −active length / signed pitch, eqs. 6 and 13).
void adaptLegTable(hexbench::sim::ResultTable& table, const hexbench::sim::HexapodConfig& config,
                   const hexbench::kinematics::HexapodGeometry& geometry, const IkOptions& o) {
  if (o.length_unit == "um") {
    for (auto& c : table.columns)
      if (c.name == "length_mm") {
        c.name = "length_um";
        c.digits = 3;
      }
    for (auto& row : table.rows) row[2].number *= 1000.0;
  }
  if (!o.motor) return;
  bool counted = false;  // a column of encoder counts when some leg's encoder has counts
  for (int i = 0; i < hexbench::kinematics::kNumLegs; ++i) counted = counted || config.legDrive(i).encoder_counts_per_rev > 0;
  table.columns.push_back({"motor_angle_deg", 4});
  if (counted) table.columns.push_back({"encoder_counts", 0});
  for (auto& row : table.rows) {
    const int leg = int(row[1].number) - 1;  // the leg column, 1..6
    const hexbench::sim::DriveTrainParameters& drive = config.legDrive(leg);
    const double pitch = hexbench::kinematics::signedPitch(geometry.actuator(leg));
    const double active = row[4].number * units::kUm;  // active_length_um
    const double motor = -active / pitch * drive.harmonic_ratio;
    row.push_back(hexbench::sim::Cell::of(motor / units::kDeg));
    if (counted)
      row.push_back(drive.encoder_counts_per_rev > 0
                        ? hexbench::sim::Cell::of(std::round(motor / (2.0 * units::kPi) * drive.encoder_counts_per_rev))
                        : hexbench::sim::Cell::of(std::numeric_limits<double>::quiet_NaN()));  // no encoder
  }
}

int runIk(const IkOptions& o) {
  const hexbench::sim::HexapodConfig config = hexbench::sim::loadHexapodConfig(hexapodPath(o.common.hexapod));
  const hexbench::kinematics::HexapodGeometry geometry = config.geometry();
  Pose pose = geometry.homePose();
  pose[0] += o.x_mm * units::kMm + o.x_um * units::kUm;
  pose[1] += o.y_mm * units::kMm + o.y_um * units::kUm;
  pose[2] += o.z_mm * units::kMm + o.z_um * units::kUm;
  pose[3] += o.alpha_deg * units::kDeg + o.alpha_arcsec * units::kArcsec;
  pose[4] += o.beta_deg * units::kDeg + o.beta_arcsec * units::kArcsec;
  pose[5] += o.gamma_deg * units::kDeg + o.gamma_arcsec * units::kArcsec;
  const hexbench::kinematics::LimitReport limits = hexbench::kinematics::checkLimits(geometry, pose);
  if (o.common.format == "table") {
    std::cout << "hexapod: " << config.source << "\n"
              << (config.pivot.isZero() ? "" : "poses are of the pivot C (geometry.pivot_mm), not P's origin\n")
              << "pose from home: x " << (pose[0] - geometry.homePose()[0]) / units::kMm << " mm, y "
              << (pose[1] - geometry.homePose()[1]) / units::kMm << " mm, z " << (pose[2] - geometry.homePose()[2]) / units::kMm
              << " mm, alpha " << (pose[3] - geometry.homePose()[3]) / units::kDeg << " deg, beta "
              << (pose[4] - geometry.homePose()[4]) / units::kDeg << " deg, gamma "
              << (pose[5] - geometry.homePose()[5]) / units::kDeg << " deg (R = Rz(gamma)*Ry(beta)*Rx(alpha), fixed axes of B)\n";
  }
  hexbench::sim::ResultTable table = hexbench::sim::inverseKinematicsTable(geometry, "");
  hexbench::sim::appendInverseKinematicsRows(table, geometry, pose, "command");
  adaptLegTable(table, config, geometry, o);
  // As CSV with --compensate only the compensated table is printed (it holds the rigid values
  // too), so that the output is one table.
  if (!(o.compensate && o.common.format == "csv")) print(table, o.common);
  if (o.common.format == "table") {
    std::cout << "delta = L - L0; active = what the motor must produce (dL1); passive = spiral (dL2, eq. 13); "
                 "twist = screw relative to nut (eq. 12)\n";
    for (int i = 0; i < hexbench::kinematics::kNumLegs; ++i) {
      if (geometry.legsAlike() && i > 0) break;
      const auto& act = geometry.actuator(i);
      std::cout << (geometry.legsAlike() ? "limits" : "leg " + std::to_string(i + 1) + " limits") << ": stroke ["
                << act.stroke_min / units::kMm << ", " << act.stroke_max / units::kMm << "] mm, hinge stop +-"
                << act.hinge_angle_limit / units::kDeg << " deg (base), +-" << act.platformHingeAngleLimit() / units::kDeg
                << " deg (platform) per bending axis\n";
    }
  }
  if (!limits.withinLimits()) {
    std::cerr << "hexbench ik: the pose is outside the hexapod's limits:\n";
    for (const auto& v : limits.violations) std::cerr << "  " << v.describe() << "\n";
    return hexbench::sim::kExitBadInput;
  }
  if (o.compensate) return printCompensation(config, pose, o);
  return 0;
}

struct FkOptions {
  CommonOptions common;
  std::vector<double> lengths_mm;
  std::vector<double> delta_mm;
  std::vector<double> delta_um;
  int max_iterations = 30;
};

int runFk(const FkOptions& o) {
  const hexbench::sim::HexapodConfig config = hexbench::sim::loadHexapodConfig(hexapodPath(o.common.hexapod));
  const hexbench::kinematics::HexapodGeometry geometry = config.geometry();
  hexbench::kinematics::Vector6d lengths;
  for (int i = 0; i < kNumLegs; ++i) {
    const auto k = static_cast<std::size_t>(i);
    lengths[i] = !o.delta_um.empty()   ? geometry.homeLength(i) + o.delta_um[k] * units::kUm
                 : o.lengths_mm.empty() ? geometry.homeLength(i) + o.delta_mm[k] * units::kMm
                                      : o.lengths_mm[k] * units::kMm;
  }
  hexbench::kinematics::ForwardKinematicsOptions options;
  options.max_iterations = o.max_iterations;
  const auto result = hexbench::kinematics::solveForwardKinematics(geometry, lengths, options);
  if (!result.converged()) {
    std::cerr << "hexbench fk: the forward kinematics found no pose for these leg lengths: "
              << hexbench::kinematics::toString(result.status) << " after " << result.iterations
              << " iterations: " << result.message
              << (result.iterations >= o.max_iterations ? " (more --max-iterations may find one)" : "") << "\n";
    // Out of iterations is a solve that did not converge (4): more may find the pose. A singular
    // or diverging iteration says that the lengths are no pose's (2).
    return result.status == hexbench::kinematics::ForwardKinematicsStatus::kMaxIterations ? hexbench::sim::kExitFailedSolves
                                                                                          : hexbench::sim::kExitBadInput;
  }
  if (o.common.format == "table")
    std::cout << "hexapod: " << config.source << "\n"
              << (config.pivot.isZero() ? "pose X_BP" : "pose X_BC of the pivot (geometry.pivot_mm)")
              << " (R = Rz(gamma)*Ry(beta)*Rx(alpha), fixed axes of B):\n";
  // The pose exists, but lengths beyond the stroke or bends past a hinge stop are not a command
  // the hexapod can take: the status says which, and the exit code is 2, as for ik.
  hexbench::sim::ResultTable table = hexbench::sim::forwardKinematicsTable(geometry, result);
  const hexbench::kinematics::LimitReport limits = hexbench::kinematics::checkLimits(geometry, result.pose());
  if (!limits.withinLimits()) table.status[0] = "limit: " + limits.violations[0].describe();
  print(table, o.common);
  if (!limits.withinLimits()) {
    std::cerr << "hexbench fk: the leg lengths are outside the hexapod's limits:\n";
    for (const auto& v : limits.violations) std::cerr << "  " << v.describe() << "\n";
    return hexbench::sim::kExitBadInput;
  }
  return hexbench::sim::kExitOk;
}

struct RunCommandOptions {
  std::vector<std::string> paths;
  std::string hexapod;
  bool out_given = false;
  bool golden_given = false;
  std::string out = "results";
  int jobs = 1;
  bool update_golden = false;
  bool quiet = false;
  std::string golden = "results/golden";
  std::string shard;  // "K/N"
  bool shard_given = false;
  std::vector<std::string> command_line;
};

// --shard K/N: 1 <= K <= N. Throws ConfigError naming the value.
std::pair<int, int> parseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  const auto whole = [](const std::string& part) {
    if (part.empty() || part.size() > 6 || part.find_first_not_of("0123456789") != std::string::npos) return -1;
    return std::stoi(part);
  };
  const int k = slash == std::string::npos ? -1 : whole(text.substr(0, slash));
  const int n = slash == std::string::npos ? -1 : whole(text.substr(slash + 1));
  if (k < 1 || n < 1)
    throw hexbench::ConfigError({{"--shard", 0, 0, "--shard", text,
                                  "give the shard as K/N, whole numbers of at most six digits, e.g. 2/4 (shard 2 of 4)"}});
  if (k > n)
    throw hexbench::ConfigError({{"--shard", 0, 0, "--shard", text,
                                  "shard " + std::to_string(k) + " is out of range: there are shards 1 to " + std::to_string(n)}});
  return {k, n};
}

// SIGINT, SIGTERM and SIGHUP (the terminal closed): no new scenario starts, no folder is
// replaced, staging is removed, and a run waiting for the output folder's lock stops waiting. The
// handlers are installed without SA_RESTART, so that a blocking wait returns EINTR.
void installStopHandlers() {
  struct sigaction stop {};
  stop.sa_handler = [](int signal_number) { hexbench::sim::requestStop(signal_number); };
  sigemptyset(&stop.sa_mask);
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) sigaction(s, &stop, nullptr);
  // A file-size limit (ulimit -f) makes a write fail with EFBIG, reported like a full disk,
  // instead of killing the run between two files.
  signal(SIGXFSZ, SIG_IGN);
}

std::string signalName(int signal_number) {
  switch (signal_number) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP (the terminal closed)";
    default: return "signal " + std::to_string(signal_number);
  }
}

// One line per scenario (with `quiet`, only those that are not ok), then the count.
int reportOutcomes(const std::vector<hexbench::sim::ScenarioOutcome>& outcomes, bool ran, bool quiet = false) {
  int failed_user = 0, failed_internal = 0, partial = 0, stopped = 0;
  for (const auto& o : outcomes) {
    if (o.ok) {
      char seconds[32];
      std::snprintf(seconds, sizeof seconds, "%.2f s", o.seconds);
      // A scenario some of whose solves did not converge ran, but is not ok.
      partial += o.failed_solves > 0 ? 1 : 0;
      if (quiet && o.failed_solves == 0 && o.warnings.empty()) continue;
      std::cout << (o.failed_solves > 0 ? "PARTIAL " : "ok      ") << hexbench::terminalEscaped(o.name)
                << (ran ? " (" + std::string(seconds) + "): " : ": ") << o.summary << "\n";
      for (const std::string& change : o.golden_changes) std::cout << "        golden " << change << "\n";
      for (const std::string& warning : o.warnings) std::cout << "        warning: " << warning << "\n";
    } else if (o.interrupted) {
      ++stopped;
      std::cout << "stopped " << hexbench::terminalEscaped(o.name) << ": " << o.summary << "\n";
    } else {
      (o.user_error ? failed_user : failed_internal)++;
      std::cout << "FAILED  " << hexbench::terminalEscaped(o.name) << "\n";
      std::cerr << o.summary << "\n";
    }
  }
  std::cout << outcomes.size() - static_cast<std::size_t>(failed_user + failed_internal + stopped) << " of " << outcomes.size()
            << " scenarios " << (ran ? "ran" : "are valid");
  if (partial > 0) std::cout << ", " << partial << " of them with solves that did not converge";
  std::cout << "\n";
  if (failed_internal > 0) return hexbench::sim::kExitInternal;
  if (failed_user > 0) return hexbench::sim::kExitBadInput;
  return partial > 0 ? hexbench::sim::kExitFailedSolves : hexbench::sim::kExitOk;
}

int runScenariosCommand(const RunCommandOptions& o) {
  hexbench::sim::RunOptions options;
  options.out_dir = o.out;
  options.jobs = o.jobs;
  // The progress line only on a terminal, and not with --quiet.
  options.progress = isatty(2) != 0 && !o.quiet;
  options.update_golden = o.update_golden;
  options.golden_dir = o.golden;
  options.command_line = o.command_line;
  if (o.shard_given) {
    std::tie(options.shard, options.shards) = parseShard(o.shard);
    if (o.paths.size() != 1)
      throw hexbench::ConfigError({{"--shard", 0, 0, "--shard", o.shard, "a shard is of one scenario: name one scenario file"}});
    if (o.update_golden)
      throw hexbench::ConfigError({{"--shard", 0, 0, "--update-golden", "",
                                    "a shard is not a result: update the golden references from a whole run or a merge"}});
  }
  if (!o.hexapod.empty()) {
    (void)hexbench::sim::loadHexapodConfig(o.hexapod);  // a bad file is said once, before any scenario
    options.hexapod = o.hexapod;
    // A suite on another hexapod goes to a folder of its own unless told otherwise, and never
    // makes its tables the default suite's references unless a golden folder is named.
    if (!o.out_given) options.out_dir = "results-" + fs::path(o.hexapod).stem().string();
    if (o.update_golden && !o.golden_given)
      throw hexbench::ConfigError({{o.hexapod, 0, 0, "--update-golden", "",
                                    "with --hexapod the references would replace the default suite's in " + o.golden +
                                        "; name a folder for this hexapod's references with --golden DIR"}});
  }
  const auto files = hexbench::sim::expandScenarioPaths(o.paths);
  installStopHandlers();
  const int code = reportOutcomes(hexbench::sim::runScenarios(files, options), true, o.quiet);
  if (const int signal_number = hexbench::sim::stopSignal(); signal_number != 0) {
    std::cerr << "hexbench: stopped by " << signalName(signal_number) << "; results of unfinished scenarios not written\n";
    return 128 + signal_number;
  }
  return code;
}

// Each scenario as `run` would read it, and the result folders it would write in `out`.
int checkScenariosCommand(const std::vector<std::string>& paths, const std::string& out) {
  hexbench::sim::checkOutputFolderPlace(out);
  const std::vector<std::string> files = hexbench::sim::expandScenarioPaths(paths);
  std::vector<std::string> names;
  for (const std::string& file : files) names.push_back(hexbench::sim::scenarioNameOf(file));
  std::vector<hexbench::ConfigProblem> name_problems;
  try {
    hexbench::sim::checkScenarioNames(names, files);
  } catch (const hexbench::ConfigError& e) {
    name_problems = e.problems();
  }
  try {
    hexbench::sim::checkResultNames(out, names, files);
  } catch (const hexbench::ConfigError& e) {
    name_problems.insert(name_problems.end(), e.problems().begin(), e.problems().end());
  }
  std::vector<hexbench::sim::ScenarioOutcome> outcomes;
  for (std::size_t i = 0; i < files.size(); ++i) {
    hexbench::sim::ScenarioOutcome o;
    o.file = files[i];
    o.name = names[i];
    std::vector<hexbench::ConfigProblem> problems;
    for (const hexbench::ConfigProblem& p : name_problems)
      if (p.file == files[i]) problems.push_back(p);
    try {
      const hexbench::sim::Scenario scenario = hexbench::sim::loadScenario(files[i]);
      if (!problems.empty()) throw hexbench::ConfigError(problems);
      o.ok = true;
      o.summary = scenario.kind->name() + " scenario, valid";
    } catch (const hexbench::ConfigError& e) {
      o.user_error = true;
      o.summary = e.what();
    } catch (const std::exception& e) {  // a bug: said, and the other files are still checked
      o.summary = files[i] + ": internal error: " + e.what();
    }
    outcomes.push_back(std::move(o));
  }
  return reportOutcomes(outcomes, false);
}

int compareCommand(const std::string& results, const std::string& golden, bool present_only, bool cells) {
  std::vector<std::string> notes;
  std::vector<hexbench::sim::TableComparison> summary;
  const std::vector<std::string> differences =
      hexbench::sim::compareWithGolden(results, golden, &notes, &summary, present_only);
  for (const std::string& n : notes) std::cout << n << "\n";
  std::cout << hexbench::sim::comparisonSummary(summary);
  // Each cell beyond tolerance with --cells; otherwise the per-table summary says where they
  // are, and only what is not a cell (a missing table, one without a reference) is listed.
  const auto isCell = [&](const std::string& d) {  // "<table> row <r> column <c>: ..." of a compared table
    for (const hexbench::sim::TableComparison& t : summary)
      if (t.problem.empty() && d.rfind(t.table + " row ", 0) == 0) return true;
    return false;
  };
  for (const std::string& d : differences)
    if (cells || !isCell(d)) std::cout << hexbench::terminalEscaped(d, false, false) << "\n";  // one line each, whatever a name holds
  if (differences.empty()) {
    std::cout << "no differences beyond tolerance between " << results << " and " << golden << "\n";
    return 0;
  }
  std::cout << differences.size() << " differences from the reference tables (beyond tolerance, missing or without a reference)\n";
  return hexbench::sim::kExitDifferences;
}

// Output that could not be written (a full disk, a closed descriptor) is a failure: the exit
// code must not say success when the answer was lost.
// A reader that closed the pipe (`| head`) wanted no more: the run ends quietly, with the code of
// a process SIGPIPE ends (SIGPIPE itself is ignored, so that whoever started hexbench with it
// ignored or not sees the same).
int checkedOutput(int code) {
  errno = 0;
  std::cout.flush();
  const bool failed = !std::cout.good() || std::fflush(stdout) != 0 || std::ferror(stdout) != 0;
  if (!failed) return code;
  const int error = errno;
  if (error == EPIPE) return 128 + SIGPIPE;
  std::cerr << "hexbench: cannot write the output" << (error != 0 ? std::string(": ") + std::strerror(error) : "") << "\n";
  return code == hexbench::sim::kExitOk ? hexbench::sim::kExitInternal : code;
}

}  // namespace

int main(int argc, char** argv) {
  // Every byte for the terminal passes the escaping filter (common/terminal.h); a closed pipe is
  // an EPIPE error (checkedOutput), not a signal.
  hexbench::filterTerminalOutput();
  signal(SIGPIPE, SIG_IGN);
  const std::vector<std::string> command_line(argv, argv + argc);
  CLI::App app{"hexbench: simulation testbench for the flexure-jointed M2 hexapod"};
  app.require_subcommand(1);
  app.footer(hexbench::sim::kExitCodeHelp);

  IkOptions ik_options;
  CLI::App* ik = app.add_subcommand(
      "ik", "Rigid inverse kinematics with the passive-spiral correction (eqs. 3-13) for one pose "
            "given as a displacement from home");
  addCommonOptions(ik, ik_options.common);
  ik->add_option("--x-mm", ik_options.x_mm, "translation along x of B")->check(kFinite)->check(kTranslationRange);
  ik->add_option("--y-mm", ik_options.y_mm, "translation along y of B")->check(kFinite)->check(kTranslationRange);
  ik->add_option("--z-mm", ik_options.z_mm, "translation along z of B (toward the mirror)")->check(kFinite)->check(kTranslationRange);
  ik->add_option("--alpha-deg", ik_options.alpha_deg, "rotation about the fixed x axis")->check(kFinite)->check(kRotationRange);
  ik->add_option("--beta-deg", ik_options.beta_deg, "rotation about the fixed y axis")->check(kFinite)->check(kRotationRange);
  ik->add_option("--gamma-deg", ik_options.gamma_deg, "rotation about the fixed z axis")->check(kFinite)->check(kRotationRange);
  // The same in um and arcsec, one unit per axis.
  const std::array<std::pair<const char*, double*>, 6> fine = {{{"x", &ik_options.x_um},
                                                                {"y", &ik_options.y_um},
                                                                {"z", &ik_options.z_um},
                                                                {"alpha", &ik_options.alpha_arcsec},
                                                                {"beta", &ik_options.beta_arcsec},
                                                                {"gamma", &ik_options.gamma_arcsec}}};
  for (std::size_t k = 0; k < fine.size(); ++k) {
    const bool translation = k < 3;
    const std::string coarse_name = std::string("--") + fine[k].first + (translation ? "-mm" : "-deg");
    CLI::Option* option = ik->add_option(std::string("--") + fine[k].first + (translation ? "-um" : "-arcsec"), *fine[k].second,
                                         std::string("as ") + coarse_name + ", in " + (translation ? "um" : "arcsec"))
                              ->check(kFinite)
                              ->check(translation ? withinMagnitude(1e8, "um (100 m)") : withinMagnitude(648000.0, "arcsec (180 deg)"));
    option->excludes(ik->get_option(coarse_name));
  }
  ik->add_option("--length-unit", ik_options.length_unit, "unit of the leg length column")
      ->check(CLI::IsMember({"mm", "um"}))
      ->capture_default_str();
  ik->add_flag("--motor", ik_options.motor,
               "add each leg's motor angle (screw angle x harmonic ratio) and, with an encoder, its counts");
  CLI::Option* compensate = ik->add_flag(
      "--compensate", ik_options.compensate,
      "also the command compensated for the compliant structure's deflection: the screw angles whose static "
      "equilibrium is the pose");
  ik->add_option("--elevation-deg", ik_options.elevation_deg, "telescope elevation for --compensate (90 = zenith)")
      ->check(kFinite)
      ->check(withinRange(0.0, 90.0, "deg"))
      ->needs(compensate)
      ->capture_default_str();
  ik->add_option("--payload", ik_options.payload, "the payload on the platform for --compensate")
      ->check(CLI::IsMember({"on", "off"}))
      ->needs(compensate)
      ->capture_default_str();
  ik->add_option("--temperature-K", ik_options.temperature_K,
                 "leg temperature above its reference for --compensate (each leg's thermal expansion)")
      ->check(kFinite)
      ->check(withinRange(-100.0, 100.0, "K"))
      ->needs(compensate)
      ->capture_default_str();

  FkOptions fk_options;
  CLI::App* fk = app.add_subcommand(
      "fk", "Forward kinematics: the pose for six leg lengths, by Newton-Raphson from home");
  addCommonOptions(fk, fk_options.common);
  auto* lengths = fk->add_option("--lengths-mm", fk_options.lengths_mm, "six leg lengths L1..L6")
                      ->expected(kNumLegs)->delimiter(',')->check(kFinite);
  auto* delta = fk->add_option("--delta-mm", fk_options.delta_mm, "six leg length changes from home")
                    ->expected(kNumLegs)->delimiter(',')->check(kFinite);
  auto* delta_um = fk->add_option("--delta-um", fk_options.delta_um, "six leg length changes from home, in um")
                       ->expected(kNumLegs)->delimiter(',')->check(kFinite);
  lengths->excludes(delta);
  delta_um->excludes(delta);
  delta_um->excludes(lengths);
  fk->add_option("--max-iterations", fk_options.max_iterations, "Newton iteration limit")
      ->check(CLI::Range(1, 1000))->capture_default_str();

  RunCommandOptions run_options;
  CLI::App* run = app.add_subcommand("run", "Run scenarios and write their results (a folder means every scenario in it)");
  run->add_option("paths", run_options.paths, "scenario files or folders")->required();
  run->add_option("--out", run_options.out,
                  "results folder (with --hexapod FILE the default is results-<FILE's name>, never the default suite's)")
      ->capture_default_str();
  run->add_option("--hexapod", run_options.hexapod,
                  "run every scenario on this hexapod instead of its own (record.json says so)");
  run->add_option("--jobs", run_options.jobs, "scenarios run in parallel (1 to 256)")
      ->check(kWholeNumber)
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  run->add_flag("--update-golden", run_options.update_golden,
                "make this run's tables the new golden references (and say what changed)");
  run->add_option("--golden", run_options.golden, "golden reference folder")->capture_default_str();
  run->add_flag("--quiet", run_options.quiet,
                "no progress line, and no line for a scenario that ran cleanly (failures, warnings and the count stay)");

  run->add_option("--shard", run_options.shard,
                  "K/N: only shard K of N of a monte_carlo scenario's samples, into <out>/<scenario>.shard-K-of-N "
                  "(hexbench merge puts the shards together)");

  std::vector<std::string> merge_paths;
  std::string merge_out = "results";
  CLI::App* merge = app.add_subcommand(
      "merge", "Merge the shards of a monte_carlo scenario (run --shard K/N) into the results one unsharded run writes");
  merge->add_option("shards", merge_paths, "shard folders (<scenario>.shard-K-of-N), every one of the run")->required();
  merge->add_option("--out", merge_out, "results folder")->capture_default_str();

  hexbench::sim::SlurmOptions slurm_options;
  slurm_options.out = "results";
  CLI::App* slurm = app.add_subcommand(
      "slurm", "Write (and with --submit submit) a Slurm job array that runs a monte_carlo scenario in shards, and its merge");
  slurm->add_option("scenario", slurm_options.scenario, "the monte_carlo scenario file")->required();
  slurm->add_option("--shards", slurm_options.shards, "array tasks, one shard each (1 to 10000)")
      ->required()
      ->check(kWholeNumber)
      ->check(CLI::Range(1, 10000));
  slurm->add_option("--out", slurm_options.out,
                    "results folder: the scripts go to <out>/<scenario>.slurm, the shards to <out>/<scenario>.shards, the "
                    "merged result to <out>/<scenario>")
      ->capture_default_str();
  slurm->add_option("--partition", slurm_options.partition, "Slurm partition (default: the cluster's default)");
  slurm->add_option("--time", slurm_options.time, "time limit per task, in Slurm's format (e.g. 00:30:00)");
  slurm->add_option("--cpus-per-task", slurm_options.cpus_per_task, "CPUs per array task, used as --jobs (1 to 256)")
      ->check(kWholeNumber)
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  slurm->add_flag("--submit", slurm_options.submit, "submit the array and the merge (afterok) with sbatch");

  std::vector<std::string> check_paths;
  std::string check_out = "results";
  CLI::App* check = app.add_subcommand("check", "Validate scenario files without running them");
  check->add_option("paths", check_paths, "scenario files or folders")->required();
  check->add_option("--out", check_out, "the results folder a run would write: its result folders' names are checked")
      ->capture_default_str();

  CLI::App* list = app.add_subcommand("list", "List the scenario kinds");

  std::string compare_results, compare_golden;
  CLI::App* compare = app.add_subcommand(
      "compare", "Compare result tables with golden references, column by column, within their declared tolerances");
  compare->add_option("results", compare_results, "results folder")->required();
  compare->add_option("golden", compare_golden, "golden reference folder")->required();
  bool compare_present = false, compare_cells = false;
  compare->add_flag("--present", compare_present,
                    "compare only the scenarios that have a folder in the results folder (a run of a few scenarios)");
  compare->add_flag("--cells", compare_cells, "list every cell beyond tolerance, not only the per-table summary");

  try {
    const std::vector<CLI::App*> commands_list = app.get_subcommands([](CLI::App*) { return true; });
    bool known = argc < 2 || argv[1][0] == '-';
    std::string commands;
    for (const CLI::App* c : commands_list) {
      commands += (commands.empty() ? "" : ", ") + c->get_name();
      known = known || c->get_name() == argv[1];
    }
    if (!known) {
      throw CLI::ExtrasError(std::string("unknown command '") + argv[1] + "' (commands: " + commands + ")",
                             CLI::ExitCodes::ExtrasError);
    }
    // Before a command only --help is known; anything else would read as "no command".
    if (argc >= 2 && argv[1][0] == '-' && std::string(argv[1]) != "--help" && std::string(argv[1]) != "-h") {
      throw CLI::ExtrasError(std::string("unknown option '") + argv[1] + "' (options follow a command: " + commands + ")",
                             CLI::ExitCodes::ExtrasError);
    }
    app.parse(argc, argv);
    run_options.out_given = run->count("--out") > 0;
    run_options.golden_given = run->count("--golden") > 0;
    run_options.shard_given = run->count("--shard") > 0;
    slurm_options.partition_given = slurm->count("--partition") > 0;
    slurm_options.time_given = slurm->count("--time") > 0;
    if (fk->parsed() && fk_options.lengths_mm.empty() && fk_options.delta_mm.empty() && fk_options.delta_um.empty())
      throw CLI::RequiredError("--lengths-mm, --delta-mm or --delta-um");
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return checkedOutput(app.exit(e));  // --help into a closed pipe: 141 too
    std::cerr << "hexbench: " << hexbench::terminalEscaped(e.what(), false, false) << "\nRun with --help for usage.\n";
    return hexbench::sim::kExitBadInput;
  }

  const int code = [&]() -> int {
  try {
    if (ik->parsed()) return runIk(ik_options);
    if (fk->parsed()) return runFk(fk_options);
    if (run->parsed()) {
      run_options.command_line = command_line;
      return runScenariosCommand(run_options);
    }
    if (merge->parsed() || slurm->parsed()) installStopHandlers();
    if (merge->parsed()) {
      hexbench::sim::RunOptions options;
      options.out_dir = merge_out;
      options.command_line = command_line;
      std::vector<hexbench::sim::ScenarioOutcome> outcomes;
      try {
        outcomes.push_back(hexbench::sim::mergeShards(merge_paths, options));
      } catch (const hexbench::ConfigError& e) {
        std::cerr << "hexbench merge: " << e.what() << "\n";
        return hexbench::sim::kExitBadInput;
      }
      const int merged = reportOutcomes(outcomes, true);
      if (const int signal_number = hexbench::sim::stopSignal(); signal_number != 0) {
        std::cerr << "hexbench: stopped by " << signalName(signal_number) << "; the merged result was not written\n";
        return 128 + signal_number;
      }
      return merged;
    }
    if (slurm->parsed()) {
      std::error_code error;
      slurm_options.hexbench = fs::read_symlink("/proc/self/exe", error).string();
      if (error) slurm_options.hexbench = fs::absolute(argv[0]).string();
      const hexbench::sim::SlurmJobs jobs = hexbench::sim::writeSlurmJobs(slurm_options);
      if (const int signal_number = hexbench::sim::stopSignal(); signal_number != 0) {
        std::cerr << "hexbench: stopped by " << signalName(signal_number) << " after the scripts in " << jobs.folder
                  << " were written" << (slurm_options.submit ? " (see squeue for what was submitted)" : "") << "\n";
        return 128 + signal_number;
      }
      std::cout << "wrote " << jobs.folder << "/array.sbatch (" << slurm_options.shards << " tasks) and " << jobs.folder
                << "/merge.sbatch\n";
      if (slurm_options.submit)
        std::cout << "submitted: array job " << jobs.array_job << ", merge job " << jobs.merge_job << " (afterok:" << jobs.array_job
                  << ")\n";
      else
        std::cout << "submit with: sbatch " << jobs.folder << "/array.sbatch, then sbatch --dependency=afterok:<its job id> "
                  << jobs.folder << "/merge.sbatch (or run hexbench slurm again with --submit)\n";
      return 0;
    }
    if (check->parsed()) return checkScenariosCommand(check_paths, check_out);
    if (compare->parsed()) return compareCommand(compare_results, compare_golden, compare_present, compare_cells);
    if (list->parsed()) {
      for (const hexbench::sim::ScenarioKind& kind : hexbench::sim::scenarioKinds())
        std::printf("%-18s %s\n", kind.name().c_str(), kind.summary().c_str());
      return 0;
    }
  } catch (const hexbench::sim::StoppedWaiting& e) {
    std::cerr << "hexbench: " << e.what() << ", by " << signalName(hexbench::sim::stopSignal()) << "; nothing was written\n";
    return 128 + hexbench::sim::stopSignal();
  } catch (const hexbench::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return hexbench::sim::kExitBadInput;
  } catch (const hexbench::kinematics::InvalidGeometry& e) {
    std::cerr << e.what() << "\n";
    return hexbench::sim::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "hexbench: internal error: " << e.what() << "\n";
    return hexbench::sim::kExitInternal;
  }
  return hexbench::sim::kExitOk;
  }();
  return checkedOutput(code);
}
