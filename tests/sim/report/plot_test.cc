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

// gnuplot's substitutions, each in a title and a key: nothing runs, and the SVG shows every
// text as it is. Without the single-quoted form, the backquotes ran /bin/sh.
TEST_F(PlotRendering, EveryTextThroughGnuplotStringIsShownAsItIsAndRunsNothing) {
  const std::vector<std::string> texts = {"`touch BQ`", "$(touch DS)", "@TITLE", "system('touch SY')", "it's \"quoted\" \\ ",
                                          "two\nlines", "tab\tand\x01 control", "'; system(\"touch SQ\"); '",
                                          "platform's @TITLE", "10\" @TITLE", "back\\ @TITLE"};
  std::string script = "set key below\nplot ";
  for (std::size_t k = 0; k < texts.size(); ++k)
    script += std::string(k ? ", " : "") + "'DATA' using 1:2 with lines title " + gnuplotString(texts[k]);
  Plot plot = line("0 0\n1 1\n", script + "\n");
  plot.title = "title `touch BQ` @TITLE";
  const PlotOutcome outcome = renderPlot(plot, dir_.string(), "$(touch DS) system('touch SY')");
  ASSERT_EQ(outcome.status, PlotOutcome::Status::kDrawn) << outcome.message;
  EXPECT_EQ(files(), (std::vector<std::string>{"curve.png", "curve.svg"}));  // no BQ, DS, SY or SQ
  const std::string svg = readFile((dir_ / "curve.svg").string()).value_or("");
  for (const char* shown : {"`touch BQ`", "$(touch DS)", "@TITLE", "system('touch SY')", "'; system(\"touch SQ\"); '", "it's", "title `touch BQ` @TITLE",
                            "platform's @TITLE", "10\" @TITLE", "back\\ @TITLE",
                            "tab\\x09and\\x01 control", "lines"})
    EXPECT_NE(svg.find(shown), std::string::npos) << shown;
}

TEST(Plot, GnuplotStringIsSingleQuotedWithQuotesAndLinesJoinedIn) {
  EXPECT_EQ(gnuplotString("it's"), "'it'.\"\\047\".'s'");
  EXPECT_EQ(gnuplotString("'"), "\"\\047\"");
  EXPECT_EQ(gnuplotString("a\"b\\"), "'a'.\"\\042\".'b'.\"\\134\"");
  EXPECT_EQ(gnuplotString("a\nb"), "'a'.\"\\n\".'b'");
  EXPECT_EQ(gnuplotString("`x`\x1b"), "'`x`'.\"\\134\".'x1b'");
  EXPECT_EQ(gnuplotString(""), "''");
}

TEST(Plot, ADataLabelStaysOneFieldOfItsLine) {
  EXPECT_EQ(gnuplotDataLabel("legs[1].hinge_base.bending"), "\"legs[1].hinge_base.bending\"");
  EXPECT_EQ(gnuplotDataLabel("a \"b\"\nc"), "\"a 'b'\\x0ac\"");
  EXPECT_TRUE(hasFinitePoint("1 0.5 0 " + gnuplotDataLabel("x \"y\" z") + "\n"));
}

TEST(Plot, TheGateRefusesWhatCouldRunOrExpandText) {
  EXPECT_EQ(uninertPart("set title 'a `b` @c system(1)'\nplot 'DATA' using 1:2 title \"x\\n\"\n"), "");
  EXPECT_EQ(uninertPart("set title TITLE\nset key 'it''s'\n"), "");
  EXPECT_EQ(uninertPart("set key samplen 2\nset style fill solid\nplot 'DATA' title " + gnuplotString("<1 um | x") + "\n"), "");
  // A quote inside a string of the other kind: gnuplot's macro scanner miscounts it.
  EXPECT_EQ(uninertPart("x = 'a'.\"'\".'@M'\n"), "a single quote inside a double-quoted string");
  EXPECT_EQ(uninertPart("x = 'a\"b'\n"), "a double quote inside a single-quoted string");
  for (const char* bad : {"set title \"`id`\"\n", "set title `id`\n", "set title @M\n", "!id\n", "  !id\n",
                          "x = system('id')\n", "eval 'x'\n", "load 'f'\n", "call 'f'\n", "set title 'open\n",
                          "set title \"open\n", "shell\n",
                          // abbreviations, the full evaluate, and file names that are pipes
                          "sys 'id'\n", "syst('id')\n", "lo 'f'\n", "ca 'f'\n", "evaluate 'x'\n", "sa 'f'\n",
                          "set output '| id'\n", "set print '|id'\n", "plot '< id' using 1:2\n", "plot \"<id\"\n"})
    EXPECT_NE(uninertPart(bad), "") << bad;
  const PlotOutcome refused = renderPlot(line("0 0\n1 1\n", "set title \"`touch X`\"\nplot 'DATA' using 1:2\n"), "/nonexistent");
  EXPECT_EQ(refused.status, PlotOutcome::Status::kFailed);
  EXPECT_NE(refused.message.find("a backquote inside a double-quoted string"), std::string::npos) << refused.message;
}

}  // namespace
}  // namespace hexbench::sim
