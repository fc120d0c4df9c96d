// Tests: tests/sim/app/record_diff_test.cc and cli_test.cc (compare after an input change).
#include "sim/app/record_diff.h"

#include <yaml-cpp/yaml.h>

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
  for (const auto& [key, value] : result) {
    const auto it = theirs.find(key);
    if (it == theirs.end() || it->second != value) out.push_back({key, it == theirs.end() ? "" : it->second, value, false});
  }
  for (const auto& [key, value] : reference)
    if (ours.count(key) == 0) out.push_back({key, value, "", false});
  const Json none = Json::object();
  const Json& a = result_record.contains("versions") ? result_record["versions"] : none;
  const Json& b = reference_record.contains("versions") ? reference_record["versions"] : none;
  for (auto it = a.begin(); it != a.end(); ++it) {
    if (it.key() == "gnuplot" || it.key() == "dirty") continue;  // gnuplot only draws; dirty is in the revision
    const std::string mine = versionText(*it), theirs_version = b.contains(it.key()) ? versionText(b[it.key()]) : "";
    if (mine != theirs_version)
      out.push_back({it.key() == "git_revision" ? "hexbench build" : it.key(), theirs_version, mine, true});
  }
  return out;
}

}  // namespace hexbench::sim
