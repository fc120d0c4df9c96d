#include "sim/config/hexapod_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "hinge_model/notch_flexure.h"
#include "common/units.h"
#include "sim/config/hexapod_reader.h"

namespace hexbench::sim {
namespace {

using ::testing::AllOf;
using ::testing::Contains;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const std::string kDefaultPath = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/hexapod.yaml";

std::string defaultText() {
  std::ifstream in(kDefaultPath);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The default file with `from` replaced by `to` (which must occur exactly once).
std::string edited(const std::string& from, const std::string& to) {
  std::string text = defaultText();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

int lineOf(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

std::vector<std::string> problemsOf(const std::string& text) {
  YamlDocument doc = YamlDocument::parse(text, "h.yaml");
  YamlMap root = doc.root();
  readHexapodConfig(doc, root);
  std::vector<std::string> out;
  for (const ConfigProblem& p : doc.problems()) out.push_back(p.format());
  return out;
}

TEST(HexapodConfig, DefaultFileLoadsInSI) {
  const HexapodConfig c = loadHexapodConfig(kDefaultPath);
  EXPECT_DOUBLE_EQ(c.symmetric.base_radius, 0.55);
  EXPECT_DOUBLE_EQ(c.symmetric.platform_radius, 0.40);
  EXPECT_DOUBLE_EQ(c.symmetric.height, 0.5413);
  EXPECT_DOUBLE_EQ(c.symmetric.base_pair_separation, 20 * units::kDeg);
  EXPECT_DOUBLE_EQ(c.actuator.screw_lead, 1e-3);
  EXPECT_EQ(c.actuator.screw_hand, kinematics::ScrewHand::kRight);
  EXPECT_DOUBLE_EQ(c.geometry().actuator(0).hinge_angle_limit, 2.5 * units::kDeg);  // from the hinge's stop
  EXPECT_EQ(c.actuator_stiffness, std::numeric_limits<double>::infinity());
  const hinge::HingeModelParameters& h = c.hinge.parameters();
  EXPECT_DOUBLE_EQ(h.stiffness(hinge::kAxial, hinge::kAxial), 3.15e8);
  EXPECT_DOUBLE_EQ(h.stiffness(hinge::kBendX, hinge::kBendX), 1.17e3);
  EXPECT_DOUBLE_EQ(h.stiffness(hinge::kBendY, hinge::kBendY), 1.17e3);
  EXPECT_DOUBLE_EQ(h.stiffness(hinge::kTorsion, hinge::kTorsion), 7.7e2);
  EXPECT_DOUBLE_EQ(h.stop.limit(), 2.5 * units::kDeg);
  EXPECT_DOUBLE_EQ(h.stress.parameters().throat_area, 60e-6);
  EXPECT_DOUBLE_EQ(h.stress.parameters().torsion_section_modulus, 60e-9);
  EXPECT_EQ(h.material.name, "17-4PH");
  // The YAML hinge is the library's paper default: stress at the stop 574 MPa, SF 1.92.
  EXPECT_NEAR(c.hinge.vonMisesAtStop(), 574e6, 1e-3);  // measured exactly 0; the tolerance allows for rounding of the value
  EXPECT_EQ(c.hinge.parameters().stiffness.matrix(), hinge::HingeModel::paperDefault().parameters().stiffness.matrix());
  EXPECT_DOUBLE_EQ(c.payload.mass, 1200.0);
  EXPECT_DOUBLE_EQ(c.payload.center_of_mass.z(), 0.3);
  EXPECT_EQ(c.source, kDefaultPath);
  EXPECT_NO_THROW(c.geometry());
}

TEST(HexapodConfig, EveryValueThePaperDoesNotGiveIsAnAssumption) {
  const HexapodConfig c = loadHexapodConfig(kDefaultPath);
  std::set<std::string> assumed;
  for (const Assumption& a : c.assumptions) {
    EXPECT_FALSE(a.reason.empty()) << a.key;
    assumed.insert(a.key);
  }
  // The values the paper gives: lead, hinge axial and bending stiffness, rotation limit and the
  // payload mass. Everything else the file holds is assumed.
  const std::set<std::string> expected = {
      "geometry.base_radius_mm", "geometry.platform_radius_mm", "geometry.base_pair_separation_deg",
      "geometry.platform_pair_separation_deg", "geometry.height_mm", "geometry.azimuth_offset_deg",
      "actuator.screw_hand", "actuator.stroke_min_mm", "actuator.stroke_max_mm",
      "hinge.torsion_stiffness_Nm_per_rad", "hinge.shear_stiffness_N_per_m",
      "hinge.stop_stiffness_Nm_per_rad", "hinge.throat_area_mm2", "hinge.torsion_section_modulus_mm3",
      "hinge.damping_ratio", "hinge.damping_reference_frequency_Hz",
      "platform.mass_kg", "platform.center_of_mass_mm", "platform.principal_inertia_kg_m2",
      "payload.center_of_mass_mm", "payload.principal_inertia_kg_m2",
      "leg_bodies.housing_mass_kg", "leg_bodies.screw_mass_kg", "leg_bodies.nut_mass_kg",
      "drive.harmonic_ratio", "drive.encoder_counts_per_rev", "drive.dead_band_counts",
      "drive.transmission_error_arcsec", "drive.lost_motion_arcsec", "drive.smallest_step_nm",
      "drive.lead_error_periodic_um", "drive.lead_error_cumulative_ratio", "drive.thermal_expansion_um_per_K",
      "drive.homing_repeatability_um"};
  EXPECT_EQ(assumed, expected);
}

TEST(HexapodConfig, ActuatorStiffnessIsOptional) {
  const HexapodConfig c = [] {
    YamlDocument doc = YamlDocument::parse(
        edited("  screw_lead_mm: 1.0", "  axial_stiffness_N_per_m: 2.0e8\n  screw_lead_mm: 1.0"), "h.yaml");
    YamlMap root = doc.root();
    HexapodConfig config = readHexapodConfig(doc, root);
    EXPECT_TRUE(doc.problems().empty());
    return config;
  }();
  EXPECT_DOUBLE_EQ(c.actuator_stiffness, 2.0e8);
}

TEST(HexapodConfig, ALegMayHaveItsOwnActuatorDriveAndHinges) {
  const std::string legs =
      "legs:\n"
      "  - {leg: 3, actuator: {axial_stiffness_N_per_m: 1.0e8, screw_hand: left, stroke_max_mm: 8},\n"
      "     drive: {harmonic_ratio: 80}, hinge_platform: {bending_stiffness_Nm_per_rad: 1.3e3, rotation_limit_deg: 2}}\n"
      "  - {leg: 5, hinge_base: {stiffness_matrix_SI: [[1e3,0,0,0,0,0],[0,1e3,0,0,0,0],[0,0,700,0,0,0],"
      "[0,0,0,1e8,0,0],[0,0,0,0,1e8,0],[0,0,0,0,0,3e8]]}}\n";
  YamlDocument doc = YamlDocument::parse(edited("schema_version: 1\n", "schema_version: 1\n" + legs), "h.yaml");
  YamlMap root = doc.root();
  const HexapodConfig c = readHexapodConfig(doc, root);
  ASSERT_TRUE(doc.problems().empty()) << doc.problems()[0].format();
  EXPECT_DOUBLE_EQ(c.legActuatorStiffness(2), 1.0e8);
  EXPECT_FALSE(std::isfinite(c.legActuatorStiffness(0)));  // the shared value: rigid
  EXPECT_EQ(c.legActuator(2).screw_hand, kinematics::ScrewHand::kLeft);
  EXPECT_EQ(c.legActuator(1).screw_hand, kinematics::ScrewHand::kRight);
  EXPECT_DOUBLE_EQ(c.legActuator(2).stroke_max, 8 * units::kMm);
  EXPECT_DOUBLE_EQ(c.legActuator(2).stroke_min, -10 * units::kMm);  // the shared value
  EXPECT_DOUBLE_EQ(c.legDrive(2).harmonic_ratio, 80.0);
  EXPECT_EQ(c.legDrive(2).encoder_counts_per_rev, 10000);  // the rest of the drive is the shared one
  EXPECT_DOUBLE_EQ(c.legDrive(0).harmonic_ratio, 100.0);
  // The platform hinge of leg 3: bending and stop its own, the rest (axial, torsion) the shared hinge's.
  const hinge::Matrix6d& k3 = c.platformHinge(2).parameters().stiffness.matrix();
  EXPECT_DOUBLE_EQ(k3(hinge::kBendX, hinge::kBendX), 1.3e3);
  EXPECT_DOUBLE_EQ(k3(hinge::kBendY, hinge::kBendY), 1.3e3);
  EXPECT_DOUBLE_EQ(k3(hinge::kAxial, hinge::kAxial), 3.15e8);
  EXPECT_DOUBLE_EQ(k3(hinge::kTorsion, hinge::kTorsion), 7.7e2);
  EXPECT_DOUBLE_EQ(c.legActuator(2).platformHingeAngleLimit(), 2 * units::kDeg);
  EXPECT_DOUBLE_EQ(c.legActuator(2).hinge_angle_limit, 2.5 * units::kDeg);
  EXPECT_DOUBLE_EQ(c.baseHinge(2).parameters().stiffness(hinge::kBendX, hinge::kBendX), 1.17e3);
  // Leg 5's base hinge: a matrix replaces the shared four values.
  EXPECT_DOUBLE_EQ(c.baseHinge(4).parameters().stiffness(hinge::kAxial, hinge::kAxial), 3e8);
  EXPECT_DOUBLE_EQ(c.baseHinge(4).parameters().stiffness(hinge::kTorsion, hinge::kTorsion), 700);
  EXPECT_DOUBLE_EQ(c.legAxialStiffness()[4], kinematics::legAxialStiffness(3e8, 3.15e8, std::numeric_limits<double>::infinity()));
  EXPECT_TRUE(c.legsDiffer());
  EXPECT_FALSE(c.geometry().legsAlike());
  EXPECT_LT(kinematics::signedPitch(c.geometry().actuator(2)), 0.0);

  // Strict like the rest, each problem at its key.
  const auto problems = [&](const std::string& text) {
    return problemsOf(edited("schema_version: 1\n", "schema_version: 1\n" + text));
  };
  EXPECT_THAT(problems("legs:\n  - {leg: 7}\n"), ElementsAre(HasSubstr("legs[0].leg = 7: must be at least 1 and at most 6")));
  const std::string stroke = "actuator: {stroke_max_mm: 5}";
  EXPECT_THAT(problems("legs:\n  - {leg: 2, " + stroke + "}\n  - {leg: 2, " + stroke + "}\n"),
              ElementsAre(HasSubstr("legs[1].leg = 2: this leg is already given above")));
  EXPECT_THAT(problems("legs:\n  - {leg: 2, " + stroke + ", stroke_mm: 3}\n"),
              ElementsAre(HasSubstr("legs[0].stroke_mm: unknown key (known here: actuator, drive, hinge_base, hinge_platform, leg)")));
  EXPECT_THAT(problems("legs:\n  - {leg: 2}\n"), ElementsAre(HasSubstr("legs[0]: gives leg 2 nothing of its own")));
  EXPECT_THAT(problems("legs:\n  - {leg: 2, drive: {}}\n"), ElementsAre(HasSubstr("legs[0].drive = {}: is empty")));
  // A misspelt key is told every key of its section, the optional ones too.
  EXPECT_THAT(problems("legs:\n  - {leg: 2, actuator: {hand: left}}\n"),
              ElementsAre(HasSubstr("legs[0].actuator.hand: unknown key (known here: axial_stiffness_N_per_m, length_offset_mm, screw_hand, "
                                    "screw_lead_mm, stroke_max_mm, stroke_min_mm)")));
  EXPECT_THAT(problems("legs:\n  - {leg: 2, drive: {encoder_count_per_rev: 5}}\n"),
              ElementsAre(HasSubstr("known here: dead_band_counts, encoder_counts_per_rev")));
  EXPECT_THAT(problems("legs:\n  - {leg: 2, actuator: {stroke_min_mm: 0, stroke_max_mm: 0}}\n"),
              ElementsAre(HasSubstr("legs[0].actuator.stroke_min_mm = 0 mm: this leg's stroke_min_mm and stroke_max_mm are both 0 mm")));
  // A rotor without a position loop would change nothing.
  EXPECT_THAT(problems("legs:\n  - {leg: 2, drive: {rotor_inertia_kg_m2: 1e-4}}\n"),
              ElementsAre(HasSubstr("legs[0].drive.rotor_inertia_kg_m2: needs servo_stiffness_Nm_per_rad")));
  EXPECT_THAT(problems("legs:\n  - {leg: 2, drive: {rotor_inertia_kg_m2: 1e-4, servo_stiffness_Nm_per_rad: 50}}\n"),
              ::testing::IsEmpty());
  // An entry of a leg that does not exist is still checked.
  EXPECT_THAT(problems("legs:\n  - {leg: 7, actuator: {stroke_max_mm: -5}}\n"),
              ElementsAre(HasSubstr("legs[0].leg = 7"), HasSubstr("legs[0].actuator.stroke_max_mm = -5")));
  EXPECT_THAT(problems("legs:\n  - {leg: 2, actuator: {stroke_max_mm: -1}}\n"),
              ElementsAre(HasSubstr("legs[0].actuator.stroke_max_mm = -1: must be at least 0 mm")));
  EXPECT_THAT(problems("legs:\n  - {leg: 2, drive: {homing_repeatability_um: 1}}\n"),
              ElementsAre(HasSubstr("legs[0].drive.homing_repeatability_um: shared by the legs")));
  EXPECT_THAT(problems("legs:\n  - {leg: 2, hinge_base: {bending_stiffness_Nm_per_rad: -3}}\n"),
              ElementsAre(HasSubstr("legs[0].hinge_base.bending_stiffness_Nm_per_rad = -3: must be at least 0.01")));
  EXPECT_THAT(problems("legs:\n  - {leg: 2, hinge_base: {bending_stiffnes_Nm_per_rad: 3}}\n"),
              ElementsAre(HasSubstr("legs[0].hinge_base.bending_stiffnes_Nm_per_rad: unknown key")));
  EXPECT_THAT(problems("legs:\n  - {leg: 2, hinge_base: {stiffness_matrix_SI: [[1]], axial_stiffness_N_per_m: 1}}\n"),
              Contains(HasSubstr("legs[0].hinge_base.axial_stiffness_N_per_m: give either stiffness_matrix_SI")));
  // A leg's stroke that the leg cannot reach is reported at the leg's key.
  EXPECT_THAT(problems("legs:\n  - {leg: 4, actuator: {stroke_min_mm: -900}}\n"),
              ElementsAre(HasSubstr("legs[0].actuator.stroke_min_mm: leg 4:")));
}

struct BadCase {
  const char* name;
  std::string from, to;
  std::string expected;  // the message, after "h.yaml:LINE:COL: "
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class HexapodConfigBadValue : public ::testing::TestWithParam<BadCase> {};

TEST_P(HexapodConfigBadValue, IsReportedWithFileLineKeyValueAndUnit) {
  const BadCase& c = GetParam();
  const std::string text = edited(c.from, c.to);
  const std::vector<std::string> problems = problemsOf(text);
  ASSERT_EQ(problems.size(), 1u) << ::testing::PrintToString(problems);
  // The problem sits on the line of the edited value: the first line of `to` that `from`
  // does not have.
  std::string changed = c.to;
  for (std::size_t start = 0; start < c.to.size();) {
    const std::size_t end = c.to.find('\n', start);
    const std::string line = c.to.substr(start, end - start);
    if (c.from.find(line) == std::string::npos) {
      changed = line;
      break;
    }
    if (end == std::string::npos) break;
    start = end + 1;
  }
  const std::string prefix = "h.yaml:" + std::to_string(lineOf(text, changed)) + ":";
  EXPECT_EQ(problems[0].rfind(prefix, 0), 0u) << problems[0];
  EXPECT_THAT(problems[0], HasSubstr(c.expected));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, HexapodConfigBadValue,
    ::testing::Values(
        BadCase{"NegativeRadius", "base_radius_mm:\n    value: 550\n", "base_radius_mm:\n    value: -550\n",
                "geometry.base_radius_mm = -550: must be at least 1 mm and at most 10000 mm (a hexapod between 1 mm and 10 m across)"},
        BadCase{"AbsurdRadius", "base_radius_mm:\n    value: 550\n", "base_radius_mm:\n    value: 5.5e9\n",
                "geometry.base_radius_mm = 5.5e9: must be at least 1 mm and at most 10000 mm"},
        BadCase{"NaN", "  screw_lead_mm: 1.0", "  screw_lead_mm: .nan",
                "actuator.screw_lead_mm = .nan: must be a finite number"},
        BadCase{"Infinity", "axial_stiffness_N_per_m: 3.15e8", "axial_stiffness_N_per_m: .inf",
                "hinge.axial_stiffness_N_per_m = .inf: must be a finite number"},
        BadCase{"ZeroStiffness", "bending_stiffness_Nm_per_rad: 1.17e3", "bending_stiffness_Nm_per_rad: 0",
                "hinge.bending_stiffness_Nm_per_rad = 0: must be at least 0.01 N·m/rad and at most 1e+09 N·m/rad"},
        BadCase{"WrongType", "  mass_kg: 1200", "  mass_kg: heavy",
                "payload.mass_kg = heavy: expected a number, found \"heavy\""},
        BadCase{"QuotedNumber", "  mass_kg: 1200", "  mass_kg: \"1200\"",
                "payload.mass_kg = \"1200\": expected a number, found a quoted string"},
        BadCase{"Hand", "    value: right\n", "    value: up\n",
                "actuator.screw_hand = up: must be one of right, left"},
        BadCase{"PositiveStrokeMin", "    value: -10\n", "    value: 1\n",
                "actuator.stroke_min_mm = 1: must be at least -1000 mm and at most 0 mm (down to 1 m below home)"},
        BadCase{"NoStroke", "    value: -10\n    assumption: stroke not given; ±10 mm covers the 6 mm moves of Table 3 with margin\n  stroke_max_mm:\n    value: 10\n",
                "    value: -0\n    assumption: stroke not given; ±10 mm covers the 6 mm moves of Table 3 with margin\n  stroke_max_mm:\n    value: 0\n",
                "actuator.stroke_min_mm = 0: stroke_min_mm and stroke_max_mm are both 0: the legs could not move"},
        BadCase{"Material", "  material: 17-4PH ", "  material: unobtainium ",
                "hinge.material = unobtainium: must be one of 17-4PH, Ti-6Al-4V"},
        BadCase{"RotationLimit", "  rotation_limit_deg: 2.5", "  rotation_limit_deg: 95",
                "hinge.rotation_limit_deg = 95: must be at least 0.01 deg and at most 30 deg (a flexure's stop between 0.01 and 30 deg)"},
        BadCase{"ShortVector", "    value: [0, 0, 300]\n", "    value: [0, 300]\n",
                "payload.center_of_mass_mm = [...]: expected a list of three numbers [x, y, z], found a list of 2"},
        BadCase{"NegativeInertia", "    value: [133, 133, 254]\n", "    value: [133, -133, 254]\n",
                "payload.principal_inertia_kg_m2[1] = -133: must be at least 0 kg·m² and at most 1e+06 kg·m²"},
        BadCase{"InertiaNoBodyHas", "    value: [133, 133, 254]\n", "    value: [133, 133, 300]\n",
                "payload.principal_inertia_kg_m2 = [133, 133, 300] kg·m²: no body has these principal moments: each "
                "must be at most the sum of the other two"},
        BadCase{"UnknownKey", "  nut_mass_kg:", "  nut_mas_kg: 3\n  nut_mass_kg:",
                "leg_bodies.nut_mas_kg: unknown key (known here: housing_mass_kg, nut_mass_kg, screw_mass_kg)"},
        BadCase{"UnknownSection", "schema_version: 1\n", "thermal: {}\nschema_version: 1\n",
                "thermal: unknown key (known here: actuator, drive, geometry, hinge, leg_bodies, legs, payload, platform, references, requirements, schema_version, telescope)"},
        BadCase{"SchemaVersion", "schema_version: 1\n", "schema_version: 2\n",
                "schema_version = 2: this hexbench reads schema version 1"},
        BadCase{"EmptyAssumption", "    assumption: stroke not given; ±10 mm covers the 6 mm moves of Table 3 with margin\n  stroke_max_mm",
                "    assumption: \"\"\n  stroke_max_mm",
                "actuator.stroke_min_mm.assumption: must be a one-line reason"}),
    [](const ::testing::TestParamInfo<BadCase>& param) { return param.param.name; });

TEST(HexapodConfig, ABodyWithoutMassHasNoInertia) {
  const std::vector<std::string> problems = problemsOf(edited("  mass_kg: 1200", "  mass_kg: 0"));
  ASSERT_EQ(problems.size(), 1u) << ::testing::PrintToString(problems);
  EXPECT_THAT(problems[0], HasSubstr("payload.principal_inertia_kg_m2 = [133, 133, 254] kg·m²: a body without mass "
                                     "(mass_kg 0) has no inertia"));
}

TEST(HexapodConfig, FullStiffnessMatrixReplacesTheFourValues) {
  const std::string matrix =
      "  stiffness_matrix_SI:\n"
      "    - [1.17e3, 0, 0, 0, -2.0e4, 0]\n"
      "    - [0, 1.17e3, 0, 2.0e4, 0, 0]\n"
      "    - [0, 0, 7.7e2, 0, 0, 0]\n"
      "    - [0, 2.0e4, 0, 1.0e8, 0, 0]\n"
      "    - [-2.0e4, 0, 0, 0, 1.0e8, 0]\n"
      "    - [0, 0, 0, 0, 0, 3.15e8]\n";
  std::string text = defaultText();
  const auto from = text.find("  axial_stiffness_N_per_m: 3.15e8");
  const auto to = text.find("  # stiffness_matrix_SI");
  text.replace(from, to - from, matrix);
  YamlDocument doc = YamlDocument::parse(text, "h.yaml");
  YamlMap root = doc.root();
  const HexapodConfig c = readHexapodConfig(doc, root);
  ASSERT_TRUE(doc.problems().empty()) << doc.problems()[0].format();
  EXPECT_FALSE(c.hinge.parameters().stiffness.isDiagonal());
  EXPECT_EQ(c.hinge.parameters().stiffness(hinge::kShearY, hinge::kBendX), -2.0e4);

  // Both forms at once, and a matrix that is not positive definite.
  std::string both = defaultText();
  both.replace(both.find("  # stiffness_matrix_SI"), 0, matrix);
  const std::vector<std::string> problems = problemsOf(both);
  ASSERT_EQ(problems.size(), 4u);
  EXPECT_THAT(problems[0], HasSubstr("hinge.axial_stiffness_N_per_m: give either stiffness_matrix_SI or the four stiffness values, not both"));
  std::string indefinite = text;
  indefinite.replace(indefinite.find("[1.17e3, 0, 0, 0, -2.0e4, 0]"), 28, "[1.17e3, 0, 0, 0, -2.0e6, 0]");
  indefinite.replace(indefinite.find("[-2.0e4, 0, 0, 0, 1.0e8, 0]"), 27, "[-2.0e6, 0, 0, 0, 1.0e8, 0]");
  EXPECT_THAT(problemsOf(indefinite),
              ElementsAre(AllOf(HasSubstr(":1: hinge: the matrix is not positive definite (smallest eigenvalue"),
                                HasSubstr("h.yaml:" + std::to_string(lineOf(indefinite, "hinge:"))))));
  std::string ragged = text;
  ragged.replace(ragged.find("[0, 0, 7.7e2, 0, 0, 0]"), 22, "[0, 0, 7.7e2, 0, 0]");
  EXPECT_THAT(problemsOf(ragged),
              ElementsAre(HasSubstr("hinge.stiffness_matrix_SI[2] = [...]: expected a row of six numbers, found a list of 5")));
}

// The default file with the hinge's stiffness and stress keys replaced by a notch geometry.
std::string withNotch(const std::string& notch) {
  std::string text = defaultText();
  const auto stiffness_from = text.find("  axial_stiffness_N_per_m: 3.15e8");
  text.erase(stiffness_from, text.find("  # stiffness_matrix_SI") - stiffness_from);
  const auto stress_from = text.find("  stress_at_limit_MPa: 574");
  text.erase(stress_from, text.find("  pivot_drift_along_m_per_rad") - stress_from);
  return text.replace(text.find("  # stiffness_matrix_SI"), 0, notch);
}

HexapodConfig withLegs(const std::string& legs) {
  YamlDocument doc = YamlDocument::parse(edited("schema_version: 1\n", "schema_version: 1\n" + legs), "h.yaml");
  YamlMap root = doc.root();
  HexapodConfig c = readHexapodConfig(doc, root);
  EXPECT_TRUE(doc.problems().empty()) << doc.problems()[0].format();
  return c;
}

TEST(HexapodConfig, ALegsValueEqualToTheSharedOneChangesNothing) {
  const HexapodConfig c = withLegs(
      "legs:\n  - {leg: 3, actuator: {stroke_max_mm: 10, screw_lead_mm: 1.0}, drive: {encoder_counts_per_rev: 10000},\n"
      "     hinge_base: {bending_stiffness_Nm_per_rad: 1.17e3}}\n");
  EXPECT_FALSE(c.legDiffers(2));
  EXPECT_FALSE(withLegs("legs:\n  - {leg: 3, drive: {encoder_counts_per_rev: 5000}}\n").legDiffers(1));
  EXPECT_TRUE(withLegs("legs:\n  - {leg: 3, drive: {encoder_counts_per_rev: 5000}}\n").legDiffers(2));
  EXPECT_TRUE(withLegs("legs:\n  - {leg: 3, hinge_base: {bending_stiffness_Nm_per_rad: 1.3e3}}\n").legDiffers(2));
}

TEST(HexapodConfig, ALegsOwnStopKeepsTheSharedStressAnchor) {
  // The 574 MPa of the FEA are at the shared 2.5 deg stop; a leg that only moves its stop to 5
  // deg has the same stress at a given bend, not 574 MPa at 5 deg.
  const HexapodConfig c = withLegs("legs:\n  - {leg: 1, hinge_base: {rotation_limit_deg: 5}}\n");
  EXPECT_DOUBLE_EQ(c.baseHinge(0).parameters().stop.limit(), 5 * units::kDeg);
  EXPECT_EQ(c.baseHinge(0).parameters().stress.parameters().anchor_angle, c.hinge.parameters().stress.parameters().anchor_angle);
  EXPECT_DOUBLE_EQ(c.baseHinge(0).parameters().stress.vonMises(1e-2, 0, 0, 0, c.hinge.parameters().material),
                   c.hinge.parameters().stress.vonMises(1e-2, 0, 0, 0, c.hinge.parameters().material));
  // Given with its own stress, the anchor is the leg's stop.
  const HexapodConfig d = withLegs("legs:\n  - {leg: 1, hinge_base: {rotation_limit_deg: 5, stress_at_limit_MPa: 900}}\n");
  EXPECT_DOUBLE_EQ(d.baseHinge(0).parameters().stress.parameters().anchor_angle, 5 * units::kDeg);
}

TEST(HexapodConfig, AnAssumptionEveryLegReplacesIsNotCarried) {
  std::string six = "legs:\n";
  for (int leg = 1; leg <= 6; ++leg) six += "  - {leg: " + std::to_string(leg) + ", actuator: {screw_hand: left}}\n";
  const auto has = [](const HexapodConfig& c, const std::string& key) {
    return std::any_of(c.assumptions.begin(), c.assumptions.end(), [&](const Assumption& a) { return a.key == key; });
  };
  EXPECT_FALSE(has(withLegs(six), "actuator.screw_hand"));
  EXPECT_TRUE(has(withLegs(six), "actuator.stroke_min_mm"));
  EXPECT_TRUE(has(withLegs("legs:\n  - {leg: 2, actuator: {screw_hand: left}}\n"), "actuator.screw_hand"));
  // The hinge's: all twelve hinges must replace it (here by matrices of their own).
  std::string matrices = "legs:\n";
  const std::string m = "{stiffness_matrix_SI: [[1e3,0,0,0,0,0],[0,1e3,0,0,0,0],[0,0,700,0,0,0],[0,0,0,1e8,0,0],"
                        "[0,0,0,0,1e8,0],[0,0,0,0,0,3e8]]}";
  for (int leg = 1; leg <= 6; ++leg)
    matrices += "  - {leg: " + std::to_string(leg) + ", hinge_base: " + m + (leg < 6 ? ", hinge_platform: " + m : "") + "}\n";
  EXPECT_TRUE(has(withLegs(matrices), "hinge.torsion_stiffness_Nm_per_rad"));  // leg 6's platform hinge still uses it
  matrices.replace(matrices.rfind("}"), 1, ", hinge_platform: " + m + "}");
  EXPECT_FALSE(has(withLegs(matrices), "hinge.torsion_stiffness_Nm_per_rad"));
  EXPECT_TRUE(has(withLegs(matrices), "hinge.stop_stiffness_Nm_per_rad"));
}

TEST(HexapodConfig, ALegsHingeOnASharedNotch) {
  // The shared hinge a notch. A leg's hinge may change its material (the notch's stiffness
  // follows), may not give stress keys alone (the notch gives them), and leaving the notch for
  // four values needs all four and the stress keys.
  const std::string notch = "  notch: {radius_mm: 20, min_thickness_mm: 3.363, width_mm: 17.76}\n";
  const auto with = [&](const std::string& legs) {
    std::string text = withNotch(notch);
    return text.replace(text.find("schema_version: 1\n"), 18, "schema_version: 1\n" + legs);
  };
  YamlDocument doc = YamlDocument::parse(with("legs:\n  - {leg: 1, hinge_base: {material: Ti-6Al-4V}}\n"), "h.yaml");
  YamlMap root = doc.root();
  const HexapodConfig c = readHexapodConfig(doc, root);
  ASSERT_TRUE(doc.problems().empty()) << doc.problems()[0].format();
  const hinge::CircularNotch n{20e-3, 3.363e-3, 17.76e-3};
  EXPECT_DOUBLE_EQ(c.baseHinge(0).parameters().stiffness(hinge::kAxial, hinge::kAxial),
                   hinge::notchHingeStiffness({n, n, hinge::materialByName("Ti-6Al-4V")}).axial);
  EXPECT_DOUBLE_EQ(c.platformHinge(0).parameters().stiffness(hinge::kAxial, hinge::kAxial),
                   hinge::notchHingeStiffness({n, n, hinge::material17_4PH()}).axial);
  EXPECT_THAT(problemsOf(with("legs:\n  - {leg: 1, hinge_base: {stress_at_limit_MPa: 500}}\n")),
              ElementsAre(HasSubstr("legs[0].hinge_base.stress_at_limit_MPa: the shared hinge's notch gives")));
  EXPECT_THAT(problemsOf(with("legs:\n  - {leg: 1, hinge_base: {bending_stiffness_Nm_per_rad: 1e3}}\n")),
              ElementsAre(HasSubstr("legs[0].hinge_base: the shared hinge's stiffness is a notch, which a leg's stiffness "
                                    "values replace whole: give axial_stiffness_N_per_m, shear_stiffness_N_per_m and "
                                    "torsion_stiffness_Nm_per_rad as well"),
                          HasSubstr("legs[0].hinge_base: the shared hinge is a notch, whose stress model a leg's own "
                                    "stiffness leaves: give stress_at_limit_MPa, throat_area_mm2 and "
                                    "torsion_section_modulus_mm3 as well")));
  EXPECT_THAT(problemsOf(with("legs:\n  - {leg: 1, hinge_base: {notch: {min_thickness_mm: 3}}}\n")),
              ElementsAre(HasSubstr("legs[0].hinge_base.notch: a leg's notch replaces the shared hinge's stiffness and is "
                                    "not merged with a shared notch: give radius_mm and width_mm as well")));
}

TEST(HexapodConfig, NotchGeometryGivesTheHingeStiffnessAndStress) {
  // notch_design's 20 mm design (its bending one notch about its axis in series with the other
  // about its stiff one).
  const std::string notch = "  notch: {radius_mm: 20, min_thickness_mm: 3.506, width_mm: 17.28}\n";
  YamlDocument doc = YamlDocument::parse(withNotch(notch), "h.yaml");
  YamlMap root = doc.root();
  const HexapodConfig c = readHexapodConfig(doc, root);
  ASSERT_TRUE(doc.problems().empty()) << doc.problems()[0].format();
  const hinge::CircularNotch n{20e-3, 3.506e-3, 17.28e-3};
  const hinge::Material steel = hinge::material17_4PH();
  const hinge::DiagonalStiffness k = hinge::notchHingeStiffness({n, n, steel});
  const hinge::HingeStiffness& K = c.hinge.parameters().stiffness;
  EXPECT_TRUE(K.isDiagonal());
  EXPECT_EQ(K(hinge::kBendX, hinge::kBendX), k.bending_x);
  EXPECT_EQ(K(hinge::kAxial, hinge::kAxial), k.axial);
  EXPECT_EQ(K(hinge::kTorsion, hinge::kTorsion), k.torsion);
  EXPECT_EQ(K(hinge::kShearY, hinge::kShearY), k.shear_y);
  // This notch has the paper's stiffness...
  std::printf("rounded notch: bending %.2e, axial %.2e off\n", k.bending_x / 1.17e3 - 1.0, k.axial / 3.15e8 - 1.0);
  EXPECT_NEAR(k.bending_x / 1.17e3, 1.0, 1e-3);  // rounded notch inputs; measured 1.3e-4
  EXPECT_NEAR(k.axial / 3.15e8, 1.0, 1e-3);  // rounded notch inputs; measured 6.3e-5
  // ...but its own stress at the stop, well above the paper's FEA hinge (574 MPa).
  EXPECT_DOUBLE_EQ(c.hinge.vonMisesAtStop(), hinge::notchPeakStress(n, steel, 2.5 * units::kDeg));
  EXPECT_GT(c.hinge.vonMisesAtStop(), 1000e6);

  // With Ti-6Al-4V the same notch is softer by the modulus ratio.
  std::string titanium = withNotch(notch);
  titanium.replace(titanium.find("material: 17-4PH"), 16, "material: Ti-6Al-4V");
  YamlDocument ti_doc = YamlDocument::parse(titanium, "h.yaml");
  YamlMap ti_root = ti_doc.root();
  const HexapodConfig ti = readHexapodConfig(ti_doc, ti_root);
  ASSERT_TRUE(ti_doc.problems().empty()) << ti_doc.problems()[0].format();
  // measured 1.1e-16 (rounding), about a tenth of the tolerance
  EXPECT_NEAR(ti.hinge.parameters().stiffness(hinge::kAxial, hinge::kAxial) / k.axial, 113.8 / 196.5, 2e-15);
}

TEST(HexapodConfig, NotchesApartGiveTheCoupledStiffnessTurnedAtThePlatform) {
  // notch_distance_mm: the two notches 44 mm apart, the coupled 6×6 at the hinge's centre from the
  // closed forms (notchHingeCompliance), the first notch toward the base at a base hinge and
  // toward the platform at a platform hinge, as a part given by its geometry.
  const std::string notch = "  notch: {radius_mm: 20, min_thickness_mm: 3.363, width_mm: 17.76, notch_distance_mm: 44}\n";
  YamlDocument doc = YamlDocument::parse(withNotch(notch), "h.yaml");
  YamlMap root = doc.root();
  const HexapodConfig c = readHexapodConfig(doc, root);
  ASSERT_TRUE(doc.problems().empty()) << doc.problems()[0].format();
  const hinge::CircularNotch n{20e-3, 3.363e-3, 17.76e-3};
  const hinge::Matrix6d C = hinge::notchHingeCompliance({n, n, hinge::material17_4PH()}, 44e-3);
  const hinge::Matrix6d& K_base = c.baseHinge(0).parameters().stiffness.matrix();
  const hinge::Matrix6d& K_platform = c.platformHinge(0).parameters().stiffness.matrix();
  const double residual = (K_base * C - hinge::Matrix6d::Identity()).cwiseAbs().maxCoeff();
  std::printf("K·C − I: %.2g\n", residual);
  EXPECT_LT(residual, 2e-13);  // measured 1.4e-14 (the inverse of a coupled matrix in doubles)
  EXPECT_EQ(K_platform, hinge::turnedEndForEnd(c.baseHinge(0).parameters().stiffness).matrix());
  // Coupled (the compliance's C(θx, uy) is negative, the bend being at the first notch, z = −d/2),
  // and the coupling's sign turns with the part.
  EXPECT_LT(C(hinge::kBendX, hinge::kShearY), 0.0);
  EXPECT_GT(K_base(hinge::kBendX, hinge::kShearY), 0.0);
  EXPECT_EQ(K_platform(hinge::kBendX, hinge::kShearY), -K_base(hinge::kBendX, hinge::kShearY));
  EXPECT_EQ(c.hinge_notch_distance, 44e-3);
  // Notches closer than their two radii cross.
  EXPECT_THAT(problemsOf(withNotch("  notch: {radius_mm: 20, min_thickness_mm: 3.363, width_mm: 17.76, notch_distance_mm: 30}\n")),
              ElementsAre(HasSubstr("hinge.notch.notch_distance_mm = 30 mm: the notches cross: at least 2 radius = 40 mm between their centres")));
}

TEST(HexapodConfig, NotchGeometryConflictsAndBadDimensionsAreReported) {
  const std::string notch = "  notch: {radius_mm: 20, min_thickness_mm: 3.363, width_mm: 17.76}\n";
  std::string both = withNotch(notch + "  axial_stiffness_N_per_m: 3.15e8\n  throat_area_mm2: 60\n");
  EXPECT_THAT(problemsOf(both),
              ElementsAre(AllOf(HasSubstr("h.yaml:" + std::to_string(lineOf(both, "  axial_stiffness_N_per_m")) + ":"),
                                HasSubstr("hinge.axial_stiffness_N_per_m: the notch geometry gives the hinge's "
                                          "stiffness and stress; give either notch or this key, not both")),
                          HasSubstr("hinge.throat_area_mm2: the notch geometry gives")));
  const std::string bad = withNotch("  notch: {radius_mm: -20, min_thickness_mm: 3.363, width_mm: 17.76}\n");
  EXPECT_THAT(problemsOf(bad), ElementsAre(AllOf(HasSubstr("h.yaml:" + std::to_string(lineOf(bad, "  notch:"))),
                                                 HasSubstr("hinge.notch.radius_mm = -20"))));
  EXPECT_THAT(problemsOf(withNotch("  notch: {radius_mm: 20, width_mm: 17.76}\n")),
              ElementsAre(HasSubstr("hinge.notch.min_thickness_mm")));
}

TEST(HexapodConfig, MissingKeyIsNamedAtItsSection) {
  const std::string text = edited("  screw_mass_kg:\n    value: 2\n", "");
  EXPECT_THAT(problemsOf(text),
              ElementsAre("h.yaml:" + std::to_string(lineOf(text, "leg_bodies:")) +
                          ":1: leg_bodies.screw_mass_kg: missing required key"));
}

TEST(HexapodConfig, MissingSectionIsNamed) {
  std::string text = defaultText();
  text = text.substr(0, text.find("leg_bodies:"));
  EXPECT_THAT(problemsOf(text), ElementsAre("h.yaml:1:1: leg_bodies: missing required section"));
}

TEST(HexapodConfig, AllProblemsOfAFileAreReportedTogether) {
  std::string text = edited("  screw_lead_mm: 1.0", "  screw_lead_mm: -1");
  text.replace(text.find("  mass_kg: 1200"), 15, "  mass_kg: lots");
  text += "colour: blue\n";
  try {
    YamlDocument doc = YamlDocument::parse(text, "h.yaml");
    YamlMap root = doc.root();
    readHexapodConfig(doc, root);
    doc.throwIfProblems();
    FAIL();
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.problems().size(), 3u);
    EXPECT_EQ(e.problems()[0].key, "actuator.screw_lead_mm");
    EXPECT_EQ(e.problems()[1].key, "payload.mass_kg");
    EXPECT_EQ(e.problems()[2].key, "colour");
  }
}

TEST(HexapodConfig, GeometryThatCannotBeBuiltIsReportedAtTheGeometrySection) {
  // Equal radii with 60° pairs put every platform hinge straight above its base hinge.
  std::string text = edited("  platform_radius_mm:\n    value: 400", "  platform_radius_mm:\n    value: 550");
  for (const char* key : {"base_pair_separation_deg:\n    value: 20", "platform_pair_separation_deg:\n    value: 20"}) {
    const std::string from(key);
    text.replace(text.find(from), from.size(), from.substr(0, from.size() - 2) + "60");
  }
  const std::vector<std::string> problems = problemsOf(text);
  ASSERT_EQ(problems.size(), 6u);
  EXPECT_EQ(problems[0], "h.yaml:" + std::to_string(lineOf(text, "geometry:")) +
                             ":1: geometry: leg 1 is vertical at home, so a horizontal hinge axis "
                             "perpendicular to it is not defined: give explicit coordinates and axes");
}

TEST(HexapodConfig, LoadThrowsWithTheFileName) {
  try {
    loadHexapodConfig("/nonexistent/hexapod.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/hexapod.yaml: no such file");
  }
}

}  // namespace
}  // namespace hexbench::sim
