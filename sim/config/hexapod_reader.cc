// Tests: tests/sim/config/hexapod_config_test.cc (the reader and the structs it fills, together).
#include "sim/config/hexapod_reader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>

#include "hinge_model/fea_hinge.h"
#include "hinge_model/notch_flexure.h"
#include "sim/config/fea_hinges.h"
#include "sim/config/requirements_reader.h"
#include "common/text.h"
#include "common/units.h"

namespace hexbench::sim {
namespace {

using kinematics::ScrewHand;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The ranges of a real hexapod, in each key's unit, with the reason a refusal gives. They catch
// typing errors (a radius in m under a _mm key, a stiffness off by orders of magnitude) and the
// values no real part has (a hinge of 4e-320 N/m), and hold the default hexapod well inside.
constexpr double kMaxLength_mm = 1e4;  // 10 m
constexpr double kMaxMass_kg = 1e5;
constexpr double kMaxInertia_kg_m2 = 1e6;
const Range kSize_mm = Range::physical(1.0, kMaxLength_mm, "a hexapod between 1 mm and 10 m across");
const Range kPosition_mm = Range::physical(-kMaxLength_mm, kMaxLength_mm, "within 10 m of the frame's origin");
const Range kPayloadMass_kg = Range::physical(0.0, kMaxMass_kg, "0 for none, at most 100 t");
const Range kBodyMass_kg =
    Range::physical(1e-3, kMaxMass_kg, "every body of the structure has mass, which its modes need; at least 1 g");
const Range kInertia_kg_m2 = Range::physical(0.0, kMaxInertia_kg_m2, "at most 1e6 kg m2");
const Range kBodyInertia_kg_m2 =
    Range::physical(1e-6, kMaxInertia_kg_m2, "a platform's, at least 1e-6 kg m2 (its rotations need inertia) and at most 1e6");
const Range& kStiffness_N_per_m = kHingeStiffnessRange_N_per_m;
const Range& kRotationalStiffness_Nm_per_rad = kRotationalStiffnessRange_Nm_per_rad;
const Range kStress_MPa = Range::physical(1.0, 1e5, "a stress of a metal part between 1 MPa and 100 GPa");
const Range kArea_mm2 = Range::physical(1e-4, 1e6, "a cross-section between 1e-4 mm2 and 1 m2");
const Range kLead_mm = Range::physical(0.01, 100.0, "a screw's lead between 0.01 and 100 mm");
const Range kStrokeMin_mm = Range::physical(-1e3, 0.0, "down to 1 m below home");
const Range kStrokeMax_mm = Range::physical(0.0, 1e3, "up to 1 m above home");
// A home zero is off by manufacturing and assembly tolerances, not by a stroke.
const Range kLengthOffset_mm = Range::physical(-50.0, 50.0, "a leg's home zero off by at most 50 mm");
const Range kSectionModulus_mm3 = Range::physical(1e-6, 1e9, "a section modulus between 1e-6 mm3 and 1 m3");

// A rigid body: mass, centre of mass and principal moments of inertia about it. The moments
// must be those of a real body (each at most the sum of the other two), and a body without mass
// has none.
RigidBodyConfig readBody(YamlDocument& document, YamlMap map, bool massless_allowed) {
  RigidBodyConfig body;
  const std::size_t before = document.problems().size();
  body.mass = map.quantity("mass_kg", massless_allowed ? kPayloadMass_kg : kBodyMass_kg);
  body.center_of_mass = map.vector3("center_of_mass_mm", kPosition_mm);
  body.principal_inertia = map.vector3("principal_inertia_kg_m2", massless_allowed ? kInertia_kg_m2 : kBodyInertia_kg_m2);
  map.finish();
  if (document.problems().size() != before) return body;
  const Eigen::Vector3d& I = body.principal_inertia;
  const std::string written = "[" + formatNumber(I[0]) + ", " + formatNumber(I[1]) + ", " + formatNumber(I[2]) + "] kg·m²";
  if (body.mass == 0.0 && I.cwiseAbs().maxCoeff() > 0.0)
    document.addProblem(map.valueMarkOf("principal_inertia_kg_m2"), map.pathOf("principal_inertia_kg_m2"), written,
                        "a body without mass (mass_kg 0) has no inertia");
  for (int k = 0; k < 3; ++k) {
    // The triangle inequality, with a margin of rounding (a thin plate has I_zz = I_xx + I_yy).
    if (I[k] > I[(k + 1) % 3] + I[(k + 2) % 3] + 1e-12 * I.sum()) {
      document.addProblem(map.valueMarkOf("principal_inertia_kg_m2"), map.pathOf("principal_inertia_kg_m2"), written,
                          "no body has these principal moments: each must be at most the sum of the other two");
      break;
    }
  }
  return body;
}

// The four stiffness values that stiffness_matrix_SI or a notch replaces, and the stress keys
// that a notch replaces as well.
const std::vector<std::string> kStiffnessKeys = {"axial_stiffness_N_per_m", "shear_stiffness_N_per_m",
                                                 "bending_stiffness_Nm_per_rad", "torsion_stiffness_Nm_per_rad"};
const std::vector<std::string> kStressKeys = {"stress_at_limit_MPa", "throat_area_mm2", "torsion_section_modulus_mm3"};

// Reports every key of `keys` that `map` has, claimed so that it is not reported again as unknown.
void rejectKeys(YamlDocument& document, YamlMap& map, const std::vector<std::string>& keys,
                const std::string& message) {
  for (const std::string& key : keys) {
    if (!map.has(key)) continue;
    map.claim(key);
    document.addProblem(map.markOf(key), map.pathOf(key), "", message);
  }
}

// An including file's own form replaces an included file's other form: when a key of `form`
// is written in the document's own file, the keys of `others` that came from an included file are
// set aside (a joints-form hexapod can include the symmetric default without removing its keys).
void replaceIncludedForm(const YamlDocument& document, YamlMap& map, const std::vector<std::string>& form,
                         const std::vector<std::string>& others) {
  const auto own = [&](const std::string& key) { return document.fileOf(map.pathOf(key)) == document.file(); };
  if (std::none_of(form.begin(), form.end(), [&](const std::string& k) { return map.has(k) && own(k); })) return;
  for (const std::string& key : others)
    if (map.has(key) && !own(key)) map.setAside(key);
}

// `notch:` — two alike orthogonal circular notches (hinge_model/notch_flexure.h), at the hinge's
// centre or `notch_distance_mm` apart (the coupled 6×6 at the centre).
hinge::CircularNotch readNotch(YamlDocument& document, YamlMap map, double& distance) {
  hinge::CircularNotch n;
  n.radius = map.quantity("radius_mm", Range::physical(0.01, 1e3, "a notch radius between 0.01 mm and 1 m"));
  n.min_thickness = map.quantity("min_thickness_mm", Range::physical(0.001, 1e3, "a throat between 1 um and 1 m"));
  n.width = map.quantity("width_mm", Range::physical(0.01, 1e3, "a notch width between 0.01 mm and 1 m"));
  distance = map.optionalQuantity("notch_distance_mm", Range::physical(0.02, 2e3, "a distance between 0.02 mm and 2 m")).value_or(0.0);
  if (distance > 0.0 && std::isfinite(n.radius) && distance < 2.0 * n.radius)
    document.addProblem(map.valueMarkOf("notch_distance_mm"), map.pathOf("notch_distance_mm"), formatNumber(distance / units::kMm) + " mm",
                        "the notches cross: at least 2 radius = " + formatNumber(2.0 * n.radius / units::kMm) + " mm between their centres");
  map.finish();
  return n;
}

// What the hinge keys say: the stiffness in one of its four forms, and the rest.
struct HingeInputs {
  enum class Form { kValues, kMatrix, kNotch, kGeometry };
  Form form = Form::kValues;
  std::string material;
  hinge::CircularNotch notch;
  double notch_distance = 0.0;    // m between the notches' centres; 0: both at the centre
  hinge::HingeGeometry geometry;  // the part as drawn, whose FEA gives stiffness and stress
  int fea_level = hinge::kDefaultFeaLevel;
  Eigen::Matrix<double, 6, 6> matrix = Eigen::Matrix<double, 6, 6>::Zero();
  hinge::DiagonalStiffness k;
  hinge::StressParameters stress;  // its anchor_stress, throat_area and torsion_section_modulus
  double anchor_angle = 0.0;       // rad: the stop the file's stress_at_limit_MPa was given at
  double limit = 0.0, stop_stiffness = 0.0;
  hinge::PivotDrift pivot;
  double damping_ratio = 0.0, damping_frequency = 0.0;
};

// `geometry:` — the hinge as drawn (hinge_model/hinge_geometry.h), every key of its kind given.
void readHingeGeometry(YamlDocument& document, YamlMap map, HingeInputs& in) {
  const std::size_t problems_before = document.problems().size();
  hinge::HingeGeometry& g = in.geometry;
  const std::string kind = map.choice("kind", {"single_notch", "two_axis_rod", "two_axis_square"});
  g.kind = kind == "two_axis_rod"      ? hinge::HingeGeometry::Kind::kTwoAxisRod
           : kind == "two_axis_square" ? hinge::HingeGeometry::Kind::kTwoAxisSquare
                                       : hinge::HingeGeometry::Kind::kSingleNotch;
  const Range size = Range::physical(0.001, 1e3, "a hinge dimension between 1 um and 1 m");
  g.radius = map.quantity("radius_mm", size);
  g.throat = map.quantity("throat_mm", size);
  g.land = map.quantity("land_mm", size);
  if (g.kind == hinge::HingeGeometry::Kind::kSingleNotch) {
    g.width = map.quantity("width_mm", size);
    g.thickness = map.quantity("thickness_mm", size);
  } else {
    g.thickness = map.quantity(g.kind == hinge::HingeGeometry::Kind::kTwoAxisRod ? "diameter_mm" : "side_mm", size);
    g.notch_distance = map.quantity("notch_distance_mm", size);
  }
  // The convergence study's levels end at this one, from max(1, fea_level − 3): at least three.
  in.fea_level = map.has("fea_level") ? map.integer("fea_level", Range::closed(3, 12)) : hinge::kDefaultFeaLevel;
  const YAML::Mark mark = map.mark();
  const std::string path = map.path();
  map.finish();
  if (document.problems().size() == problems_before)
    for (const std::string& problem : hinge::geometryProblems(g)) document.addProblem(mark, path, "", problem);
}

const std::vector<std::string> kHingeKeys = {
    "material", "notch", "geometry", "stiffness_matrix_SI", "axial_stiffness_N_per_m", "shear_stiffness_N_per_m",
    "bending_stiffness_Nm_per_rad", "torsion_stiffness_Nm_per_rad", "stress_at_limit_MPa", "throat_area_mm2",
    "torsion_section_modulus_mm3", "rotation_limit_deg", "stop_stiffness_Nm_per_rad", "pivot_drift_along_m_per_rad",
    "pivot_drift_across_m_per_rad", "damping_ratio", "damping_reference_frequency_Hz"};

// Marks the keys of `keys` that `map` does not have as known, so that a misspelt key is told
// every key it could have meant (optional keys are otherwise known only once read).
void knowKeys(YamlMap& map, const std::vector<std::string>& keys) {
  for (const std::string& key : keys)
    if (!map.has(key)) map.claim(key);
}

// Which keys of `required` `map` lacks, as "a, b and c".
std::string missingKeys(const YamlMap& map, const std::vector<std::string>& required) {
  std::vector<std::string> missing;
  for (const std::string& key : required)
    if (!map.has(key)) missing.push_back(key);
  std::string text;
  for (std::size_t i = 0; i < missing.size(); ++i)
    text += (i == 0 ? "" : i + 1 == missing.size() ? " and " : ", ") + missing[i];
  return text;
}

// Reads the hinge keys of `map` into `in`. A leg's own hinge (`own`) starts from the shared
// hinge's inputs and every key is optional: each key given replaces the shared one. A key of
// another stiffness form replaces the shared form, and then gives it completely (four values,
// and the stress keys when the shared hinge was a notch): a leg's notch or values are not
// merged with a shared form they leave.
void readHingeInputs(YamlDocument& document, YamlMap& map, HingeInputs& in, bool own) {
  using Form = HingeInputs::Form;
  const auto take = [&](const std::string& key, const Range& range, double& target, bool required) {
    if (required || map.has(key)) target = map.quantity(key, range);
  };
  // Keys a leg's hinge must give together because it leaves the shared form; reported once,
  // with the reason, instead of one "missing" per key.
  const auto complete = [&](const std::vector<std::string>& keys, const std::string& reason) {
    const std::string missing = missingKeys(map, keys);
    if (missing.empty()) return true;
    document.addProblem(map.mark(), map.path(), "", reason + ": give " + missing + " as well");
    for (const std::string& key : keys) map.claim(key);
    return false;
  };
  std::vector<std::string> material_names;
  for (const hinge::Material& m : hinge::knownMaterials()) material_names.push_back(m.name);
  if (!own || map.has("material")) in.material = map.choice("material", material_names);
  const Form before = in.form;
  // A shared hinge whose stress comes from its geometry (a notch, or a part by FEA).
  const bool before_drawn = before == Form::kNotch || before == Form::kGeometry;
  if (map.has("geometry")) {
    in.form = Form::kGeometry;
    readHingeGeometry(document, map.map("geometry"), in);
    const std::string message =
        "the hinge's geometry gives its stiffness and stress (by FEA); give either geometry or this key, not both";
    rejectKeys(document, map, {"stiffness_matrix_SI", "notch"}, message);
    rejectKeys(document, map, kStiffnessKeys, message);
    rejectKeys(document, map, kStressKeys, message);
  } else if (map.has("notch")) {
    in.form = Form::kNotch;
    YamlMap notch = map.map("notch");
    const std::string missing =
        own && notch.usable() ? missingKeys(notch, {"radius_mm", "min_thickness_mm", "width_mm"}) : "";
    if (missing.empty()) {
      in.notch = readNotch(document, notch, in.notch_distance);
    } else {
      document.addProblem(notch.mark(), notch.path(), "",
                          "a leg's notch replaces the shared hinge's stiffness and is not merged with a shared notch: "
                          "give " + missing + " as well");
      notch.claimAll();
      notch.finish();
    }
    const std::string message =
        "the notch geometry gives the hinge's stiffness and stress; give either notch or this key, not both";
    rejectKeys(document, map, {"stiffness_matrix_SI"}, message);
    rejectKeys(document, map, kStiffnessKeys, message);
    rejectKeys(document, map, kStressKeys, message);
  } else {
    const bool values_given =
        std::any_of(kStiffnessKeys.begin(), kStiffnessKeys.end(), [&](const std::string& key) { return map.has(key); });
    if (const std::optional<Eigen::Matrix<double, 6, 6>> matrix = map.optionalMatrix6("stiffness_matrix_SI")) {
      in.form = Form::kMatrix;
      in.matrix = *matrix;
      rejectKeys(document, map, kStiffnessKeys, "give either stiffness_matrix_SI or the four stiffness values, not both");
    } else if (!own || values_given) {
      const bool all = !own || before != Form::kValues;
      if (!own || before == Form::kValues ||
          complete(kStiffnessKeys, std::string("the shared hinge's stiffness is ") +
                                       (before == Form::kNotch ? "a notch" : before == Form::kGeometry ? "its geometry's FEA" : "a matrix") +
                                       ", which a leg's stiffness values replace whole")) {
        in.form = Form::kValues;
        take(kStiffnessKeys[0], kStiffness_N_per_m, in.k.axial, all);
        take(kStiffnessKeys[1], kStiffness_N_per_m, in.k.shear_x, all);
        take(kStiffnessKeys[2], kRotationalStiffness_Nm_per_rad, in.k.bending_x, all);
        take(kStiffnessKeys[3], kRotationalStiffness_Nm_per_rad, in.k.torsion, all);
        in.k.shear_y = in.k.shear_x;
        in.k.bending_y = in.k.bending_x;
      }
    }
    const bool leaves_drawn = own && before_drawn && (values_given || map.has("stiffness_matrix_SI"));
    if ((in.form == Form::kNotch || in.form == Form::kGeometry) && !leaves_drawn) {
      rejectKeys(document, map, kStressKeys,
                 std::string("the shared hinge's ") + (in.form == Form::kNotch ? "notch" : "geometry") +
                     " gives this hinge's stress; give the stiffness (four values or stiffness_matrix_SI) with it, or a " +
                     (in.form == Form::kNotch ? "notch" : "geometry") + " of its own");
    } else {
      const bool all = !own || before_drawn;
      if (!own || !before_drawn ||
          complete(kStressKeys, std::string("the shared hinge is ") + (before == Form::kNotch ? "a notch" : "given by its geometry") +
                                    ", whose stress model a leg's own stiffness leaves")) {
        take(kStressKeys[0], kStress_MPa, in.stress.anchor_stress, all);
        take(kStressKeys[1], kArea_mm2, in.stress.throat_area, all);
        take(kStressKeys[2], kSectionModulus_mm3, in.stress.torsion_section_modulus, all);
      }
    }
  }
  take("rotation_limit_deg", kStopAngleRange_deg, in.limit, !own);
  // The FEA stress is at the stop the file gives with it; a leg that moves only its stop keeps
  // the shared anchor (its stresses at a given bend do not change).
  if (!own || map.has(kStressKeys[0])) in.anchor_angle = in.limit;
  take("stop_stiffness_Nm_per_rad", kRotationalStiffness_Nm_per_rad, in.stop_stiffness, !own);
  take("pivot_drift_along_m_per_rad", Range::physical(-0.1, 0.1, "a hinge's centre moves at most 100 mm per radian of bend"), in.pivot.along, !own);
  take("pivot_drift_across_m_per_rad", Range::physical(-0.1, 0.1, "a hinge's centre moves at most 100 mm per radian of bend"), in.pivot.across, !own);
  take("damping_ratio", Range::physical(0.0, 2.0, "structures damp a few percent; 2 is far past critical"), in.damping_ratio, !own);
  take("damping_reference_frequency_Hz", Range::physical(0.1, 1e5, "a structural frequency between 0.1 Hz and 100 kHz"), in.damping_frequency, !own);
  knowKeys(map, kHingeKeys);
  map.finish();
}

// The hinge the inputs describe; nothing when they cannot (the problem is recorded at `map`).
// `platform_side`: the hinge as the platform holds it (a part given by its geometry turned end
// for end). A hinge given by its geometry runs its FEA here (or finds it cached); `fea` gets it.
std::optional<hinge::HingeModel> buildHinge(YamlDocument& document, const YamlMap& map, const HingeInputs& in,
                                            bool platform_side = false,
                                            std::shared_ptr<const hinge::FeaHingeResult>* fea = nullptr) {
  using Form = HingeInputs::Form;
  try {
    const hinge::Material material = hinge::materialByName(in.material);
    hinge::DiagonalStiffness k = in.k;
    hinge::StressParameters stress = in.stress;
    stress.anchor_youngs_modulus = hinge::material17_4PH().youngs_modulus;  // the paper's FEA
    stress.anchor_angle = in.anchor_angle;
    std::optional<hinge::HingeStiffness> stiffness;
    if (in.form == Form::kNotch) {
      // The first notch (about x) toward the body the hinge's frame is fixed to, as a part given
      // by its geometry: turned end for end at the platform (only coupling terms change).
      stiffness = hinge::asHeldAt(hinge::notchHingeStiffnessMatrix({in.notch, in.notch, material}, in.notch_distance), platform_side);
      stress = hinge::notchStressParameters(in.notch, material, in.limit);
    }
    if (in.form == Form::kGeometry) {
      std::shared_ptr<const hinge::FeaHingeResult> result;
      try {
        result = feaHinge(in.geometry, material, in.limit, in.fea_level);
      } catch (const hinge::FeaUnavailable& e) {
        document.addProblem(map.mark(), map.pathOf("geometry"), "", e.what());
        return std::nullopt;
      } catch (const hinge::FeaFailed& e) {
        throw FeaHingeFailed(document.fileOf(map.path()) + ":" + std::to_string(map.mark().line + 1) + ": " + map.pathOf("geometry") +
                             ": the hinge's FEA failed: " + e.what() + (e.logTail().empty() ? "" : "\n" + e.logTail()));
      }
      if (fea != nullptr) *fea = result;
      stiffness = feaStiffness(*result, platform_side);
      stress = feaStressParameters(*result);
    } else if (in.form != Form::kNotch) {
      stiffness = in.form == Form::kMatrix ? hinge::HingeStiffness::fromMatrix(in.matrix) : hinge::HingeStiffness::diagonal(k);
    }
    return hinge::HingeModel({*stiffness, hinge::HingeDamping::ratio(in.damping_ratio, in.damping_frequency),
                              hinge::MechanicalStop(in.limit, in.stop_stiffness), hinge::StressModel(stress), material,
                              in.pivot});
  } catch (const hexbench::InvalidParameters& e) {
    for (const std::string& problem : e.problems()) document.addProblem(map.mark(), map.path(), "", problem);
  }
  return std::nullopt;
}

// The hinge section: stiffness as four values, a full matrix, or a notch geometry; stop, stress
// anchor and section (from the notch when one is given), pivot drift and damping. Nothing when
// a value is bad (the problem is recorded). The shared hinge; a leg's own hinge is read on top of
// its inputs (readLegs).
std::optional<hinge::HingeModel> readHinge(YamlDocument& document, YamlMap& map, HingeInputs& in, HexapodConfig& c) {
  const std::size_t problems_before = document.problems().size();
  // The including file's form of the stiffness replaces an included one's (a notch its stiffness
  // and stress keys; a matrix or the four values a notch or each other).
  std::vector<std::string> not_notch = kStiffnessKeys;
  not_notch.push_back("stiffness_matrix_SI");
  not_notch.insert(not_notch.end(), kStressKeys.begin(), kStressKeys.end());
  std::vector<std::string> not_geometry = not_notch;
  not_geometry.push_back("notch");
  not_notch.push_back("geometry");
  std::vector<std::string> not_matrix = kStiffnessKeys;
  not_matrix.push_back("notch");
  not_matrix.push_back("geometry");
  replaceIncludedForm(document, map, {"notch"}, not_notch);
  replaceIncludedForm(document, map, {"geometry"}, not_geometry);
  replaceIncludedForm(document, map, {"stiffness_matrix_SI"}, not_matrix);
  replaceIncludedForm(document, map, kStiffnessKeys, {"stiffness_matrix_SI", "notch", "geometry"});
  readHingeInputs(document, map, in, false);
  if (!map.usable() || document.problems().size() != problems_before) return std::nullopt;
  std::shared_ptr<const hinge::FeaHingeResult> fea;
  std::optional<hinge::HingeModel> model = buildHinge(document, map, in, false, &fea);
  if (model && fea) c.fea_hinges.emplace_back("hinge", fea);
  // A part whose first notch sits on one side is held the other way round at the platform.
  if (model && (fea || (in.form == HingeInputs::Form::kNotch && in.notch_distance > 0.0)))
    c.hinge_platform_side = buildHinge(document, map, in, true);
  return model;
}

// The drive keys a leg may give its own (all but homing_repeatability_um and
// magnetic_scale_resolution_um, which belong to the hexapod).
const std::vector<std::string> kLegDriveKeys = {
    "harmonic_ratio",         "encoder_counts_per_rev",      "dead_band_counts",           "transmission_error_arcsec",
    "lost_motion_arcsec",     "smallest_step_nm",            "lead_error_periodic_um",     "lead_error_cumulative_ratio",
    "thermal_expansion_um_per_K", "servo_stiffness_Nm_per_rad", "rotor_inertia_kg_m2"};

// The drive keys of `map` into `d`; for a leg's own drive (`own`) every key is optional.
void readDrive(YamlDocument& document, YamlMap& map, DriveTrainParameters& d, bool own) {
  const auto take = [&](const std::string& key, const Range& range, double& target) {
    if (!own || map.has(key)) target = map.quantity(key, range);
  };
  const auto whole = [&](const std::string& key, const Range& range, int& target) {
    if (!own || map.has(key)) target = map.integer(key, range);
  };
  take("harmonic_ratio", Range::physical(1.0, 1e4, "a reduction from direct drive (1) to 10000:1"), d.harmonic_ratio);
  whole("encoder_counts_per_rev", Range::physical(0, 1e8, "0 for none, at most 1e8 counts per motor turn"), d.encoder_counts_per_rev);
  whole("dead_band_counts", Range::physical(0, 1e6, "at most 1e6 counts"), d.dead_band_counts);
  take("transmission_error_arcsec", Range::physical(0, 3600, "at most 1 deg"), d.transmission_error);
  take("lost_motion_arcsec", Range::physical(0, 3600, "at most 1 deg"), d.lost_motion);
  take("smallest_step_nm", Range::physical(0, 1e6, "at most 1 mm"), d.smallest_step);
  take("lead_error_periodic_um", Range::physical(0, 1e3, "at most 1 mm"), d.lead_error_periodic);
  take("lead_error_cumulative_ratio", Range::physical(0, 0.01, "at most 1 % of the travel"), d.lead_error_cumulative);
  take("thermal_expansion_um_per_K", Range::physical(0, 1e3, "at most 1 mm per K"), d.thermal_expansion);
  // Optional everywhere: without them the screws are held (the paper's statics).
  if (map.has("servo_stiffness_Nm_per_rad"))
    d.servo_stiffness = map.quantity("servo_stiffness_Nm_per_rad", kRotationalStiffness_Nm_per_rad);
  if (map.has("rotor_inertia_kg_m2")) {
    d.rotor_inertia = map.quantity("rotor_inertia_kg_m2", Range::physical(0, 1e3, "at most 1000 kg m2"));
    // A held screw has no rotor dynamics: the inertia would change nothing.
    if (!std::isfinite(d.servo_stiffness))
      document.addProblem(map.markOf("rotor_inertia_kg_m2"), map.pathOf("rotor_inertia_kg_m2"), "",
                          "needs servo_stiffness_Nm_per_rad (without a position loop the screw is held and its rotor "
                          "does not move)");
  }
  knowKeys(map, kLegDriveKeys);
}

// geometry: the symmetric keys or `joints`, exactly one of the two forms.
const std::vector<std::string> kSymmetricKeys = {"base_radius_mm",           "platform_radius_mm", "base_pair_separation_deg",
                                                 "platform_pair_separation_deg", "height_mm",      "azimuth_offset_deg"};

void readGeometry(YamlDocument& document, YamlMap& geometry, HexapodConfig& c) {
  if (!geometry.usable()) return;
  replaceIncludedForm(document, geometry, {"joints"}, kSymmetricKeys);
  replaceIncludedForm(document, geometry, kSymmetricKeys, {"joints"});
  bool symmetric = false;
  for (const std::string& key : kSymmetricKeys) symmetric = symmetric || geometry.has(key);
  if (geometry.has("joints")) {
    rejectKeys(document, geometry, kSymmetricKeys,
               "give the geometry either as joints or as the symmetric layout, not both (a file that includes "
               "another replaces the included form with its own)");
    YamlMap joints = geometry.map("joints");
    const Range length = kPosition_mm;
    const Range component = Range::physical(-1e6, 1e6, "an axis direction, any length up to 1e6 (it is normalised)");
    JointCoordinates j;
    const auto copy = [](const std::optional<std::vector<Eigen::Vector3d>>& from, auto& to) {
      if (from) std::copy(from->begin(), from->end(), to.begin());
    };
    copy(joints.vector3List("base_mm", kinematics::kNumLegs, length, true), j.base);
    copy(joints.vector3List("platform_mm", kinematics::kNumLegs, length, true), j.platform);
    j.platform_origin = joints.optionalVector3("platform_origin_mm", length);
    const auto axes = [&](const char* key) -> std::optional<std::array<Eigen::Vector3d, kinematics::kNumLegs>> {
      const std::optional<std::vector<Eigen::Vector3d>> list = joints.vector3List(key, kinematics::kNumLegs, component, false);
      if (!list) return std::nullopt;
      std::array<Eigen::Vector3d, kinematics::kNumLegs> a;
      copy(list, a);
      return a;
    };
    j.base_axes = axes("base_axes");
    j.platform_axes = axes("platform_axes");
    joints.finish();
    c.joints = j;
    return;
  }
  if (!symmetric) {
    document.addProblem(geometry.mark(), geometry.path(), "",
                        "give the geometry as joints (joints: {base_mm, platform_mm, ...}) or as the symmetric layout "
                        "(base_radius_mm, platform_radius_mm, base_pair_separation_deg, platform_pair_separation_deg, "
                        "height_mm, azimuth_offset_deg)");
    return;
  }
  c.symmetric.base_radius = geometry.quantity("base_radius_mm", kSize_mm);
  c.symmetric.platform_radius = geometry.quantity("platform_radius_mm", kSize_mm);
  c.symmetric.base_pair_separation = geometry.quantity("base_pair_separation_deg", Range::physical(0.1, 119.9, "two joints of a pair between 0.1 and 119.9 deg apart (120 would merge neighbouring pairs)"));
  c.symmetric.platform_pair_separation = geometry.quantity("platform_pair_separation_deg", Range::physical(0.1, 119.9, "two joints of a pair between 0.1 and 119.9 deg apart (120 would merge neighbouring pairs)"));
  c.symmetric.height = geometry.quantity("height_mm", kSize_mm);
  c.symmetric.azimuth_offset = geometry.quantity("azimuth_offset_deg", Range::physical(-360.0, 360.0, "one turn either way"));
}

// Keys of the drive section that belong to the hexapod, not to a leg's drive train.
const std::vector<std::string> kSharedDriveKeys = {"homing_repeatability_um", "magnetic_scale_resolution_um"};

// `legs:` — a leg's own actuator, drive and hinges on top of the shared sections:
//   legs: [{leg: 3, actuator: {stroke_max_mm: 8}, drive: {harmonic_ratio: 80},
//           hinge_base: {bending_stiffness_Nm_per_rad: 1.3e3}, hinge_platform: {...}}]
// Every key of a section is optional there; `leg` is 1..6, each leg once. `replaced` counts, per
// shared key ("actuator.screw_hand", "hinge.notch"), the legs (or hinges) that give their own,
// so that an assumption no leg uses any more can be dropped.
void readLegs(YamlDocument& document, YamlMap& root, const HingeInputs& shared_hinge, bool hinge_read, HexapodConfig& c,
              std::array<std::optional<YamlMap>, kinematics::kNumLegs>& leg_maps, std::map<std::string, int>& replaced) {
  std::array<bool, kinematics::kNumLegs> seen{};
  const auto section = [&](YamlMap& leg, const char* key) -> std::optional<YamlMap> {
    if (!leg.has(key)) return std::nullopt;
    YamlMap map = leg.map(key);
    if (map.usable() && map.empty())
      document.addProblem(leg.markOf(key), leg.pathOf(key), "{}", "is empty: give a key of this leg's own, or leave it out");
    return map;
  };
  const auto count = [&](const YamlMap& map, const std::string& prefix, const std::vector<std::string>& keys) {
    for (const std::string& key : keys)
      if (map.has(key)) ++replaced[prefix + key];
  };
  for (YamlMap leg : root.mapList("legs")) {
    const int number = leg.integer("leg", Range::closed(1, kinematics::kNumLegs));
    const bool valid = number >= 1 && number <= kinematics::kNumLegs;
    const std::size_t i = valid ? std::size_t(number - 1) : 0;
    LegOverrides scratch;  // an entry of a leg that does not exist is still checked
    LegOverrides& own = valid ? c.legs[i] : scratch;
    if (valid) {
      if (seen[i])
        document.addProblem(leg.valueMarkOf("leg"), leg.pathOf("leg"), std::to_string(number),
                            "this leg is already given above; give each leg once");
      seen[i] = true;
      leg_maps[i] = leg;
    }
    if (!leg.has("actuator") && !leg.has("drive") && !leg.has("hinge_base") && !leg.has("hinge_platform") && valid)
      document.addProblem(leg.mark(), leg.path(), "",
                          "gives leg " + std::to_string(number) +
                              " nothing of its own: add actuator, drive, hinge_base or hinge_platform, or leave the entry out");
    if (std::optional<YamlMap> a = section(leg, "actuator")) {
      own.screw_lead = a->optionalQuantity("screw_lead_mm", kLead_mm);
      if (a->has("screw_hand"))
        own.screw_hand = a->choice("screw_hand", {"right", "left"}) == "left" ? ScrewHand::kLeft : ScrewHand::kRight;
      own.stroke_min = a->optionalQuantity("stroke_min_mm", kStrokeMin_mm);
      own.stroke_max = a->optionalQuantity("stroke_max_mm", kStrokeMax_mm);
      own.actuator_stiffness = a->optionalQuantity("axial_stiffness_N_per_m", kStiffness_N_per_m);
      own.length_offset = a->optionalQuantity("length_offset_mm", kLengthOffset_mm);
      if ((own.stroke_min || own.stroke_max) && own.stroke_min.value_or(c.actuator.stroke_min) == 0.0 &&
          own.stroke_max.value_or(c.actuator.stroke_max) == 0.0) {
        const char* key = own.stroke_min ? "stroke_min_mm" : "stroke_max_mm";
        document.addProblem(a->valueMarkOf(key), a->pathOf(key), "0 mm",
                            "this leg's stroke_min_mm and stroke_max_mm are both 0 mm: the leg could not move");
      }
      const std::vector<std::string> keys = {"screw_lead_mm", "screw_hand", "stroke_min_mm", "stroke_max_mm",
                                             "axial_stiffness_N_per_m", "length_offset_mm"};
      if (valid) count(*a, "actuator.", keys);
      knowKeys(*a, keys);
      a->finish();
    }
    if (std::optional<YamlMap> d = section(leg, "drive")) {
      rejectKeys(document, *d, kSharedDriveKeys, "shared by the legs: give it in the drive section");
      DriveTrainParameters drive = c.drive;
      readDrive(document, *d, drive, true);
      if (valid)
        count(*d, "drive.", kLegDriveKeys);
      d->finish();
      own.drive = drive;
    }
    for (const char* key : {"hinge_base", "hinge_platform"}) {
      std::optional<YamlMap> h = section(leg, key);
      if (!h) continue;
      HingeInputs inputs = shared_hinge;
      const std::size_t before = document.problems().size();
      readHingeInputs(document, *h, inputs, true);
      // A hinge on a shared hinge with problems of its own is checked, not built.
      std::optional<hinge::HingeModel> model;
      const bool platform_side = std::string(key) == "hinge_platform";
      std::shared_ptr<const hinge::FeaHingeResult> fea;
      if (hinge_read && h->usable() && document.problems().size() == before) model = buildHinge(document, *h, inputs, platform_side, &fea);
      (platform_side ? own.platform_hinge : own.base_hinge) = model;
      if (!valid) continue;
      if (fea) c.fea_hinges.emplace_back("legs[" + std::to_string(number) + "]." + key, fea);
      count(*h, "hinge.", kHingeKeys);
      // A form of its own replaces the shared form's keys.
      const bool own_values =
          std::any_of(kStiffnessKeys.begin(), kStiffnessKeys.end(), [&](const std::string& k) { return h->has(k); });
      std::vector<std::string> gone;
      if (h->has("notch") || h->has("geometry")) {
        gone = kStiffnessKeys;
        gone.push_back("stiffness_matrix_SI");
        gone.push_back(h->has("notch") ? "geometry" : "notch");
        gone.insert(gone.end(), kStressKeys.begin(), kStressKeys.end());
      } else if (h->has("stiffness_matrix_SI")) {
        gone = kStiffnessKeys;
        gone.push_back("notch");
        gone.push_back("geometry");
      } else if (own_values && shared_hinge.form != HingeInputs::Form::kValues) {
        gone = {"stiffness_matrix_SI", "notch", "geometry"};
      }
      for (const std::string& k : gone)
        if (!h->has(k)) ++replaced["hinge." + k];
    }
    knowKeys(leg, {"leg", "actuator", "drive", "hinge_base", "hinge_platform"});
    leg.finish();
  }
}

// A geometry problem the kinematics found, at the key it is about: a leg's own stroke_min_mm or
// the shared one; in the joints form the joint list or axis list of the hinge it names; else the
// geometry section.
void addGeometryProblem(YamlDocument& document, YamlMap& geometry, YamlMap& actuator, const HexapodConfig& c,
                        std::array<std::optional<YamlMap>, kinematics::kNumLegs>& leg_maps,
                        const kinematics::GeometryProblem& problem) {
  using Part = kinematics::GeometryProblem::Part;
  using Check = kinematics::GeometryProblem::Check;
  if (problem.part == Part::kActuator && problem.check == Check::kStrokeMin) {
    YamlMap at = actuator;
    const std::size_t leg = std::size_t(problem.leg - 1);
    if (problem.leg > 0 && c.legs[leg].stroke_min && leg_maps[leg]) {
      at = leg_maps[leg]->map("actuator");
      at.claimAll();
    }
    document.addProblem(at.valueMarkOf("stroke_min_mm"), at.pathOf("stroke_min_mm"), "", problem.message);
    return;
  }
  std::string key;
  if (c.joints) {
    switch (problem.part) {
      case Part::kBaseAxis: key = c.joints->base_axes ? "base_axes" : "base_mm"; break;
      case Part::kPlatformAxis: key = c.joints->platform_axes ? "platform_axes" : "platform_mm"; break;
      case Part::kBaseCentre: key = "base_mm"; break;
      case Part::kPlatformCentre: key = "platform_mm"; break;
      default: break;
    }
  }
  if (key.empty()) {
    document.addProblem(geometry.mark(), "geometry", "", problem.message);
  } else {
    YamlMap joints = geometry.map("joints");
    joints.claimAll();
    document.addProblem(joints.valueMarkOf(key), joints.pathOf(key), "", problem.message);
  }
}

// The values a hexapod file calibrates for its own hexapod, and what they were calibrated for.
struct Calibrated {
  const char* section;
  const char* key;
  const char* why;
};
const Calibrated kCalibrated[] = {
    {"hinge", "stress_at_limit_MPa", "the stress at the stop of the included file's hinge (its FEA)"},
    {"hinge", "throat_area_mm2", "the throat of the included file's hinge"},
    {"hinge", "torsion_section_modulus_mm3", "the throat of the included file's hinge"},
    {"hinge", "torsion_stiffness_Nm_per_rad", "the torsion of the included file's hinge"},
    {"hinge", "shear_stiffness_N_per_m", "the shear of the included file's hinge"},
    {"hinge", "stop_stiffness_Nm_per_rad", "a multiple of the included file's hinge's bending stiffness"},
    {"geometry", "height_mm", "the included file's layout (the default's calibrated to its lateral stiffness)"},
    {"platform", "mass_kg", "the included file's platform"},
    {"platform", "center_of_mass_mm", "the included file's platform"},
    {"platform", "principal_inertia_kg_m2", "the included file's platform"},
    {"leg_bodies", "housing_mass_kg", "the included file's legs"},
    {"leg_bodies", "screw_mass_kg", "the included file's legs"},
    {"leg_bodies", "nut_mass_kg", "the included file's legs"},
};

// Whether the document's own file (not one it includes) writes any key of `sections` of `root`:
// a key of a map section, or a list or plain section itself.
bool writesOwn(const YamlDocument& document, YamlMap& root, const std::vector<std::string>& sections) {
  const auto own = [&](const std::string& path) { return document.fileOf(path) == document.file(); };
  for (const std::string& section : sections) {
    if (!root.has(section)) continue;
    if (root.isScalar(section) || root.holdsList(section)) {
      if (own(root.pathOf(section))) return true;
      continue;
    }
    YamlMap map = root.map(section);
    map.claimAll();
    for (const std::string& key : map.keys())
      if (own(map.pathOf(key))) return true;
  }
  return false;
}

// The calibrated values `root` keeps from an included file while its own file changes the
// geometry, the hinge or a leg: each with what it was calibrated for and the included file's
// reason, when it gave one.
// A hinge given by its notch has no stress or stiffness keys in use, a joints-form geometry no
// height: those are not kept, whatever the included file says.
std::vector<Assumption> inheritedAssumptions(const YamlDocument& document, YamlMap& root, bool notch, bool joints) {
  std::vector<Assumption> out;
  const auto own = [&](const std::string& path) { return document.fileOf(path) == document.file(); };
  if (!writesOwn(document, root, {"geometry", "hinge", "legs"})) return out;
  for (const Calibrated& c : kCalibrated) {
    const std::string section = c.section, key = c.key;
    if ((section == "hinge" && notch && key != "stop_stiffness_Nm_per_rad") || (section == "geometry" && joints)) continue;
    if (!root.has(c.section) || root.isScalar(c.section)) continue;
    YamlMap map = root.map(c.section);
    map.claimAll();
    if (!map.has(c.key) || own(map.pathOf(c.key))) continue;
    const std::string path = map.pathOf(c.key);
    std::string reason = std::string("kept from ") + document.fileOf(path) + ", calibrated for " + c.why;
    for (const Assumption& a : document.assumptions())
      if (a.key == path) reason += " (" + a.reason + ")";
    out.push_back({path, reason});
  }
  return out;
}

}  // namespace

HexapodConfig readHexapodConfig(YamlDocument& document, YamlMap& root) {
  HexapodConfig c;
  c.source = document.file();

  // A scenario given where a hexapod belongs: said once, with what to do.
  if (root.has("kind") && !root.has("geometry")) {
    document.addProblem(root.markOf("kind"), root.pathOf("kind"), "",
                        "this is a scenario file, not a hexapod (it has kind and no geometry); give the hexapod file it "
                        "names in its hexapod:");
    root.claimAll();
    return c;
  }
  const int version = root.integer("schema_version", Range::closed(1, 1e6));
  if (version != 0 && version != kHexapodSchemaVersion)
    document.addProblem(root.markOf("schema_version"), root.pathOf("schema_version"), std::to_string(version),
                        "this hexbench reads schema version " + std::to_string(kHexapodSchemaVersion));

  YamlMap geometry = root.map("geometry");
  readGeometry(document, geometry, c);
  c.pivot = geometry.optionalVector3("pivot_mm", kPosition_mm).value_or(Eigen::Vector3d::Zero());
  geometry.finish();

  YamlMap actuator = root.map("actuator");
  c.actuator.screw_lead = actuator.quantity("screw_lead_mm", kLead_mm);
  const std::string hand = actuator.choice("screw_hand", {"right", "left"});
  c.actuator.screw_hand = hand == "left" ? ScrewHand::kLeft : ScrewHand::kRight;
  c.actuator.stroke_min = actuator.quantity("stroke_min_mm", kStrokeMin_mm);
  c.actuator.stroke_max = actuator.quantity("stroke_max_mm", kStrokeMax_mm);
  if (c.actuator.stroke_min == 0.0 && c.actuator.stroke_max == 0.0)
    document.addProblem(actuator.valueMarkOf("stroke_min_mm"), actuator.pathOf("stroke_min_mm"), "0",
                        "stroke_min_mm and stroke_max_mm are both 0: the legs could not move");
  c.actuator_stiffness = actuator.optionalQuantity("axial_stiffness_N_per_m", kStiffness_N_per_m)
                             .value_or(kInf);
  c.length_offset = actuator.optionalQuantity("length_offset_mm", kLengthOffset_mm).value_or(0.0);
  actuator.finish();

  YamlMap hinge = root.map("hinge");
  HingeInputs shared_hinge;
  std::optional<hinge::HingeModel> hinge_model = readHinge(document, hinge, shared_hinge, c);
  const bool hinge_read = hinge_model.has_value();

  c.platform = readBody(document, root.map("platform"), false);
  c.payload = readBody(document, root.map("payload"), true);

  YamlMap drive = root.map("drive");
  readDrive(document, drive, c.drive, false);
  c.homing_repeatability = drive.quantity("homing_repeatability_um", Range::physical(0, 1e3, "at most 1 mm"));
  c.magnetic_scale_resolution = drive.quantity("magnetic_scale_resolution_um", Range::physical(0, 1e3, "0 for none, at most 1 mm"));
  drive.finish();

  YamlMap legs = root.map("leg_bodies");
  c.leg_bodies.housing_mass = legs.quantity("housing_mass_kg", kBodyMass_kg);
  c.leg_bodies.screw_mass = legs.quantity("screw_mass_kg", kBodyMass_kg);
  c.leg_bodies.nut_mass = legs.quantity("nut_mass_kg", kBodyMass_kg);
  legs.finish();
  // legs: values of single legs on top of the shared ones (optional), each leg at most once.
  root.claim("legs");  // known, so that a misspelt key is told it exists
  std::array<std::optional<YamlMap>, kinematics::kNumLegs> leg_maps;
  std::map<std::string, int> replaced;
  if (root.has("legs")) readLegs(document, root, shared_hinge, hinge_read, c, leg_maps, replaced);
  // telescope: the elevation axis gravity turns about (optional; default B's y).
  root.claim("telescope");
  if (root.has("telescope")) {
    YamlMap telescope = root.map("telescope");
    const std::optional<Eigen::Vector3d> axis =
        telescope.optionalVector3("elevation_axis", Range::physical(-1e6, 1e6, "an axis direction, any length (it is normalised)"));
    telescope.finish();
    if (axis && axis->allFinite()) {
      const std::string written = "[" + formatNumber((*axis)[0]) + ", " + formatNumber((*axis)[1]) + ", " + formatNumber((*axis)[2]) + "]";
      if (axis->norm() == 0.0 || std::abs(axis->z()) > 1e-9 * axis->norm())
        document.addProblem(telescope.valueMarkOf("elevation_axis"), telescope.pathOf("elevation_axis"), written,
                            "must be a direction perpendicular to the base's z (zenith is along z at every azimuth of "
                            "the axis), e.g. [0, 1, 0]");
      else
        c.elevation_axis = axis->normalized();
    }
  }
  c.requirements = readRequirements(document, root);
  c.inherited = inheritedAssumptions(document, root, shared_hinge.form == HingeInputs::Form::kNotch, c.joints.has_value());
  // Requirements and references from an included file, when this file changes the hexapod: the
  // requirements stay (an error budget may well carry over) and are listed; the references, the
  // included hexapod's published figures, are not this hexapod's and are not quoted.
  {
    const auto own = [&](const std::string& path) { return document.fileOf(path) == document.file(); };
    // Any section that describes the hexapod (not a key the reader does not know: that is said as unknown).
    const bool differs = writesOwn(document, root, {"geometry", "actuator", "hinge", "platform", "payload", "drive",
                                                    "leg_bodies", "legs", "telescope"});
    bool included = false;
    for (const Requirement& r : c.requirements.bounds) included = included || !own(r.key);
    for (const Reference& r : c.requirements.references) included = included || !own(r.key);
    if (differs && included) {
      for (const Requirement& r : c.requirements.bounds)
        if (!own(r.key)) c.inherited.push_back({r.key, "kept from " + document.fileOf(r.key) + ", a requirement declared for the hexapod it describes"});
      std::vector<Reference> kept;
      for (const Reference& r : c.requirements.references) {
        if (own(r.key)) kept.push_back(r);
        else c.inherited.push_back({r.key, "not quoted: a figure published for the hexapod of " + document.fileOf(r.key) +
                                               ", which this one changes"});
      }
      c.requirements.references = kept;
    }
  }
  root.claim("requirements");  // known, so that a misspelt key is told they exist
  root.claim("references");
  root.finish();

  // Cross-field checks of the geometry, once every field read cleanly.
  if (hinge_model) c.hinge = *hinge_model;
  if (hinge_model && shared_hinge.form == HingeInputs::Form::kNotch) {
    c.hinge_notch = shared_hinge.notch;
    c.hinge_notch_distance = shared_hinge.notch_distance;
  }
  if (document.problems().empty()) {
    try {
      (void)c.geometry();
    } catch (const kinematics::InvalidGeometry& e) {
      for (const kinematics::GeometryProblem& problem : e.details())
        addGeometryProblem(document, geometry, actuator, c, leg_maps, problem);
    }
  }
  // An assumption of a shared value that every leg (every hinge, for the hinge's keys) replaces
  // is not used, and is not carried into the results.
  for (const Assumption& a : document.assumptions()) {
    bool unused = false;
    for (const auto& [key, users] : replaced)
      if ((a.key == key || a.key.rfind(key + ".", 0) == 0) && users >= (key.rfind("hinge.", 0) == 0 ? 12 : 6)) unused = true;
    if (!unused) c.assumptions.push_back(a);
  }
  return c;
}

HexapodConfig loadHexapodConfig(const std::string& path) {
  YamlDocument document = YamlDocument::load(path);
  YamlMap root = document.root();
  HexapodConfig config = readHexapodConfig(document, root);
  document.throwIfProblems();
  return config;
}

}  // namespace hexbench::sim
