// The two forms of a hexapod's geometry (issue 12): the symmetric layout written out as joints
// gives the same results in every kind; a pivot moves the commanded point and nothing else.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>

#include <cmath>
#include <cstdio>
#include <limits>
#include <filesystem>
#include <string>
#include <vector>

#include "common/config_error.h"
#include "common/files.h"
#include "common/text.h"
#include "common/units.h"
#include "kinematics/inverse_kinematics.h"
#include "kinematics/stiffness.h"
#include "sim/config/hexapod_reader.h"
#include "sim/kinds/scenario.h"
#include "sim/kinds/table3_moves.h"
#include "sim/model/compliant_model.h"

namespace hexbench::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
const fs::path kScenarios = fs::path(HEXBENCH_SOURCE_DIR) / "scenarios";

std::string number(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string point(const Eigen::Vector3d& p, double unit) {
  return "[" + number(p.x() / unit) + ", " + number(p.y() / unit) + ", " + number(p.z() / unit) + "]";
}

// An inline hexapod: the default file with its twelve hinge centres given as joints (axes and
// P's origin left to their defaults), plus `extra` lines in the geometry map. The joints replace
// the included file's symmetric keys (issue 25: no `~` lines).
std::string defaultAsJoints(const std::string& extra = "") {
  const HexapodConfig c = loadHexapodConfig((kScenarios / "hexapod.yaml").string());
  const kinematics::ExplicitParameters e = c.coordinates();
  std::string base, platform;
  for (std::size_t i = 0; i < e.p_BoBi_B.size(); ++i) {
    base += std::string(i == 0 ? "" : ", ") + point(e.p_BoBi_B[i], units::kMm);
    platform += std::string(i == 0 ? "" : ", ") + point(e.home_pose.head<3>() + e.p_PoAi_P[i], units::kMm);
  }
  // The references restated: a file that changes the included hexapod does not quote the included
  // file's published figures (these are the same hexapod's, in another form).
  std::string references = "  references:\n";
  for (const Reference& r : c.requirements.references)
    references += "    " + r.key.substr(r.key.rfind('.') + 1) + ": {value: " + formatNumber(r.reported(), 17) + ", source: \"" +
                  r.source + "\"}\n";
  return "hexapod:\n  include: hexapod.yaml\n" + references + "  geometry:\n"
         "    joints:\n      base_mm: [" + base + "]\n      platform_mm: [" + platform + "]\n" + extra;
}

// A scenario of the default suite with its `hexapod: hexapod.yaml` line replaced.
std::string withHexapod(const std::string& scenario_text, const std::string& hexapod) {
  std::string text = scenario_text;
  const std::size_t at = text.find("hexapod: hexapod.yaml\n");
  EXPECT_NE(at, std::string::npos);
  text.replace(at, 22, hexapod);
  return text;
}

// The largest difference between two runs' numeric cells, relative to the largest magnitude
// of the column; text cells and statuses must be equal.
double largestRelativeDifference(const ResultSet& a, const ResultSet& b, const std::string& scenario) {
  double worst = 0.0;
  EXPECT_EQ(a.tables.size(), b.tables.size()) << scenario;
  for (std::size_t t = 0; t < a.tables.size() && t < b.tables.size(); ++t) {
    const ResultTable& x = a.tables[t];
    const ResultTable& y = b.tables[t];
    EXPECT_EQ(x.status, y.status) << scenario << "/" << x.name;
    if (x.rows.size() != y.rows.size()) {
      ADD_FAILURE() << scenario << "/" << x.name << ": rows differ";
      continue;
    }
    for (std::size_t c = 0; c < x.columns.size(); ++c) {
      double scale = 0.0;
      for (const auto& row : x.rows)
        if (!row[c].is_text && std::isfinite(row[c].number)) scale = std::max(scale, std::abs(row[c].number));
      for (std::size_t r = 0; r < x.rows.size(); ++r) {
        const Cell& p = x.rows[r][c];
        const Cell& q = y.rows[r][c];
        if (p.is_text || q.is_text) {
          EXPECT_EQ(p.text, q.text) << scenario << "/" << x.name << " row " << r << " column " << x.columns[c].name;
          continue;
        }
        if (!std::isfinite(p.number) || !std::isfinite(q.number)) {
          EXPECT_EQ(std::isfinite(p.number), std::isfinite(q.number)) << scenario << "/" << x.name;
          continue;
        }
        if (scale > 0.0) worst = std::max(worst, std::abs(p.number - q.number) / scale);
      }
    }
  }
  return worst;
}

TEST(GeometryForms, TheSymmetricHexapodWrittenAsJointsGivesTheSameResultsInEveryKind) {
  int kinds = 0;
  double worst = 0.0;
  for (const auto& entry : fs::directory_iterator(kScenarios)) {
    if (entry.path().extension() != ".yaml" || entry.path().stem() == "hexapod") continue;
    const std::string text = readFile(entry.path().string()).value();
    const Scenario symmetric = parseScenario(text, entry.path().string());
    // P's origin given: the centroid of the written centres is the symmetric origin only to
    // rounding (1e-17 m), which the solver's 1e-12 m step tolerance and the symmetric layout's
    // tied limits would then show (see the next test).
    const Scenario joints = parseScenario(
        withHexapod(text, defaultAsJoints("      platform_origin_mm: [0, 0, 541.3]\n")), entry.path().string());
    ASSERT_TRUE(joints.context.hexapod.joints.has_value());
    const double difference = largestRelativeDifference(symmetric.job->run(), joints.job->run(), entry.path().stem());
    // Measured: 0, bit for bit (the centres are written with 17 digits and the default axes
    // follow the same rule in both forms); the issue asks for 1e-12.
    EXPECT_LT(difference, 1e-12) << entry.path().stem();
    worst = std::max(worst, difference);
    ++kinds;
  }
  EXPECT_EQ(kinds, 16);  // every scenario of the default suite
  std::printf("largest difference, relative to its column: %.3g\n", worst);
}

TEST(GeometryForms, PsOriginDefaultsToTheCentroidOfThePlatformJoints) {
  // Without platform_origin_mm the origin is the centroid of the six centres: the symmetric
  // layout's, to rounding. Every hinge centre and axis and every leg length agree to 1e-15 m.
  const fs::path file = kScenarios / "ik_table3_poses.yaml";
  const std::string text = readFile(file.string()).value();
  const HexapodConfig symmetric = parseScenario(text, file.string()).context.hexapod;
  const HexapodConfig joints = parseScenario(withHexapod(text, defaultAsJoints()), file.string()).context.hexapod;
  const kinematics::HexapodGeometry a = symmetric.geometry(), b = joints.geometry();
  EXPECT_LT((a.homePose() - b.homePose()).cwiseAbs().maxCoeff(), 1e-15);
  kinematics::Pose pose = a.homePose();
  pose << 3e-3, -2e-3, a.homePose()[2] + 1e-3, 0.2 * units::kDeg, -0.1 * units::kDeg, 0.3 * units::kDeg;
  const kinematics::InverseKinematics ik_a = kinematics::solveInverseKinematics(a, pose);
  const kinematics::InverseKinematics ik_b = kinematics::solveInverseKinematics(b, pose);
  for (int i = 0; i < kinematics::kNumLegs; ++i) {
    EXPECT_LT((a.p_PoAi_P(i) - b.p_PoAi_P(i)).norm(), 1e-15);
    EXPECT_LT((a.n_B(i) - b.n_B(i)).norm(), 1e-15);
    EXPECT_LT((a.j_P(i) - b.j_P(i)).norm(), 1e-15);
    EXPECT_NEAR(ik_a.legs[std::size_t(i)].length, ik_b.legs[std::size_t(i)].length, 1e-15);
  }
}

TEST(GeometryForms, EitherFormButNotBothAndTheJointsAreChecked) {
  const fs::path file = kScenarios / "stiffness.yaml";
  const std::string text = readFile(file.string()).value();
  const auto problem = [&](const std::string& hexapod) {
    try {
      parseScenario(withHexapod(text, hexapod), file.string());
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  // Both forms in one file: the symmetric keys are named where they are. (The joints of an
  // including file replace an included file's symmetric keys: defaultAsJoints.)
  std::string both = defaultAsJoints();
  both.replace(both.find("    joints:"), 0, "    base_radius_mm: 550\n");
  EXPECT_THAT(problem(both), HasSubstr("geometry.base_radius_mm: give the geometry either as joints or as the symmetric layout"));
  // Neither.
  EXPECT_THAT(problem("hexapod:\n  include: hexapod.yaml\n  geometry:\n    base_radius_mm: ~\n    platform_radius_mm: ~\n"
                      "    base_pair_separation_deg: ~\n    platform_pair_separation_deg: ~\n    height_mm: ~\n"
                      "    azimuth_offset_deg: ~\n    pivot_mm: [0, 0, 0]\n"),
              HasSubstr("give the geometry as joints (joints: {base_mm, platform_mm, ...}) or as the symmetric layout"));
  // Five joints; a non-number; an axis along its leg; two base hinges at one point.
  std::string five = defaultAsJoints();
  const std::size_t list = five.find("base_mm: [") + 9;
  five.replace(list, five.find('\n', list) - list, "[[0, 0, 0], [100, 0, 0], [200, 0, 0], [300, 0, 0], [400, 0, 0]]");
  EXPECT_THAT(problem(five), HasSubstr("geometry.joints.base_mm = [...]: expected a list of 6 points [x, y, z], found a list of 5"));
  std::string text_value = defaultAsJoints();
  text_value.replace(text_value.find("base_mm: [[") + 11, 0, "x");
  EXPECT_THAT(problem(text_value), HasSubstr("geometry.joints.base_mm[0][0]"));
  EXPECT_THAT(problem(defaultAsJoints("      base_axes: [[0, 0, 1], [1, 0, 0], [1, 0, 0], [1, 0, 0], [1, 0, 0], [1, 0, 0]]\n")),
              HasSubstr("geometry.joints.base_axes: base hinge 1: axis n is not perpendicular to the leg at home"));
  const HexapodConfig c = loadHexapodConfig((kScenarios / "hexapod.yaml").string());
  const kinematics::ExplicitParameters e = c.coordinates();
  std::string same = defaultAsJoints();
  const std::string first = point(e.p_BoBi_B[0], units::kMm), other = point(e.p_BoBi_B[1], units::kMm);
  same.replace(same.find(other), other.size(), first);
  EXPECT_THAT(problem(same), HasSubstr("geometry.joints.base_mm: the base hinge of leg 1 and the base hinge of leg 2 coincide at ("));
  // A base hinge on another leg's platform hinge collides with it at home.
  std::string crossed = defaultAsJoints();
  const std::string platform_first = point(e.home_pose.head<3>() + e.p_PoAi_P[0], units::kMm);
  crossed.replace(crossed.find(other), other.size(), platform_first);
  EXPECT_THAT(problem(crossed), HasSubstr("joints.base_mm: the base hinge of leg 2 and the platform hinge of leg 1 coincide"));
}

TEST(GeometryForms, APivotIsThePointWhosePoseIsCommanded) {
  // C = P moved by the pivot c (in P): a pose [p, R] of C is the pose [p − R·c, R] of P, and
  // the leg lengths of the two agree.
  const fs::path file = kScenarios / "ik_table3_poses.yaml";
  const std::string text = readFile(file.string()).value();
  const HexapodConfig plain = parseScenario(text, file.string()).context.hexapod;
  const HexapodConfig pivoted = parseScenario(
      withHexapod(text, "hexapod:\n  include: hexapod.yaml\n  geometry:\n    pivot_mm: [12, -30, 850]\n"), file.string())
                                    .context.hexapod;
  const Eigen::Vector3d c(12e-3, -30e-3, 850e-3);
  ASSERT_LT((pivoted.pivot - c).norm(), 1e-15);
  const kinematics::HexapodGeometry p = plain.geometry(), g = pivoted.geometry();
  // Home: C sits at the pivot above P's origin.
  EXPECT_LT((g.homePose().head<3>() - (p.homePose().head<3>() + c)).norm(), 1e-15);
  kinematics::Pose of_c = g.homePose();
  of_c.tail<3>() << 0.3 * units::kDeg, -0.2 * units::kDeg, 0.5 * units::kDeg;  // rotations about the pivot
  of_c[0] += 1e-3;
  const kinematics::Transform X_BC = kinematics::transformFromPose(of_c);
  kinematics::Pose of_p = of_c;
  of_p.head<3>() = X_BC.p_BoPo_B - X_BC.R_BP * c;
  const kinematics::InverseKinematics a = kinematics::solveInverseKinematics(g, of_c);
  const kinematics::InverseKinematics b = kinematics::solveInverseKinematics(p, of_p);
  for (std::size_t i = 0; i < a.legs.size(); ++i) EXPECT_NEAR(a.legs[i].length, b.legs[i].length, 1e-15);
  // A pure rotation about the pivot leaves the pivot where it was.
  kinematics::Pose turned = g.homePose();
  turned[5] += 0.5 * units::kDeg;
  const kinematics::InverseKinematics t = kinematics::solveInverseKinematics(g, turned);
  EXPECT_GT(std::abs(t.legs[0].length - g.homeLength(0)), 1e-6);  // the legs did move
  // The stiffness at one physical point is the same whichever frame the pose is in.
  const kinematics::Vector6d k = kinematics::Vector6d::Constant(1.5e8);
  const Eigen::Vector3d q_from_p(0.05, 0.02, 0.3);  // the point, from P's origin (axes of B at home)
  const kinematics::StiffnessSummary at_p = kinematics::stiffnessAt(p, p.homePose(), k, q_from_p);
  const kinematics::StiffnessSummary at_c = kinematics::stiffnessAt(g, g.homePose(), k, q_from_p - c);
  EXPECT_NEAR(at_c.lateral_x / at_p.lateral_x, 1.0, 1e-12);
  EXPECT_NEAR(at_c.lateral_y / at_p.lateral_y, 1.0, 1e-12);
  EXPECT_NEAR(at_c.vertical / at_p.vertical, 1.0, 1e-12);
}

// Requirements and references are the hexapod file's (issue 25): the default hexapod's verdicts
// quote the paper's figures with their sections; a hexapod that declares none (the asymmetric
// example) gets no pass or fail and no published figure anywhere in its results.
TEST(GeometryForms, VerdictsAndReferencesComeFromTheHexapodsOwnFile) {
  const std::string asymmetric = (kScenarios / "examples" / "asymmetric_hexapod.yaml").string();
  for (const char* name : {"stiffness.yaml", "lateral_stiffness.yaml", "table3.yaml", "repeatability.yaml"}) {
    const fs::path file = kScenarios / name;
    const ResultSet own = loadScenario(file.string()).job->run();
    const ResultSet other = loadScenario(file.string(), asymmetric).job->run();
    std::string own_text = own.summary, other_text = other.summary;
    for (const ResultTable& t : own.tables) own_text += t.notes;
    for (const ResultTable& t : other.tables) {
      other_text += t.notes;
      for (const Column& c : t.columns) EXPECT_THAT(c.name, Not(HasSubstr("reference"))) << name << " " << t.name;
      for (const char* verdict : {"meets_requirement", "meets_requirements"}) {
        if (std::none_of(t.columns.begin(), t.columns.end(), [&](const Column& c) { return c.name == verdict; })) continue;
        for (std::size_t r = 0; r < t.rows.size(); ++r)
          EXPECT_THAT(t.cell(r, verdict).text, ::testing::AnyOf(std::string(kNoRequirement), std::string("-")))
              << name << " " << t.name << " row " << r;
      }
    }
    EXPECT_THAT(own_text, HasSubstr("paper section")) << name;
    EXPECT_THAT(other_text, HasSubstr(kNoRequirement)) << name;
    for (const char* figure : {"paper", "139.71", "131.6", "133.0"}) EXPECT_THAT(other_text, Not(HasSubstr(figure))) << name;
  }
  // A payload is named by its own mass.
  HexapodConfig heavier = loadHexapodConfig((kScenarios / "hexapod.yaml").string());
  heavier.payload.mass = 1500.0;
  EXPECT_EQ(heavier.payloadLabel(), "1.5 t payload");
}

// A hexapod that includes the default and changes its hinges keeps values the default calibrated
// for its own hinge and bodies: they are listed as inherited, with what they were calibrated for;
// a hinge given by its notch replaces the included stiffness and stress keys without `~` lines,
// and keeps none of them.
TEST(GeometryForms, AssumptionsInheritedFromTheIncludedHexapodAreListed) {
  const fs::path file = kScenarios / "stiffness.yaml";
  const std::string text = readFile(file.string()).value();
  const auto keys = [](const HexapodConfig& h) {
    std::vector<std::string> k;
    for (const Assumption& a : h.inherited) k.push_back(a.key);
    return k;
  };
  const HexapodConfig softer =
      parseScenario(withHexapod(text, "hexapod:\n  include: hexapod.yaml\n  hinge:\n    bending_stiffness_Nm_per_rad: 600\n"),
                    file.string())
          .context.hexapod;
  EXPECT_THAT(keys(softer), ::testing::IsSupersetOf({"hexapod.hinge.stress_at_limit_MPa", "hexapod.hinge.torsion_stiffness_Nm_per_rad",
                                                     "hexapod.hinge.shear_stiffness_N_per_m", "hexapod.platform.mass_kg",
                                                     "hexapod.leg_bodies.housing_mass_kg", "hexapod.geometry.height_mm"}));
  EXPECT_THAT(softer.inherited.front().reason, HasSubstr("kept from"));
  EXPECT_THAT(softer.inherited.front().reason, HasSubstr("hexapod.yaml, calibrated for"));
  // The notch replaces the included stiffness and stress keys: none of those is inherited.
  const HexapodConfig notched = parseScenario(withHexapod(text, "hexapod:\n  include: hexapod.yaml\n  hinge:\n"
                                                               "    notch: {radius_mm: 20, min_thickness_mm: 3.363, width_mm: 17.76}\n"),
                                              file.string())
                                    .context.hexapod;
  EXPECT_THAT(keys(notched), Not(::testing::Contains("hexapod.hinge.stress_at_limit_MPa")));
  EXPECT_THAT(keys(notched), ::testing::Contains("hexapod.platform.mass_kg"));
  // The included file's requirements stay and are listed; its references (the paper's figures
  // for its own hexapod) are not this hexapod's and are not quoted.
  EXPECT_THAT(keys(softer), ::testing::Contains("hexapod.requirements.lateral_stiffness_min_N_per_um"));
  EXPECT_THAT(keys(softer), ::testing::Contains("hexapod.references.lateral_stiffness_simulated_N_per_um"));
  EXPECT_TRUE(softer.requirements.references.empty());
  EXPECT_NE(softer.requirements.find(Quantity::kLateralStiffness, LoadCase::kWithPayload), nullptr);
  // The default itself inherits nothing and keeps its references; a hexapod that changes only its
  // payload keeps the calibrated values without listing them (they were not calibrated for the
  // payload) but not the references.
  const HexapodConfig own = parseScenario(text, file.string()).context.hexapod;
  EXPECT_TRUE(own.inherited.empty());
  EXPECT_EQ(own.requirements.references.size(), 7u);
  const HexapodConfig lighter =
      parseScenario(withHexapod(text, "hexapod:\n  include: hexapod.yaml\n  payload: {mass_kg: 300}\n"), file.string()).context.hexapod;
  EXPECT_THAT(keys(lighter), Not(::testing::Contains("hexapod.platform.mass_kg")));
  EXPECT_TRUE(lighter.requirements.references.empty());
  // Declaring its own requirements only changes nothing else: the references stay.
  const HexapodConfig budget = parseScenario(withHexapod(text, "hexapod:\n  include: hexapod.yaml\n  requirements: "
                                                               "{lateral_stiffness_min_N_per_um: 100}\n"),
                                             file.string())
                                   .context.hexapod;
  EXPECT_EQ(budget.requirements.references.size(), 7u);
  EXPECT_TRUE(budget.inherited.empty());
}

// The elevation axis is the telescope's (issue 25), checked by symmetry: the whole hexapod turned
// 90 deg about z (its layout's azimuth offset) under gravity turned with it (the elevation axis
// turned too) deflects as the default does, turned. The payload and platform are axisymmetric.
TEST(GeometryForms, GravityTurnsAboutTheDeclaredElevationAxis) {
  const fs::path file = kScenarios / "stiffness.yaml";
  const std::string text = readFile(file.string()).value();
  const HexapodConfig plain = loadHexapodConfig((kScenarios / "hexapod.yaml").string());
  const HexapodConfig turned =
      parseScenario(withHexapod(text, "hexapod:\n  include: hexapod.yaml\n  geometry: {azimuth_offset_deg: 90}\n"
                                      "  telescope: {elevation_axis: [-2, 0, 0]}\n"),
                    file.string())
          .context.hexapod;
  EXPECT_LT((turned.elevation_axis - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-15);  // normalised
  EXPECT_LT((plain.gravityDirection(0.0) - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-15);  // the default: about y
  EXPECT_LT((turned.gravityDirection(0.0) - Eigen::Vector3d(0, -1, 0)).norm(), 1e-15);
  const auto deflection = [](const HexapodConfig& h) {
    ModelOptions o;
    o.elevation = 30 * units::kDeg;
    const CompliantModel model(h, o);
    ModelWorkspace workspace(model);
    const MoveResult home = solveMove(workspace, -1, 0.0, true);  // the rigid home command
    EXPECT_TRUE(home.converged);
    return home.error;
  };
  const kinematics::Vector6d d = deflection(plain), e = deflection(turned);
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(90 * units::kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double off_um = (e.head<3>() - Rz * d.head<3>()).norm() / units::kUm;
  const double off_arcsec = (e.tail<3>() - Rz * d.tail<3>()).norm() / units::kArcsec;
  std::printf("turned hexapod against the default turned: %.3g um, %.3g arcsec (of %.3g um)\n", off_um, off_arcsec,
              d.head<3>().norm() / units::kUm);
  // Measured 1.7e-10 um and 3.2e-11 arcsec (the solver's steps) of a 79.7 um deflection, mostly
  // along x: an axis ignored would leave it there, 80 um off. 2e-9 is about ten times the residual.
  EXPECT_LT(off_um, 2e-9);
  EXPECT_LT(off_arcsec, 5e-10);
  // An axis with a z component is refused where it is written.
  try {
    parseScenario(withHexapod(text, "hexapod:\n  include: hexapod.yaml\n  telescope: {elevation_axis: [0, 1, 0.5]}\n"),
                  file.string());
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& error) {
    EXPECT_THAT(error.what(), HasSubstr("hexapod.telescope.elevation_axis = [0, 1, 0.5]: must be a direction perpendicular"));
  }
}

// Rodrigues: the rotation by the vector v (rad).
Eigen::Matrix3d rotationOf(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, v / angle).toRotationMatrix();
}

TEST(GeometryForms, TheAsymmetricExampleHasTheStiffnessOfVirtualWork) {
  // An independent construction of K: the leg-length changes of small rigid displacements of the
  // platform, by central differences of the inverse kinematics (not the analytic Jacobian), and
  // K = Σ k·∇L·∇Lᵀ from the virtual work of six springs. Displacements are of the pivot C, in B,
  // rotations about it as rotation vectors, which is how stiffnessMatrix defines K.
  const HexapodConfig config = loadHexapodConfig((kScenarios / "examples" / "asymmetric_hexapod.yaml").string());
  ASSERT_TRUE(config.joints.has_value());
  const kinematics::HexapodGeometry g = config.geometry();
  const kinematics::Pose home = g.homePose();
  const kinematics::Transform X_home = kinematics::transformFromPose(home);
  const double h = 1e-6;
  Eigen::Matrix<double, 6, 6> dL;  // row i: ∂L_i/∂[δp; δθ]
  for (int k = 0; k < 6; ++k) {
    kinematics::Vector6d lengths[2];
    for (int side = 0; side < 2; ++side) {
      Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Zero();
      d[k] = side == 0 ? h : -h;
      kinematics::Transform X = X_home;
      X.p_BoPo_B += d.head<3>();
      X.R_BP = rotationOf(d.tail<3>()) * X_home.R_BP;
      const kinematics::InverseKinematics ik = kinematics::solveInverseKinematics(g, kinematics::poseFromTransform(X));
      for (int i = 0; i < 6; ++i) lengths[side][i] = ik.legs[std::size_t(i)].length;
    }
    dL.col(k) = (lengths[0] - lengths[1]) / (2.0 * h);
  }
  const double k_leg = kinematics::legAxialStiffness(config.hinge.parameters().stiffness(hinge::kAxial, hinge::kAxial));
  const Eigen::Matrix<double, 6, 6> virtual_work = k_leg * dL.transpose() * dL;
  const kinematics::Matrix6d analytic = kinematics::stiffnessMatrix(g, home, kinematics::Vector6d::Constant(k_leg));
  const double relative = (virtual_work - analytic).norm() / analytic.norm();
  // Measured 9.5e-11 (the differences' truncation and rounding at h = 1e-6); the issue expects
  // 1e-6 against an independent model, and ten times the residual is asserted here.
  EXPECT_LT(relative, 1e-9);
  std::printf("asymmetric hexapod: |K_virtual_work - K| / |K| = %.3g\n", relative);
  // Its layout is irregular: x and y differ, unlike the symmetric hexapod's.
  const kinematics::StiffnessSummary s = kinematics::stiffnessAt(g, home, kinematics::Vector6d::Constant(k_leg), Eigen::Vector3d::Zero());
  EXPECT_GT(std::abs(s.lateral_x / s.lateral_y - 1.0), 0.01);
}

TEST(GeometryForms, TheCompliantModelOfTheAsymmetricExampleFollowsTheAnalyticCompliance) {
  // Bending near zero, no gravity: a force at the pivot moves it by C·F, with each leg its two
  // hinges in series with the screw back-drive k_t/(2·pitch²), as for the symmetric hexapod
  // (tests/sim/model/compliant_model_test.cc). Here x, y and z couple, so the whole
  // displacement is compared.
  HexapodConfig config = loadHexapodConfig((kScenarios / "examples" / "asymmetric_hexapod.yaml").string());
  hinge::HingeModelParameters p = config.hinge.parameters();
  hinge::Matrix6d K = p.stiffness.matrix();
  K(hinge::kBendX, hinge::kBendX) *= 1e-9;
  K(hinge::kBendY, hinge::kBendY) *= 1e-9;
  p.stiffness = hinge::HingeStiffness::fromMatrix(K);
  config.hinge = hinge::HingeModel(p);
  ModelOptions options;
  options.gravity = options.payload = false;
  const CompliantModel model(config, options);
  ModelWorkspace workspace(model);
  const kinematics::Pose home = model.geometry().homePose();
  const double pitch = model.geometry().actuator(0).screw_lead / (2.0 * units::kPi);
  const double k_leg = kinematics::legAxialStiffness(K(hinge::kAxial, hinge::kAxial), K(hinge::kTorsion, hinge::kTorsion) / (2.0 * pitch * pitch));
  const kinematics::Matrix6d C = kinematics::stiffnessMatrix(model.geometry(), home, kinematics::Vector6d::Constant(k_leg)).inverse();
  double worst = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    f[axis] = 1000.0;
    workspace.setExternalLoad(f, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    const StaticSolution s = workspace.solve(model.motorAngles(home, true), home);
    ASSERT_TRUE(s.converged()) << s.message;
    kinematics::Vector6d wrench = kinematics::Vector6d::Zero();
    wrench.head<3>() = f;
    const Eigen::Vector3d expected = (C * wrench).head<3>();
    const Eigen::Vector3d moved = s.pose.head<3>() - home.head<3>();
    worst = std::max(worst, (moved - expected).norm() / expected.norm());
  }
  // Measured 7.6e-5 (the hinges' leftover bending, shear and torsion, which K leaves out; 2.2e-6
  // for the symmetric hexapod, whose hinges all bend alike); the issue expects a few 1e-4
  // between the compliant model and an independent one. Ten times the residual is asserted.
  EXPECT_LT(worst, 8e-4);
  std::printf("asymmetric hexapod: compliant vs analytic displacement, worst relative %.3g\n", worst);
}

Eigen::Vector3d vectorOf(const Json& j, double unit) { return Eigen::Vector3d(j[0], j[1], j[2]) * unit; }

TEST(GeometryForms, TheRecordRebuildsTheHexapodWithEveryLegsOwnValues) {
  // The hexapod of measured, unequal legs and hinges, as record.json gives it: geometry and each
  // leg's actuator and hinge stops are rebuilt from the record alone and give the same inverse
  // kinematics and limits; the analytic leg stiffness follows from the recorded hinges.
  const Scenario scenario = loadScenario((kScenarios / "examples" / "measured_legs_table3.yaml").string());
  const HexapodConfig& config = scenario.context.hexapod;
  const Json record = Json::parse(scenario.record().dump());  // through text, as a reader of the file gets it
  const Json& hexapod = record["inputs"]["hexapod"];
  const Json& joints = hexapod["geometry"]["joints"];
  kinematics::ExplicitParameters e;
  const Eigen::Vector3d origin = vectorOf(joints["platform_origin_mm"], units::kMm);
  const Eigen::Vector3d pivot = vectorOf(hexapod["geometry"]["pivot_mm"], units::kMm);
  e.home_pose << origin + pivot, 0.0, 0.0, 0.0;  // C: P moved to the pivot, axes B's at home
  kinematics::LegActuators actuators;
  kinematics::Vector6d k_leg;
  ASSERT_EQ(hexapod["legs"].size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    e.p_BoBi_B[i] = vectorOf(joints["base_mm"][i], units::kMm);
    e.p_PoAi_P[i] = vectorOf(joints["platform_mm"][i], units::kMm) - origin - pivot;
    e.n_B[i] = vectorOf(joints["base_axes"][i], 1.0);
    e.j_P[i] = vectorOf(joints["platform_axes"][i], 1.0);
    const Json& leg = hexapod["legs"][i];
    EXPECT_EQ(leg["leg"], int(i) + 1);
    kinematics::ActuatorParameters& a = actuators[i];
    a.screw_lead = leg["actuator"]["screw_lead_mm"].get<double>() * units::kMm;
    a.screw_hand = leg["actuator"]["screw_hand"] == "left" ? kinematics::ScrewHand::kLeft : kinematics::ScrewHand::kRight;
    a.stroke_min = leg["actuator"]["stroke_min_mm"].get<double>() * units::kMm;
    a.stroke_max = leg["actuator"]["stroke_max_mm"].get<double>() * units::kMm;
    a.hinge_angle_limit = leg["hinge_base"]["rotation_limit_deg"].get<double>() * units::kDeg;
    a.platform_hinge_angle_limit = leg["hinge_platform"]["rotation_limit_deg"].get<double>() * units::kDeg;
    const double actuator = leg["actuator"]["axial_stiffness_N_per_m"].is_null()
                                ? std::numeric_limits<double>::infinity() : leg["actuator"]["axial_stiffness_N_per_m"].get<double>();
    k_leg[int(i)] = kinematics::legAxialStiffness(leg["hinge_base"]["stiffness_matrix_SI"][5][5].get<double>(),
                                                  leg["hinge_platform"]["stiffness_matrix_SI"][5][5].get<double>(), actuator);
  }
  const kinematics::HexapodGeometry rebuilt = kinematics::HexapodGeometry::fromCoordinates(e, actuators);
  const kinematics::HexapodGeometry geometry = config.geometry();
  kinematics::Pose pose = geometry.homePose();
  pose << pose.head<3>() + Eigen::Vector3d(3e-3, -2e-3, 1e-3), 0.2 * units::kDeg, -0.3 * units::kDeg, 0.4 * units::kDeg;
  const kinematics::InverseKinematics a = kinematics::solveInverseKinematics(geometry, pose);
  const kinematics::InverseKinematics b = kinematics::solveInverseKinematics(rebuilt, pose);
  double worst = 0.0;
  for (std::size_t i = 0; i < 6; ++i) {
    worst = std::max({worst, std::abs(a.legs[i].length - b.legs[i].length), std::abs(a.legs[i].passive_length - b.legs[i].passive_length)});
    EXPECT_EQ(rebuilt.actuator(int(i)).stroke_max, geometry.actuator(int(i)).stroke_max);
    EXPECT_EQ(rebuilt.actuator(int(i)).platformHingeAngleLimit(), geometry.actuator(int(i)).platformHingeAngleLimit());
  }
  // Measured 9.5e-21 m (the record writes numbers to round-trip); the issue asks 1e-9 m.
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT((k_leg - config.legAxialStiffness()).cwiseAbs().maxCoeff() / k_leg.maxCoeff(), 1e-15);
  // The legs' own values as the example gives them, and the flag that says which legs have any.
  EXPECT_EQ(hexapod["legs"][3]["actuator"]["stroke_max_mm"], 8.0);
  EXPECT_EQ(hexapod["legs"][3]["actuator"]["screw_lead_mm"], 1.0004);
  EXPECT_EQ(hexapod["legs"][4]["drive"]["encoder_counts_per_rev"], 5000);
  EXPECT_EQ(hexapod["legs"][0]["drive"]["encoder_counts_per_rev"], 10000);
  EXPECT_EQ(hexapod["legs"][1]["hinge_platform"]["stiffness_matrix_SI"][0][0], 0.98e3);
  EXPECT_EQ(hexapod["legs"][1]["hinge_base"]["stiffness_matrix_SI"][0][0], 1.17e3);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(hexapod["legs"][i]["differs_from_shared"], i == 1 || i == 3 || i == 4) << i;
  std::printf("rebuilt from the record: IK differs by %.3g m\n", worst);
}

}  // namespace
}  // namespace hexbench::sim
