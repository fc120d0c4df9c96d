// Names a hostile user chooses reach gnuplot and the terminal as inert text: every kind that
// plots, run from a file whose name holds gnuplot's and the shell's substitutions, then rebuilt
// from its record.json, and a Monte Carlo study merged from its shards. Nothing may be run or
// expanded (no file the substitutions would make appears), each plot's title shows the name as it
// is, and the terminal sees no control character.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/sim/app/run_command.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using hexbench::testing::CommandRun;

const fs::path kSource = HEXBENCH_SOURCE_DIR;

// Backquotes (gnuplot and sh), $(...) (sh), a gnuplot macro, gnuplot's system(), a quote that
// would end a single-quoted string, and an escape sequence that would turn a terminal red.
const std::string kHostile = "_`touch BQ`$(touch DS)@TITLE system('touch SY')\x1b[31m";
// What each plot's title must show: the name up to the escape, as gnuplot writes it into SVG.
const std::string kShown = "`touch BQ`$(touch DS)@TITLE system(";
const char* const kMadeBySubstitution[] = {"BQ", "DS", "SY"};

// The default suite's scenarios of every kind that plots (a Monte Carlo study of 8 samples).
const char* const kPlotting[] = {"compensation_table", "elevation_sweep", "helix",      "hinge_sweep",  "lateral_stiffness",
                                 "modes",              "monte_carlo",     "notch_design", "repeatability", "resolution",
                                 "table3",             "workspace_xy"};

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class HostileNames : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hexbench_hostile_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "suite");
    for (const char* kind : kPlotting) {
      std::string text = readText(kSource / "scenarios" / (std::string(kind) + ".yaml"));
      const std::string from = "hexapod: hexapod.yaml";
      const std::size_t at = text.find(from);
      ASSERT_NE(at, std::string::npos) << kind;
      text.replace(at, from.size(), "hexapod: " + (kSource / "scenarios" / "hexapod.yaml").string());
      const std::size_t samples = text.find("samples: 200");
      if (samples != std::string::npos) text.replace(samples, 12, "samples: 8");
      std::ofstream(dir_ / "suite" / (kind + kHostile + ".yaml")) << text;
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  CommandRun run(const std::vector<std::string>& arguments) { return hexbench::testing::runHexbench(arguments, dir_.string()); }

  // Nothing a substitution would have made, anywhere under the test's folder.
  void expectNothingRan() {
    for (const auto& entry : fs::recursive_directory_iterator(dir_))
      for (const char* made : kMadeBySubstitution) EXPECT_NE(entry.path().filename().string(), made) << entry.path();
  }

  // Every result folder under `out` with the hostile name holds its plots, each titled with it.
  int expectPlotsShowTheName(const fs::path& out) {
    int plots = 0;
    for (const auto& folder : fs::directory_iterator(out)) {
      if (folder.path().filename().string().find(kShown) == std::string::npos) continue;
      for (const auto& file : fs::directory_iterator(folder.path())) {
        if (file.path().extension() != ".svg") continue;
        ++plots;
        EXPECT_THAT(readText(file.path()), HasSubstr(kShown)) << file.path();
        EXPECT_TRUE(fs::exists(fs::path(file.path()).replace_extension(".png"))) << file.path();
      }
    }
    return plots;
  }

  static void expectTerminalSafe(const CommandRun& r) {
    EXPECT_EQ(r.output.find('\x1b'), std::string::npos) << r.output;
    EXPECT_THAT(r.output, HasSubstr("system('touch SY')\\e[31m"));
  }

  fs::path dir_;
};

TEST_F(HostileNames, ThroughAFileNameARecordAndAMergeNothingRunsAndEveryTitleShowsTheName) {
  // Through the file name.
  const CommandRun first = run({"run", "suite", "--out", "out", "--jobs", "2"});
  ASSERT_EQ(first.exit_code, 0) << first.output;
  expectTerminalSafe(first);
  expectNothingRan();
  const int plots = expectPlotsShowTheName(dir_ / "out");
  EXPECT_GE(plots, int(std::size(kPlotting)));  // every kind draws one at least

  // Through each record.json.
  std::vector<std::string> records{"run"};
  for (const auto& folder : fs::directory_iterator(dir_ / "out"))
    if (fs::exists(folder.path() / "record.json")) records.push_back((folder.path() / "record.json").string());
  ASSERT_EQ(records.size(), std::size(kPlotting) + 1);
  records.insert(records.end(), {"--out", "rebuilt", "--jobs", "2"});
  const CommandRun rebuilt = run(records);
  ASSERT_EQ(rebuilt.exit_code, 0) << rebuilt.output;
  expectTerminalSafe(rebuilt);
  expectNothingRan();
  EXPECT_EQ(expectPlotsShowTheName(dir_ / "rebuilt"), plots);

  // Through the shards of the study and their merge.
  const std::string study = "suite/monte_carlo" + kHostile + ".yaml";
  for (const char* shard : {"1/2", "2/2"}) ASSERT_EQ(run({"run", study, "--shard", shard, "--out", "shards"}).exit_code, 0);
  std::vector<std::string> merge{"merge"};
  for (const auto& folder : fs::directory_iterator(dir_ / "shards"))
    if (folder.is_directory()) merge.push_back(folder.path().string());
  ASSERT_EQ(merge.size(), 3u);
  merge.insert(merge.end(), {"--out", "merged"});
  const CommandRun merged = run(merge);
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  expectTerminalSafe(merged);
  expectNothingRan();
  EXPECT_GE(expectPlotsShowTheName(dir_ / "merged"), 1);
}

}  // namespace
