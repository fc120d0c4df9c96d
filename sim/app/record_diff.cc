// Tests: tests/sim/app/record_diff_test.cc and cli_test.cc (compare after an input change).
#include "sim/app/record_diff.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <map>

#include "common/config_error.h"

namespace hexbench::sim {
namespace {

void flatten(const YAML::Node& node, const std::string& path, std::vector<std::pair<std::string, std::string>>& out) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      // A value with its reason ({value, assumption} or {value, source}) is that value, and its reason
      // a key of its own.
      const YAML::Node value = node["value"];
      if (value && (node["assumption"] || node["source"])) {
        flatten(value, path, out);
        for (const char* reason : {"assumption", "source"})
          if (const YAML::Node r = node[reason]) flatten(r, path + "." + reason, out);
        return;
      }
      for (const auto& item : node) flatten(item.second, (path.empty() ? "" : path + ".") + item.first.Scalar(), out);
      return;
    }
    case YAML::NodeType::Sequence:
      for (std::size_t k = 0; k < node.size(); ++k) flatten(node[k], path + "[" + std::to_string(k) + "]", out);
      return;
    case YAML::NodeType::Scalar:
      out.emplace_back(path, node.Scalar());
      return;
    case YAML::NodeType::Null:
      out.emplace_back(path, "null");
      return;
    case YAML::NodeType::Undefined:
      return;
  }
}

std::string documentOf(const Json& record) {
  const auto input = record.find("input");
  if (input == record.end() || !input->is_object()) return "";
  const auto document = input->find("document");
  return document != input->end() && document->is_string() ? document->get<std::string>() : "";
}

std::string versionText(const Json& value) { return value.is_string() ? value.get<std::string>() : value.dump(); }

// Two scalars that are the same: equal texts, or numbers equal as numbers.
bool same(const std::string& a, const std::string& b) {
  if (a == b) return true;
  char* end_a = nullptr;
  char* end_b = nullptr;
  const double x = std::strtod(a.c_str(), &end_a), y = std::strtod(b.c_str(), &end_b);
  return !a.empty() && !b.empty() && *end_a == '\0' && *end_b == '\0' && x == y;
}

bool describes(const std::string& key) {
  const auto endsWith = [&](const std::string& tail) {
    return key.size() >= tail.size() && key.compare(key.size() - tail.size(), tail.size(), tail) == 0;
  };
  return endsWith(".assumption") || endsWith(".source") || endsWith("description") || key == "description";
}

// The data files of a record's input: file name → SHA-256.
std::map<std::string, std::string> dataFiles(const Json& record) {
  std::map<std::string, std::string> out;
  const auto input = record.find("input");
  if (input == record.end() || !input->is_object() || !input->contains("files") || !(*input)["files"].is_array()) return out;
  for (const Json& f : (*input)["files"])
    if (f.is_object() && f.contains("path") && f.contains("sha256") && f["path"].is_string() && f["sha256"].is_string()) {
      const std::string path = f["path"].get<std::string>();
      out[path.substr(path.find_last_of('/') + 1)] = f["sha256"].get<std::string>();
    }
  return out;
}

}  // namespace

std::string InputDifference::text() const {
  const std::string from = reference.empty() ? "(none)" : reference, to = result.empty() ? "(none)" : result;
  return key + " " + from + " \u2192 " + to;
}

std::vector<std::pair<std::string, std::string>> flattenedYaml(const std::string& text, const std::string& label) {
  std::vector<std::pair<std::string, std::string>> out;
  try {
    flatten(YAML::Load(text), "", out);
  } catch (const YAML::Exception& e) {
    throw ConfigError({{label, 0, 0, "input.document", "", std::string("is not a YAML document: ") + e.what()}});
  }
  return out;
}

std::vector<InputDifference> inputDifferences(const Json& result_record, const Json& reference_record) {
  std::vector<InputDifference> out;
  const auto result = flattenedYaml(documentOf(result_record), "the results' record.json");
  const auto reference = flattenedYaml(documentOf(reference_record), "the references' record.json");
  std::map<std::string, std::string> theirs(reference.begin(), reference.end());
  std::map<std::string, std::string> ours(result.begin(), result.end());
  // In the order of the results' document, then what only the references' holds.
  const auto kindOf = [](const std::string& key) {
    return describes(key) ? InputDifference::Kind::kText : InputDifference::Kind::kValue;
  };
  for (const auto& [key, value] : result) {
    const auto it = theirs.find(key);
    if (it == theirs.end() || !same(it->second, value)) out.push_back({key, it == theirs.end() ? "" : it->second, value, kindOf(key)});
  }
  for (const auto& [key, value] : reference)
    if (ours.count(key) == 0) out.push_back({key, value, "", kindOf(key)});
  // The data files, by name: their SHA-256 (the first 12 digits said).
  const std::map<std::string, std::string> files = dataFiles(result_record), their_files = dataFiles(reference_record);
  const auto shortSha = [](const std::string& sha) { return sha.empty() ? std::string() : "sha256 " + sha.substr(0, 12); };
  for (const auto& [name, sha] : files) {
    const auto it = their_files.find(name);
    const std::string theirs_sha = it == their_files.end() ? "" : it->second;
    if (theirs_sha != sha) out.push_back({"data file " + name, shortSha(theirs_sha), shortSha(sha), InputDifference::Kind::kFile});
  }
  for (const auto& [name, sha] : their_files)
    if (files.count(name) == 0) out.push_back({"data file " + name, shortSha(sha), "", InputDifference::Kind::kFile});
  const Json none = Json::object();
  const Json& a = result_record.contains("versions") ? result_record["versions"] : none;
  const Json& b = reference_record.contains("versions") ? reference_record["versions"] : none;
  // Every version either record names; the revision with "-dirty" when its tree had changes (two
  // dirty builds of one revision look the same here, though their trees may differ).
  const auto revision = [](const Json& versions) {
    if (!versions.contains("git_revision")) return std::string();
    std::string r = versionText(versions["git_revision"]);
    if (versions.value("dirty", false) && r.find("-dirty") == std::string::npos) r += "-dirty";
    return r;
  };
  std::vector<std::string> keys;
  for (const Json* v : {&a, &b})
    for (auto it = v->begin(); it != v->end(); ++it)
      if (std::find(keys.begin(), keys.end(), it.key()) == keys.end()) keys.push_back(it.key());
  for (const std::string& key : keys) {
    if (key == "gnuplot" || key == "dirty") continue;  // gnuplot only draws; dirty goes with the revision
    const std::string mine = key == "git_revision" ? revision(a) : a.contains(key) ? versionText(a[key]) : "";
    const std::string theirs_version = key == "git_revision" ? revision(b) : b.contains(key) ? versionText(b[key]) : "";
    if (mine != theirs_version)
      out.push_back({key == "git_revision" ? "hexbench build" : key, theirs_version, mine, InputDifference::Kind::kBuild});
  }
  return out;
}

}  // namespace hexbench::sim
