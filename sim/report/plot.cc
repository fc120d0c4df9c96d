#include "sim/report/plot.h"

#include <filesystem>
#include <optional>

#include "common/files.h"
#include "common/process.h"

namespace hexbench::sim {
namespace {

namespace fs = std::filesystem;

// A complete PNG: the signature first and the IEND chunk last (a file cut short by a full disk
// has the first and not the second).
bool isCompletePng(const fs::path& path) {
  const std::string content = readFile(path.string()).value_or("");
  const std::string signature("\x89PNG\r\n\x1a\n", 8);
  const std::string iend("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  return content.size() >= signature.size() + iend.size() && content.compare(0, 8, signature) == 0 &&
         content.compare(content.size() - iend.size(), iend.size(), iend) == 0;
}

}  // namespace

// gnuplot's version line, or nothing when it cannot be run; asked once per process.
const std::optional<std::string>& gnuplotProbe() {
  static const std::optional<std::string> probe = []() -> std::optional<std::string> {
    const ProgramResult r = runProgram({"gnuplot", "--version"});
    if (!r.succeeded()) return std::nullopt;
    std::string out = r.output;
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    return out;
  }();
  return probe;
}

bool gnuplotAvailable() { return gnuplotProbe().has_value(); }

const std::string& gnuplotVersion() {
  static const std::string missing = "not installed";
  return gnuplotAvailable() ? *gnuplotProbe() : missing;
}

std::string renderPlot(const Plot& plot, const std::string& folder) {
  const std::string data = plot.name + ".dat", script = plot.name + ".gp", png = plot.name + ".png";
  const fs::path dir(folder);
  std::string body = plot.script;
  for (std::size_t at = body.find("'DATA'"); at != std::string::npos; at = body.find("'DATA'", at))
    body.replace(at, 6, "'" + data + "'");
  writeFileAtomically((dir / data).string(), plot.data);
  writeFileAtomically((dir / script).string(),
                      "set terminal pngcairo noenhanced size 900,650\nset output '" + png + "'\n" + body);
  const ProgramResult run = runProgram({"gnuplot", script}, folder);
  fs::remove(dir / data);
  fs::remove(dir / script);
  if (!run.succeeded() || !isCompletePng(dir / png)) {
    fs::remove(dir / png);
    std::string output = run.output;
    while (!output.empty() && (output.back() == '\n' || output.back() == '\r')) output.pop_back();
    return "gnuplot did not produce " + png + (output.empty() ? "" : ": " + output);
  }
  return "";
}

}  // namespace hexbench::sim
