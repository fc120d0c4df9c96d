// The calibration kinds' inputs and the measurement file's writer (calibration_input.h).
//
// Tests: tests/sim/kinds/calibration_kinds_test.cc (every refusal, the file's round trip).
#include "sim/kinds/calibration_input.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "common/files.h"
#include "common/sha256.h"
#include "common/text.h"
#include "common/units.h"
#include "kinematics/forward_kinematics.h"
#include "kinematics/limits.h"
#include "sim/config/hexapod_variation.h"
#include "sim/kinds/key_distributions.h"
#include "sim/kinds/pose_input.h"

namespace hexbench::sim {
namespace {

using calibration::Measurement;
using calibration::MeasurementKind;

constexpr std::size_t kMaxMeasurements = 10000;

// What a column holds: a text, or a number of a kind of unit.
enum class Dimension { kText, kLength, kAngle, kForce, kStiffness, kFrequency, kTemperature };

const char* describe(Dimension d) {
  switch (d) {
    case Dimension::kText: return "no unit";
    case Dimension::kLength: return "a length unit (mm, um, nm, m)";
    case Dimension::kAngle: return "an angle unit (deg, rad, mrad, urad, arcsec)";
    case Dimension::kForce: return "N";
    case Dimension::kStiffness: return "a stiffness unit (N_per_um, N_per_m)";
    case Dimension::kFrequency: return "Hz";
    case Dimension::kTemperature: return "K";
  }
  return "";
}

Dimension dimensionOfSymbol(const std::string& symbol) {
  const std::string d = dimensionOf(symbol);
  if (d == "length") return Dimension::kLength;
  if (d == "angle") return Dimension::kAngle;
  if (symbol == "N") return Dimension::kForce;
  if (symbol == "N/µm" || symbol == "N/m") return Dimension::kStiffness;
  if (symbol == "Hz") return Dimension::kFrequency;
  if (symbol == "K") return Dimension::kTemperature;
  return Dimension::kText;
}

// The columns a measurement file may have, by their name without the unit; t<k>_ and
// command_leg<k> are matched apart.
const std::map<std::string, Dimension>& knownColumns() {
  static const std::map<std::string, Dimension> columns = [] {
    std::map<std::string, Dimension> c = {
        {"id", Dimension::kText},          {"type", Dimension::kText},
        {"payload", Dimension::kText},     {"mode", Dimension::kText},
        {"elevation", Dimension::kAngle},  {"temperature_offset", Dimension::kTemperature},
        {"dx", Dimension::kLength},        {"dy", Dimension::kLength},
        {"dz", Dimension::kLength},        {"stiffness", Dimension::kStiffness},
        {"frequency", Dimension::kFrequency}, {"sigma_position", Dimension::kLength},
        {"sigma_rotation", Dimension::kAngle}, {"sigma_stiffness", Dimension::kStiffness},
        {"sigma_frequency", Dimension::kFrequency}};
    for (int k = 0; k < 6; ++k) {
      const std::string axis = kinematics::kPoseAxisNames[std::size_t(k)];
      const Dimension d = k < 3 ? Dimension::kLength : Dimension::kAngle;
      c["command_" + axis] = d;
      c[axis] = d;
    }
    for (const char* axis : {"x", "y", "z"}) {
      c[std::string("force_") + axis] = Dimension::kForce;
      c[std::string("point_") + axis] = Dimension::kLength;
    }
    return c;
  }();
  return columns;
}

struct CsvColumn {
  std::string name;  // as written
  std::string field;  // without the unit: "command_x", "t2_y", "command_leg3"
  double to_si = 1.0;
  bool text = false;
};

// A column of the header, or why it is not one.
std::optional<CsvColumn> parseColumn(const std::string& name, std::size_t targets, std::string& problem) {
  CsvColumn c;
  c.name = name;
  const std::optional<units::UnitSuffix> unit = units::unitOfKey(name);
  const std::string base = unit ? name.substr(0, name.size() - unit->suffix.size()) : name;
  Dimension wanted = Dimension::kText;
  const auto& known = knownColumns();
  unsigned k = 0;
  char axis = 0;
  char rest = 0;
  if (known.count(base)) {
    wanted = known.at(base);
  } else if (std::sscanf(base.c_str(), "t%u_%c%c", &k, &axis, &rest) == 2 && (axis == 'x' || axis == 'y' || axis == 'z') &&
             base == "t" + std::to_string(k) + "_" + axis) {
    if (k == 0 || k > targets) {
      problem = "target " + std::to_string(k) + " does not exist: the scenario's targets_mm gives " +
                (targets == 0 ? std::string("none") : std::to_string(targets) + (targets == 1 ? " target" : " targets") + " (t1 to t" + std::to_string(targets) + ")");
      return std::nullopt;
    }
    wanted = Dimension::kLength;
  } else if (std::sscanf(base.c_str(), "command_leg%u%c", &k, &rest) == 1 && base == "command_leg" + std::to_string(k)) {
    if (k == 0 || k > 6) {
      problem = "leg " + std::to_string(k) + " does not exist: a hexapod has legs 1 to 6";
      return std::nullopt;
    }
    wanted = Dimension::kLength;
  } else {
    problem = "is not a column of a measurement file (docs/reference.md, calibration: id, type, command_<axis>_<unit>, "
              "command_leg<n>_<unit>, elevation_deg, payload, temperature_offset_K, the measured values and their sigma_)";
    return std::nullopt;
  }
  c.field = base;
  if (wanted == Dimension::kText) {
    if (unit) {
      problem = "'" + base + "' is a text column: it has no unit";
      return std::nullopt;
    }
    c.text = true;
    return c;
  }
  if (!unit || dimensionOfSymbol(std::string(unit->symbol)) != wanted) {
    problem = "'" + base + "' needs " + describe(wanted) + " in its name, e.g. " + base + "_" +
              (wanted == Dimension::kLength      ? "mm"
               : wanted == Dimension::kAngle     ? "deg"
               : wanted == Dimension::kForce     ? "N"
               : wanted == Dimension::kStiffness ? "N_per_um"
               : wanted == Dimension::kFrequency ? "Hz"
                                                 : "K");
    return std::nullopt;
  }
  c.to_si = unit->to_si;
  return c;
}

// One row's cells by field, with where each is.
struct Cells {
  std::map<std::string, std::pair<std::string, int>> by_field;  // field → (text, column)
  std::set<std::string> used;
  bool has(const std::string& f) const { return by_field.count(f) && !by_field.at(f).first.empty(); }
};

}  // namespace

std::vector<Eigen::Vector3d> readTargets(KindInput& in) {
  if (!in.parameters.has("targets_mm")) return {};
  const std::size_t count = std::max<std::size_t>(1, in.parameters.listSize("targets_mm"));
  if (count > 100) {
    in.problem(in.parameters, "targets_mm", std::to_string(count), "at most 100 targets");
    return {};
  }
  return in.parameters.vector3List("targets_mm", count, Range::closed(-1e4, 1e4), false).value_or(std::vector<Eigen::Vector3d>{});
}

std::optional<MeasurementFile> readMeasurementFile(KindInput& in, YamlMap& map, const std::string& key,
                                                   const std::vector<Eigen::Vector3d>& targets) {
  const std::string name = map.text(key);
  if (name.empty()) return std::nullopt;
  const std::filesystem::path path = (std::filesystem::path(in.context.source).parent_path() / name).lexically_normal();
  std::error_code error;
  if (!std::filesystem::exists(path, error)) {
    in.problem(map, key, name, "no such measurement file: " + path.string() + " (a path is relative to the scenario file)");
    return std::nullopt;
  }
  std::string problem;
  const std::optional<std::string> text = readRegularFile(path.string(), kMaxConfigFileSize, "a measurement file", problem);
  if (!text) {
    in.problem(map, key, name, problem);
    return std::nullopt;
  }
  MeasurementFile file;
  file.path = path.string();
  file.sha256 = sha256Hex(*text);
  in.document.addDataFile(file.path, file.sha256);
  const std::size_t before = in.document.problems().size();
  const auto say = [&](int line, int column, const std::string& what, const std::string& value, const std::string& why) {
    in.document.addProblemIn(file.path, markAt(line, column), what, value, why);
  };
  const HexapodConfig& config = in.context.hexapod;
  const kinematics::HexapodGeometry geometry = config.geometry();
  const CompliantModel model(config);
  std::vector<CsvColumn> columns;
  std::istringstream lines(*text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::vector<std::pair<std::string, int>> cells = csvCells(line);
    if (columns.empty()) {
      std::set<std::string> seen;
      for (const auto& [cell, at] : cells) {
        std::string why;
        std::optional<CsvColumn> c = parseColumn(cell, targets.size(), why);
        if (c && seen.count(c->field)) why = "'" + c->field + "' has a column already", c.reset();
        if (!c) {
          say(number, at, "header", cell, why);
          c = CsvColumn{cell, "", 1.0, true};
        }
        seen.insert(c->field);
        columns.push_back(*c);
      }
      if (!seen.count("type")) say(number, 1, "header", line, "has no type column: each row is a pose, points, push, stiffness or frequency");
      continue;
    }
    if (cells.size() != columns.size()) {
      say(number, 1, "line " + std::to_string(number), "",
          "has " + std::to_string(cells.size()) + " cells; the header names " + std::to_string(columns.size()) + " columns");
      continue;
    }
    if (file.rows.size() == kMaxMeasurements) {
      say(number, 1, "", "", "more than " + std::to_string(kMaxMeasurements) + " measurements; split the file");
      break;
    }
    Cells row;
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (!columns[i].field.empty()) row.by_field[columns[i].field] = cells[i];
    const std::size_t row_problems = in.document.problems().size();
    // A number of the row (in SI), said when it is not one or outside `range` (in the column's unit).
    const auto number_of = [&](const std::string& field, double lower, double upper, const std::string& what) -> double {
      row.used.insert(field);
      const auto& [cell, at] = row.by_field.at(field);
      const CsvColumn& c = *std::find_if(columns.begin(), columns.end(), [&](const CsvColumn& k) { return k.field == field; });
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (end != cell.c_str() + cell.size() || !std::isfinite(v) || v < lower || v > upper) {
        say(number, at, c.name, cell, what.empty() ? std::string("must be a finite number") : "must be a number " + what);
        return std::nan("");
      }
      return v * c.to_si;
    };
    const auto need = [&](const std::string& field, const std::string& why) {
      if (row.has(field)) return true;
      const auto it = row.by_field.find(field);
      say(number, it == row.by_field.end() ? 1 : it->second.second, field, "", why);
      return false;
    };
    Measurement m;
    m.where = file.path + ":" + std::to_string(number);
    m.id = row.has("id") ? row.by_field["id"].first : "line " + std::to_string(number);
    row.used.insert("id");
    row.used.insert("type");
    const std::string type = row.has("type") ? row.by_field["type"].first : "";
    static const std::map<std::string, MeasurementKind> kTypes = {{"pose", MeasurementKind::kPose},
                                                                  {"points", MeasurementKind::kPoints},
                                                                  {"push", MeasurementKind::kPush},
                                                                  {"stiffness", MeasurementKind::kPush},
                                                                  {"frequency", MeasurementKind::kFrequency}};
    if (!kTypes.count(type)) {
      say(number, row.by_field.count("type") ? row.by_field["type"].second : 1, "type", type,
          "must be pose, points, push, stiffness or frequency");
      continue;
    }
    m.kind = kTypes.at(type);
    // The command.
    bool by_pose = false;
    for (int k = 0; k < 6; ++k) {
      const std::string f = std::string("command_") + kinematics::kPoseAxisNames[std::size_t(k)];
      if (!row.has(f)) continue;
      by_pose = true;
      m.command[k] = number_of(f, -1e300, 1e300, k < 3 ? "within 10 m of home" : "within 180 deg of home");
      if (std::abs(m.command[k]) > (k < 3 ? 10.0 : units::kPi)) {
        say(number, row.by_field[f].second, f, row.by_field[f].first,
            std::string("must be ") + (k < 3 ? "within 10 m of home" : "within 180 deg of home"));
        m.command[k] = std::nan("");
      }
    }
    int legs = 0;
    for (int k = 1; k <= 6; ++k) legs += row.has("command_leg" + std::to_string(k));
    if (legs > 0 && by_pose) {
      say(number, 1, "line " + std::to_string(number), "", "gives both a commanded pose and commanded leg lengths: give one");
      continue;
    }
    if (legs > 0 && legs < 6) {
      say(number, 1, "line " + std::to_string(number), "", "gives " + std::to_string(legs) + " commanded leg lengths: give all six");
      continue;
    }
    const kinematics::Pose home = geometry.homePose();
    if (legs == 6) {
      m.by_lengths = true;
      kinematics::Vector6d lengths;
      for (int k = 0; k < 6; ++k) {
        m.command_lengths[k] = number_of("command_leg" + std::to_string(k + 1), -1e300, 1e300, "");
        const kinematics::ActuatorParameters a = config.legActuator(k);
        if (std::isfinite(m.command_lengths[k]) && (m.command_lengths[k] < a.stroke_min || m.command_lengths[k] > a.stroke_max))
          say(number, row.by_field["command_leg" + std::to_string(k + 1)].second, "command_leg" + std::to_string(k + 1),
              row.by_field["command_leg" + std::to_string(k + 1)].first,
              "is beyond leg " + std::to_string(k + 1) + "'s stroke [" + formatNumber(a.stroke_min / units::kMm) + ", " +
                  formatNumber(a.stroke_max / units::kMm) + "] mm");
        lengths[k] = geometry.homeLength(k) + m.command_lengths[k];
        // What the drive counts: the screw's turn for this length change (a leg's offset is the
        // built leg's, which the fit identifies, not the command's).
        m.motor_angles[k] = -m.command_lengths[k] / kinematics::signedPitch(config.legActuator(k));
      }
      if (in.document.problems().size() == row_problems) {
        const kinematics::ForwardKinematicsResult fk = kinematics::solveForwardKinematics(geometry, lengths, home);
        if (!fk.converged()) {
          say(number, 1, "line " + std::to_string(number), "", "no pose has these leg lengths: " + fk.message);
          continue;
        }
        m.guess = fk.pose();
      }
    } else if (!m.command.allFinite()) {
      continue;  // said
    } else {
      m.guess = home + m.command;
      const kinematics::LimitReport limits = kinematics::checkLimits(geometry, m.guess);
      if (!limits.withinLimits()) {
        say(number, 1, "line " + std::to_string(number), "",
            "the commanded pose is outside the hexapod's limits: " + limits.violations[0].describe());
        continue;
      }
      m.motor_angles = model.motorAngles(m.guess, true);
    }
    // The condition.
    if (row.has("elevation")) m.elevation = number_of("elevation", -1e300, 1e300, "from 0 to 180 deg");
    if (std::isfinite(m.elevation) && (m.elevation < 0.0 || m.elevation > units::kPi)) {
      say(number, row.by_field["elevation"].second, "elevation", row.by_field["elevation"].first, "must be from 0 to 180 deg");
    }
    row.used.insert("elevation");
    if (row.has("payload")) {
      const std::string p = row.by_field["payload"].first;
      if (p != "yes" && p != "no") say(number, row.by_field["payload"].second, "payload", p, "must be yes or no");
      m.payload = p != "no";
    }
    row.used.insert("payload");
    if (row.has("temperature_offset")) m.temperature_offset = number_of("temperature_offset", -100, 100, "from -100 to 100 K");
    row.used.insert("temperature_offset");
    for (int k = 1; k <= 6; ++k) row.used.insert("command_leg" + std::to_string(k));
    for (int k = 0; k < 6; ++k) row.used.insert(std::string("command_") + kinematics::kPoseAxisNames[std::size_t(k)]);
    const auto sigma = [&](const std::string& field) {
      if (!need(field, "a " + type + " row needs its " + field + " (> 0)")) return std::nan("");
      const double s = number_of(field, 0.0, 1e300, "above 0");
      if (s < 1e-15) {  // in SI: below a femtometre, a femtoradian, 1e-15 N/m or Hz, no instrument reads
        say(number, row.by_field[field].second, field, row.by_field[field].first,
            s == 0.0 ? "must be above 0: every measurement has its own uncertainty"
                     : "is below 1e-15 of its SI unit: no instrument reads so finely");
        return std::nan("");
      }
      return s;
    };
    std::string mode_name;
    switch (m.kind) {
      case MeasurementKind::kPose: {
        m.measured = Eigen::VectorXd::Zero(6);
        for (int k = 0; k < 6; ++k) {
          const std::string f = kinematics::kPoseAxisNames[std::size_t(k)];
          if (need(f, "a pose row needs the measured " + f + " (all six axes)")) m.measured[k] = number_of(f, -1e300, 1e300, "");
        }
        m.measured = (home + m.measured.head<6>()).eval();
        const double sp = sigma("sigma_position"), sr = sigma("sigma_rotation");
        m.sigma = Eigen::VectorXd(6);
        m.sigma << sp, sp, sp, sr, sr, sr;
        break;
      }
      case MeasurementKind::kPoints: {
        std::vector<double> values;
        for (std::size_t t = 0; t < targets.size(); ++t) {
          int given = 0;
          for (const char* axis : {"x", "y", "z"}) given += row.has("t" + std::to_string(t + 1) + "_" + axis);
          if (given == 0) continue;
          if (given < 3) {
            say(number, 1, "t" + std::to_string(t + 1), "", "a target needs all three coordinates (x, y, z)");
            continue;
          }
          m.targets.push_back(targets[t]);
          for (const char* axis : {"x", "y", "z"}) values.push_back(number_of("t" + std::to_string(t + 1) + "_" + axis, -1e300, 1e300, ""));
        }
        if (m.targets.size() < 3)
          say(number, 1, "line " + std::to_string(number), "",
              "a points row needs the positions of 3 or more targets (it gives " + std::to_string(m.targets.size()) + ")");
        m.measured = Eigen::Map<const Eigen::VectorXd>(values.data(), Eigen::Index(values.size()));
        m.sigma = Eigen::VectorXd::Constant(m.measured.size(), sigma("sigma_position"));
        break;
      }
      case MeasurementKind::kPush: {
        for (int k = 0; k < 3; ++k) {
          const std::string axis(1, "xyz"[k]);
          if (row.has("force_" + axis)) m.force[k] = number_of("force_" + axis, -1e6, 1e6, "within 1 MN");
          if (row.has("point_" + axis)) m.point[k] = number_of("point_" + axis, -1e300, 1e300, "");
          row.used.insert("force_" + axis);
          row.used.insert("point_" + axis);
        }
        if (!(m.force.norm() > 0.0)) {
          say(number, 1, "line " + std::to_string(number), "", "a " + type + " row needs a force (force_x_N, force_y_N, force_z_N)");
          break;
        }
        if (type == "stiffness") {
          m.along_force = true;
          double k = std::nan("");
          if (need("stiffness", "a stiffness row needs the measured stiffness_N_per_um")) k = number_of("stiffness", 1e-300, 1e300, "above 0");
          const double sk = sigma("sigma_stiffness");
          // The push's displacement along the force, F/k, and its σ: F·σ_k/k².
          m.measured = Eigen::VectorXd::Constant(1, m.force.norm() / k);
          m.sigma = Eigen::VectorXd::Constant(1, m.force.norm() * sk / (k * k));
        } else {
          m.measured = Eigen::VectorXd::Zero(3);
          for (int k = 0; k < 3; ++k) {
            const std::string f = std::string("d") + "xyz"[k];
            if (need(f, "a push row needs the measured displacement " + f)) m.measured[k] = number_of(f, -1e300, 1e300, "");
          }
          m.sigma = Eigen::VectorXd::Constant(3, sigma("sigma_position"));
        }
        break;
      }
      case MeasurementKind::kFrequency: {
        row.used.insert("mode");
        if (need("mode", "a frequency row needs its mode: a number from the lowest (1) or a name")) {
          const std::string text_mode = row.by_field["mode"].first;
          char* end = nullptr;
          const long n = std::strtol(text_mode.c_str(), &end, 10);
          if (end == text_mode.c_str() + text_mode.size()) {
            if (n < 1 || n > 1000) say(number, row.by_field["mode"].second, "mode", text_mode, "must be from 1 (the lowest) to 1000");
            m.mode = int(n) - 1;
          } else {
            mode_name = text_mode;
          }
        }
        double f = std::nan("");
        if (need("frequency", "a frequency row needs the measured frequency_Hz")) f = number_of("frequency", 1e-300, 1e6, "above 0 Hz, at most 1 MHz");
        m.measured = Eigen::VectorXd::Constant(1, f);
        m.sigma = Eigen::VectorXd::Constant(1, sigma("sigma_frequency"));
        break;
      }
    }
    // What the row's type does not use must be empty.
    for (const auto& [field, cell] : row.by_field)
      if (!cell.first.empty() && !row.used.count(field)) {
        const CsvColumn& c = *std::find_if(columns.begin(), columns.end(), [&](const CsvColumn& k) { return k.field == field; });
        say(number, cell.second, c.name, cell.first, "a " + type + " row does not use " + c.name + ": leave it empty");
      }
    for (const Measurement& other : file.rows)
      if (other.id == m.id) {
        say(number, row.by_field.count("id") ? row.by_field["id"].second : 1, "id", m.id,
            "is the id of " + other.where + " too: give each measurement its own");
        break;
      }
    if (in.document.problems().size() != row_problems) continue;
    file.rows.push_back(m);
    file.mode_names.push_back(mode_name);
  }
  if (columns.empty()) say(1, 1, "header", "", "no header line: the file names no columns");
  else if (file.rows.empty() && in.document.problems().size() == before) say(number, 1, "", "", "has a header but no measurement");
  if (in.document.problems().size() != before) return std::nullopt;
  return file;
}

std::optional<IdentifiedParameters> readIdentified(KindInput& in, const std::string& list_key) {
  std::vector<std::string> groups;
  std::optional<KeyDistributions> d = readKeyDistributions(in, list_key, [&](YamlMap& entry, std::size_t) {
    groups.push_back(entry.has("group") ? entry.choice("group", {"each", "one"}) : "each");
  });
  if (!d) return std::nullopt;
  IdentifiedParameters out;
  out.tree = d->tree;
  out.where = in.document.fileOf(in.parameters.path()) + ":" + std::to_string(in.parameters.markOf(list_key).line + 1);
  std::map<std::size_t, std::size_t> factor_of;  // entry → its parameter
  for (const Input& input : d->inputs) {
    const double sd = standardDeviationOf(input);
    if (!(sd > 0.0)) {
      in.problem(d->entries[input.entry], "key", input.path, "a prior needs a spread above 0: a parameter known exactly is not one to fit");
      continue;
    }
    if (groups[input.entry] == "one") {
      if (input.nominal == 0.0) {
        in.problem(d->entries[input.entry], "group", "one",
                   "'" + input.path + "' is 0: one factor on several values cannot move a value of 0 (give each its own, group: each)");
        continue;
      }
      const double mean = input.mean / input.nominal, sigma = sd / std::abs(input.nominal);
      auto it = factor_of.find(input.entry);
      if (it == factor_of.end()) {
        calibration::Parameter p;
        p.name = d->entries[input.entry].text("key");
        p.factor = true;
        p.prior_mean = mean;
        p.prior_sigma = sigma;
        factor_of[input.entry] = out.parameters.size();
        out.parameters.push_back(p);
        it = factor_of.find(input.entry);
      }
      calibration::Parameter& p = out.parameters[it->second];
      if (std::abs(mean - p.prior_mean) > 1e-9 * std::abs(p.prior_mean) || std::abs(sigma - p.prior_sigma) > 1e-9 * p.prior_sigma) {
        in.problem(d->entries[input.entry], "group", "one",
                   "one factor needs the same relative mean and spread for every value it moves ('" + input.path +
                       "' differs): give the spread as sigma_percent, or each its own (group: each)");
        continue;
      }
      p.paths.push_back(input.path);
      p.nominal.push_back(input.nominal);
      continue;
    }
    calibration::Parameter p;
    p.name = input.path;
    p.paths = {input.path};
    p.nominal = {input.nominal};
    p.unit = unitSymbol(input.key);
    p.prior_mean = input.mean;
    p.prior_sigma = sd;
    out.parameters.push_back(p);
  }
  if (!in.clean()) return std::nullopt;
  return out;
}

YAML::Node treeWith(const YAML::Node& tree, const std::vector<calibration::Parameter>& parameters, const Eigen::VectorXd& p) {
  YAML::Node copy = YAML::Clone(tree);
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const std::vector<double> w = parameters[k].written(p[Eigen::Index(k)]);
    for (std::size_t j = 0; j < w.size(); ++j) writeValue(copy, parameters[k].paths[j], w[j]);
  }
  return copy;
}

calibration::HexapodBuilder builderOf(const YAML::Node& tree, const std::vector<calibration::Parameter>& parameters,
                                      const std::string& source) {
  const YAML::Node fresh = withoutAliases(tree);
  return [fresh, parameters, source](const Eigen::VectorXd& p) {
    std::vector<std::pair<std::string, double>> values;
    for (std::size_t k = 0; k < parameters.size(); ++k) {
      const std::vector<double> w = parameters[k].written(p[Eigen::Index(k)]);
      for (std::size_t j = 0; j < w.size(); ++j) values.emplace_back(parameters[k].paths[j], w[j]);
    }
    return readWithValues(fresh, values, "the hexapod with the calibration's parameters", source);
  };
}

std::string measurementCsv(const std::vector<calibration::Measurement>& rows, const Eigen::VectorXd& values,
                           const kinematics::Pose& home) {
  std::size_t targets = 0;
  bool lengths = false;
  for (const Measurement& m : rows) {
    targets = std::max(targets, m.targets.size());
    lengths = lengths || m.by_lengths;
  }
  std::vector<std::string> header = {"id", "type"};
  const char* pose_units[6] = {"mm", "mm", "mm", "deg", "deg", "deg"};
  for (int k = 0; k < 6; ++k) header.push_back(std::string("command_") + kinematics::kPoseAxisNames[std::size_t(k)] + "_" + pose_units[k]);
  if (lengths)
    for (int k = 1; k <= 6; ++k) header.push_back("command_leg" + std::to_string(k) + "_mm");
  for (const char* h : {"elevation_deg", "payload", "temperature_offset_K"}) header.push_back(h);
  for (int k = 0; k < 6; ++k) header.push_back(std::string(kinematics::kPoseAxisNames[std::size_t(k)]) + "_" + pose_units[k]);
  for (std::size_t t = 1; t <= targets; ++t)
    for (const char* axis : {"x", "y", "z"}) header.push_back("t" + std::to_string(t) + "_" + axis + "_mm");
  for (const char* h : {"force_x_N", "force_y_N", "force_z_N", "point_x_mm", "point_y_mm", "point_z_mm", "dx_um", "dy_um",
                        "dz_um", "stiffness_N_per_um", "mode", "frequency_Hz", "sigma_position_um", "sigma_rotation_arcsec",
                        "sigma_stiffness_N_per_um", "sigma_frequency_Hz"})
    header.push_back(h);
  std::map<std::string, std::size_t> at;
  for (std::size_t i = 0; i < header.size(); ++i) at[header[i]] = i;
  std::string out;
  for (std::size_t i = 0; i < header.size(); ++i) out += (i ? "," : "") + header[i];
  out += "\n";
  const auto num = [](double v) {
    if (!std::isfinite(v)) return std::string();
    char b[40];
    std::snprintf(b, sizeof b, "%.15g", v);
    return std::string(b);
  };
  Eigen::Index offset = 0;
  for (const Measurement& m : rows) {
    std::vector<std::string> cells(header.size());
    const Eigen::VectorXd v = values.segment(offset, m.size());
    offset += m.size();
    std::string id = m.id;  // the reader splits at every comma and reads no quotes
    std::replace(id.begin(), id.end(), ',', ';');
    cells[at["id"]] = id;
    cells[at["elevation_deg"]] = num(m.elevation / units::kDeg);
    cells[at["payload"]] = m.payload ? "yes" : "no";
    cells[at["temperature_offset_K"]] = num(m.temperature_offset);
    const double pose_scale[6] = {units::kMm, units::kMm, units::kMm, units::kDeg, units::kDeg, units::kDeg};
    if (m.by_lengths) {
      for (int k = 0; k < 6; ++k) cells[at["command_leg" + std::to_string(k + 1) + "_mm"]] = num(m.command_lengths[k] / units::kMm);
    } else {
      for (int k = 0; k < 6; ++k) cells[at[header[std::size_t(2 + k)]]] = num(m.command[k] / pose_scale[k]);
    }
    switch (m.kind) {
      case MeasurementKind::kPose: {
        cells[at["type"]] = "pose";
        const kinematics::Pose offset_from_home = v.head<6>() - home;
        for (int k = 0; k < 6; ++k)
          cells[at[std::string(kinematics::kPoseAxisNames[std::size_t(k)]) + "_" + pose_units[k]]] = num(offset_from_home[k] / pose_scale[k]);
        cells[at["sigma_position_um"]] = num(m.sigma[0] / units::kUm);
        cells[at["sigma_rotation_arcsec"]] = num(m.sigma[3] / units::kArcsec);
        break;
      }
      case MeasurementKind::kPoints: {
        cells[at["type"]] = "points";
        for (std::size_t t = 0; t < m.targets.size(); ++t)
          for (int k = 0; k < 3; ++k)
            cells[at["t" + std::to_string(t + 1) + "_" + "xyz"[k] + "_mm"]] = num(v[Eigen::Index(3 * t) + k] / units::kMm);
        cells[at["sigma_position_um"]] = num(m.sigma[0] / units::kUm);
        break;
      }
      case MeasurementKind::kPush: {
        for (int k = 0; k < 3; ++k) {
          cells[at[std::string("force_") + "xyz"[k] + "_N"]] = num(m.force[k]);
          cells[at[std::string("point_") + "xyz"[k] + "_mm"]] = num(m.point[k] / units::kMm);
        }
        if (m.along_force) {
          cells[at["type"]] = "stiffness";
          const double k = m.force.norm() / v[0];
          cells[at["stiffness_N_per_um"]] = num(k / units::kNPerUm);
          cells[at["sigma_stiffness_N_per_um"]] = num(m.sigma[0] * k * k / m.force.norm() / units::kNPerUm);
        } else {
          cells[at["type"]] = "push";
          for (int k = 0; k < 3; ++k) cells[at[std::string("d") + "xyz"[k] + "_um"]] = num(v[k] / units::kUm);
          cells[at["sigma_position_um"]] = num(m.sigma[0] / units::kUm);
        }
        break;
      }
      case MeasurementKind::kFrequency:
        cells[at["type"]] = "frequency";
        cells[at["mode"]] = std::to_string(m.mode + 1);
        cells[at["frequency_Hz"]] = num(v[0]);
        cells[at["sigma_frequency_Hz"]] = num(m.sigma[0]);
        break;
    }
    for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
    out += "\n";
  }
  return out;
}

}  // namespace hexbench::sim
