// Reading and drawing distributions on numbers addressed by key path (key_distributions.h).
#include "sim/kinds/key_distributions.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "common/text.h"
#include "common/units.h"
#include "kinematics/geometry.h"
#include "sim/config/hexapod_reader.h"
#include "sim/config/hexapod_variation.h"

namespace hexbench::sim {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* nameOf(Distribution d) {
  switch (d) {
    case Distribution::kNormal: return "normal";
    case Distribution::kTruncatedNormal: return "truncated_normal";
    case Distribution::kUniform: return "uniform";
  }
  return "";
}

double Input::draw(RandomStream& rng) const {
  switch (distribution) {
    case Distribution::kNormal: return mean + spread * rng.normal();
    case Distribution::kTruncatedNormal:
      return spread == 0.0 ? mean : mean + spread * rng.truncatedNormal(lower / spread, upper / spread);
    case Distribution::kUniform: return rng.uniform(mean - spread, mean + spread);
  }
  return kNaN;
}

std::string unitSymbol(const std::string& key) {
  const std::optional<units::UnitSuffix> u = units::unitOfKey(key);
  return u ? std::string(u->symbol) : "";
}

double unitFactor(const std::string& key) {
  const std::optional<units::UnitSuffix> u = units::unitOfKey(key);
  return u ? u->to_si : 1.0;
}

std::string dimensionOf(const std::string& symbol) {
  for (const char* length : {"mm", "µm", "nm", "m"})
    if (symbol == length) return "length";
  for (const char* angle : {"deg", "rad", "mrad", "µrad", "arcsec"})
    if (symbol == angle) return "angle";
  return symbol;
}

double standardDeviationOf(const Input& input) {
  return input.distribution == Distribution::kUniform ? input.spread / std::sqrt(3.0) : input.spread;
}

namespace {

// A mean, limit or spread is in the unit of the key it varies; whatever it is, it stays within the
// largest magnitude any key of a hexapod file may have (a stiffness of 1e13 N/m). Whether the
// values it gives are valid is the strict reader's to say, before any sampling.
const Range kAmountRange = Range::physical(-1e13, 1e13, "within the largest magnitude a hexapod key may have");
const Range kSpreadRange = Range::physical(0.0, 1e13, "within the largest magnitude a hexapod key may have");

// A spread or limit as written: in the varied key's unit, or a percentage of each value's mean.
struct Amount {
  double value = 0.0;
  bool percent = false;
  std::string key;  // as written, e.g. sigma_um
  double of(double mean) const { return percent ? value / 100.0 * std::abs(mean) : value; }
};

// The one key of `entry` that starts with `prefix` (sigma_, half_width_, lower_, upper_, mean_),
// in the unit of the varied key `key` or (where `percent_allowed`) in percent. Nothing when no
// key starts with it, or when it is bad (said).
std::optional<Amount> amountKey(KindInput& in, YamlMap& entry, const std::string& prefix, const std::string& key,
                                const Range& range, bool percent_allowed) {
  std::vector<std::string> found;
  for (const std::string& k : entry.keys())
    if (k.rfind(prefix, 0) == 0) found.push_back(k);
  if (found.empty()) return std::nullopt;
  for (const std::string& k : found) entry.claim(k);
  if (found.size() > 1) {
    in.problem(entry, found[1], entry.isScalar(found[1]) ? entry.text(found[1]) : "",
               "give " + prefix + "<unit> once (also " + found[0] + ")");
    return std::nullopt;
  }
  const std::string& name = found[0];
  const std::string suffix = name.substr(prefix.size());
  Amount a;
  a.key = name;
  if (suffix == "percent" && percent_allowed) {
    const std::optional<double> percent = entry.optionalQuantity(name, range);
    if (!percent || !std::isfinite(*percent)) return std::nullopt;
    a.value = *percent;
    a.percent = true;
    return a;
  }
  const std::string own = unitSymbol(name), keys = unitSymbol(key);
  if (suffix == "percent" || (own.empty() && !keys.empty()) || dimensionOf(own) != dimensionOf(keys) ||
      (own.empty() && suffix != "value")) {
    const std::string value = entry.isScalar(name) ? entry.text(name) : "";
    const std::string allowed = keys.empty() ? prefix + "value (" + key + " has no unit)" : prefix + "<unit> in " + keys + " or a unit of the same kind";
    in.problem(entry, name, value,
               "is not in a unit of " + key + (keys.empty() ? "" : " (" + keys + ")") + ": give " + allowed +
                   (percent_allowed ? ", or " + prefix + "percent" : ""));
    return std::nullopt;
  }
  const std::optional<double> si = entry.optionalQuantity(name, range);
  if (!si || !std::isfinite(*si)) return std::nullopt;
  a.value = *si / unitFactor(key);
  return a;
}

// The nominal tree with every input at `value_of(input)` must read: said at the entry that varies
// the key the reader refuses (else at the vary list). With `keep`, the tree with the values
// written (and the legs entries they need) replaces it.
bool readsWith(KindInput& in, YamlMap& parameters, const std::string& list_key, std::vector<YamlMap>& entries, YAML::Node& tree,
               const std::vector<Input>& inputs, const std::function<double(const Input&)>& value_of,
               const std::string& what, bool keep = false) {
  YAML::Node copy = YAML::Clone(tree);
  for (const Input& input : inputs) writeValue(copy, input.path, value_of(input));
  YamlDocument document = YamlDocument::fromTree(copy, "the hexapod with " + what);
  YamlMap root = document.root();
  try {
    (void)readHexapodConfig(document, root);
  } catch (const kinematics::InvalidGeometry& e) {
    in.problem(parameters, list_key, "", "with " + what + " the hexapod is not valid: " + e.what());
    return false;
  }
  if (document.problems().empty()) {
    // A fresh tree the reader never touched (its lookups add hidden entries to what it reads),
    // which the sample threads then only clone. reset() rebinds the handle (assigning would
    // write through it).
    if (keep) tree.reset(withoutAliases(copy));
    return true;
  }
  const ConfigProblem& p = document.problems().front();
  const std::string key = keyPathOf(copy, p.key);
  for (const Input& input : inputs)
    if (key == input.path || key.rfind(input.path + "[", 0) == 0) {
      in.problem(entries[input.entry], "key", input.path,
                 "with " + what + " (" + formatNumber(value_of(input)) + ") the hexapod does not read: " + p.message);
      return false;
    }
  in.problem(parameters, list_key, p.value, "with " + what + " the hexapod does not read: " + key + ": " + p.message);
  return false;
}

// The numbers an entry's key path addresses, or why there are none.
Addressed addressedBy(const KindInput& in, const YAML::Node& tree, YamlMap& entry, const std::string& pattern, bool joints) {
  Addressed addressed = addressValues(tree, pattern);
  if (pattern.empty() && entry.has("key"))
    addressed.problem = "the key path is empty: give the number to vary, e.g. hinge.bending_stiffness_Nm_per_rad";
  // A symmetric key when another entry varies the joints: the layout is varied as joints.
  if (joints && !addressed.problem.empty() && pattern.rfind("geometry.", 0) == 0 && !addressesJoints(pattern) &&
      !in.context.hexapod.joints)
    addressed.problem += "; another entry varies geometry.joints, so the layout is varied as joints: vary its joints or "
                         "its symmetric keys, not both";
  // What the hexapod must meet and what it is compared with are the study's yardstick, not a
  // property of a sample: varying them would change no metric.
  if (pattern.rfind("requirements", 0) == 0 || pattern.rfind("references", 0) == 0) {
    addressed.problem = "'" + pattern + "' is a requirement or reference, the yardstick of the yields, not a property of "
                        "the hexapod a sample can vary";
    addressed.values.clear();
  }
  if (addressed.problem.empty())
    for (const AddressedValue& v : addressed.values)
      if (v.path.find(".value") != std::string::npos || v.path.find(".assumption") != std::string::npos) {
        addressed.problem = "'" + v.path + "': address the number itself, not the value inside its {value, assumption}";
        addressed.values.clear();
      }
  return addressed;
}

// The keys of an entry that do not belong to its distribution, said (and claimed).
void refuseOtherDistributionsKeys(KindInput& in, YamlMap& entry, Distribution distribution,
                                  const std::string& distribution_name) {
  const bool uniform = distribution == Distribution::kUniform;
  for (const std::string& k : entry.keys()) {
    const auto starts = [&](const char* prefix) { return k.rfind(prefix, 0) == 0; };
    std::string why;
    if (uniform && starts("sigma_")) why = "a uniform distribution takes half_width_<unit>, not a sigma";
    if (!uniform && starts("half_width_"))
      why = "a " + distribution_name + " distribution takes sigma_<unit>, not a half width";
    if (distribution != Distribution::kTruncatedNormal && (starts("lower_") || starts("upper_")))
      why = "only a truncated_normal distribution has limits (lower_<unit>, upper_<unit>)";
    if (!why.empty()) {
      entry.claim(k);
      in.problem(entry, k, entry.isScalar(k) ? entry.text(k) : "", why);
    }
  }
}

bool hasKeyStarting(const YamlMap& entry, const std::string& prefix) {
  for (const std::string& k : entry.keys())
    if (k.rfind(prefix, 0) == 0) return true;
  return false;
}

// An entry's mean, spread and (truncated) limits as written.
struct Amounts {
  std::optional<Amount> mean, spread, lower, upper;
};

Amounts readAmounts(KindInput& in, YamlMap& entry, Distribution distribution, const std::string& distribution_name,
                    const std::string& unit_key, std::size_t values) {
  Amounts a;
  a.mean = amountKey(in, entry, "mean_", unit_key, kAmountRange, false);
  if (a.mean && values > 1)
    in.problem(entry, a.mean->key, formatNumber(a.mean->value),
               "one mean for the " + std::to_string(values) +
                   " values the key addresses would put them all at one value: give each its own entry, or leave the "
                   "mean at each value's nominal");
  const std::string spread_prefix = distribution == Distribution::kUniform ? "half_width_" : "sigma_";
  a.spread = amountKey(in, entry, spread_prefix, unit_key, kSpreadRange, true);
  if (!a.spread && !entry.has(spread_prefix + "percent") && !hasKeyStarting(entry, spread_prefix))
    in.problem(entry, "", "", "a " + distribution_name + " distribution needs " + spread_prefix + "<unit> (in a unit of " +
                                 unit_key + ") or " + spread_prefix + "percent");
  if (distribution != Distribution::kTruncatedNormal) return a;
  a.lower = amountKey(in, entry, "lower_", unit_key, kAmountRange, true);
  a.upper = amountKey(in, entry, "upper_", unit_key, kAmountRange, true);
  for (const char* prefix : {"lower_", "upper_"})
    if (!hasKeyStarting(entry, prefix))
      in.problem(entry, "", "", std::string("a truncated_normal distribution needs ") + prefix + "<unit> (a deviation from the mean)");
  const std::optional<Amount>& lower = a.lower;
  const std::optional<Amount>& upper = a.upper;
  if (lower && upper && !(lower->value < 0.0 && upper->value > 0.0))
    in.problem(entry, lower->value >= 0.0 ? lower->key : upper->key,
               formatNumber(lower->value >= 0.0 ? lower->value : upper->value),
               "the truncation [" + formatNumber(lower->value) + ", " + formatNumber(upper->value) +
                   "] (deviations from the mean) excludes the mean: lower_ must be below 0 and upper_ above it");
  return a;
}

// One input per addressed value: its own spread and limits (a percentage is of its own mean).
void addInputs(KindInput& in, std::vector<Input>& inputs, YamlMap& entry, std::size_t entry_index, const std::string& pattern,
               const Addressed& addressed, Distribution distribution, const Amounts& a, const std::string& where,
               std::map<std::string, std::string>& seen) {
  const std::string unit_key = addressed.values.front().key;
  for (const AddressedValue& value : addressed.values) {
    Input input;
    input.path = value.path;
    input.key = value.key;
    input.nominal = value.nominal;
    input.distribution = distribution;
    input.mean = a.mean ? a.mean->value : value.nominal;
    input.where = where;
    input.entry = entry_index;
    if (seen.count(value.path))
      in.problem(entry, "key", pattern,
                 "'" + value.path + "' is varied already (" + seen[value.path] + "): vary each value once");
    seen[value.path] = where;
    const auto zero_percent = [&](const std::optional<Amount>& amount) {
      if (amount && amount->percent && input.mean == 0.0 && amount->value != 0.0)
        in.problem(entry, amount->key, formatNumber(amount->value),
                   "is a percentage of " + value.path + "'s mean, which is 0: give " +
                       amount->key.substr(0, amount->key.size() - 7) + "<unit> in a unit of " + unit_key);
    };
    zero_percent(a.spread);
    zero_percent(a.lower);
    zero_percent(a.upper);
    if (a.spread) input.spread = a.spread->of(input.mean);
    if (distribution == Distribution::kTruncatedNormal && a.lower && a.upper && a.lower->value < 0.0 && a.upper->value > 0.0) {
      input.lower = a.lower->of(input.mean);
      input.upper = a.upper->of(input.mean);
      const std::string truncation =
          "for " + value.path + " the truncation [" + formatNumber(input.lower) + ", " + formatNumber(input.upper) + "]";
      if (!(input.lower < 0.0 && input.upper > 0.0) && input.mean != 0.0)  // a percentage too small to be a number
        in.problem(entry, a.lower->key, formatNumber(a.lower->value), truncation + " leaves no room about the mean");
      const double mass = input.spread > 0.0 ? 0.5 * (std::erfc(-input.upper / input.spread / std::sqrt(2.0)) -
                                                       std::erfc(-input.lower / input.spread / std::sqrt(2.0)))
                                             : 1.0;
      if (input.lower < 0.0 && input.upper > 0.0 && mass < 1e-6)
        in.problem(entry, a.lower->key, formatNumber(a.lower->value),
                   truncation + " holds less than 1e-6 of the distribution (sigma " + formatNumber(input.spread) + ")");
    }
    inputs.push_back(input);
  }
}

// One `vary` entry: its key path, distribution and amounts, as inputs of the study.
void readVaryEntry(KindInput& in, const YAML::Node& tree, std::vector<Input>& inputs, YamlMap& entry, std::size_t entry_index, bool joints,
                   std::map<std::string, std::string>& seen) {
  const std::string pattern = entry.text("key");
  const std::string where = in.document.fileOf(entry.path()) + ":" + std::to_string(entry.mark().line + 1);
  const std::string distribution_name = entry.choice("distribution", {"normal", "truncated_normal", "uniform"});
  const Distribution distribution = distribution_name == "uniform"            ? Distribution::kUniform
                                    : distribution_name == "truncated_normal" ? Distribution::kTruncatedNormal
                                                                              : Distribution::kNormal;
  const Addressed addressed = addressedBy(in, tree, entry, pattern, joints);
  if (!addressed.problem.empty()) in.problem(entry, "key", pattern, addressed.problem);
  if (addressed.values.empty()) {
    for (const std::string& k : entry.keys()) entry.claim(k);  // only the key's problem is said
    return;
  }
  refuseOtherDistributionsKeys(in, entry, distribution, distribution_name);
  const Amounts amounts =
      readAmounts(in, entry, distribution, distribution_name, addressed.values.front().key, addressed.values.size());
  entry.claim("key");
  entry.finish();
  addInputs(in, inputs, entry, entry_index, pattern, addressed, distribution, amounts, where, seen);
}

}  // namespace

std::optional<KeyDistributions> readKeyDistributions(KindInput& in, const std::string& list_key,
                                                     const std::function<void(YamlMap&, std::size_t)>& before_each) {
  YamlMap& parameters = in.parameters;
  KeyDistributions d;
  d.entries = parameters.mapList(list_key);
  // Joints varied on a symmetric hexapod: the same layout in the joints form first.
  for (YamlMap& entry : d.entries)
    if (entry.isScalar("key") && addressesJoints(entry.text("key"))) d.joints = true;
  try {
    const YAML::Node plain = withoutAliases(in.context.hexapod_tree);
    d.tree = d.joints ? toJointsForm(plain, in.context.hexapod) : plain;
  } catch (const kinematics::InvalidGeometry& e) {
    in.problem(parameters, list_key, "", std::string("the hexapod's layout cannot be written as joints: ") + e.what());
    return std::nullopt;
  }
  std::map<std::string, std::string> seen;  // concrete path -> entry that gives it
  for (std::size_t i = 0; i < d.entries.size(); ++i) {
    if (before_each) before_each(d.entries[i], i);
    readVaryEntry(in, d.tree, d.inputs, d.entries[i], i, d.joints, seen);
  }
  if (!in.clean()) return std::nullopt;
  // The hexapod must read with every key at its mean, and at its mean plus about half its spread
  // (a whole-number key, a value beyond the reader's range): said now, not per sample. Tails
  // beyond the reader's range (a stiffness drawn negative) are the samples' own failures.
  // 0.5137: about half the spread, and not a whole number of it, so that a key that takes whole
  // numbers only (encoder counts) is found.
  if (!readsWith(in, parameters, list_key, d.entries, d.tree, d.inputs, [](const Input& i) { return i.nominal; },
                 "the varied keys written", true) ||
      !readsWith(in, parameters, list_key, d.entries, d.tree, d.inputs, [](const Input& i) { return i.mean; },
                 "every varied value at its mean") ||
      !readsWith(in, parameters, list_key, d.entries, d.tree, d.inputs,
                 [](const Input& i) { return i.mean + 0.5137 * i.spread; },
                 "every varied value at its mean plus about half its spread"))
    return std::nullopt;
  return d;
}

}  // namespace hexbench::sim
