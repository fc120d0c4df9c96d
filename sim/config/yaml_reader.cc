#include "sim/config/yaml_reader.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <unordered_map>

#include "common/files.h"
#include "common/text.h"
#include "common/units.h"

namespace hexbench::sim {
namespace {

using hexbench::formatNumber;

std::string kindOf(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar:
      return "\"" + (node.Scalar().size() > 60 ? node.Scalar().substr(0, 57) + "..." : node.Scalar()) + "\"";
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Undefined: return "nothing";
  }
  return "something else";
}

std::string asWritten(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  if (node.IsSequence()) return "[...]";
  if (node.IsMap()) return "{...}";
  return "";
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string unitSymbol(const std::string& key) {
  const auto unit = units::unitOfKey(key);
  return unit ? std::string(unit->symbol) : std::string();
}

double unitFactor(const std::string& key) {
  const auto unit = units::unitOfKey(key);
  return unit ? unit->to_si : 1.0;
}

// A bound exactly as it is: six significant digits when they give it back (1e+09, 0.35, 360),
// else as many as it takes (2147483647, not 2.14748e+09).
std::string exactly(double value) {
  for (int digits = 6; digits < 17; ++digits) {
    const std::string text = formatNumber(value, digits);
    if (std::strtod(text.c_str(), nullptr) == value) return text;
  }
  return formatNumber(value, 17);
}

std::string withUnit(double value, const std::string& unit) {
  return unit.empty() ? exactly(value) : exactly(value) + " " + unit;
}

}  // namespace

bool Range::contains(double value) const {
  const bool above = lower_open ? value > lower : value >= lower;
  const bool below = upper_open ? value < upper : value <= upper;
  return above && below;
}

std::string Range::describe(const std::string& unit) const {
  std::vector<std::string> parts;
  if (std::isfinite(lower))
    parts.push_back((lower_open ? "greater than " : "at least ") + withUnit(lower, unit));
  if (std::isfinite(upper))
    parts.push_back((upper_open ? "less than " : "at most ") + withUnit(upper, unit));
  if (parts.empty()) return "must be a finite number";
  std::string text = "must be " + parts[0];
  for (std::size_t i = 1; i < parts.size(); ++i) text += " and " + parts[i];
  return reason.empty() ? text : text + " (" + reason + ")";
}

namespace {

std::string childPath(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string canonical(const std::string& path) {
  std::error_code error;
  const std::filesystem::path p = std::filesystem::weakly_canonical(path, error);
  return error ? path : p.string();
}

// The text of a configuration file (common/files.h: regular files only, at most kMaxConfigFileSize).
std::optional<std::string> readConfigFile(const std::string& path, std::string& problem) {
  return readRegularFile(path, kMaxConfigFileSize, "a configuration file", problem);
}

}  // namespace

YamlDocument YamlDocument::load(const std::string& path) {
  YamlDocument doc;
  doc.file_ = path;
  std::string problem;
  const std::optional<std::string> text = readConfigFile(path, problem);
  if (!text) {
    doc.addProblem(YAML::Mark::null_mark(), "", "", problem);
    return doc;
  }
  doc.parseText(*text);
  return doc;
}

YamlDocument YamlDocument::parse(const std::string& text, const std::string& name) {
  YamlDocument doc;
  doc.file_ = name;
  doc.parseText(text);
  return doc;
}

YamlDocument YamlDocument::fromTree(const YAML::Node& root, const std::string& name) {
  YamlDocument doc;
  doc.file_ = name;
  doc.root_ = root;
  doc.usable_ = root.IsMap();
  if (!doc.usable_) doc.addProblem(root.Mark(), "", "", "the document is not a map of keys");
  return doc;
}

namespace {

// Whether `node` can be walked: no node inside is its own ancestor (an alias to a map or list
// that holds the alias), at most kMaxYamlDepth levels, and at most kMaxAliasExpansion values
// repeated through aliases. yaml-cpp shares an aliased node, which keeps the mark of its anchor:
// a node met again at a mark already walked is an alias, and adds its whole size (remembered)
// without being walked again. Plain values are not counted: the 16 MiB file cap bounds them (a
// 16 MiB table of poses is about 2.4 million values). Says why not, and where.
constexpr std::size_t kMaxAliasExpansion = 1000000;
constexpr std::size_t kMaxYamlDepth = 200;

struct Walk {
  std::vector<YAML::Node> ancestors;
  // The values under each node walked and the levels it holds, by its mark's offset.
  std::unordered_map<int, std::pair<std::size_t, std::size_t>> size_at;
  std::size_t expanded = 0;                      // values repeated through aliases
  std::size_t height = 0;  // the deepest level reached by the last node walked, from the root
  std::string problem;
  YAML::Mark where;
};

// The values in `node` (itself included), or nothing when the walk must stop.
std::optional<std::size_t> walkable(const YAML::Node& node, Walk& walk) {
  if (!node.IsMap() && !node.IsSequence()) return 1;  // an aliased scalar adds one value
  for (const YAML::Node& ancestor : walk.ancestors)
    if (ancestor.is(node)) {
      walk.problem = "an alias refers to a map or list that contains it, which would never end";
      walk.where = node.Mark();
      return std::nullopt;
    }
  const int at = node.Mark().pos;
  if (const auto seen = walk.size_at.find(at); at >= 0 && seen != walk.size_at.end()) {
    // Met again through an alias: its levels count from here (aliases nest deeper too).
    if (walk.ancestors.size() + seen->second.second > kMaxYamlDepth) {
      walk.problem = "nested more than " + std::to_string(kMaxYamlDepth) + " levels deep (through aliases)";
      walk.where = node.Mark();
      return std::nullopt;
    }
    walk.expanded += seen->second.first;
    if (walk.expanded > kMaxAliasExpansion) {
      walk.problem = "its aliases repeat more than " + std::to_string(kMaxAliasExpansion) +
                     " values (aliases repeated inside aliases?)";
      walk.where = node.Mark();
      return std::nullopt;
    }
    walk.height = std::max(walk.height, walk.ancestors.size() + seen->second.second);
    return seen->second.first;
  }
  if (walk.ancestors.size() >= kMaxYamlDepth) {
    walk.problem = "nested more than " + std::to_string(kMaxYamlDepth) + " levels deep";
    walk.where = node.Mark();
    return std::nullopt;
  }
  std::size_t size = 1;
  walk.ancestors.push_back(node);
  const std::size_t depth = walk.ancestors.size();
  std::size_t deepest = depth;  // the deepest level under this node, counted from the root
  const bool map = node.IsMap();
  for (auto it = node.begin(); it != node.end(); ++it) {
    walk.height = depth;  // a scalar child adds no level
    const std::optional<std::size_t> first = walkable(map ? it->first : *it, walk);
    deepest = std::max(deepest, walk.height);
    walk.height = depth;
    const std::optional<std::size_t> second = !first ? std::nullopt : map ? walkable(it->second, walk) : std::optional<std::size_t>(0);
    if (!second) return std::nullopt;
    size += *first + *second;
    deepest = std::max(deepest, walk.height);
  }
  walk.ancestors.pop_back();
  walk.height = deepest;
  if (at >= 0) walk.size_at.emplace(at, std::make_pair(size, deepest - depth + 1));
  return size;
}

}  // namespace

std::optional<YAML::Node> YamlDocument::parseFile(const std::string& text, const std::string& file, const IncludeSite* site) {
  const YAML::Mark none = YAML::Mark::null_mark();
  // An included file that is not YAML of hexbench's may be anybody's file: it is said at the line
  // that includes it, and nothing of its content is repeated.
  const auto report = [&](const YAML::Mark& mark, const std::string& message) {
    if (site == nullptr) {
      addProblemIn(file, mark, "", "", message);
      return;
    }
    addProblemIn(site->file, site->mark, site->path, site->value,
                 "the included file " + file + (mark.line >= 0 ? " (its line " + std::to_string(mark.line + 1) + ")" : "") +
                     " is not a hexbench YAML file: " + message);
  };
  const auto nul = text.find('\0');
  if (nul != std::string::npos) {
    report(none, "not a text file (a NUL byte at offset " + std::to_string(nul) + ")");
    return std::nullopt;
  }
  const std::size_t bad_utf8 = firstInvalidUtf8(text);
  if (bad_utf8 != std::string::npos) {
    report(none, "not a text file (invalid UTF-8 at offset " + std::to_string(bad_utf8) + ")");
    return std::nullopt;
  }
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    report(none, "the file is empty");
    return std::nullopt;
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    report(e.mark, "YAML syntax error: " + e.msg);
    return std::nullopt;
  }
  if (root.IsNull()) {
    report(none, "the file holds no YAML document (only comments?)");
    return std::nullopt;
  }
  if (!root.IsMap()) {
    report(root.Mark(), "the top level must be a map of keys, found " +
                            (site == nullptr ? kindOf(root) : root.IsScalar() ? std::string("text") : kindOf(root)));
    return std::nullopt;
  }
  // yaml-cpp shares an aliased node instead of copying it, so `&a {b: *a}` is a cycle (every
  // walk over it would recurse without end) and nested aliases can expand exponentially.
  Walk walk;
  walk.where = none;
  if (!walkable(root, walk)) {
    report(walk.where, walk.problem);
    return std::nullopt;
  }
  return root;
}

void YamlDocument::parseText(const std::string& text) {
  const std::optional<YAML::Node> root = parseFile(text, file_);
  if (!root) return;
  std::vector<std::string> stack{canonical(file_)};
  root_ = resolveIncludes(*root, file_, "", stack);
  usable_ = true;
}

YAML::Node YamlDocument::resolveIncludes(const YAML::Node& node, const std::string& file,
                                         const std::string& path, std::vector<std::string>& stack) {
  if (!node.IsMap()) return node;
  // Resolve the children first; rebuild this map only when something inside it changed.
  bool changed = false, has_include = false;
  YAML::Node include_key, include_value;
  YAML::Node rebuilt(YAML::NodeType::Map);
  for (const auto& entry : node) {
    if (entry.first.IsScalar() && entry.first.Scalar() == "include") {
      if (has_include) {
        addProblemIn(file, entry.first.Mark(), childPath(path, "include"), asWritten(entry.second),
                     "a second include in one map (the first is at line " + std::to_string(include_key.Mark().line + 1) +
                         "): a map includes one file; let the included file include the other");
        continue;
      }
      include_key = entry.first;
      include_value = entry.second;
      changed = has_include = true;
      continue;
    }
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "";
    const YAML::Node child = resolveIncludes(entry.second, file, childPath(path, key), stack);
    changed = changed || !child.is(entry.second);
    rebuilt.force_insert(entry.first, child);
  }
  if (!changed) return node;
  if (!has_include) return rebuilt;

  const std::string include_path = childPath(path, "include");
  if (!include_value.IsScalar() || include_value.Scalar().empty()) {
    addProblemIn(file, include_key.Mark(), include_path, asWritten(include_value), "expected a file name");
    return rebuilt;
  }
  namespace fs = std::filesystem;
  const fs::path target = fs::path(file).parent_path() / include_value.Scalar();
  // Only a YAML file is included: a file of another kind (include: /etc/passwd) is not read at all,
  // so nothing of it can appear in a message.
  if (target.extension() != ".yaml" && target.extension() != ".yml") {
    addProblemIn(file, include_value.Mark(), include_path, include_value.Scalar(),
                 "includes only a .yaml or .yml file (a hexapod description or a part of one)");
    return rebuilt;
  }
  const std::string target_name = target.lexically_normal().string();
  const std::string target_id = canonical(target_name);
  for (std::size_t i = 0; i < stack.size(); ++i) {
    if (stack[i] != target_id) continue;
    std::string chain;
    for (std::size_t k = i; k < stack.size(); ++k) chain += fs::path(stack[k]).filename().string() + " -> ";
    addProblemIn(file, include_value.Mark(), include_path, include_value.Scalar(),
                 "include cycle: " + chain + fs::path(target_id).filename().string());
    return rebuilt;
  }
  std::string problem;
  const std::optional<std::string> text = readConfigFile(target_name, problem);
  if (!text) {
    addProblemIn(file, include_value.Mark(), include_path, include_value.Scalar(),
                 "the included file " + target_name + ": " + problem);
    return rebuilt;
  }
  const IncludeSite site{file, include_value.Mark(), include_path, include_value.Scalar()};
  const std::optional<YAML::Node> included = parseFile(*text, target_name, &site);
  if (!included) return rebuilt;
  stack.push_back(target_id);
  const YAML::Node base = resolveIncludes(*included, target_name, path, stack);
  stack.pop_back();
  return merge(base, target_name, rebuilt, file, path);
}

YAML::Node YamlDocument::merge(const YAML::Node& base, const std::string& base_file,
                               const YAML::Node& overlay, const std::string& overlay_file,
                               const std::string& path) {
  YAML::Node merged(YAML::NodeType::Map);
  auto overlayEntry = [&](const std::string& key) -> std::optional<std::pair<YAML::Node, YAML::Node>> {
    for (const auto& entry : overlay)
      if (entry.first.IsScalar() && entry.first.Scalar() == key) return std::make_pair(entry.first, entry.second);
    return std::nullopt;
  };
  std::set<std::string> taken;
  for (const auto& entry : base) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "";
    const std::string key_path = childPath(path, key);
    const auto over = overlayEntry(key);
    if (!over) {
      merged.force_insert(entry.first, entry.second);
      origin_.emplace(key_path, base_file);  // keep what deeper includes recorded
      continue;
    }
    taken.insert(key);
    origin_[key_path] = overlay_file;
    if (over->second.IsNull()) continue;  // `key: ~` in the overlay removes the included key
    if (entry.second.IsMap() && over->second.IsMap())
      merged.force_insert(over->first, merge(entry.second, base_file, over->second, overlay_file, key_path));
    else
      merged.force_insert(over->first, over->second);
  }
  for (const auto& entry : overlay) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "";
    if (taken.count(key) != 0) continue;
    origin_[childPath(path, key)] = overlay_file;
    merged.force_insert(entry.first, entry.second);
  }
  return merged;
}

std::string YamlDocument::fileOf(const std::string& key) const {
  std::string path = key;
  while (!path.empty()) {
    const auto it = origin_.find(path);
    if (it != origin_.end()) return it->second;
    const auto cut = path.find_last_of(".[");
    path = cut == std::string::npos ? "" : path.substr(0, cut);
  }
  return file_;
}

YamlMap YamlDocument::root() {
  YAML::Mark start;
  start.line = 0;
  start.column = 0;
  return YamlMap(this, usable_ ? root_ : YAML::Node(), "", start);
}

void YamlDocument::addProblem(const YAML::Mark& mark, std::string key, std::string value,
                              std::string message) {
  const std::string file = fileOf(key);
  addProblemIn(file, mark, std::move(key), std::move(value), std::move(message));
}

void YamlDocument::addProblemIn(const std::string& file, const YAML::Mark& mark, std::string key,
                                std::string value, std::string message) {
  ConfigProblem p;
  p.file = file;
  p.line = mark.line >= 0 ? mark.line + 1 : 0;
  p.column = mark.column >= 0 ? mark.column + 1 : 0;
  p.key = std::move(key);
  p.value = std::move(value);
  p.message = std::move(message);
  problems_.push_back(std::move(p));
}

void YamlDocument::throwIfProblems() const {
  if (!problems_.empty()) throw ConfigError(problems_);
}

std::string YamlMap::pathOf(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

YAML::Mark YamlMap::markOf(const std::string& key) const {
  if (node_.IsMap())
    for (const auto& entry : node_)
      if (entry.first.IsScalar() && entry.first.Scalar() == key) return entry.first.Mark();
  return mark_;
}

YAML::Mark YamlMap::valueMarkOf(const std::string& key) const {
  if (node_.IsMap())
    for (const auto& entry : node_) {
      if (!entry.first.IsScalar() || entry.first.Scalar() != key) continue;
      const YAML::Node value = entry.second;
      return value.IsMap() && value["value"] ? value["value"].Mark() : value.Mark();
    }
  return mark_;
}

void YamlMap::setAside(const std::string& key) {
  known_.insert(key);
  set_aside_.insert(key);
  if (node_.IsMap()) node_.remove(key);
}

bool YamlMap::has(const std::string& key) const {
  if (!node_.IsMap() || set_aside_.count(key) > 0) return false;
  for (const auto& entry : node_)
    if (entry.first.IsScalar() && entry.first.Scalar() == key) return true;
  return false;
}

std::optional<YAML::Node> YamlMap::valueOf(const std::string& key, bool required) {
  known_.insert(key);
  if (!node_.IsMap() || set_aside_.count(key) > 0) {
    if (required && node_.IsMap()) document_->addProblem(mark_, pathOf(key), "", "missing required key");
    return std::nullopt;
  }
  for (const auto& entry : node_) {
    if (!entry.first.IsScalar() || entry.first.Scalar() != key) continue;
    const YAML::Node value = entry.second;
    if (value.IsMap() && value["value"]) {
      // {value: V, assumption: "why"}
      for (const auto& inner : value) {
        const std::string name = inner.first.IsScalar() ? inner.first.Scalar() : "";
        if (name != "value" && name != "assumption" && !(sources_allowed_ && name == "source"))
          document_->addProblem(inner.first.Mark(), pathOf(key) + "." + name, "",
                                sources_allowed_ ? "unknown key in a value wrapper (only 'value', 'assumption' and 'source')"
                                                 : "unknown key in a value wrapper (only 'value' and 'assumption')");
      }
      if (const YAML::Node source = value["source"]; source && sources_allowed_) {
        if (!source.IsScalar() || source.Scalar().empty())
          document_->addProblem(source.Mark(), pathOf(key) + ".source", asWritten(source),
                                "must be one line saying where the figure comes from");
        else
          document_->addSource(pathOf(key), source.Scalar());
      }
      const YAML::Node reason = value["assumption"];
      if (reason) {
        if (!reason.IsScalar() || reason.Scalar().empty())
          document_->addProblem(reason.Mark(), pathOf(key) + ".assumption", asWritten(reason),
                                "must be a one-line reason");
        else
          document_->addAssumption({pathOf(key), reason.Scalar()});
      }
      const YAML::Node inner = value["value"];
      if (inner.IsNull()) {
        document_->addProblem(entry.first.Mark(), pathOf(key), "", "has no value");
        return std::nullopt;
      }
      return inner;
    }
    if (value.IsNull()) {
      document_->addProblem(entry.first.Mark(), pathOf(key), "", "has no value");
      return std::nullopt;
    }
    return value;
  }
  if (required) document_->addProblem(mark_, pathOf(key), "", "missing required key");
  return std::nullopt;
}

std::optional<double> YamlMap::number(const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) {
    document_->addProblem(node.Mark(), pathOf(key), asWritten(node),
                          "expected a number, found " + kindOf(node));
    return std::nullopt;
  }
  const std::string& text = node.Scalar();
  // yaml-cpp tags a quoted scalar "!", a plain one "?"; an explicit tag is the user's word for
  // its type: !!str is a string, and only !!int and !!float are numbers.
  const std::string& tag = node.Tag();
  if (tag == "!" || tag == "tag:yaml.org,2002:str") {
    document_->addProblem(node.Mark(), pathOf(key), tag == "!" ? "\"" + text + "\"" : "!!str " + text,
                          tag == "!" ? "expected a number, found a quoted string" : "expected a number, found a string (tagged !!str)");
    return std::nullopt;
  }
  if (tag != "?" && !tag.empty() && tag != "tag:yaml.org,2002:int" && tag != "tag:yaml.org,2002:float") {
    document_->addProblem(node.Mark(), pathOf(key), text, "expected a number, found a value tagged " + tag);
    return std::nullopt;
  }
  const std::string l = lower(text);
  double value = 0.0;
  if (l == ".nan") {
    value = std::nan("");
  } else if (l == ".inf" || l == "+.inf") {
    value = std::numeric_limits<double>::infinity();
  } else if (l == "-.inf") {
    value = -std::numeric_limits<double>::infinity();
  } else {
    const bool plain = !text.empty() && text.find_first_not_of("0123456789+-.eE") == std::string::npos;
    char* end = nullptr;
    errno = 0;
    if (plain) value = std::strtod(text.c_str(), &end);
    if (!plain || end != text.c_str() + text.size()) {
      document_->addProblem(node.Mark(), pathOf(key), text, "expected a number, found " + kindOf(node));
      return std::nullopt;
    }
    // A literal beyond what a double holds is refused, not made 0 or a subnormal number.
    if (errno == ERANGE && std::isfinite(value)) {
      document_->addProblem(node.Mark(), pathOf(key), text,
                            "is too small to be a number hexbench computes with (its magnitude is below 2.2e-308); write 0 "
                            "for zero");
      return std::nullopt;
    }
  }
  return value;
}

std::optional<double> YamlMap::optionalQuantity(const std::string& key, const Range& range,
                                                const std::string& unit_key) {
  const std::string& unit = unit_key.empty() ? key : unit_key;
  const std::optional<YAML::Node> found = valueOf(key, false);
  if (!found) return std::nullopt;
  const YAML::Node& node = *found;
  document_->noteRange({pathOf(key), range, unitSymbol(unit), false});
  const std::optional<double> value = number(node, key);
  if (!value) return std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(*value)) {
    document_->addProblem(node.Mark(), pathOf(key), node.Scalar(), "must be a finite number");
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (!range.contains(*value)) {
    document_->addProblem(node.Mark(), pathOf(key), node.Scalar(), range.describe(unitSymbol(unit)));
    return std::numeric_limits<double>::quiet_NaN();
  }
  return *value * unitFactor(unit);
}

double YamlMap::quantity(const std::string& key, const Range& range, const std::string& unit_key) {
  if (node_.IsMap() && !has(key)) {
    valueOf(key, true);
    return std::numeric_limits<double>::quiet_NaN();
  }
  return optionalQuantity(key, range, unit_key).value_or(std::numeric_limits<double>::quiet_NaN());
}

std::string YamlMap::text(const std::string& key) {
  const std::optional<YAML::Node> found = valueOf(key, true);
  if (!found) return "";
  if (!found->IsScalar()) {
    document_->addProblem(found->Mark(), pathOf(key), asWritten(*found), "expected text, found " + kindOf(*found));
    return "";
  }
  return found->Scalar();
}

bool YamlMap::isScalar(const std::string& key) const {
  if (!node_.IsMap() || set_aside_.count(key) > 0) return false;
  for (const auto& entry : node_)
    if (entry.first.IsScalar() && entry.first.Scalar() == key) return entry.second.IsScalar();
  return false;
}

bool YamlMap::holdsList(const std::string& key) const {
  if (!node_.IsMap() || set_aside_.count(key) > 0) return false;
  for (const auto& entry : node_)
    if (entry.first.IsScalar() && entry.first.Scalar() == key) {
      const YAML::Node value = entry.second.IsMap() && entry.second["value"] ? entry.second["value"] : entry.second;
      return value.IsSequence();
    }
  return false;
}

std::string YamlDocument::sourceOf(const std::string& path) const {
  const auto found = sources_.find(path);
  return found == sources_.end() ? std::string() : found->second;
}

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> names;
  if (!node_.IsMap()) return names;
  for (const auto& entry : node_)
    if (entry.first.IsScalar() && set_aside_.count(entry.first.Scalar()) == 0) names.push_back(entry.first.Scalar());
  return names;
}

void YamlMap::claimAll() {
  if (!node_.IsMap()) return;
  for (const auto& entry : node_)
    if (entry.first.IsScalar()) known_.insert(entry.first.Scalar());
}

Eigen::Vector3d YamlMap::vector3(const std::string& key, const Range& range) {
  const std::optional<YAML::Node> found = valueOf(key, true);
  if (!found) return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  return vector3Of(*found, key, key, range);
}

std::optional<Eigen::Vector3d> YamlMap::optionalVector3(const std::string& key, const Range& range) {
  const std::optional<YAML::Node> found = valueOf(key, false);
  if (!found) return std::nullopt;
  return vector3Of(*found, key, key, range);
}

Eigen::Vector3d YamlMap::vector3Of(const YAML::Node& node, const std::string& item_path, const std::string& unit_key,
                                   const Range& range) {
  Eigen::Vector3d result = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  if (!node.IsSequence() || node.size() != 3) {
    document_->addProblem(node.Mark(), pathOf(item_path), asWritten(node),
                          "expected a list of three numbers [x, y, z], found " + kindOf(node) +
                              (node.IsSequence() ? " of " + std::to_string(node.size()) : ""));
    return result;
  }
  const double factor = unitFactor(unit_key);
  for (std::size_t k = 0; k < 3; ++k) {
    const YAML::Node item = node[k];
    const std::string item_key = item_path + "[" + std::to_string(k) + "]";
    document_->noteRange({pathOf(item_key), range, unitSymbol(unit_key), false});
    const std::optional<double> value = number(item, item_key);
    if (!value) continue;
    if (!std::isfinite(*value)) {
      document_->addProblem(item.Mark(), pathOf(item_key), item.Scalar(), "must be a finite number");
    } else if (!range.contains(*value)) {
      document_->addProblem(item.Mark(), pathOf(item_key), item.Scalar(), range.describe(unitSymbol(unit_key)));
    } else {
      result[static_cast<Eigen::Index>(k)] = *value * factor;
    }
  }
  return result;
}

std::optional<std::vector<double>> YamlMap::optionalQuantities(const std::string& key, const Range& range) {
  if (!holdsList(key)) {
    const std::optional<double> one = optionalQuantity(key, range);
    if (!one) return std::nullopt;
    return std::vector<double>{*one};
  }
  const std::optional<YAML::Node> found = valueOf(key, false);
  if (!found) return std::nullopt;
  const YAML::Node& node = *found;
  std::vector<double> result;
  if (node.size() == 0) {
    document_->addProblem(node.Mark(), pathOf(key), "[]", "expected a number or a non-empty list of numbers");
    return result;
  }
  const double factor = unitFactor(key);
  for (std::size_t k = 0; k < node.size(); ++k) {
    const YAML::Node item = node[k];
    const std::string item_key = key + "[" + std::to_string(k) + "]";
    document_->noteRange({pathOf(item_key), range, unitSymbol(key), false});
    const std::optional<double> value = number(item, item_key);
    if (!value) {
      result.push_back(std::numeric_limits<double>::quiet_NaN());
    } else if (!std::isfinite(*value)) {
      document_->addProblem(item.Mark(), pathOf(item_key), item.Scalar(), "must be a finite number");
      result.push_back(std::numeric_limits<double>::quiet_NaN());
    } else if (!range.contains(*value)) {
      document_->addProblem(item.Mark(), pathOf(item_key), item.Scalar(), range.describe(unitSymbol(key)));
      result.push_back(std::numeric_limits<double>::quiet_NaN());
    } else {
      result.push_back(*value * factor);
    }
  }
  return result;
}

std::optional<std::vector<Eigen::Vector3d>> YamlMap::vector3List(const std::string& key, std::size_t count,
                                                                 const Range& range, bool required) {
  const std::optional<YAML::Node> found = valueOf(key, required);
  if (!found) return std::nullopt;
  const YAML::Node& node = *found;
  if (!node.IsSequence() || node.size() != count) {
    document_->addProblem(node.Mark(), pathOf(key), asWritten(node),
                          "expected a list of " + std::to_string(count) + " points [x, y, z], found " + kindOf(node) +
                              (node.IsSequence() ? " of " + std::to_string(node.size()) : ""));
    return std::vector<Eigen::Vector3d>(count, Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
  }
  std::vector<Eigen::Vector3d> result;
  for (std::size_t i = 0; i < count; ++i) result.push_back(vector3Of(node[i], key + "[" + std::to_string(i) + "]", key, range));
  return result;
}

std::size_t YamlMap::listSize(const std::string& key) const {
  if (!node_ || !node_.IsMap()) return 0;
  const YAML::Node n = node_[key];
  return n && n.IsSequence() ? n.size() : 0;
}

std::optional<Eigen::Matrix<double, 6, 6>> YamlMap::optionalMatrix6(const std::string& key) {
  const std::optional<YAML::Node> found = valueOf(key, false);
  if (!found) return std::nullopt;
  const YAML::Node& node = *found;
  Eigen::Matrix<double, 6, 6> result = Eigen::Matrix<double, 6, 6>::Constant(std::numeric_limits<double>::quiet_NaN());
  const std::string shape = "expected six rows of six numbers, found ";
  if (!node.IsSequence() || node.size() != 6) {
    document_->addProblem(node.Mark(), pathOf(key), asWritten(node),
                          shape + kindOf(node) + (node.IsSequence() ? " of " + std::to_string(node.size()) : ""));
    return result;
  }
  for (std::size_t r = 0; r < 6; ++r) {
    const YAML::Node row = node[r];
    const std::string row_key = key + "[" + std::to_string(r) + "]";
    if (!row.IsSequence() || row.size() != 6) {
      document_->addProblem(row.Mark(), pathOf(row_key), asWritten(row),
                            "expected a row of six numbers, found " + kindOf(row) +
                                (row.IsSequence() ? " of " + std::to_string(row.size()) : ""));
      continue;
    }
    for (std::size_t c = 0; c < 6; ++c) {
      const std::string item_key = row_key + "[" + std::to_string(c) + "]";
      const std::optional<double> value = number(row[c], item_key);
      if (!value) continue;
      if (!std::isfinite(*value))
        document_->addProblem(row[c].Mark(), pathOf(item_key), row[c].Scalar(), "must be a finite number");
      else
        result(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = *value;
    }
  }
  return result;
}

int YamlMap::integer(const std::string& key, const Range& range) {
  const std::optional<YAML::Node> found = valueOf(key, true);
  if (!found) return 0;
  const YAML::Node& node = *found;
  document_->noteRange({pathOf(key), range, "", true});
  const std::optional<double> value = number(node, key);
  if (!value) return 0;
  if (!std::isfinite(*value) || std::floor(*value) != *value) {
    document_->addProblem(node.Mark(), pathOf(key), node.Scalar(), "must be a whole number");
    return 0;
  }
  // The range first, so that a large whole number is told the range it is outside of.
  const Range representable = Range::closed(std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
  for (const Range& r : {range, representable}) {
    if (!r.contains(*value)) {
      document_->addProblem(node.Mark(), pathOf(key), node.Scalar(), r.describe(""));
      return 0;
    }
  }
  return static_cast<int>(*value);
}

std::string YamlMap::choice(const std::string& key, const std::vector<std::string>& options) {
  const std::optional<YAML::Node> found = valueOf(key, true);
  if (!found) return "";
  const YAML::Node& node = *found;
  std::string list;
  for (const std::string& o : options) list += (list.empty() ? "" : ", ") + o;
  if (!node.IsScalar()) {
    document_->addProblem(node.Mark(), pathOf(key), asWritten(node),
                          "expected one of " + list + ", found " + kindOf(node));
    return "";
  }
  for (const std::string& o : options)
    if (node.Scalar() == o) return o;
  document_->addProblem(node.Mark(), pathOf(key), node.Scalar(), "must be one of " + list);
  return "";
}

std::vector<std::string> YamlMap::textList(const std::string& key) {
  std::vector<std::string> texts;
  const std::optional<YAML::Node> found = valueOf(key, true);
  if (!found) return texts;
  if (!found->IsSequence() || found->size() == 0) {
    document_->addProblem(found->Mark(), pathOf(key), asWritten(*found), "expected a non-empty list of texts, found " + kindOf(*found));
    return texts;
  }
  for (std::size_t i = 0; i < found->size(); ++i) {
    const YAML::Node item = (*found)[i];
    const std::string path = pathOf(key) + "[" + std::to_string(i) + "]";
    if (!item.IsScalar()) document_->addProblem(item.Mark(), path, asWritten(item), "must be a text");
    else if (std::find(texts.begin(), texts.end(), item.Scalar()) != texts.end())
      document_->addProblem(item.Mark(), path, item.Scalar(), "is named twice");
    else texts.push_back(item.Scalar());
  }
  return texts;
}

std::vector<std::string> YamlMap::choiceList(const std::string& key, const std::vector<std::string>& options) {
  std::vector<std::string> chosen;
  const std::optional<YAML::Node> found = valueOf(key, true);
  if (!found) return chosen;
  std::string list;
  for (const std::string& o : options) list += (list.empty() ? "" : ", ") + o;
  if (!found->IsSequence() || found->size() == 0) {
    document_->addProblem(found->Mark(), pathOf(key), asWritten(*found),
                          "expected one of " + list + ", or a non-empty list of them, found " + kindOf(*found));
    return chosen;
  }
  for (std::size_t i = 0; i < found->size(); ++i) {
    const YAML::Node item = (*found)[i];
    const std::string path = pathOf(key) + "[" + std::to_string(i) + "]";
    const auto match = std::find(options.begin(), options.end(), item.IsScalar() ? item.Scalar() : std::string());
    if (!item.IsScalar() || match == options.end()) {
      document_->addProblem(item.Mark(), path, asWritten(item), "must be one of " + list);
    } else if (std::find(chosen.begin(), chosen.end(), *match) != chosen.end()) {
      document_->addProblem(item.Mark(), path, item.Scalar(), "is named twice");
    } else {
      chosen.push_back(*match);
    }
  }
  return chosen;
}

YamlMap YamlMap::map(const std::string& key) {
  known_.insert(key);
  if (node_.IsMap() && set_aside_.count(key) == 0) {
    for (const auto& entry : node_) {
      if (!entry.first.IsScalar() || entry.first.Scalar() != key) continue;
      if (entry.second.IsMap()) {
        YamlMap child(document_, entry.second, pathOf(key), entry.first.Mark());
        child.sources_allowed_ = sources_allowed_;
        return child;
      }
      document_->addProblem(entry.first.Mark(), pathOf(key), asWritten(entry.second),
                            "expected a map of keys, found " + kindOf(entry.second));
      return YamlMap(document_, YAML::Node(), pathOf(key), entry.first.Mark());
    }
    document_->addProblem(mark_, pathOf(key), "", "missing required section");
  }
  return YamlMap(document_, YAML::Node(), pathOf(key), mark_);
}

std::vector<YamlMap> YamlMap::mapList(const std::string& key) {
  std::vector<YamlMap> items;
  const std::optional<YAML::Node> found = valueOf(key, true);
  if (!found) return items;
  if (!found->IsSequence() || found->size() == 0) {
    document_->addProblem(found->Mark(), pathOf(key), asWritten(*found),
                          "expected a non-empty list of maps, found " + kindOf(*found));
    return items;
  }
  for (std::size_t i = 0; i < found->size(); ++i) {
    const YAML::Node item = (*found)[i];
    const std::string item_path = pathOf(key) + "[" + std::to_string(i) + "]";
    if (!item.IsMap()) {
      document_->addProblem(item.Mark(), item_path, asWritten(item), "expected a map of keys, found " + kindOf(item));
      continue;
    }
    items.push_back(YamlMap(document_, item, item_path, item.Mark()));
  }
  return items;
}

void YamlMap::finish() {
  if (!node_.IsMap()) return;
  std::map<std::string, int> first_line;
  for (const auto& entry : node_) {
    if (!entry.first.IsScalar()) {
      document_->addProblem(entry.first.Mark(), path_, "", "a key must be a plain name");
      continue;
    }
    const std::string& key = entry.first.Scalar();
    const auto seen = first_line.find(key);
    if (seen != first_line.end()) {
      document_->addProblem(entry.first.Mark(), pathOf(key), "",
                            "duplicate key (first given on line " + std::to_string(seen->second) + ")");
      continue;
    }
    first_line[key] = entry.first.Mark().line + 1;
    if (known_.count(key) == 0) {
      std::string known;
      for (const std::string& k : known_) known += (known.empty() ? "" : ", ") + k;
      document_->addProblem(entry.first.Mark(), pathOf(key), "",
                            "unknown key (known here: " + known + ")");
    }
  }
}

}  // namespace hexbench::sim
