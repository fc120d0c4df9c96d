#include "sim/app/runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <algorithm>
#include <map>
#include <sstream>

#include "common/files.h"
#include "sim/app/result_folder.h"
#include "sim/kinds/scenario.h"
#include "sim/report/golden.h"
#include "sim/report/plot.h"
#include "sim/report/progress.h"
#include "sim/report/record.h"
#include "tests/sim/app/run_command.h"

namespace hexbench::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;

const fs::path kSource = HEXBENCH_SOURCE_DIR;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Runner : public ::testing::Test {
 protected:
  void SetUp() override {
    // The process id keeps suites that run at the same time (a sanitizer build beside the
    // plain one) out of each other's folders.
    dir_ = fs::temp_directory_path() / ("hexbench_runner_test_" + std::to_string(getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::string scenario(const char* name) const { return (kSource / "scenarios" / name).string(); }
  fs::path dir_;
};

TEST_F(Runner, WritesCsvMarkdownJsonAndPng) {
  RunOptions options;
  options.out_dir = (dir_ / "out").string();
  const auto outcomes = runScenarios({scenario("stiffness.yaml"), scenario("workspace_xy.yaml")}, options);
  ASSERT_TRUE(outcomes[0].ok) << outcomes[0].summary;
  ASSERT_TRUE(outcomes[1].ok) << outcomes[1].summary;
  const fs::path s = dir_ / "out" / "stiffness";
  EXPECT_EQ(readText(s / "stiffness.csv").rfind("quantity,hexbench_N_per_um,reference_simulated_N_per_um,reference_measured_N_per_um,required_min_N_per_um,"
                                                    "meets_requirement,status\n", 0), 0u);
  EXPECT_THAT(readText(s / "report.md"), HasSubstr("| lateral x, platform free to rotate | 141.131 | 139.71 | 131.6 | 80.00 | yes | ok |"));
  // The note names both effects the analytic figure leaves out (with the default hinges the compliant
  // model is softer, 139.70 against 141.13 N/um; with bending at 100 times it is stiffer, 142.66).
  EXPECT_THAT(readText(s / "report.md"), HasSubstr("the hinges' bending, which stiffens the hexapod"));
  EXPECT_THAT(readText(s / "report.md"), HasSubstr("back-drive through the hinges' torsion, which softens each leg"));
  const Json record = Json::parse(readText(s / "record.json"));
  EXPECT_EQ(record["scenario"], "stiffness");
  EXPECT_EQ(record["kind"], "stiffness");
  // The revision this program was built from (fixed at build time), with a dirty flag.
  EXPECT_THAT(record["versions"]["git_revision"].get<std::string>(), MatchesRegex("[0-9a-f]{12}(-dirty)?|unknown"));
  for (const char* dependency : {"eigen", "yaml_cpp", "simbody", "nlohmann_json", "gnuplot"})
    EXPECT_FALSE(record["versions"][dependency].get<std::string>().empty()) << dependency;
  EXPECT_EQ(record["inputs"]["parameters"]["point_mm"], Json({0.0, 0.0, 0.0}));
  ASSERT_EQ(record["inputs"]["hexapod"]["legs"].size(), 6u);
  EXPECT_EQ(record["inputs"]["hexapod"]["legs"][0]["hinge_base"]["stiffness_matrix_SI"].size(), 6u);
  EXPECT_FALSE(record["assumptions"].empty());
  ASSERT_EQ(record["tables"].size(), 3u);
  EXPECT_EQ(record["tables"][0]["name"], "stiffness");
  EXPECT_EQ(record["tables"][0]["rows"][0][0], "lateral x, platform free to rotate");
  ASSERT_TRUE(gnuplotAvailable()) << "dev.sh installs gnuplot-nox";
  const std::string png = readText(dir_ / "out" / "workspace_xy" / "workspace.png");
  EXPECT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

TEST_F(Runner, AFailedScenarioLosesNothingElseAndLeavesNoPartialFiles) {
  const std::string bad = write("broken.yaml", "schema_version: 1\nkind: stiffness\nhexapod: " + (kSource / "scenarios/hexapod.yaml").string() +
                                                   "\nparameters: {point_mm: [0, 0]}\n");
  RunOptions options;
  options.out_dir = (dir_ / "out").string();
  fs::create_directories(dir_ / "out" / "stiffness");
  std::ofstream(dir_ / "out" / "stiffness" / "stale.csv") << "x,status\n1,ok\n";  // a table an earlier version wrote
  std::ofstream(dir_ / "out" / "stiffness" / kResultMarker) << "written by hexbench: scenario stiffness\n";
  // (Its marker lists no file: its record names what it wrote.)
  std::ofstream(dir_ / "out" / "stiffness" / "record.json")
      << R"({"scenario": "stiffness", "versions": {"hexbench": "0.1"}, "tables": [{"name": "stale"}]})";
  const auto outcomes = runScenarios({bad, scenario("stiffness.yaml")}, options);
  EXPECT_FALSE(outcomes[0].ok);
  EXPECT_TRUE(outcomes[0].user_error);
  EXPECT_THAT(outcomes[0].summary, HasSubstr("broken.yaml:4:24: parameters.point_mm = [...]: expected a list of three numbers"));
  EXPECT_TRUE(outcomes[1].ok);
  EXPECT_FALSE(fs::exists(dir_ / "out" / "broken"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "stiffness" / "stale.csv"));  // replaced as a whole
  // Nothing left behind, not even the run lock (the run that made it removes it while it holds it).
  for (const auto& entry : fs::directory_iterator(dir_ / "out"))
    EXPECT_NE(entry.path().filename().string()[0], '.') << "left behind: " << entry.path();
}

TEST_F(Runner, ResultsDoNotDependOnTheNumberOfJobs) {
  const std::vector<std::string> files = expandScenarioPaths({(kSource / "scenarios").string()});
  ASSERT_GE(files.size(), 4u);
  RunOptions one, two;
  one.out_dir = (dir_ / "one").string();
  two.out_dir = (dir_ / "two").string();
  two.jobs = 2;
  for (const RunOptions* options : {&one, &two})
    for (const ScenarioOutcome& o : runScenarios(files, *options)) EXPECT_TRUE(o.ok) << o.name << ": " << o.summary;
  const std::vector<std::string> differences = compareWithGolden(one.out_dir, two.out_dir);
  EXPECT_TRUE(differences.empty()) << differences.size() << " differences, the first: " << differences.front();
  EXPECT_EQ(readText(dir_ / "one" / "workspace_xy" / "workspace.csv"), readText(dir_ / "two" / "workspace_xy" / "workspace.csv"));
}

TEST_F(Runner, FoldersSkipHexapodDescriptionsAndMissingPathsAreErrors) {
  const std::vector<std::string> files = expandScenarioPaths({(kSource / "scenarios").string()});
  for (const std::string& f : files) EXPECT_THAT(f, ::testing::Not(HasSubstr("hexapod.yaml")));
  EXPECT_THAT([&] { (void)expandScenarioPaths({(dir_ / "nothing.yaml").string()}); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("nothing.yaml: no such file or folder")));
  // A scenario whose `kind` is misspelt is reported, not skipped as if it were a hexapod.
  fs::create_directories(dir_ / "typo");
  std::ofstream(dir_ / "typo" / "typo.yaml") << "schema_version: 1\nKind: stiffness\nhexapod: hexapod.yaml\nparameters: {}\n";
  std::ofstream(dir_ / "typo" / "fragment.yaml") << "hinge: {bending_stiffness_Nm_per_rad: 2e3}\n";  // an include
  EXPECT_THAT(expandScenarioPaths({(dir_ / "typo").string()}), ::testing::ElementsAre((dir_ / "typo" / "typo.yaml").string()));
}

TEST_F(Runner, AnEntryOfAFolderThatCannotBeReadIsReportedAndTheRestRuns) {
  const fs::path in = dir_ / "in";
  fs::create_directories(in / "folder.yaml");
  fs::copy_file(scenario("stiffness.yaml"), in / "stiffness.yaml");
  fs::copy_file(scenario("hexapod.yaml"), in / "hexapod.yaml");
  fs::create_symlink("nowhere.yaml", in / "broken.yaml");
  fs::create_symlink("loop_b.yaml", in / "loop_a.yaml");
  fs::create_symlink("loop_a.yaml", in / "loop_b.yaml");
  ASSERT_EQ(mkfifo((in / "pipe.yaml").c_str(), 0600), 0);  // read, it would block the batch
  RunOptions options;
  options.out_dir = (dir_ / "out").string();
  const std::vector<ScenarioOutcome> outcomes = runScenarios(expandScenarioPaths({in.string()}), options);
  std::map<std::string, std::string> failed;
  for (const ScenarioOutcome& o : outcomes) {
    if (o.ok) {
      EXPECT_EQ(o.name, "stiffness");
    } else {
      EXPECT_TRUE(o.user_error) << o.name;
      failed[o.name] = o.summary;
    }
  }
  ASSERT_EQ(outcomes.size(), 6u);  // hexapod.yaml is not a scenario
  EXPECT_THAT(failed["broken"], HasSubstr("broken.yaml: is a symbolic link to nothing"));
  EXPECT_THAT(failed["loop_a"], HasSubstr("Too many levels of symbolic links"));
  EXPECT_THAT(failed["pipe"], HasSubstr("is not a regular file"));
  EXPECT_THAT(failed["folder"], HasSubstr("is a folder, not a file"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "stiffness" / "stiffness.csv"));
}

TEST_F(Runner, InlineHexapodOverridesAnIncludedFile) {
  const std::string file = write("stiff.yaml", "schema_version: 1\nkind: stiffness\nhexapod:\n  include: " +
                                                   (kSource / "scenarios/hexapod.yaml").string() +
                                                   "\n  hinge: {axial_stiffness_N_per_m: 6.3e8}\nparameters: {point_mm: [0, 0, 0]}\n");
  const Scenario s = loadScenario(file);
  EXPECT_EQ(s.context.hexapod.hinge.parameters().stiffness(hinge::kAxial, hinge::kAxial), 6.3e8);
  EXPECT_EQ(s.context.hexapod.hinge.parameters().stiffness(hinge::kBendX, hinge::kBendX), 1.17e3);
  const ResultSet r = s.job->run();
  const ResultSet plain = loadScenario(scenario("stiffness.yaml")).job->run();
  // Twice the hinge, twice the stiffness.
  EXPECT_NEAR(r.tables[0].rows[0][1].number / plain.tables[0].rows[0][1].number, 2.0, 1e-12);  // measured exactly 0; the tolerance allows for rounding of the value

  const std::string typo = write("typo.yaml", "schema_version: 1\nkind: stiffness\nhexapod:\n  include: " +
                                                  (kSource / "scenarios/hexapod.yaml").string() +
                                                  "\n  hinge: {axial_stifness_N_per_m: 6.3e8}\nparameters: {point_mm: [0, 0, 0]}\n");
  try {
    loadScenario(typo);
    FAIL();
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].file, typo);  // the override's own file and line
    EXPECT_EQ(e.problems()[0].line, 5);
    EXPECT_EQ(e.problems()[0].key, "hexapod.hinge.axial_stifness_N_per_m");
  }
}

TEST_F(Runner, ANotchHingeReplacesTheIncludedStiffness) {
  // docs/reference.md's example: the Ti-6Al-4V notch hinge that notch_design finds, over the
  // default file.
  const std::string head = "schema_version: 1\nkind: stiffness\nhexapod:\n  include: " +
                           (kSource / "scenarios/hexapod.yaml").string() +
                           "\n  hinge:\n    material: Ti-6Al-4V\n"
                           "    notch: {radius_mm: 50, min_thickness_mm: 3.199, width_mm: 56.11}\n";
  const std::string removed =
      "    axial_stiffness_N_per_m: ~\n    bending_stiffness_Nm_per_rad: ~\n    torsion_stiffness_Nm_per_rad: ~\n"
      "    shear_stiffness_N_per_m: ~\n    stress_at_limit_MPa: ~\n    throat_area_mm2: ~\n"
      "    torsion_section_modulus_mm3: ~\n";
  const std::string tail = "parameters: {point_mm: [0, 0, 0]}\n";
  const Scenario s = loadScenario(write("notch.yaml", head + removed + tail));
  const hinge::HingeModel& h = s.context.hexapod.hinge;
  // The rounded dimensions give the targets to 1e-4 (the designed ones give them to 1e-9).
  EXPECT_NEAR(h.parameters().stiffness(hinge::kAxial, hinge::kAxial) / 3.15e8, 1.0, 1e-3);
  EXPECT_NEAR(h.parameters().stiffness(hinge::kBendY, hinge::kBendY) / 1.17e3, 1.0, 1e-3);
  EXPECT_EQ(h.parameters().material.name, "Ti-6Al-4V");
  EXPECT_NEAR(h.vonMisesAtStop() / 1e6, 537.4, 0.5);  // notch_design's figure for this hinge

  // Without removing them: the including file's notch replaces the included stiffness and stress
  // keys all the same (issue 25), to the same hinge.
  const Scenario kept = loadScenario(write("kept.yaml", head + tail));
  EXPECT_EQ(kept.context.hexapod.hinge.parameters().stiffness.matrix(), h.parameters().stiffness.matrix());
  EXPECT_EQ(kept.context.hexapod.hinge.vonMisesAtStop(), h.vonMisesAtStop());
  // In one file, a notch and a stiffness key conflict, each reported.
  try {
    loadScenario(write("conflict.yaml", head + "    shear_stiffness_N_per_m: 1.0e8\n    stress_at_limit_MPa: 574\n" + tail));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.problems().size(), 2u);
    EXPECT_THAT(e.what(), HasSubstr("give either notch or this key, not both"));
  }
}

TEST_F(Runner, NotchDesignFindsTheTitaniumHingeAndSaysWhySteelFails) {
  const Scenario s = loadScenario(scenario("notch_design.yaml"));
  const ResultSet r = s.job->run();
  ASSERT_EQ(r.tables.size(), 2u);
  const ResultTable& best = r.tables[0];
  ASSERT_EQ(best.rows.size(), 2u);
  EXPECT_EQ(best.rows[0][0].text, "17-4PH");
  EXPECT_THAT(best.status[0], HasSubstr("safety factor of 1.18 at the stop, below the required 1.4"));
  EXPECT_EQ(best.status[1], "ok");
  EXPECT_NEAR(best.rows[1][9].number, 1.638, 0.001);  // Ti-6Al-4V safety factor; figure as printed; measured 4.0e-4
  // Targets default to the hexapod file's hinge: the bending to the bisection's 1e-12 in the
  // throat (measured 2.1e-13), the axial by the width it sets (measured 2.2e-16).
  EXPECT_NEAR(best.rows[1][4].number / 1.17e3, 1.0, 3e-12);
  EXPECT_NEAR(best.rows[1][5].number / 3.15e8, 1.0, 5e-15);
  // The trade-off: the small radii have no design (the width the axial target sets comes down
  // to the throat's size, and the other notch's stiff axis with it), then the safety factor grows
  // with the radius, and the best design is the last row.
  const ResultTable& scan = r.tables[1];
  ASSERT_EQ(scan.rows.size(), 24u);
  for (std::size_t m = 0; m < 2; ++m) {
    std::size_t first = 0;
    while (first < 12 && scan.rows[12 * m + first][5].number == 0.0) {
      EXPECT_THAT(scan.status[12 * m + first], HasSubstr("gives the wanted bending at the width the axial stiffness sets"));
      ++first;
    }
    EXPECT_EQ(first, m == 0 ? 6u : 5u);  // 17-4PH from 8.4 mm, Ti-6Al-4V from 5.9 mm
    for (std::size_t k = first + 1; k < 12; ++k) EXPECT_GT(scan.rows[12 * m + k][5].number, scan.rows[12 * m + k - 1][5].number);
    EXPECT_EQ(scan.rows[12 * m + 11][5].number, best.rows[m][9].number);
  }

  ASSERT_EQ(r.plots.size(), 1u);
  // The notes are whole (they were once cut at 640 bytes): the last sentence of the comparison
  // with the paper is there, and so is the one about the radius bound that follows it.
  EXPECT_THAT(best.notes, HasSubstr("against yield / 1.4 (the hexapod's requirement (paper section 3))"));
  EXPECT_THAT(best.notes, HasSubstr("Best design at the largest radius allowed (17-4PH, Ti-6Al-4V)"));
  // Bounds where no radius meets the stiffness: every row says why, and there is no plot.
  std::string text = readText(scenario("notch_design.yaml"));
  text.replace(text.find("thickness_min_mm: 0.2"), 21, "thickness_min_mm: 10");
  text.replace(text.find("hexapod: hexapod.yaml"), 21, "hexapod: " + (kSource / "scenarios/hexapod.yaml").string());
  const ResultSet none = loadScenario(write("none.yaml", text)).job->run();
  EXPECT_TRUE(none.plots.empty());
  for (const std::string& status : none.tables[0].status) EXPECT_THAT(status, HasSubstr("no throat thickness within [0.01, 0.02] m"));
  for (const std::string& status : none.tables[1].status) EXPECT_THAT(status, HasSubstr("at this radius"));

  const std::string inverted = write("inverted.yaml", "schema_version: 1\nkind: notch_design\nhexapod: " +
                                                          (kSource / "scenarios/hexapod.yaml").string() +
                                                          "\nparameters:\n  radius_min_mm: 50\n  radius_max_mm: 1\n"
                                                          "  thickness_min_mm: 0.2\n  thickness_max_mm: 20\n"
                                                          "  width_min_mm: 1\n  width_max_mm: 100\n  radii: 12\n");
  try {
    loadScenario(inverted);
    FAIL();
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].line, 6);
    EXPECT_THAT(e.problems()[0].format(), HasSubstr("parameters.radius_max_mm = 1 mm: must not be below radius_min_mm (50 mm)"));
  }
}

TEST_F(Runner, CompareReportsDifferencesBeyondTheDeclaredTolerance) {
  RunOptions options;
  options.out_dir = (dir_ / "out").string();
  runScenarios({scenario("stiffness.yaml")}, options);
  const std::string golden = (dir_ / "golden").string();
  const Scenario s = loadScenario(scenario("stiffness.yaml"));
  const ResultSet r = s.job->run();
  const std::vector<std::string> first = updateGolden(golden, "stiffness", r.tables);
  EXPECT_EQ(first[0], "stiffness/stiffness.csv: new reference (6 rows)");
  EXPECT_EQ(updateGolden(golden, "stiffness", r.tables)[0], "stiffness/stiffness.csv: unchanged");
  ResultSet moved = r;
  moved.tables[0].rows[0][1].number += 1e-9;  // within the 1e-6 N/um tolerance
  moved.tables[0].rows[1][1].number += 1.0;   // beyond it
  const std::vector<std::string> changed = updateGolden(golden, "stiffness", moved.tables);
  EXPECT_EQ(changed[0], "stiffness/stiffness.csv: 1 cells changed beyond tolerance, 1 within it");
  EXPECT_THAT(changed[1], HasSubstr("row 2 column hexbench_N_per_um"));
  updateGolden(golden, "stiffness", r.tables);
  EXPECT_TRUE(compareWithGolden(options.out_dir, golden).empty());

  // Within tolerance (1e-6 N/µm + 1e-9 relative) and beyond it.
  const fs::path csv = dir_ / "golden" / "stiffness" / "stiffness.csv";
  std::string text = readText(csv);
  const std::string row = "\"lateral x, platform free to rotate\",";
  ASSERT_NE(text.find(row), std::string::npos);
  const auto at = text.find(row) + row.size();
  const std::string original = text;
  const double value = std::stod(text.substr(at, text.find(',', at) - at));
  std::ofstream(csv) << text.replace(at, text.find(',', at) - at, std::to_string(value + 5e-7));
  EXPECT_TRUE(compareWithGolden(options.out_dir, golden).empty());
  text = original;
  std::ofstream(csv) << text.replace(at, text.find(',', at) - at, "139.71");
  const std::vector<std::string> d = compareWithGolden(options.out_dir, golden);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_THAT(d[0], HasSubstr("stiffness/stiffness.csv row 1 column hexbench_N_per_um: 141.13"));
  EXPECT_THAT(d[0], HasSubstr("reference 139.71"));
  fs::remove(dir_ / "out" / "stiffness" / "stiffness_matrix_forces.csv");
  EXPECT_THAT(compareWithGolden(options.out_dir, golden), ::testing::Contains(HasSubstr("stiffness_matrix_forces.csv: missing from")));
  // A result table that has no reference is reported, not silently left unchecked.
  std::ofstream(dir_ / "out" / "stiffness" / "extra.csv") << "a,status\n1,ok\n";
  EXPECT_THAT(compareWithGolden(options.out_dir, golden),
              ::testing::Contains(HasSubstr("stiffness/extra.csv: no reference in " + golden)));
}

// A scenario's `tolerances:` reach the golden tolerance file with their file and line; a table
// or column the scenario does not write is an error there, and nothing is written.
TEST_F(Runner, AScenarioDeclaresItsOwnTolerances) {
  const std::string hexapod = (kSource / "scenarios/hexapod.yaml").string();
  const std::string file = write("stiff.yaml", "schema_version: 1\nkind: stiffness\nhexapod: " + hexapod +
                                                   "\ntolerances:\n  stiffness:\n    hexbench_N_per_um: {abs: 0.01, rel: 1e-4}\n"
                                                   "solver: {step_tolerance_m: 1e-13}\nparameters: {point_mm: [0, 0, 0]}\n");
  const Scenario s = loadScenario(file);
  EXPECT_EQ(s.context.solver.step_tolerance, 1e-13);
  ASSERT_EQ(s.context.tolerances.size(), 1u);
  RunOptions options;
  options.out_dir = (dir_ / "out").string();
  options.update_golden = true;
  options.golden_dir = (dir_ / "golden").string();
  const auto outcomes = runScenarios({file}, options);
  ASSERT_TRUE(outcomes[0].ok) << outcomes[0].summary;
  const std::string tolerances = readText(dir_ / "golden" / "stiff" / "stiffness.tolerances.csv");
  EXPECT_THAT(tolerances, HasSubstr("hexbench_N_per_um,0.01,0.0001,"));
  EXPECT_THAT(tolerances, HasSubstr(",scenario " + file + ":6,0.01,0.0001\n"));
  // The residual was measured by the second, tighter solve.
  EXPECT_THAT(tolerances, ::testing::Not(HasSubstr(",,scenario")));

  const std::string bad = write("bad.yaml", "schema_version: 1\nkind: stiffness\nhexapod: " + hexapod +
                                                "\ntolerances:\n  stifness:\n    hexbench_N_per_um: {abs: 0.01}\n"
                                                "  stiffness:\n    hexbench_N_per_m: {rel: 1e-4}\n    quantity: {abs: 1}\n"
                                                "parameters: {point_mm: [0, 0, 0]}\n");
  options.update_golden = false;
  const auto failed = runScenarios({bad}, options);
  ASSERT_FALSE(failed[0].ok);
  EXPECT_TRUE(failed[0].user_error);
  EXPECT_THAT(failed[0].summary, HasSubstr("tolerances.stifness.hexbench_N_per_um"));
  EXPECT_THAT(failed[0].summary, HasSubstr("this scenario writes no such table; its tables: stiffness, stiffness_matrix_forces, stiffness_matrix_moments"));
  EXPECT_THAT(failed[0].summary, HasSubstr(":9"));
  EXPECT_THAT(failed[0].summary, HasSubstr("table stiffness has no such column"));
  EXPECT_THAT(failed[0].summary, HasSubstr("a column of text is compared exactly"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "bad"));
  // Strict keys: a tolerance without abs or rel, an unknown key, a negative value.
  const std::string keys = write("keys.yaml", "schema_version: 1\nkind: stiffness\nhexapod: " + hexapod +
                                                  "\ntolerances:\n  stiffness:\n    hexbench_N_per_um: {}\n"
                                                  "    analytic_ideal_hinges_N_per_um: {absolute: 1}\n    x: {rel: -1}\n"
                                                  "parameters: {point_mm: [0, 0, 0]}\n");
  try {
    loadScenario(keys);
    FAIL();
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_THAT(what, HasSubstr("give abs (in the column's unit), rel (a fraction), or both"));
    EXPECT_THAT(what, HasSubstr("absolute"));
    EXPECT_THAT(what, HasSubstr("tolerances.stiffness.x.rel"));
  }
}

// compare begins with what differs in the inputs and the build, from the records the result
// folder and the references keep: an input change by its key path and values, a build change as
// such, and says which of them it is; then one line per table.
TEST_F(Runner, CompareNamesTheInputOrBuildThatChanged) {
  const fs::path in = dir_ / "in";
  fs::create_directories(in);
  fs::copy_file(scenario("stiffness.yaml"), in / "stiffness.yaml");
  fs::copy_file(scenario("hexapod.yaml"), in / "hexapod.yaml");
  RunOptions options;
  options.out_dir = (dir_ / "out").string();
  options.update_golden = true;
  options.golden_dir = (dir_ / "golden").string();
  ASSERT_TRUE(runScenarios({(in / "stiffness.yaml").string()}, options).front().ok);
  ASSERT_TRUE(fs::exists(dir_ / "golden" / "stiffness" / "record.json"));
  const std::string compare = "compare " + options.out_dir + " " + options.golden_dir;
  auto run = testing::runHexbench(compare);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("inputs and build: the same as the references' (the records of 1 scenario compared)"));

  // Another hexapod height: its key path and both values, and that the inputs differ.
  std::string hexapod = readFile((in / "hexapod.yaml").string()).value();
  const std::size_t at = hexapod.find("    value: 541.3\n");
  ASSERT_NE(at, std::string::npos);
  hexapod.replace(at, 16, "    value: 545.0");
  writeFileAtomically((in / "hexapod.yaml").string(), hexapod);
  options.update_golden = false;
  ASSERT_TRUE(runScenarios({(in / "stiffness.yaml").string()}, options).front().ok);
  run = testing::runHexbench(compare);
  EXPECT_EQ(run.exit_code, 3) << run.output;
  EXPECT_THAT(run.output, HasSubstr("hexapod.geometry.height_mm 541.3 \u2192 545.0  (every scenario)"));
  EXPECT_THAT(run.output, HasSubstr("the inputs differ, the build is the same"));
  EXPECT_THAT(run.output, HasSubstr("stiffness/stiffness.csv: 1 of 7 columns beyond tolerance (hexbench_N_per_um); largest "
                                    "hexbench_N_per_um: "));

  // The same inputs from another build: said to be the build's alone.
  hexapod.replace(at, 16, "    value: 541.3");
  writeFileAtomically((in / "hexapod.yaml").string(), hexapod);
  ASSERT_TRUE(runScenarios({(in / "stiffness.yaml").string()}, options).front().ok);
  const fs::path kept = dir_ / "golden" / "stiffness" / "record.json";
  Json record = Json::parse(readFile(kept.string()).value());
  record["versions"]["git_revision"] = "0123456789ab";
  record["versions"]["dirty"] = false;
  writeFileAtomically(kept.string(), record.dump(1));
  run = testing::runHexbench(compare);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("hexbench build 0123456789ab \u2192 "));
  EXPECT_THAT(run.output, HasSubstr("only the build differs, the inputs' values are the same (and no table differs beyond tolerance)"));
}

// compare --present: a run of some scenarios against the whole suite's references compares
// those and says how many it left out; the summary has a line per table.
TEST_F(Runner, CompareJustTheScenariosPresent) {
  RunOptions options;
  options.out_dir = (dir_ / "out").string();
  runScenarios({scenario("stiffness.yaml")}, options);
  const std::string golden = (kSource / "results" / "golden").string();
  EXPECT_THAT(compareWithGolden(options.out_dir, golden), ::testing::Contains(HasSubstr("table3/table3.csv: missing from")));
  std::vector<std::string> notes;
  std::vector<TableComparison> summary;
  EXPECT_TRUE(compareWithGolden(options.out_dir, golden, &notes, &summary, true).empty());
  // Every golden scenario but the one run.
  std::size_t scenarios = 0;
  for (const auto& entry : fs::directory_iterator(golden)) scenarios += entry.is_directory() ? 1u : 0u;
  EXPECT_THAT(notes, ::testing::Contains(std::to_string(scenarios - 1) + " scenarios of " + golden + " not in " + options.out_dir +
                                         ", not compared (--present)"));
  ASSERT_EQ(summary.size(), 3u);
  EXPECT_EQ(summary[0].table, "stiffness/stiffness.csv");
  const auto run = testing::runHexbench("compare --present " + options.out_dir + " " + golden, kSource.string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("3 tables within tolerance"));
  fs::remove_all(dir_ / "out" / "stiffness");
  std::ofstream(dir_ / "out" / "note.txt") << "x";
  EXPECT_THAT(compareWithGolden(options.out_dir, golden, nullptr, nullptr, true),
              ::testing::Contains(HasSubstr("holds no scenario that " + golden + " has references for")));
}

// A long kind reports how far it is to the thread's sink: rising fractions below one, nothing
// without a sink; a run whose output is not a terminal draws no progress line, and --quiet
// prints only the count for scenarios that ran cleanly.
TEST_F(Runner, LongKindsReportProgressOnlyWhereSomeoneListens) {
  struct Recorder : ProgressSink {
    std::vector<double> fractions;
    void update(double fraction) override { fractions.push_back(fraction); }
  } recorder;
  const Scenario s = loadScenario(scenario("hinge_sweep.yaml"));
  {
    const ProgressScope scope(&recorder);
    s.job->run();
  }
  ASSERT_GE(recorder.fractions.size(), 20u);
  EXPECT_EQ(recorder.fractions.front(), 0.0);
  EXPECT_LT(recorder.fractions.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(recorder.fractions.begin(), recorder.fractions.end()));
  const std::size_t seen = recorder.fractions.size();
  s.job->run();  // no sink now
  EXPECT_EQ(recorder.fractions.size(), seen);

  const std::string out = (dir_ / "out").string();
  const auto run = testing::runHexbench("run " + scenario("stiffness.yaml") + " --out " + out, kSource.string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, ::testing::Not(HasSubstr("done]")));
  EXPECT_THAT(run.output, HasSubstr("ok      stiffness"));
  const auto quiet = testing::runHexbench("run " + scenario("stiffness.yaml") + " --quiet --out " + out, kSource.string());
  EXPECT_EQ(quiet.exit_code, 0) << quiet.output;
  EXPECT_THAT(quiet.output, ::testing::Not(HasSubstr("ok      stiffness")));
  EXPECT_THAT(quiet.output, HasSubstr("1 of 1 scenarios ran"));
}

// A record rebuilds its run: record.json copied alone into another folder (no scenario, no
// hexapod, no included file beside it) runs again to byte-identical tables, for a scenario that
// includes a hexapod and overrides per-leg values, one with random draws and one run with
// --hexapod; the record holds the command line, the build and every hexapod input.
TEST_F(Runner, ARecordAloneRebuildsTheRunByteForByte) {
  const std::vector<std::pair<std::string, std::string>> runs = {
      {(kSource / "scenarios/examples/measured_legs_table3.yaml").string(), ""},
      {scenario("repeatability.yaml"), ""},
      {scenario("lateral_stiffness.yaml"), (kSource / "scenarios/examples/asymmetric_hexapod.yaml").string()}};
  for (const auto& [file, hexapod] : runs) {
    RunOptions options;
    options.out_dir = (dir_ / "first").string();
    options.hexapod = hexapod;
    options.command_line = {"hexbench", "run", file};
    const auto first = runScenarios({file}, options);
    ASSERT_TRUE(first[0].ok) << first[0].summary;
    const fs::path folder = dir_ / "first" / first[0].name;
    const Json record = Json::parse(readText(folder / "record.json"));
    EXPECT_EQ(record["command_line"], Json::array({"hexbench", "run", file}));
    EXPECT_TRUE(record["versions"]["dirty"].is_boolean());
    EXPECT_TRUE(record["versions"].contains("cxx_standard_library"));
    EXPECT_TRUE(record["inputs"]["hexapod"]["payload"].contains("principal_inertia_kg_m2"));
    EXPECT_EQ(record["inputs"]["hexapod"]["legs"].size(), 6u);
    fs::create_directories(dir_ / "alone");
    const fs::path copy = dir_ / "alone" / "record.json";
    fs::copy_file(folder / "record.json", copy, fs::copy_options::overwrite_existing);
    RunOptions again;
    again.out_dir = (dir_ / "second").string();
    const auto second = runScenarios({copy.string()}, again);
    ASSERT_TRUE(second[0].ok) << second[0].summary;
    EXPECT_EQ(second[0].name, first[0].name);
    int tables = 0;
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (entry.path().extension() != ".csv") continue;
      ++tables;
      EXPECT_EQ(readText(entry.path()), readText(dir_ / "second" / first[0].name / entry.path().filename()))
          << first[0].name << "/" << entry.path().filename().string();
    }
    EXPECT_GE(tables, 1);
  }
  // A .json that is not a record is bad input, said before anything runs.
  const std::string not_record = write("other.json", "{\"scenario\": \"x\"}");
  RunOptions options;
  options.out_dir = (dir_ / "third").string();
  try {
    runScenarios({not_record}, options);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no scenario document to rebuild the run from"));
  }
  EXPECT_FALSE(fs::exists(dir_ / "third" / "x"));
}

TEST_F(Runner, CommandLineExitCodes) {
  auto exitCode = [&](const std::string& arguments) {
    return testing::runHexbench(arguments, kSource.string()).exit_code;
  };
  const std::string out = (dir_ / "out").string();
  EXPECT_EQ(exitCode("run scenarios/stiffness.yaml --out " + out), 0);
  EXPECT_EQ(exitCode("compare " + out + " " + out), 0);
  EXPECT_EQ(exitCode("run " + (dir_ / "missing.yaml").string() + " --out " + out), 2);
  EXPECT_EQ(exitCode("check scenarios"), 0);
  EXPECT_EQ(exitCode("list"), 0);
  EXPECT_EQ(exitCode("compare " + out + " " + (dir_ / "nowhere").string()), 2);
  // A regression: a reference that disagrees.
  fs::create_directories(dir_ / "golden" / "stiffness");
  std::ofstream(dir_ / "golden" / "stiffness" / "stiffness.csv") << "quantity,status\nx,ok\n";
  EXPECT_EQ(exitCode("compare " + out + " " + (dir_ / "golden").string()), 3);
  // A scenario whose solves do not converge runs, writes empty cells and exits with 4.
  std::ofstream(dir_ / "stuck.yaml") << "schema_version: 1\nkind: table3\nhexapod: " << (kSource / "scenarios/hexapod.yaml").string()
                                     << "\nsolver: {max_iterations: 1}\nparameters: {translation_mm: 6, rotation_deg: 0.6}\n";
  EXPECT_EQ(exitCode("run " + (dir_ / "stuck.yaml").string() + " --out " + out), 4);
}

// `cp dir/* copy/` leaves the marker behind (a dot file). Every .csv, .png and .svg of such a
// folder counted as hexbench's, so the next run deleted a plot or table the user had added; now
// only the files the folder's own record.json names may go.
TEST_F(Runner, AFolderThatLostItsMarkerLosesOnlyWhatItsRecordNames) {
  RunOptions options;
  options.out_dir = (dir_ / "out").string();
  ASSERT_TRUE(runScenarios({scenario("workspace_xy.yaml")}, options)[0].ok);
  const fs::path copy = dir_ / "copy" / "workspace_xy";
  fs::create_directories(copy);
  for (const auto& entry : fs::directory_iterator(dir_ / "out" / "workspace_xy"))
    if (entry.path().filename().string()[0] != '.') fs::copy_file(entry.path(), copy / entry.path().filename());
  ASSERT_FALSE(fs::exists(copy / kResultMarker));
  for (const char* mine : {"my_fit.png", "my_table.csv", "my_plot.svg"}) {
    std::ofstream(copy / mine) << "the user's";
    options.out_dir = (dir_ / "copy").string();
    try {
      runScenarios({scenario("workspace_xy.yaml")}, options);
      ADD_FAILURE() << mine << " would have been deleted";
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr("it holds " + std::string(mine) + ", which hexbench did not write")) << mine;
    }
    EXPECT_EQ(readText(copy / mine), "the user's");
    fs::remove(copy / mine);
  }
  // Without them, the files its record names (its tables, report, record and plots) are
  // hexbench's, and the folder is replaced.
  EXPECT_TRUE(runScenarios({scenario("workspace_xy.yaml")}, options)[0].ok);
  EXPECT_TRUE(fs::exists(copy / kResultMarker));
  // A record from before the file list names its tables, not its plots: a plot is then kept.
  fs::remove(copy / kResultMarker);
  Json record = Json::parse(readText(copy / "record.json"));
  record.erase("files");
  std::ofstream(copy / "record.json") << record.dump();
  try {
    runScenarios({scenario("workspace_xy.yaml")}, options);
    ADD_FAILURE() << "a plot its record does not name would have been deleted";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), ::testing::MatchesRegex(".*it holds workspace[.](png|svg), which hexbench did not write.*"));
  }
}

// A marker from before the file list, without a record naming the files: the folder is
// hexbench's, but every file in it other than the marker is the user's (the review found that
// such a folder was deleted whole).
TEST_F(Runner, AFolderWithAnOldMarkerAndNoRecordKeepsTheUsersFiles) {
  RunOptions options;
  options.out_dir = (dir_ / "out").string();
  fs::create_directories(dir_ / "out" / "stiffness");
  std::ofstream(dir_ / "out" / "stiffness" / kResultMarker) << "written by hexbench: scenario stiffness\n";
  std::ofstream(dir_ / "out" / "stiffness" / "notes.txt") << "mine";
  try {
    runScenarios({scenario("stiffness.yaml")}, options);
    FAIL() << "replaced a folder holding the user's notes";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("it holds notes.txt, which hexbench did not write"));
  }
  EXPECT_EQ(readText(dir_ / "out" / "stiffness" / "notes.txt"), "mine");
}

// A scenario may not take the name of a study's shard or Slurm folder, which its results would
// replace (a hostile pass replaced a shard with stiffness results).
TEST_F(Runner, AScenarioCannotTakeTheNameOfAShardOrSlurmFolder) {
  RunOptions options;
  options.out_dir = (dir_ / "out").string();
  for (const char* name : {"mc.shard-1-of-2.yaml", "mc.slurm.yaml", "mc.shards.yaml"}) {
    fs::copy_file(scenario("stiffness.yaml"), dir_ / name, fs::copy_options::overwrite_existing);
    try {
      runScenarios({(dir_ / name).string()}, options);
      ADD_FAILURE() << name << " was run";
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr("is one hexbench gives the folders of a study's shards and Slurm scripts")) << name;
    }
  }
  const std::string fine = write("mc.shard-x-of-2.yaml", "schema_version: 1\nkind: stiffness\nhexapod: " +
                                                            (kSource / "scenarios/hexapod.yaml").string() +
                                                            "\nparameters: {point_mm: [0, 0, 0]}\n");  // not a shard's name
  const auto outcomes = runScenarios({fine}, options);
  EXPECT_TRUE(outcomes[0].ok) << outcomes[0].summary;
}

TEST_F(Runner, TheOutputFolderBelongsToTheUser) {
  RunOptions options;
  options.out_dir = (dir_ / "out").string();
  // A folder hexbench did not write, at the name a scenario would take: refused before any
  // computing, every byte kept.
  fs::create_directories(dir_ / "out" / "stiffness");
  std::ofstream(dir_ / "out" / "stiffness" / "thesis.tex") << "three years of work";
  try {
    runScenarios({scenario("stiffness.yaml"), scenario("table3.yaml")}, options);
    FAIL() << "replaced a folder hexbench did not write";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("refusing to replace " + (dir_ / "out" / "stiffness").string() +
                                    ": hexbench did not write it (no .hexbench-result of hexbench's for this scenario in it)"));
  }
  EXPECT_EQ(readText(dir_ / "out" / "stiffness" / "thesis.tex"), "three years of work");
  EXPECT_FALSE(fs::exists(dir_ / "out" / "table3"));  // nothing computed
  // A record.json of another scenario does not make it hexbench's either; one of its own does
  // (folders written before the marker existed).
  std::ofstream(dir_ / "out" / "stiffness" / "record.json") << R"({"scenario": "table3", "versions": {"hexbench": "0.1.0"}})";
  const auto not_written = ::testing::ThrowsMessage<ConfigError>(HasSubstr("hexbench did not write it (no .hexbench-result of hexbench's for this scenario in it)"));
  const auto run_stiffness = [&] { (void)runScenarios({scenario("stiffness.yaml")}, options); };
  EXPECT_THAT(run_stiffness, not_written);
  std::ofstream(dir_ / "out" / "stiffness" / "record.json") << R"({"scenario": "stiffness", "versions": {"hexbench": "0.1.0"}})";
  // Even a folder of hexbench's is not replaced while it holds a file hexbench did not write.
  try {
    runScenarios({scenario("stiffness.yaml")}, options);
    FAIL() << "replaced a result folder holding a user's file";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("it holds thesis.tex, which hexbench did not write"));
  }
  fs::remove(dir_ / "out" / "stiffness" / "thesis.tex");
  EXPECT_TRUE(runScenarios({scenario("stiffness.yaml")}, options)[0].ok);
  // A marker is hexbench's only when it names the scenario and is a regular file; the files it
  // lists are the only ones the folder may hold.
  const fs::path marker = dir_ / "out" / "stiffness" / kResultMarker;
  EXPECT_THAT(readText(marker), ::testing::StartsWith("written by hexbench: scenario stiffness\n"));
  EXPECT_THAT(readText(marker), HasSubstr("\nstiffness_matrix_forces.csv\n"));
  std::ofstream(dir_ / "out" / "stiffness" / "stiffness.yaml") << "the scenario, kept beside its results";
  EXPECT_THAT(run_stiffness, ::testing::ThrowsMessage<ConfigError>(HasSubstr("it holds stiffness.yaml, which hexbench did not write")));
  fs::remove(dir_ / "out" / "stiffness" / "stiffness.yaml");
  const std::string written = readText(marker);
  std::ofstream(marker) << "hello\n";
  EXPECT_THAT(run_stiffness, not_written);
  fs::remove(marker);
  fs::create_symlink(dir_ / "elsewhere", marker);
  EXPECT_THAT(run_stiffness, not_written);
  fs::remove(marker);
  std::ofstream(marker) << written;
  EXPECT_TRUE(runScenarios({scenario("stiffness.yaml")}, options)[0].ok);
  // Reserved names and two scenarios with one folder, each named with its file.
  fs::create_directories(dir_ / "a");
  fs::create_directories(dir_ / "b");
  fs::copy_file(scenario("stiffness.yaml"), dir_ / "a" / "golden.yaml");
  fs::copy_file(scenario("table3.yaml"), dir_ / "a" / "twice.yaml");
  fs::copy_file(scenario("table3.yaml"), dir_ / "b" / "twice.yaml");
  options.out_dir = (dir_ / "other").string();
  try {
    runScenarios({(dir_ / "a" / "golden.yaml").string(), (dir_ / "a" / "twice.yaml").string(),
                  (dir_ / "b" / "twice.yaml").string()},
                 options);
    FAIL();
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.problems().size(), 2u) << e.what();
    EXPECT_THAT(e.problems()[0].message, HasSubstr("a name hexbench reserves"));
    EXPECT_EQ(e.problems()[1].file, (dir_ / "b" / "twice.yaml").string());
    EXPECT_THAT(e.problems()[1].message, HasSubstr("as " + (dir_ / "a" / "twice.yaml").string()));
  }
}

TEST_F(Runner, ANameTooLongForTheFileSystemIsRefusedBeforeRunning) {
  // NAME_MAX is 255 and the staging folder adds 26 bytes: 229 is the longest name.
  const std::string longest(229, 'n'), too_long(230, 'n');
  fs::copy_file(scenario("stiffness.yaml"), dir_ / (longest + ".yaml"));
  fs::copy_file(scenario("stiffness.yaml"), dir_ / (too_long + ".yaml"));
  fs::copy_file(scenario("hexapod.yaml"), dir_ / "hexapod.yaml");  // which they include
  const std::string out = (dir_ / "out").string();
  try {
    checkResultNames(out, {longest, too_long}, {"a.yaml", "b.yaml"});
    FAIL() << "a 230-byte name was accepted";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.problems().size(), 1u) << e.what();
    EXPECT_EQ(e.problems()[0].file, "b.yaml");
    EXPECT_THAT(e.problems()[0].message, HasSubstr("its result folder name (230 bytes) is too long"));
    EXPECT_THAT(e.problems()[0].message, HasSubstr("names up to 229 bytes"));
  }
  // A path that leaves no room for the files in the folder, however short the name.
  EXPECT_THAT([] { checkResultNames("/tmp/" + std::string(3990, 'd'), {"table3"}, {"table3.yaml"}); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("the output path with a file in it under 4096")));
  // The run refuses before computing anything; the longest name runs.
  RunOptions options;
  options.out_dir = out;
  EXPECT_THAT([&] { (void)runScenarios({(dir_ / (longest + ".yaml")).string(), (dir_ / (too_long + ".yaml")).string()}, options); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("its result folder name (230 bytes) is too long")));
  EXPECT_FALSE(fs::exists(dir_ / "out" / longest));
  const std::vector<ScenarioOutcome> outcomes = runScenarios({(dir_ / (longest + ".yaml")).string()}, options);
  EXPECT_TRUE(outcomes[0].ok) << outcomes[0].summary;
  EXPECT_TRUE(fs::exists(dir_ / "out" / longest / "stiffness.csv"));
}

TEST_F(Runner, GoldenReferencesGoWhereNoRunReplacesThem) {
  RunOptions options;
  options.out_dir = (dir_ / "out").string();
  options.update_golden = true;
  const auto refused = [&](const std::string& golden) {
    options.golden_dir = golden;
    try {
      runScenarios({scenario("stiffness.yaml")}, options);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_THAT(refused(""), HasSubstr("--update-golden needs a folder for the references"));
  EXPECT_THAT(refused(options.out_dir), HasSubstr("is the output folder"));
  EXPECT_THAT(refused(options.out_dir + "/stiffness/ref"), HasSubstr("lies inside the result folder"));
  std::ofstream(dir_ / "a_file") << "x";
  EXPECT_THAT(refused((dir_ / "a_file").string()), HasSubstr("is not a folder"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "stiffness"));  // refused before computing
  EXPECT_EQ(refused(options.out_dir + "/golden"), "accepted");  // results/golden, as the README does
  EXPECT_TRUE(fs::exists(dir_ / "out" / "golden" / "stiffness" / "stiffness.csv"));
}

TEST_F(Runner, OneHexapodForAWholeBatch) {
  // run --hexapod FILE: every scenario on that hexapod, into results-<FILE's name> by default.
  const std::string asymmetric = (kSource / "scenarios" / "examples" / "asymmetric_hexapod.yaml").string();
  const testing::CommandRun run = testing::runHexbench(
      {"run", scenario("stiffness.yaml"), scenario("ik_table3_poses.yaml"), "--hexapod", asymmetric}, dir_.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const fs::path out = dir_ / "results-asymmetric_hexapod";
  const Json record = Json::parse(readText(out / "stiffness" / "record.json"));
  EXPECT_EQ(record["inputs"]["hexapod"]["source"], asymmetric);
  EXPECT_EQ(record["inputs"]["hexapod"]["replaces_the_scenarios"], "hexapod.yaml");
  EXPECT_EQ(record["inputs"]["hexapod"]["geometry"]["form"], "joints");
  EXPECT_NE(readText(out / "stiffness" / "stiffness.csv"),
            readText(kSource / "results" / "golden" / "stiffness" / "stiffness.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "results"));  // not the default suite's folder
  // Its tables never become the default suite's references by default.
  const testing::CommandRun golden = testing::runHexbench(
      {"run", scenario("stiffness.yaml"), "--hexapod", asymmetric, "--update-golden"}, dir_.string());
  EXPECT_EQ(golden.exit_code, 2);
  EXPECT_THAT(golden.output, HasSubstr("name a folder for this hexapod's references with --golden DIR"));
  // A hexapod file that cannot be read is said once, before anything runs.
  const testing::CommandRun bad =
      testing::runHexbench({"run", scenario("stiffness.yaml"), "--hexapod", (dir_ / "none.yaml").string()}, dir_.string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("none.yaml: no such file"));
}

TEST_F(Runner, AKilledRunsLeftoversAreRemovedByTheNextAndOnlyThose) {
  const fs::path out = dir_ / "out";
  const fs::path half = out / ".staging.stiffness.00000000deadbeef";
  fs::create_directories(half);
  std::ofstream(half / kResultMarker) << "written by hexbench: scenario stiffness\nstiffness.csv\nstiffness.png\n";
  std::ofstream(half / "stiffness.csv") << "half";
  std::ofstream(half / "stiffness.dat") << "1 2";  // gnuplot's data file of a listed plot
  // Killed before its marker was in place: empty, or only the marker's temporary file.
  fs::create_directories(out / ".staging.table3.0123456789abcdef");
  fs::create_directories(out / ".staging.helix.456789abcdef0123");
  std::ofstream(out / ".staging.helix.456789abcdef0123" / "..hexbench-result.tmp4242") << "written by hex";
  // Alike, but not hexbench's: kept. A name of the user's, empty or not; a staging name holding a
  // file its marker does not list (a copied result folder with the user's analysis in it).
  fs::create_directories(out / ".staging.mine");
  std::ofstream(out / ".staging.mine" / "notes.txt") << "mine";
  fs::create_directories(out / ".staging.empty");
  const fs::path copied = out / ".staging.stiffness.fedcba9876543210";
  fs::create_directories(copied);
  std::ofstream(copied / kResultMarker) << "written by hexbench: scenario stiffness\nstiffness.csv\n";
  std::ofstream(copied / "my_analysis.txt") << "precious";
  RunOptions options;
  options.out_dir = out.string();
  const auto outcomes = runScenarios({scenario("stiffness.yaml")}, options);
  ASSERT_TRUE(outcomes[0].ok);
  EXPECT_FALSE(fs::exists(half));
  EXPECT_FALSE(fs::exists(out / ".staging.table3.0123456789abcdef"));
  EXPECT_FALSE(fs::exists(out / ".staging.helix.456789abcdef0123"));
  EXPECT_EQ(readText(out / ".staging.mine" / "notes.txt"), "mine");
  EXPECT_TRUE(fs::is_directory(out / ".staging.empty"));
  EXPECT_EQ(readText(copied / "my_analysis.txt"), "precious");
  EXPECT_TRUE(fs::exists(out / "stiffness" / kResultMarker));
  // Replacing a folder hexbench wrote leaves no staging folder behind.
  ASSERT_TRUE(runScenarios({scenario("stiffness.yaml")}, options)[0].ok);
  int staging = 0;
  for (const auto& entry : fs::directory_iterator(out))
    staging += entry.path().filename().string().rfind(".staging.", 0) == 0 ? 1 : 0;
  EXPECT_EQ(staging, 3);  // the user's three
}

}  // namespace
}  // namespace hexbench::sim
