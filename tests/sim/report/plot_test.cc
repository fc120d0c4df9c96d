#include "sim/report/plot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "common/files.h"

namespace hexbench::sim {
namespace {

namespace fs = std::filesystem;

TEST(Plot, APointIsALineOfAtLeastTwoFiniteNumbers) {
  EXPECT_TRUE(hasFinitePoint("1 2\n"));
  EXPECT_TRUE(hasFinitePoint("\n\n0.5 -3e-7 4\n"));
  EXPECT_TRUE(hasFinitePoint("1 nan\n2 3\n"));
  EXPECT_FALSE(hasFinitePoint(""));
  EXPECT_FALSE(hasFinitePoint("1\n2\n"));
  EXPECT_FALSE(hasFinitePoint("1 nan\n2 inf\n3 -nan\n"));
  EXPECT_FALSE(hasFinitePoint("1 2x\n"));
}

class PlotRendering : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!gnuplotAvailable()) GTEST_SKIP() << "gnuplot is not installed (./dev.sh test installs it)";
    dir_ = fs::temp_directory_path() / ("hexbench_plot_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Every file left in the folder.
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path dir_;
};

Plot line(const std::string& data, const std::string& script = "plot 'DATA' using 1:2 with lines\n") {
  return {"curve", "A curve", data, script};
}

TEST_F(PlotRendering, DrawsACompletePngAndSvgAndLeavesOnlyThem) {
  const PlotOutcome outcome = renderPlot(line("0 0\n1 1\n2 4\n"), dir_.string());
  EXPECT_EQ(outcome.status, PlotOutcome::Status::kDrawn) << outcome.message;
  EXPECT_EQ(files(), (std::vector<std::string>{"curve.png", "curve.svg"}));
  const std::string png = readFile((dir_ / "curve.png").string()).value_or("");
  ASSERT_GT(png.size(), 100u);
  EXPECT_EQ(png.substr(png.size() - 8, 4), "IEND");
  const std::string svg = readFile((dir_ / "curve.svg").string()).value_or("");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST_F(PlotRendering, DataWithoutAPointIsNotDrawnAndSaysWhy) {
  const PlotOutcome outcome = renderPlot(line("0 nan\n1 nan\n"), dir_.string());
  EXPECT_EQ(outcome.status, PlotOutcome::Status::kNoData);
  EXPECT_NE(outcome.message.find("no solve of it converged"), std::string::npos) << outcome.message;
  EXPECT_TRUE(files().empty());
}

TEST_F(PlotRendering, AScriptGnuplotRejectsIsAFailureWithItsMessage) {
  const PlotOutcome outcome = renderPlot(line("0 0\n1 1\n", "plot 'DATA' using 1:2 with no_such_style\n"), dir_.string());
  EXPECT_EQ(outcome.status, PlotOutcome::Status::kFailed);
  EXPECT_NE(outcome.message.find("gnuplot exited with status"), std::string::npos) << outcome.message;
  EXPECT_NE(outcome.message.find("no_such_style"), std::string::npos) << outcome.message;
  EXPECT_TRUE(files().empty());  // no PNG, and neither data nor script left behind
}

}  // namespace
}  // namespace hexbench::sim
