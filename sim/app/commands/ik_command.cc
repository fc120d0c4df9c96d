// hexbench ik: the rigid inverse kinematics of one pose given as an offset from home, the legs'
// motor angles and encoder counts, and with --compensate the command corrected for the compliant
// structure's deflection.
//
// Tests: tests/sim/app/cli_test.cc (hexbench ik, run as a process).
#include <array>
#include <cmath>
#include <iostream>
#include <limits>

#include "common/text.h"
#include "common/units.h"
#include "kinematics/limits.h"
#include "sim/app/commands/command.h"
#include "sim/app/exit_codes.h"
#include "sim/config/hexapod_reader.h"
#include "sim/kinds/kinematics_report.h"
#include "sim/model/compensation.h"
#include "sim/rig/drive_train.h"

namespace hexbench::sim::commands {
namespace {

using kinematics::kNumLegs;
using kinematics::Pose;
using kinematics::Vector6d;

struct IkOptions {
  TableOptions table;
  // The offset from home in mm and deg, or per axis in um and arcsec (the units a user of a
  // micrometre-class hexapod types); the two are exclusive per axis.
  std::array<double, 6> coarse{};  // mm, deg
  std::array<double, 6> fine{};    // um, arcsec
  std::string length_unit = "mm";  // of the leg length column: mm or um
  bool motor = false;              // add the motor angle and encoder counts of each leg
  // Compensated for the compliant structure's deflection (sim/model/compensation.h).
  bool compensate = false;
  double elevation_deg = 90.0;
  std::string payload = "on";
  double temperature_K = 0.0;
};

const double kNaN = std::numeric_limits<double>::quiet_NaN();

Cell countsCell(const DriveTrain& drive, double screw_angle) {
  const std::optional<long> counts = drive.encoderCounts(screw_angle);
  return Cell::of(counts ? double(*counts) + 0.0 : kNaN);  // no encoder: an empty cell
}

// The compensated command beside the rigid one, per leg: the active length the motor produces,
// the motor angle and the encoder counts; then the pose the compensated command reaches,
// against the desired one.
int printCompensation(const HexapodConfig& config, const Pose& pose, const IkOptions& o) {
  ModelOptions options;
  options.elevation = o.elevation_deg * units::kDeg;
  options.payload = o.payload == "on";
  const CompliantModel model(config, options);
  ModelWorkspace workspace(model);
  CompensationOptions compensation;
  compensation.temperature_offset = o.temperature_K;
  const CompensatedCommand c = compensate(workspace, pose, compensation);
  if (!c.converged) {
    std::cerr << "hexbench ik: the compensated command did not converge: " << c.message
              << "\n  no compensated command is given; the rigid one above is uncompensated\n";
    return kExitFailedSolves;
  }
  if (!c.limit_violations.empty()) {
    std::cerr << "hexbench ik: the compensated command is outside the hexapod's limits:\n";
    for (const std::string& v : c.limit_violations) std::cerr << "  " << v << "\n";
    return kExitBadInput;
  }
  // What the rigid command reaches, from where the rigid kinematics put it for its own angles.
  const Vector6d thermal = thermalScrewAngles(model, o.temperature_K);
  const StaticSolution rigid_solution =
      workspace.solve(c.rigid_motor_angles + thermal, rigidPoseOf(model, c.rigid_motor_angles + thermal, pose));
  const Vector6d rigid_error =
      rigid_solution.converged() ? kinematics::poseError(rigid_solution.pose, pose) : Vector6d::Constant(kNaN);
  const bool csv = o.table.csv();
  ResultTable t;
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
        t.columns.push_back({std::string(which) + "_error_" + kinematics::kPoseAxisNames[std::size_t(k)] +
                                 std::string(units::poseAxisUnit(k).suffix),
                             6});
  }
  const auto plain = [](double v) { return Cell::of(v + 0.0); };  // no "-0"
  for (int i = 0; i < kNumLegs; ++i) {
    const DriveTrain drive = DriveTrain::ofLeg(config, model.geometry(), i);
    const double rigid = c.rigid_motor_angles[i], compensated = c.motor_angles[i];  // screw angles
    std::vector<Cell> cells{Cell::of(i + 1),
                            plain(drive.activeLength(rigid) / units::kUm),
                            plain(drive.activeLength(compensated) / units::kUm),
                            plain(drive.activeLength(compensated - rigid) / units::kUm),
                            plain(drive.motorAngle(rigid) / units::kDeg),
                            plain(drive.motorAngle(compensated) / units::kDeg),
                            countsCell(drive, rigid),
                            countsCell(drive, compensated)};
    if (csv) {
      cells.push_back(Cell::of(o.elevation_deg));
      cells.push_back(Cell::of(o.payload));
      cells.push_back(Cell::of(o.temperature_K));
      for (const Vector6d* e : {&rigid_error, &c.residual})
        for (int k = 0; k < 6; ++k) cells.push_back(Cell::of((*e)[k] / units::poseAxisUnit(k).to_si));
    }
    t.addRow(std::move(cells));
  }
  if (!csv)
    std::cout << "\ncompensated for the compliant model at elevation " << o.elevation_deg << " deg, payload " << o.payload
              << (o.temperature_K != 0.0 ? ", legs " + formatNumber(o.temperature_K) + " K above reference" : "")
              << " (" << c.iterations << " Newton steps on the screw angles):\n";
  print(t, o.table);
  if (!csv) {
    const auto line = [](const char* what, const Vector6d& e) {
      std::cout << what << ":";
      for (int k = 0; k < 6; ++k) {
        const units::UnitSuffix unit = units::poseAxisUnit(k);
        std::cout << (k > 0 ? ", " : " ") << (k < 3 ? "" : "r") << "xyzxyz"[k] << " " << e[k] / unit.to_si << " "
                  << unit.name();
      }
      std::cout << "\n";
    };
    line("reached minus desired, rigid command      ", rigid_error);
    line("reached minus desired, compensated command", c.residual);
    std::cout << "(the residual's tolerance: 1 nm and 0.001 arcsec; rotations as the rotation vector in B)\n";
  }
  return kExitOk;
}

// The leg table with the lengths in um instead of mm, and with each leg's motor angle and
// encoder counts from its drive train.
void adaptLegTable(ResultTable& table, const HexapodConfig& config, const kinematics::HexapodGeometry& geometry,
                   const IkOptions& o) {
  if (o.length_unit == "um") {
    const std::size_t length = table.columnIndex("length_mm");
    table.columns[length].name = "length_um";
    table.columns[length].digits = 3;
    for (auto& row : table.rows) row[length].number *= 1000.0;  // mm to um (exactly, as kMm / kUm is not)
  }
  if (!o.motor) return;
  bool counted = false;  // a column of encoder counts when some leg's encoder has counts
  for (int i = 0; i < kNumLegs; ++i) counted = counted || config.legDrive(i).encoder_counts_per_rev > 0;
  const std::size_t leg_column = table.columnIndex("leg"), active_column = table.columnIndex("active_length_um");
  table.columns.push_back({"motor_angle_deg", 4});
  if (counted) table.columns.push_back({"encoder_counts", 0});
  for (auto& row : table.rows) {
    const DriveTrain drive = DriveTrain::ofLeg(config, geometry, int(row[leg_column].number) - 1);  // legs 1..6
    const double screw = drive.screwAngle(row[active_column].number * units::kUm);
    row.push_back(Cell::of(drive.motorAngle(screw) / units::kDeg));
    if (counted) row.push_back(countsCell(drive, screw));
  }
}

class IkCommand : public Command {
 public:
  CLI::App* define(CLI::App& program) override {
    CLI::App* ik = program.add_subcommand(
        "ik", "Rigid inverse kinematics with the passive-spiral correction (eqs. 3-13) for one pose "
              "given as a displacement from home");
    addTableOptions(ik, o_.table);
    const CLI::Validator translation_range = withinMagnitude(1e5, "mm (100 m)");
    const CLI::Validator rotation_range = withinMagnitude(180.0, "deg");
    static constexpr std::array<const char*, 6> kHelp{"translation along x of B",
                                                      "translation along y of B",
                                                      "translation along z of B (toward the mirror)",
                                                      "rotation about the fixed x axis",
                                                      "rotation about the fixed y axis",
                                                      "rotation about the fixed z axis"};
    for (std::size_t k = 0; k < 6; ++k) {
      const bool translation = k < 3;
      const std::string axis = kinematics::kPoseAxisNames[k];
      const std::string coarse_name = "--" + axis + "-" + std::string(units::poseAxisInputUnit(int(k)).name());
      CLI::Option* coarse = ik->add_option(coarse_name, o_.coarse[k], kHelp[k])
                                ->check(kFinite)
                                ->check(translation ? translation_range : rotation_range);
      // The same in um and arcsec, one unit per axis.
      const std::string fine_unit(units::poseAxisUnit(int(k)).name());
      ik->add_option("--" + axis + "-" + fine_unit, o_.fine[k], "as " + coarse_name + ", in " + fine_unit)
          ->check(kFinite)
          ->check(translation ? withinMagnitude(1e8, "um (100 m)") : withinMagnitude(648000.0, "arcsec (180 deg)"))
          ->excludes(coarse);
    }
    ik->add_option("--length-unit", o_.length_unit, "unit of the leg length column")
        ->check(CLI::IsMember({"mm", "um"}))
        ->capture_default_str();
    ik->add_flag("--motor", o_.motor,
                 "add each leg's motor angle (screw angle x harmonic ratio) and, with an encoder, its counts");
    CLI::Option* compensate = ik->add_flag(
        "--compensate", o_.compensate,
        "also the command compensated for the compliant structure's deflection: the screw angles whose static "
        "equilibrium is the pose");
    ik->add_option("--elevation-deg", o_.elevation_deg, "telescope elevation for --compensate (90 = zenith)")
        ->check(kFinite)
        ->check(withinRange(0.0, 90.0, "deg"))
        ->needs(compensate)
        ->capture_default_str();
    ik->add_option("--payload", o_.payload, "the payload on the platform for --compensate")
        ->check(CLI::IsMember({"on", "off"}))
        ->needs(compensate)
        ->capture_default_str();
    ik->add_option("--temperature-K", o_.temperature_K,
                   "leg temperature above its reference for --compensate (each leg's thermal expansion)")
        ->check(kFinite)
        ->check(withinRange(-100.0, 100.0, "K"))
        ->needs(compensate)
        ->capture_default_str();
    return ik;
  }

  int run(const Invocation&) override {
    const HexapodConfig config = loadHexapodConfig(hexapodPath(o_.table.hexapod));
    const kinematics::HexapodGeometry geometry = config.geometry();
    const Pose home = geometry.homePose();
    Pose pose = home;
    for (int k = 0; k < 6; ++k) {
      const auto i = std::size_t(k);
      pose[k] += o_.coarse[i] * units::poseAxisInputUnit(k).to_si + o_.fine[i] * units::poseAxisUnit(k).to_si;
    }
    const kinematics::LimitReport limits = kinematics::checkLimits(geometry, pose);
    if (!o_.table.csv()) {
      std::cout << "hexapod: " << config.source << "\n"
                << (config.pivot.isZero() ? "" : "poses are of the pivot C (geometry.pivot_mm), not P's origin\n")
                << "pose from home:";
      for (int k = 0; k < 6; ++k)
        std::cout << (k > 0 ? ", " : " ") << kinematics::kPoseAxisNames[std::size_t(k)] << " "
                  << (pose[k] - home[k]) / units::poseAxisInputUnit(k).to_si << " " << units::poseAxisInputUnit(k).name();
      std::cout << " (R = Rz(gamma)*Ry(beta)*Rx(alpha), fixed axes of B)\n";
    }
    ResultTable table = inverseKinematicsTable(geometry, "");
    appendInverseKinematicsRows(table, geometry, pose, "command");
    adaptLegTable(table, config, geometry, o_);
    // As CSV with --compensate only the compensated table is printed (it holds the rigid values
    // too), so that the output is one table.
    if (!(o_.compensate && o_.table.csv())) print(table, o_.table);
    if (!o_.table.csv()) {
      std::cout << "delta = L - L0; active = what the motor must produce (dL1); passive = spiral (dL2, eq. 13); "
                   "twist = screw relative to nut (eq. 12)\n";
      for (int i = 0; i < kNumLegs; ++i) {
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
      return kExitBadInput;
    }
    if (o_.compensate) return printCompensation(config, pose, o_);
    return kExitOk;
  }

 private:
  IkOptions o_;
};

}  // namespace

std::unique_ptr<Command> makeIkCommand() { return std::make_unique<IkCommand>(); }

}  // namespace hexbench::sim::commands
