// Strict reading of YAML configuration files.
//
// Every key a program reads is asked for by name; whatever the file holds beyond that is an
// unknown key. Every problem (parse error, unknown key, missing key, wrong type, non-finite or
// out-of-range value) is collected with its file, line, column, dotted key and value, and the
// caller throws them all together with YamlDocument::throwIfProblems().
//
// Units come from the key's suffix through the one conversion table (common/units.h): a
// key `radius_mm` holds millimetres, and quantity() returns metres. Ranges are written in the
// key's own unit, so that messages speak the user's language.
//
// Any value may be written as `{value: V, assumption: "why"}` to record that it is an
// assumption rather than a figure from the paper; the reasons are collected with their keys.
// In a map that allows sources (requirements, references), `{value: V, source: "where from"}`
// records where a figure comes from.
//
// Any map may hold `include: FILE` (relative to the file that says it): the included file's
// top-level map is the base and the map's other keys override it, recursively for maps and
// wholesale for everything else. Missing files and include cycles are problems like any other,
// and every problem names the file its key actually came from.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/config_error.h"
#include "sim/config/assumption.h"

namespace hexbench::sim {

/// An accepted interval, in the unit of the key it applies to.
struct Range {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool lower_open = false;  // lower itself excluded
  bool upper_open = false;
  std::string reason;  // why these bounds (empty: none given)

  Range() = default;
  Range(double lower_bound, double upper_bound, bool lower_excluded = false, bool upper_excluded = false, std::string why = "")
      : lower(lower_bound), upper(upper_bound), lower_open(lower_excluded), upper_open(upper_excluded), reason(std::move(why)) {}

  static Range positive(double upper = std::numeric_limits<double>::infinity()) {
    return {0.0, upper, true, false};
  }
  static Range nonNegative(double upper = std::numeric_limits<double>::infinity()) {
    return {0.0, upper, false, false};
  }
  static Range closed(double lower, double upper) { return {lower, upper, false, false}; }
  static Range any() { return {}; }
  /// [lower, upper] with the reason a real hexapod lies inside, which refusals say.
  static Range physical(double lower, double upper, std::string why) { return {lower, upper, false, false, std::move(why)}; }

  bool contains(double value) const;
  /// "must be greater than 0 mm and at most 1e+05 mm", then the reason in parentheses
  std::string describe(const std::string& unit) const;
};

/// A number the reader read, with the range it was checked against (for the test that runs every
/// key at both ends of its range, and for anyone who wants to know what a file may hold).
struct RangeRead {
  std::string path;  // the key path as messages name it (a component as key[k])
  Range range;
  std::string unit;  // the unit symbol of the key ("mm", "N/m"; empty for a plain number)
  bool whole = false;
};

class YamlMap;

/// The largest configuration file read, bytes.
inline constexpr std::uintmax_t kMaxConfigFileSize = 16u << 20;

class YamlDocument {
 public:
  /// Reads and parses `path`. Parse errors, an empty file or a root that is not a map become
  /// problems; nothing is thrown here.
  static YamlDocument load(const std::string& path);
  /// Parses `text` as if it were the file `name` (for tests and inline documents).
  static YamlDocument parse(const std::string& text, const std::string& name);
  /// A document of a tree already parsed and resolved (no includes are followed), as if it were
  /// the file `name` (a Monte Carlo sample's hexapod, built from a scenario's).
  static YamlDocument fromTree(const YAML::Node& root, const std::string& name);

  /// The root map. Reading from it when the root is unusable yields nothing and adds nothing.
  YamlMap root();
  /// The document as read, its includes resolved (null when it could not be parsed).
  const YAML::Node& resolved() const { return root_; }

  const std::string& file() const { return file_; }
  /// The file a dotted key path was written in (an included one, or this document's).
  std::string fileOf(const std::string& key) const;
  const std::vector<ConfigProblem>& problems() const { return problems_; }
  const std::vector<Assumption>& assumptions() const { return assumptions_; }
  bool usable() const { return usable_; }
  /// Records a problem at `mark` of the file that key `key` came from.
  void addProblem(const YAML::Mark& mark, std::string key, std::string value, std::string message);
  /// Records a problem in a named file (for files reached through includes).
  void addProblemIn(const std::string& file, const YAML::Mark& mark, std::string key, std::string value,
                    std::string message);
  void addAssumption(Assumption assumption) { assumptions_.push_back(std::move(assumption)); }
  /// The source a `{value, source}` wrapper gave the key at `path`, or "".
  std::string sourceOf(const std::string& path) const;
  void addSource(const std::string& path, std::string source) { sources_[path] = std::move(source); }
  /// A data file the document's values name (a pose table), with the SHA-256 of what was read:
  /// the record keeps them, so that compare can tell when one changed.
  struct DataFile {
    std::string path, sha256;
  };
  void addDataFile(std::string path, std::string sha256) { data_files_.push_back({std::move(path), std::move(sha256)}); }
  const std::vector<DataFile>& dataFiles() const { return data_files_; }
  /// Takes over the problems of another document (a file this one refers to).
  void addProblems(const std::vector<ConfigProblem>& problems) {
    problems_.insert(problems_.end(), problems.begin(), problems.end());
  }
  /// Throws ConfigError with every problem collected so far, if there is one.
  void throwIfProblems() const;

  /// Every number read so far with its range, in reading order.
  const std::vector<RangeRead>& rangesRead() const { return ranges_read_; }
  void noteRange(RangeRead read) { ranges_read_.push_back(std::move(read)); }

 private:
  YamlDocument() = default;
  void parseText(const std::string& text);
  /// Where a file is included: the including file, the include line, its key path and value.
  struct IncludeSite {
    std::string file;
    YAML::Mark mark;
    std::string path, value;
  };
  /// Parses one file's text; problems go to `file`, or for an included file to the line that
  /// includes it, without any of the included file's content. Nothing when it is unusable.
  std::optional<YAML::Node> parseFile(const std::string& text, const std::string& file, const IncludeSite* site = nullptr);
  YAML::Node resolveIncludes(const YAML::Node& node, const std::string& file, const std::string& path,
                             std::vector<std::string>& stack);
  YAML::Node merge(const YAML::Node& base, const std::string& base_file, const YAML::Node& overlay,
                   const std::string& overlay_file, const std::string& path);
  std::string file_;
  std::map<std::string, std::string> origin_;  // dotted key path → file it came from
  std::vector<RangeRead> ranges_read_;
  YAML::Node root_;
  bool usable_ = false;
  std::vector<ConfigProblem> problems_;
  std::vector<Assumption> assumptions_;
  std::map<std::string, std::string> sources_;  // dotted key path → the source its wrapper gave
  std::vector<DataFile> data_files_;
};

/// One map of a document. Each accessor marks its key as known; finish() reports the rest.
/// Accessors return NaN (or an empty value) for a bad entry after recording the problem, so
/// that reading goes on and every problem of a file is found in one pass.
class YamlMap {
 public:
  /// A required number in the key's unit (from its suffix, or from `unit_key`'s suffix when
  /// given), returned in SI.
  double quantity(const std::string& key, const Range& range, const std::string& unit_key = "");
  /// As quantity(), or nothing when the key is absent.
  std::optional<double> optionalQuantity(const std::string& key, const Range& range,
                                         const std::string& unit_key = "");
  /// A required list of three numbers in the key's unit, returned in SI.
  Eigen::Vector3d vector3(const std::string& key, const Range& range);
  /// As vector3(), or nothing when the key is absent.
  std::optional<Eigen::Vector3d> optionalVector3(const std::string& key, const Range& range);
  /// A number or a non-empty list of numbers in the key's unit, in SI (paths "key[i]"); nothing
  /// when the key is absent.
  std::optional<std::vector<double>> optionalQuantities(const std::string& key, const Range& range);
  /// A list of exactly `count` lists of three numbers in the key's unit, in SI (paths
  /// "key[i][k]"); nothing when the key is absent and not `required` (then it is recorded).
  std::optional<std::vector<Eigen::Vector3d>> vector3List(const std::string& key, std::size_t count, const Range& range,
                                                          bool required);
  /// An optional 6×6 matrix written as six lists of six numbers (rows), in SI; each entry must
  /// be finite. Nothing when the key is absent.
  std::optional<Eigen::Matrix<double, 6, 6>> optionalMatrix6(const std::string& key);
  /// A required plain string.
  std::string text(const std::string& key);
  /// The length of the list at `key`: 0 when it is absent or not a list.
  std::size_t listSize(const std::string& key) const;
  /// True when `key` is present and holds a plain value (not a list or map).
  bool isScalar(const std::string& key) const;
  /// True when `key` is present and holds a list, inside a {value, ...} wrapper or not.
  bool holdsList(const std::string& key) const;
  /// Lets this map's values, and those of the maps read from it, carry `source` in their
  /// {value, ...} wrapper (sections of figures with a provenance: requirements, references).
  void allowSources() { sources_allowed_ = true; }
  /// Marks every key of this map as known (for a section whose reading was skipped because of
  /// problems reported elsewhere).
  void claimAll();
  /// A required whole number within range.
  int integer(const std::string& key, const Range& range);
  /// A required string that must be one of `options`.
  std::string choice(const std::string& key, const std::vector<std::string>& options);
  /// A required non-empty list of distinct strings, each one of `options`.
  std::vector<std::string> choiceList(const std::string& key, const std::vector<std::string>& options);
  /// A required non-empty list of plain texts, each named once.
  std::vector<std::string> textList(const std::string& key);
  /// A required sub-map; an unusable stand-in when it is missing or not a map.
  YamlMap map(const std::string& key);
  /// A required, non-empty list of maps, paths "key[i]".
  std::vector<YamlMap> mapList(const std::string& key);
  bool has(const std::string& key) const;
  /// The keys of this map in file order (for sections whose keys are names: tables, columns).
  std::vector<std::string> keys() const;
  /// False for the stand-in of a missing or malformed section.
  bool usable() const { return node_.IsMap(); }
  /// True for a map without keys (and for a stand-in).
  bool empty() const { return !node_.IsMap() || node_.size() == 0; }
  /// Marks `key` as known without reading it (for a key already reported otherwise).
  void claim(const std::string& key) { known_.insert(key); }
  /// Removes `key` from the document's resolved tree (so that a record or a tree rebuilt from it
  /// has it no more) and treats it as absent from now on, not unknown: an included file's key that
  /// the including file's own form replaces.
  void setAside(const std::string& key);
  /// Reports keys that were never asked for, and duplicated keys.
  void finish();

  /// Where `key` is written, or where this map starts when it is absent.
  YAML::Mark markOf(const std::string& key) const;
  /// Where the value of `key` is written (inside a {value, assumption} wrapper when there is
  /// one), or where this map starts when the key is absent.
  YAML::Mark valueMarkOf(const std::string& key) const;
  /// Dotted path of this map ("" for the root).
  const std::string& path() const { return path_; }
  /// Dotted path of a key of this map.
  std::string pathOf(const std::string& key) const;
  const YAML::Mark& mark() const { return mark_; }

 private:
  friend class YamlDocument;
  YamlMap(YamlDocument* document, YAML::Node node, std::string path, YAML::Mark mark)
      : document_(document), node_(std::move(node)), path_(std::move(path)), mark_(mark) {}
  /// The value node of `key` with an {value, assumption} wrapper removed; nothing when the
  /// key is absent (recorded as missing if `required`) or has no value (recorded).
  std::optional<YAML::Node> valueOf(const std::string& key, bool required);
  std::optional<double> number(const YAML::Node& node, const std::string& key);
  /// Three numbers of `node` (a list), at path `item_path`, in the unit of `unit_key`.
  Eigen::Vector3d vector3Of(const YAML::Node& node, const std::string& item_path, const std::string& unit_key,
                            const Range& range);

  YamlDocument* document_;
  YAML::Node node_;  // a map, or null for a stand-in
  std::string path_;
  YAML::Mark mark_;
  std::set<std::string> known_;
  std::set<std::string> set_aside_;
  bool sources_allowed_ = false;
};

}  // namespace hexbench::sim
