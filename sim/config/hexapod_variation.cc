#include "sim/config/hexapod_variation.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>

#include "common/units.h"
#include "kinematics/geometry.h"
#include "sim/config/hexapod_reader.h"
#include "sim/config/yaml_reader.h"

namespace hexbench::sim {
namespace {

// One step of a key path: a map key, or a list position (0-based; kAll for [*]).
struct Step {
  std::string name;  // a key; empty for a position
  int position = 0;
  bool component = false;  // written as x, y or z
};
constexpr int kAll = -1;

// The steps of `path`, or nothing with `problem` set.
std::optional<std::vector<Step>> parsePath(const std::string& path, std::string& problem) {
  std::vector<Step> steps;
  std::size_t i = 0;
  const auto fail = [&](const std::string& why) {
    problem = "'" + path + "': " + why;
    return std::nullopt;
  };
  while (i < path.size()) {
    std::size_t end = i;
    while (end < path.size() && path[end] != '.' && path[end] != '[') ++end;
    if (end == i) return fail("a key name is missing at character " + std::to_string(i + 1));
    steps.push_back({path.substr(i, end - i), 0, false});
    i = end;
    while (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) return fail("a '[' is not closed");
      const std::string inside = path.substr(i + 1, close - i - 1);
      Step s;
      if (inside == "*") {
        s.position = kAll;
      } else if (inside == "x" || inside == "y" || inside == "z") {
        s.position = inside[0] - 'x';
        s.component = true;
      } else {
        bool digits = !inside.empty() && inside.size() < 7;
        for (const char ch : inside) digits = digits && std::isdigit(static_cast<unsigned char>(ch));
        if (!digits || std::atoi(inside.c_str()) < 1)
          return fail("[" + inside + "] is not a position: give [1], [2], ... (counted from 1), [x], [y], [z] or [*]");
        s.position = std::atoi(inside.c_str()) - 1;
      }
      steps.push_back(s);
      i = close + 1;
    }
    if (i < path.size()) {
      if (path[i] != '.') return fail("expected '.' or '[' at character " + std::to_string(i + 1));
      ++i;
      if (i == path.size()) return fail("ends with '.'");
    }
  }
  if (steps.empty()) return fail("is empty");
  return steps;
}

std::string keysOf(const YAML::Node& map) {
  std::string keys;
  for (const auto& entry : map)
    if (entry.first.IsScalar()) keys += (keys.empty() ? "" : ", ") + entry.first.Scalar();
  return keys;
}

// A number, plain or in an {value, assumption} wrapper.
std::optional<double> numberOf(const YAML::Node& node) {
  const YAML::Node value = node.IsMap() && node["value"] ? node["value"] : node;
  if (!value.IsScalar()) return std::nullopt;
  const std::string& text = value.Scalar();
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return std::nullopt;
  return v;
}

bool isNumberList(const YAML::Node& node) {
  if (!node.IsSequence()) return false;
  for (const auto& item : node)
    if (!numberOf(item)) return false;
  return true;
}

std::string positionText(const YAML::Node& list, int position) {
  if (list.size() == 3 && isNumberList(list) && position < 3) return std::string("[") + char('x' + position) + "]";
  return "[" + std::to_string(position + 1) + "]";
}

// The shared section a leg's own section falls back to.
std::optional<std::string> sharedSection(const std::string& section) {
  if (section == "hinge_base" || section == "hinge_platform") return std::string("hinge");
  if (section == "actuator" || section == "drive") return section;
  return std::nullopt;
}

// The entry of leg `number` (1..6) in `legs` (a list), or an undefined node.
YAML::Node legEntry(const YAML::Node& legs, int number) {
  if (legs && legs.IsSequence())
    for (const auto& entry : legs)
      if (entry.IsMap() && entry["leg"] && entry["leg"].IsScalar() && entry["leg"].Scalar() == std::to_string(number))
        return entry;
  return YAML::Node(YAML::NodeType::Undefined);
}

// Keys a hexapod file may leave out whose value is then a number, which a study may still
// address: their value when left out.
std::optional<double> leftOutValue(const std::string& path) {
  if (path == "actuator.length_offset_mm") return 0.0;
  return std::nullopt;
}

void walk(const YAML::Node& node, const std::vector<Step>& steps, std::size_t k, const std::string& prefix,
          Addressed& out) {
  if (!out.problem.empty()) return;
  if (k == steps.size()) {
    const std::optional<double> v = numberOf(node);
    if (!v) {
      const bool list = node.IsSequence() || (node.IsMap() && node["value"] && node["value"].IsSequence());
      out.problem = "'" + prefix + "' is " +
                    (list ? "a list: give a position ([1], [x] or [*])"
                                       : node.IsMap() ? "a section: give one of its keys (" + keysOf(node) + ")"
                                                      : "not a number");
      return;
    }
    // The last name of the path, before its positions.
    std::string key;
    for (std::size_t s = steps.size(); s-- > 0;)
      if (!steps[s].name.empty()) {
        key = steps[s].name;
        break;
      }
    out.values.push_back({prefix, key, *v});
    return;
  }
  const Step& step = steps[k];
  if (!step.name.empty()) {
    if (!node.IsMap()) {
      out.problem = "'" + prefix + "' is not a section: it has no key '" + step.name + "'";
      return;
    }
    const std::string here = prefix.empty() ? step.name : prefix + "." + step.name;
    // legs[n].SECTION.KEY: the leg's own value or the shared one.
    if (prefix.empty() && step.name == "legs") {
      if (k + 4 != steps.size() || !steps[k + 1].name.empty() || steps[k + 1].component || steps[k + 2].name.empty() ||
          steps[k + 3].name.empty()) {
        out.problem = "'legs' is addressed as legs[n].SECTION.KEY (n a leg number or *, SECTION actuator, drive, "
                      "hinge_base or hinge_platform)";
        return;
      }
      const std::string section = steps[k + 2].name, key = steps[k + 3].name;
      const std::optional<std::string> shared = sharedSection(section);
      if (!shared) {
        out.problem = "a leg has no section '" + section + "': give actuator, drive, hinge_base or hinge_platform";
        return;
      }
      const int first = steps[k + 1].position == kAll ? 0 : steps[k + 1].position;
      const int last = steps[k + 1].position == kAll ? kinematics::kNumLegs - 1 : steps[k + 1].position;
      if (last >= kinematics::kNumLegs) {
        out.problem = "'legs[" + std::to_string(last + 1) + "]': a hexapod has legs 1 to 6";
        return;
      }
      for (int leg = first; leg <= last; ++leg) {
        const YAML::Node entry = legEntry(node["legs"], leg + 1);
        const std::string path = "legs[" + std::to_string(leg + 1) + "]." + section + "." + key;
        YAML::Node value(YAML::NodeType::Undefined);
        if (entry.IsDefined() && entry[section] && entry[section].IsMap() && entry[section][key]) value = entry[section][key];
        else if (node[*shared] && node[*shared].IsMap() && node[*shared][key]) value = node[*shared][key];
        const std::optional<double> left_out = leftOutValue(*shared + "." + key);
        if (!value.IsDefined() && left_out) {
          out.values.push_back({path, key, *left_out});
          continue;
        }
        if (!value.IsDefined()) {
          out.problem = "'" + path + "': leg " + std::to_string(leg + 1) + " gives no " + key + " of its own, and " + *shared +
                        " has none to start from (" + *shared + " has: " + keysOf(node[*shared]) + ")";
          return;
        }
        const std::optional<double> v = numberOf(value);
        if (!v) {
          out.problem = "'" + path + "' is not a number";
          return;
        }
        out.values.push_back({path, key, *v});
      }
      return;
    }
    const YAML::Node child = node[step.name];
    if (!child && k + 1 == steps.size() && leftOutValue(here)) {
      out.values.push_back({here, step.name, *leftOutValue(here)});
      return;
    }
    if (!child) {
      out.problem = "'" + here + "' is not in the hexapod" + (node.size() > 0 ? " (" + (prefix.empty() ? std::string("top level") : prefix) + " has: " + keysOf(node) + ")" : "");
      return;
    }
    walk(child, steps, k + 1, here, out);
    return;
  }
  if (node.IsMap() && node["value"] && node["value"].IsSequence()) {  // an {value, assumption} wrapper
    walk(node["value"], steps, k, prefix, out);
    return;
  }
  if (!node.IsSequence()) {
    out.problem = "'" + prefix + "' is not a list: it has no positions";
    return;
  }
  if (step.component && !(node.size() == 3 && isNumberList(node))) {
    out.problem = "'" + prefix + "' is not a list of three numbers: give its positions as [1], [2], ...";
    return;
  }
  const int size = int(node.size());
  if (step.position != kAll && step.position >= size) {
    out.problem = "'" + prefix + "' has " + std::to_string(size) + " entries: there is no " + positionText(node, step.position);
    return;
  }
  const int first = step.position == kAll ? 0 : step.position, last = step.position == kAll ? size - 1 : step.position;
  for (int i = first; i <= last; ++i) walk(node[std::size_t(i)], steps, k + 1, prefix + positionText(node, i), out);
}

std::string formatExact(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

// Sets `node` (a number, plain or wrapped) to `value`.
void setNumber(YAML::Node node, double value) {
  if (node.IsMap() && node["value"]) node["value"] = formatExact(value);
  else node = formatExact(value);
}

YAML::Node vectorNode(const Eigen::Vector3d& v, double unit) {
  YAML::Node list(YAML::NodeType::Sequence);
  list.SetStyle(YAML::EmitterStyle::Flow);
  for (int k = 0; k < 3; ++k) list.push_back(formatExact(v[k] / unit));
  return list;
}

}  // namespace

bool addressesJoints(const std::string& pattern) { return pattern.rfind("geometry.joints", 0) == 0; }

Addressed addressValues(const YAML::Node& tree, const std::string& pattern) {
  Addressed out;
  const std::optional<std::vector<Step>> steps = parsePath(pattern, out.problem);
  if (!steps) return out;
  if ((*steps)[0].name.empty()) {
    out.problem = "'" + pattern + "' must start with a key";
    return out;
  }
  walk(tree, *steps, 0, "", out);
  if (!out.problem.empty()) out.values.clear();
  return out;
}

void writeValue(YAML::Node& tree, const std::string& path, double value) {
  std::string problem;
  const std::optional<std::vector<Step>> steps = parsePath(path, problem);
  if (!steps) throw std::logic_error("writeValue: " + problem);
  if ((*steps)[0].name == "legs") {
    const int leg = (*steps)[1].position + 1;
    const std::string& section = (*steps)[2].name;
    const std::string& key = (*steps)[3].name;
    if (!tree["legs"] || !tree["legs"].IsSequence()) tree["legs"] = YAML::Node(YAML::NodeType::Sequence);
    YAML::Node entry = legEntry(tree["legs"], leg);
    if (!entry.IsDefined()) {
      YAML::Node fresh(YAML::NodeType::Map);
      fresh["leg"] = std::to_string(leg);
      tree["legs"].push_back(fresh);
      entry = legEntry(tree["legs"], leg);
    }
    if (!entry[section] || !entry[section].IsMap()) entry[section] = YAML::Node(YAML::NodeType::Map);
    YAML::Node own = entry[section];
    if (own[key]) setNumber(own[key], value);
    else own[key] = formatExact(value);
    return;
  }
  YAML::Node node = tree;
  for (const Step& step : *steps) {
    // Rebinding a handle would not change the tree; each step takes the child's handle anew.
    if (step.name.empty() && node.IsMap() && node["value"]) node.reset(node["value"]);  // a wrapped list
    YAML::Node child = step.name.empty() ? node[std::size_t(step.position)] : node[step.name];
    node.reset(child);
  }
  setNumber(node, value);
}

YAML::Node toJointsForm(const YAML::Node& tree, const HexapodConfig& config) {
  YAML::Node out = YAML::Clone(tree);
  if (config.joints) return out;
  const kinematics::ExplicitParameters e = kinematics::symmetricCoordinates(config.symmetric);
  YAML::Node joints(YAML::NodeType::Map);
  YAML::Node base(YAML::NodeType::Sequence), platform(YAML::NodeType::Sequence);
  const Eigen::Vector3d origin = e.home_pose.head<3>();  // P's axes are B's at home
  for (int i = 0; i < kinematics::kNumLegs; ++i) {
    base.push_back(vectorNode(e.p_BoBi_B[std::size_t(i)], units::kMm));
    platform.push_back(vectorNode(origin + e.p_PoAi_P[std::size_t(i)], units::kMm));
  }
  joints["base_mm"] = base;
  joints["platform_mm"] = platform;
  joints["platform_origin_mm"] = vectorNode(origin, units::kMm);
  YAML::Node geometry(YAML::NodeType::Map);
  geometry["joints"] = joints;
  if (tree["geometry"] && tree["geometry"]["pivot_mm"]) geometry["pivot_mm"] = YAML::Clone(tree["geometry"]["pivot_mm"]);
  out["geometry"] = geometry;
  return out;
}

std::string keyPathOf(const YAML::Node& tree, const std::string& reader_key) {
  if (reader_key.rfind("legs[", 0) != 0) return reader_key;
  const std::size_t close = reader_key.find(']');
  if (close == std::string::npos) return reader_key;
  const std::string index = reader_key.substr(5, close - 5);
  if (index.empty() || index.find_first_not_of("0123456789") != std::string::npos || !tree.IsMap()) return reader_key;
  const YAML::Node legs = tree["legs"];
  if (!legs || !legs.IsSequence()) return reader_key;
  const std::size_t i = std::size_t(std::stoul(index));
  if (i >= legs.size() || !legs[i].IsMap() || !legs[i]["leg"]) return reader_key;
  return "legs[" + legs[i]["leg"].Scalar() + "]" + reader_key.substr(close + 1);
}

YAML::Node withoutAliases(const YAML::Node& node) {
  if (node.IsMap()) {
    YAML::Node out(YAML::NodeType::Map);
    for (const auto& entry : node) out[entry.first.Scalar()] = withoutAliases(entry.second);
    return out;
  }
  if (node.IsSequence()) {
    YAML::Node out(YAML::NodeType::Sequence);
    for (const auto& item : node) out.push_back(withoutAliases(item));
    if (node.Style() == YAML::EmitterStyle::Flow) out.SetStyle(YAML::EmitterStyle::Flow);
    return out;
  }
  if (node.IsScalar()) return YAML::Node(node.Scalar());
  return YAML::Node(node.Type());
}

HexapodConfig readWithValues(const YAML::Node& tree, const std::vector<std::pair<std::string, double>>& values,
                             const std::string& name, const std::string& source) {
  YAML::Node copy = YAML::Clone(tree);
  for (const auto& [path, value] : values) writeValue(copy, path, value);
  YamlDocument document = YamlDocument::fromTree(copy, name);
  YamlMap root = document.root();
  HexapodConfig c = readHexapodConfig(document, root);
  if (!document.problems().empty()) {
    ConfigProblem p = document.problems().front();
    p.key = keyPathOf(copy, p.key);
    throw ConfigError({p});
  }
  c.source = source;
  return c;
}

}  // namespace hexbench::sim
