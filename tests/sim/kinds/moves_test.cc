// The moves kind (issue 25): poses from a list, +- single-axis moves, a grid, a CSV file and a
// trajectory; each move's reached pose checked against a direct solve of the model, table3 as its
// preset, and the problems of bad input said where they are.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include "common/config_error.h"
#include "common/files.h"
#include "common/units.h"
#include "sim/config/hexapod_reader.h"
#include "sim/kinds/scenario.h"
#include "sim/kinds/table3_moves.h"

namespace hexbench::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
const fs::path kScenarios = fs::path(HEXBENCH_SOURCE_DIR) / "scenarios";

class Moves : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hexbench_moves_test_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A moves scenario beside its CSV files, on the default hexapod.
  Scenario scenario(const std::string& parameters) const {
    const std::string text = "schema_version: 1\nkind: moves\nhexapod: " + (kScenarios / "hexapod.yaml").string() +
                             "\nparameters:\n" + parameters;
    return parseScenario(text, (dir_ / "moves.yaml").string());
  }
  std::string problemsOf(const std::string& parameters) const {
    try {
      (void)scenario(parameters);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  void write(const std::string& name, const std::string& text) const { writeFileAtomically((dir_ / name).string(), text); }

  fs::path dir_;
};

// Each row's error is the model's own: the same command solved directly (one move per
// workspace, cold) gives the same pose to the solver's tolerance.
TEST_F(Moves, EachRowIsWhatTheModelReachesForItsCommand) {
  const Scenario s = scenario(
      "  poses: [{name: combined, x_mm: 1.5, y_mm: -0.5, alpha_deg: 0.1, gamma_deg: -0.2}]\n"
      "  plus_minus: {translation_mm: 2, rotation_deg: 0.2, axes: [z, beta]}\n"
      "  elevation_deg: [90, 30]\n"
      "  payload: on\n"
      "  commands: [rigid]\n");
  const ResultSet r = s.job->run();
  const ResultTable& t = r.table("moves");
  ASSERT_EQ(t.rows.size(), 2u * 5u);  // two elevations, five moves
  const HexapodConfig& h = s.context.hexapod;
  std::size_t row = 0;
  double largest = 0.0;
  for (const double elevation : {90.0, 30.0}) {
    ModelOptions options;
    options.elevation = elevation * units::kDeg;
    const CompliantModel model(h, options);
    for (const char* label : {"combined", "z 2 mm", "z -2 mm", "beta 0.2 deg", "beta -0.2 deg"}) {
      EXPECT_EQ(t.cell(row, "move").text, label);
      EXPECT_DOUBLE_EQ(t.cell(row, "elevation_deg").number, elevation);
      kinematics::Vector6d offset = kinematics::Vector6d::Zero();
      if (std::string(label) == "combined") offset << 1.5e-3, -0.5e-3, 0, 0.1 * units::kDeg, 0, -0.2 * units::kDeg;
      else offset[std::string(label)[0] == 'z' ? 2 : 4] = (std::string(label).find('-') != std::string::npos ? -1 : 1) *
                                                           (std::string(label)[0] == 'z' ? 2e-3 : 0.2 * units::kDeg);
      ModelWorkspace workspace(model);
      const kinematics::Pose desired = model.geometry().homePose() + offset;
      const StaticSolution direct = workspace.solve(model.motorAngles(desired, true), desired);
      ASSERT_TRUE(direct.converged());
      const kinematics::Vector6d e = kinematics::poseError(direct.pose, desired);
      const char* columns[6] = {"dx_um", "dy_um", "dz_um", "dalpha_arcsec", "dbeta_arcsec", "dgamma_arcsec"};
      for (int k = 0; k < 6; ++k)
        largest = std::max(largest, std::abs(t.cell(row, columns[k]).number - e[k] / units::poseAxisUnit(k).to_si));
      // The verdict is checkMove's on the same error.
      EXPECT_EQ(t.cell(row, "meets_requirements").text,
                checkMove(h.requirements, LoadCase::kWithPayload, offset, e, t.cell(row, "min_safety_factor_at_pose").number).text())
          << label;
      ++row;
    }
  }
  // Measured 1.2e-10 um or arcsec (the solver's 1e-12 m steps, and the kind's Jacobian carried
  // from the move before against a cold one); 2e-9 is about ten times that.
  std::printf("moves against direct solves: largest difference %.3g um or arcsec\n", largest);
  EXPECT_LT(largest, 2e-9);
  // Only the command asked for is tabulated; the explanation comes with the rigid command.
  EXPECT_NO_THROW((void)r.table("moves_explained"));
  EXPECT_THROW((void)r.table("moves_compensated"), std::logic_error);
}

// table3 is the preset: the same six moves through the moves kind give the same tables.
TEST_F(Moves, Table3IsThePresetOfTheSameCode) {
  const ResultSet preset = loadScenario((kScenarios / "table3.yaml").string()).job->run();
  const ResultSet general = scenario(
      "  poses: [{name: x 6 mm, x_mm: 6}, {name: y 6 mm, y_mm: 6}, {name: z 6 mm, z_mm: 6},\n"
      "          {name: alpha 0.6 deg, alpha_deg: 0.6}, {name: beta 0.6 deg, beta_deg: 0.6},\n"
      "          {name: gamma 0.6 deg, gamma_deg: 0.6}]\n").job->run();
  for (const char* name : {"", "_without_spiral_correction", "_compensated", "_explained"}) {
    const ResultTable& a = preset.table(std::string("table3") + name);
    const ResultTable& b = general.table(std::string("moves") + name);
    EXPECT_EQ(toCsv(a), toCsv(b)) << name;
  }
}

TEST_F(Moves, PosesFromACsvFileInAnyUnitOfTheirAxis) {
  write("pointing.csv",
        "# exported by the pointing model\n"
        "name, x_um, z_mm, beta_arcsec, gamma_deg\n"
        "el 80, 500, 0.25, 360, 0\n"
        "\n"
        ",-500,0,0,0.1\n");
  const Scenario s = scenario("  csv: pointing.csv\n  payload: off\n  commands: [rigid]\n");
  const Json moves = s.job->inputs()["moves"];
  ASSERT_EQ(moves.size(), 2u);
  EXPECT_EQ(moves[0]["name"], "el 80");
  EXPECT_DOUBLE_EQ(moves[0]["x_mm"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(moves[0]["z_mm"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(moves[0]["beta_deg"].get<double>(), 0.1);
  EXPECT_EQ(moves[1]["name"], "line 5");  // a pose without a name is named by its line
  EXPECT_DOUBLE_EQ(moves[1]["gamma_deg"].get<double>(), 0.1);
  EXPECT_EQ(s.job->run().table("moves").rows.size(), 2u);
}

// Milliradians and microradians are angles too (the unit table's mrad and urad).
TEST_F(Moves, PosesFromACsvFileInRadianUnits) {
  write("radians.csv", "name, alpha_urad, beta_mrad\nsmall, 1745.32925199, 0\n");
  const Json moves = scenario("  csv: radians.csv\n  payload: off\n  commands: [rigid]\n").job->inputs()["moves"];
  ASSERT_EQ(moves.size(), 1u);
  // 1745.32925199 urad is 0.1 deg to its 12 digits (2e-13 deg); 1e-11 allowed.
  EXPECT_NEAR(moves[0]["alpha_deg"].get<double>(), 0.1, 1e-11);
}

// A move's name may be as long as a CSV cell allows: the plot's data line keeps its numbers after
// the whole name (a fixed line buffer once cut them off, and the plot was not drawn).
TEST_F(Moves, ALongMoveNameKeepsThePlotsNumbers) {
  const std::string name(1200, 'p');
  write("long.csv", "name,x_um\n" + name + ",500\nshort,-500\n");
  const ResultSet r = scenario("  csv: long.csv\n  payload: off\n  commands: [rigid]\n").job->run();
  ASSERT_EQ(r.plots.size(), 1u);
  std::size_t lines = 0;
  std::istringstream data(r.plots[0].data);
  for (std::string line; std::getline(data, line);) {
    if (line.empty()) continue;
    ++lines;
    // index "label" whole home bound verdict: the verdict is the last field, 0, 1 or 2.
    ASSERT_GE(line.size(), 2u);
    EXPECT_TRUE(line.substr(line.size() - 2) == " 0" || line.substr(line.size() - 2) == " 1" || line.substr(line.size() - 2) == " 2")
        << line.substr(0, 40);
    if (line.rfind("0 ", 0) == 0) {
      EXPECT_THAT(line, HasSubstr(name + " "));
    }
  }
  EXPECT_EQ(lines, 4u);  // two moves, in two panels (um and arcsec) of the one load
}

TEST_F(Moves, ABadCsvIsSaidAtItsLineAndColumn) {
  write("bad.csv", "x_mm,height_mm,alpha_deg\n1,2,3\n");
  EXPECT_THAT(problemsOf("  csv: bad.csv\n"), HasSubstr("bad.csv:1:6: header = height_mm: is not a pose column"));
  write("bad.csv", "x_mm,alpha_deg\n1,abc\n2\n");
  const std::string p = problemsOf("  csv: bad.csv\n");
  EXPECT_THAT(p, HasSubstr("bad.csv:2:3: alpha_deg = abc: must be a number within 180 deg of home"));
  EXPECT_THAT(p, HasSubstr("bad.csv:3:1: line 3: has 1 cells; the header names 2 columns"));
  // A pose beyond the hexapod's limits is refused at its line before anything runs.
  write("far.csv", "z_mm\n1\n50\n");
  EXPECT_THAT(problemsOf("  csv: far.csv\n"), HasSubstr("far.csv:3:1: line 3: the pose 'line 3' is outside the hexapod's limits"));
  // One column per axis, whatever its unit; at least one axis.
  write("twice.csv", "name,x_um,x_mm\na,1,2\n");
  EXPECT_THAT(problemsOf("  csv: twice.csv\n"), HasSubstr("twice.csv:1:11: header = x_mm: this axis (or the name) has a column already"));
  write("names.csv", "name\na\n");
  EXPECT_THAT(problemsOf("  csv: names.csv\n"), HasSubstr("names no pose axis"));
  // A missing file is said at the key that names it.
  EXPECT_THAT(problemsOf("  csv: nothere.csv\n"), HasSubstr("moves.yaml:5:3: parameters.csv = nothere.csv: no such pose file"));
}

TEST_F(Moves, AGridIsEveryCombinationTheFirstAxisSlowest) {
  const Scenario s = scenario("  grid: {x_mm: {from: -1, to: 1, points: 3}, gamma_deg: {from: 0, to: 0.2, points: 2}}\n"
                              "  payload: off\n  commands: [rigid]\n");
  const Json moves = s.job->inputs()["moves"];
  ASSERT_EQ(moves.size(), 6u);
  EXPECT_EQ(moves[0]["name"], "x -1 mm");
  EXPECT_EQ(moves[1]["name"], "x -1 mm, gamma 0.2 deg");
  EXPECT_EQ(moves[2]["name"], "home");
  EXPECT_EQ(moves[5]["name"], "x 1 mm, gamma 0.2 deg");
}

TEST_F(Moves, ATrajectoryIsItsWaypointsWithStepsBetween) {
  const Scenario s = scenario("  trajectory:\n    poses: [{name: a}, {name: b, x_mm: 1, alpha_deg: 0.4}]\n"
                              "    steps_between: 3\n  payload: off\n  commands: [rigid]\n");
  const Json moves = s.job->inputs()["moves"];
  ASSERT_EQ(moves.size(), 5u);
  EXPECT_DOUBLE_EQ(moves[2]["x_mm"].get<double>(), 0.5);
  EXPECT_NEAR(moves[1]["alpha_deg"].get<double>(), 0.1, 1e-15);
  EXPECT_TRUE(s.job->inputs()["trajectory"].get<bool>());
  EXPECT_THAT(problemsOf("  trajectory: {poses: [{name: a}]}\n  poses: [{name: b}]\n"),
              HasSubstr("a trajectory is a sequence of its own"));
  EXPECT_THAT(problemsOf("  payload: on\n"), HasSubstr("gives no moves"));
}

// The helix of eq. 14 as a trajectory: the same poses as the helix kind, solved by the moves
// kind's code, give the helix kind's errors.
TEST_F(Moves, TheHelixIsATrajectory) {
  const ResultSet helix = parseScenario("schema_version: 1\nkind: helix\nhexapod: " + (kScenarios / "hexapod.yaml").string() +
                                            "\nparameters: {steps: 100}\n",
                                        (dir_ / "h.yaml").string())
                              .job->run();
  const ResultSet moves =
      scenario("  trajectory: {helix_points: 101}\n  payload: off\n  commands: [rigid]\n").job->run();
  const ResultTable& a = helix.table("helix_platform_alone");
  const ResultTable& b = moves.table("moves");
  ASSERT_EQ(a.rows.size(), b.rows.size());
  double largest = 0.0;
  for (std::size_t r = 0; r < a.rows.size(); ++r)
    for (const auto& [ha, mb] : {std::pair{"ex_um", "dx_um"}, std::pair{"ey_um", "dy_um"}, std::pair{"ez_um", "dz_um"},
                                 std::pair{"ealpha_arcsec", "dalpha_arcsec"}, std::pair{"egamma_arcsec", "dgamma_arcsec"}})
      largest = std::max(largest, std::abs(a.cell(r, ha).number - b.cell(r, mb).number));
  std::printf("moves' helix trajectory against the helix kind: largest difference %.3g um or arcsec\n", largest);
  // The same solves in the same order: measured 0; 2e-9 (the kinds' tolerance) allows a reordering.
  EXPECT_LT(largest, 2e-9);
  EXPECT_TRUE(moves.plots.front().script.find("with lines") != std::string::npos);  // a trajectory is drawn as lines
}

// The hinges' design case: a safety factor at the stop below the requirement is said in the
// summary (the same for every move, so not in a move's verdict); notch_design refuses a required
// safety factor that contradicts the hexapod's; the Monte Carlo's compensated metrics take the
// tighter of the move's requirement and what compensation may leave.
TEST_F(Moves, TheSafetyAtTheStopAndTheCompensatedResidualAreJudged) {
  const std::string hexapod = "hexapod:\n  include: " + (kScenarios / "hexapod.yaml").string() +
                              "\n  requirements: {hinge_safety_factor_min: 2, compensated_translation_max_um: 0.005}\n";
  const ResultSet r = parseScenario("schema_version: 1\nkind: moves\n" + hexapod +
                                        "parameters:\n  plus_minus: {translation_mm: 1, axes: [x]}\n  payload: off\n",
                                    (dir_ / "m.yaml").string())
                          .job->run();
  EXPECT_THAT(r.summary, HasSubstr("the hinges' safety factor at the stop, 1.92, is below the requirement of 2"));
  // The compensated x moves leave under 1 nm of every component (the compensation's tolerance),
  // the sag included: they meet 5 nm, and not 1 pm (measured: 5e-6 um at most for x 1 mm).
  const ResultTable& c = r.table("moves_compensated");
  for (std::size_t row = 0; row < c.rows.size(); ++row) EXPECT_EQ(c.cell(row, "meets_requirements").text, "yes") << row;
  std::string tight = hexapod;
  tight.replace(tight.find("0.005"), 5, "0.000001");
  const ResultSet t = parseScenario("schema_version: 1\nkind: moves\n" + tight +
                                        "parameters:\n  plus_minus: {translation_mm: 1, axes: [x]}\n  payload: off\n  commands: [compensated]\n",
                                    (dir_ / "t.yaml").string())
                          .job->run();
  EXPECT_EQ(t.table("moves_compensated").cell(0, "meets_requirements").text, "no");
  try {
    parseScenario("schema_version: 1\nkind: notch_design\n" + hexapod +
                      "parameters: {required_safety_factor: 1.4, radius_min_mm: 1, radius_max_mm: 50, thickness_min_mm: 0.2, "
                      "thickness_max_mm: 20, width_min_mm: 1, width_max_mm: 100, radii: 3}\n",
                  (dir_ / "n.yaml").string());
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("parameters.required_safety_factor = 1.4: differs from the hexapod's requirement"));
  }
  const Scenario mc = parseScenario("schema_version: 1\nkind: monte_carlo\n" + hexapod +
                                        "parameters:\n  samples: 2\n  metrics: [table3_compensated]\n  vary:\n"
                                        "    - {key: 'payload.mass_kg', distribution: normal, sigma_kg: 10}\n",
                                    (dir_ / "mc.yaml").string());
  const ResultTable summary = mc.job->run().table("summary");
  for (std::size_t row = 0; row < summary.rows.size(); ++row) {
    const std::string metric = summary.cell(row, "metric").text;
    const bool translation = metric.find("translation") != std::string::npos;
    if (translation) EXPECT_DOUBLE_EQ(summary.cell(row, "requirement").number, 0.005) << metric;
    else EXPECT_GT(summary.cell(row, "requirement").number, 0.1) << metric;  // the move's, in arcsec
  }
}

// On a hexapod without requirements every row says so, and the summary too.
TEST_F(Moves, AHexapodWithoutRequirementsGetsNoVerdict) {
  const std::string text = "schema_version: 1\nkind: moves\nhexapod: " +
                           (kScenarios / "examples" / "asymmetric_hexapod.yaml").string() +
                           "\nparameters:\n  plus_minus: {translation_mm: 1, rotation_deg: 0.1}\n  commands: [rigid]\n";
  const ResultSet r = parseScenario(text, (dir_ / "m.yaml").string()).job->run();
  const ResultTable& t = r.table("moves");
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_EQ(t.cell(i, "meets_requirements").text, kNoRequirement);
    EXPECT_TRUE(std::isnan(t.cell(i, "required_um").number));
  }
  EXPECT_THAT(r.summary, HasSubstr(kNoRequirement));
  EXPECT_THAT(r.table("moves_explained").notes, ::testing::Not(HasSubstr("reference")));
}

}  // namespace
}  // namespace hexbench::sim
