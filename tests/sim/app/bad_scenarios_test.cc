// Every file in tests/data/bad_scenarios/ is a malformed scenario; EXPECTED.tsv names the
// message each must produce. None may crash: each must exit with code 2, naming its file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "tests/sim/app/run_command.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kFolder = fs::path(HEXBENCH_SOURCE_DIR) / "tests" / "data" / "bad_scenarios";

std::map<std::string, std::string> expectations() {
  std::map<std::string, std::string> out;
  std::ifstream in(kFolder / "EXPECTED.tsv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    out[line.substr(0, tab)] = line.substr(tab + 1);
  }
  return out;
}

TEST(BadScenarios, EachExitsWithTwoAndItsMessage) {
  const auto expected = expectations();
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kFolder)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const std::string name = entry.path().filename().string();
    const auto it = expected.find(name);
    ASSERT_NE(it, expected.end()) << name << " has no line in EXPECTED.tsv";
    const hexbench::testing::CommandRun run =
        hexbench::testing::runHexbench(std::vector<std::string>{"check", entry.path().string()});
    const std::string& output = run.output;
    ASSERT_TRUE(run.exited) << name << " crashed:\n" << output;
    EXPECT_EQ(run.exit_code, 2) << name << "\n" << output;
    EXPECT_THAT(output, HasSubstr(it->second)) << name;
    EXPECT_THAT(output, HasSubstr(".yaml")) << name << ": the message must name the file";
  }
  EXPECT_GE(files, 20);
  EXPECT_EQ(static_cast<std::size_t>(files), expected.size()) << "EXPECTED.tsv lists a file that is not there";
}

}  // namespace
