#include "sim/config/hexapod_reader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "hinge_model/notch_flexure.h"
#include "common/text.h"
#include "common/units.h"

namespace hexbench::sim {
namespace {

using kinematics::ScrewHand;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Bounds that catch typing errors (a radius in m written under a _mm key, a stiffness off by
// many orders of magnitude) without excluding any real hexapod.
constexpr double kMaxLength_mm = 1e5;      // 100 m
constexpr double kMaxMass_kg = 1e5;
constexpr double kMaxInertia_kg_m2 = 1e6;

// A rigid body: mass, centre of mass and principal moments of inertia about it. The moments
// must be those of a real body (each at most the sum of the other two), and a body without mass
// has none.
RigidBodyConfig readBody(YamlDocument& document, YamlMap map) {
  RigidBodyConfig body;
  const std::size_t before = document.problems().size();
  body.mass = map.quantity("mass_kg", Range::nonNegative(kMaxMass_kg));
  body.center_of_mass = map.vector3("center_of_mass_mm", Range::closed(-kMaxLength_mm, kMaxLength_mm));
  body.principal_inertia = map.vector3("principal_inertia_kg_m2", Range::nonNegative(kMaxInertia_kg_m2));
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

// `notch:` — two alike orthogonal circular notches (hinge_model/notch_flexure.h).
hinge::CircularNotch readNotch(YamlMap map) {
  hinge::CircularNotch n;
  n.radius = map.quantity("radius_mm", Range::positive(kMaxLength_mm));
  n.min_thickness = map.quantity("min_thickness_mm", Range::positive(kMaxLength_mm));
  n.width = map.quantity("width_mm", Range::positive(kMaxLength_mm));
  map.finish();
  return n;
}

// The hinge section: stiffness as four values, a full matrix, or a notch geometry; stop, stress
// anchor and section (from the notch when one is given), pivot drift and damping. Nothing when
// a value is bad (the problem is recorded).
std::optional<hinge::HingeModel> readHinge(YamlDocument& document, YamlMap& map) {
  const std::size_t problems_before = document.problems().size();
  std::vector<std::string> material_names;
  for (const hinge::Material& m : hinge::knownMaterials()) material_names.push_back(m.name);
  const std::string material_name = map.choice("material", material_names);
  std::optional<hinge::CircularNotch> notch;
  std::optional<Eigen::Matrix<double, 6, 6>> matrix;
  hinge::DiagonalStiffness k;
  hinge::StressParameters stress;
  if (map.has("notch")) {
    notch = readNotch(map.map("notch"));
    const std::string message =
        "the notch geometry gives the hinge's stiffness and stress; give either notch or this key, not both";
    rejectKeys(document, map, {"stiffness_matrix_SI"}, message);
    rejectKeys(document, map, kStiffnessKeys, message);
    rejectKeys(document, map, kStressKeys, message);
  } else {
    matrix = map.optionalMatrix6("stiffness_matrix_SI");
    if (matrix) {
      rejectKeys(document, map, kStiffnessKeys, "give either stiffness_matrix_SI or the four stiffness values, not both");
    } else {
      k.axial = map.quantity(kStiffnessKeys[0], Range::positive(kMaxStiffness_N_per_m));
      k.shear_x = k.shear_y = map.quantity(kStiffnessKeys[1], Range::positive(kMaxStiffness_N_per_m));
      k.bending_x = k.bending_y = map.quantity(kStiffnessKeys[2], Range::positive(kMaxRotationalStiffness_Nm_per_rad));
      k.torsion = map.quantity(kStiffnessKeys[3], Range::positive(kMaxRotationalStiffness_Nm_per_rad));
    }
    stress.anchor_stress = map.quantity(kStressKeys[0], Range::positive(1e5));
    stress.anchor_youngs_modulus = hinge::material17_4PH().youngs_modulus;  // the paper's FEA
    stress.throat_area = map.quantity(kStressKeys[1], Range::positive(1e6));
    stress.torsion_section_modulus = map.quantity(kStressKeys[2], Range::positive(1e9));
  }
  const double limit = map.quantity("rotation_limit_deg", {0.0, 90.0, true, true});
  const double stop_stiffness = map.quantity("stop_stiffness_Nm_per_rad", Range::positive(kMaxRotationalStiffness_Nm_per_rad));
  stress.anchor_angle = limit;
  hinge::PivotDrift pivot;
  pivot.along = map.quantity("pivot_drift_along_m_per_rad", Range::closed(-1.0, 1.0));
  pivot.across = map.quantity("pivot_drift_across_m_per_rad", Range::closed(-1.0, 1.0));
  const double damping_ratio = map.quantity("damping_ratio", Range::closed(0.0, 10.0));
  const double damping_frequency = map.quantity("damping_reference_frequency_Hz", Range::positive(1e6));
  map.finish();
  if (!map.usable() || document.problems().size() != problems_before) return std::nullopt;
  try {
    const hinge::Material material = hinge::materialByName(material_name);
    if (notch) {
      k = hinge::notchHingeStiffness({*notch, *notch, material});
      stress = hinge::notchStressParameters(*notch, material, limit);
    }
    const hinge::HingeStiffness stiffness =
        matrix ? hinge::HingeStiffness::fromMatrix(*matrix) : hinge::HingeStiffness::diagonal(k);
    return hinge::HingeModel({stiffness, hinge::HingeDamping::ratio(damping_ratio, damping_frequency),
                              hinge::MechanicalStop(limit, stop_stiffness), hinge::StressModel(stress),
                              material, pivot});
  } catch (const hexbench::InvalidParameters& e) {
    for (const std::string& problem : e.problems()) document.addProblem(map.mark(), "hinge", "", problem);
  }
  return std::nullopt;
}

// geometry: the symmetric keys or `joints`, exactly one of the two forms.
const std::vector<std::string> kSymmetricKeys = {"base_radius_mm",           "platform_radius_mm", "base_pair_separation_deg",
                                                 "platform_pair_separation_deg", "height_mm",      "azimuth_offset_deg"};

void readGeometry(YamlDocument& document, YamlMap& geometry, HexapodConfig& c) {
  if (!geometry.usable()) return;
  bool symmetric = false;
  for (const std::string& key : kSymmetricKeys) symmetric = symmetric || geometry.has(key);
  if (geometry.has("joints")) {
    rejectKeys(document, geometry, kSymmetricKeys,
               "give the geometry either as joints or as the symmetric layout, not both (an override removes the "
               "included form's keys with ~)");
    YamlMap joints = geometry.map("joints");
    const Range length = Range::closed(-kMaxLength_mm, kMaxLength_mm);
    const Range component = Range::closed(-1e6, 1e6);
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
  c.symmetric.base_radius = geometry.quantity("base_radius_mm", Range::positive(kMaxLength_mm));
  c.symmetric.platform_radius = geometry.quantity("platform_radius_mm", Range::positive(kMaxLength_mm));
  c.symmetric.base_pair_separation = geometry.quantity("base_pair_separation_deg", {0.0, 120.0, true, true});
  c.symmetric.platform_pair_separation = geometry.quantity("platform_pair_separation_deg", {0.0, 120.0, true, true});
  c.symmetric.height = geometry.quantity("height_mm", Range::positive(kMaxLength_mm));
  c.symmetric.azimuth_offset = geometry.quantity("azimuth_offset_deg", Range::closed(-360.0, 360.0));
}

}  // namespace

HexapodConfig readHexapodConfig(YamlDocument& document, YamlMap& root) {
  HexapodConfig c;
  c.source = document.file();

  const int version = root.integer("schema_version", Range::closed(1, 1e6));
  if (version != 0 && version != kHexapodSchemaVersion)
    document.addProblem(root.markOf("schema_version"), root.pathOf("schema_version"), std::to_string(version),
                        "this hexbench reads schema version " + std::to_string(kHexapodSchemaVersion));

  YamlMap geometry = root.map("geometry");
  readGeometry(document, geometry, c);
  c.pivot = geometry.optionalVector3("pivot_mm", Range::closed(-kMaxLength_mm, kMaxLength_mm)).value_or(Eigen::Vector3d::Zero());
  geometry.finish();

  YamlMap actuator = root.map("actuator");
  c.actuator.screw_lead = actuator.quantity("screw_lead_mm", Range::positive(1e3));
  const std::string hand = actuator.choice("screw_hand", {"right", "left"});
  c.actuator.screw_hand = hand == "left" ? ScrewHand::kLeft : ScrewHand::kRight;
  c.actuator.stroke_min = actuator.quantity("stroke_min_mm", Range::closed(-kMaxLength_mm, 0.0));
  c.actuator.stroke_max = actuator.quantity("stroke_max_mm", Range::closed(0.0, kMaxLength_mm));
  if (c.actuator.stroke_min == 0.0 && c.actuator.stroke_max == 0.0)
    document.addProblem(actuator.valueMarkOf("stroke_min_mm"), actuator.pathOf("stroke_min_mm"), "0",
                        "stroke_min_mm and stroke_max_mm are both 0: the legs could not move");
  c.actuator_stiffness = actuator.optionalQuantity("axial_stiffness_N_per_m",
                                                   Range::positive(kMaxStiffness_N_per_m))
                             .value_or(kInf);
  actuator.finish();

  YamlMap hinge = root.map("hinge");
  std::optional<hinge::HingeModel> hinge_model = readHinge(document, hinge);

  c.platform = readBody(document, root.map("platform"));
  c.payload = readBody(document, root.map("payload"));

  YamlMap drive = root.map("drive");
  c.drive.harmonic_ratio = drive.quantity("harmonic_ratio", Range::positive(1e4));
  c.drive.encoder_counts_per_rev = drive.integer("encoder_counts_per_rev", Range::closed(0, 1e8));
  c.drive.dead_band_counts = drive.integer("dead_band_counts", Range::closed(0, 1e6));
  c.drive.transmission_error = drive.quantity("transmission_error_arcsec", Range::nonNegative(3600));
  c.drive.lost_motion = drive.quantity("lost_motion_arcsec", Range::nonNegative(3600));
  c.drive.smallest_step = drive.quantity("smallest_step_nm", Range::nonNegative(1e6));
  c.drive.lead_error_periodic = drive.quantity("lead_error_periodic_um", Range::nonNegative(1e3));
  c.drive.lead_error_cumulative = drive.quantity("lead_error_cumulative_ratio", Range::nonNegative(0.01));
  c.drive.thermal_expansion = drive.quantity("thermal_expansion_um_per_K", Range::nonNegative(1e3));
  c.homing_repeatability = drive.quantity("homing_repeatability_um", Range::nonNegative(1e3));
  c.magnetic_scale_resolution = drive.quantity("magnetic_scale_resolution_um", Range::nonNegative(1e3));
  drive.finish();

  YamlMap legs = root.map("leg_bodies");
  c.leg_bodies.housing_mass = legs.quantity("housing_mass_kg", Range::nonNegative(kMaxMass_kg));
  c.leg_bodies.screw_mass = legs.quantity("screw_mass_kg", Range::nonNegative(kMaxMass_kg));
  c.leg_bodies.nut_mass = legs.quantity("nut_mass_kg", Range::nonNegative(kMaxMass_kg));
  legs.finish();
  // legs: values of single legs on top of the shared ones (optional), each leg at most once.
  root.claim("legs");  // known, so that a misspelt key is told it exists
  if (root.has("legs")) {
    std::array<bool, kinematics::kNumLegs> seen{};
    for (YamlMap leg : root.mapList("legs")) {
      const int number = leg.integer("leg", Range::closed(1, kinematics::kNumLegs));
      if (number >= 1 && number <= kinematics::kNumLegs) {
        if (seen[std::size_t(number - 1)])
          document.addProblem(leg.valueMarkOf("leg"), leg.pathOf("leg"), std::to_string(number),
                              "this leg is already given above; give each leg once");
        seen[std::size_t(number - 1)] = true;
        if (const std::optional<double> k = leg.optionalQuantity("actuator_axial_stiffness_N_per_m",
                                                                Range::positive(kMaxStiffness_N_per_m)))
          c.leg_actuator_stiffness[std::size_t(number - 1)] = *k;
      } else {
        leg.claimAll();
      }
      leg.finish();
    }
  }
  root.finish();

  // Cross-field checks of the geometry, once every field read cleanly.
  if (hinge_model) c.hinge = *hinge_model;
  if (document.problems().empty()) {
    try {
      (void)c.geometry();
    } catch (const kinematics::InvalidGeometry& e) {
      for (const std::string& problem : e.problems()) {
        // At the key the problem is about, where there is one.
        const auto has = [&](const char* text) { return problem.find(text) != std::string::npos; };
        if (has("stroke_min")) {
          document.addProblem(actuator.valueMarkOf("stroke_min_mm"), actuator.pathOf("stroke_min_mm"), "", problem);
          continue;
        }
        std::string key;
        if (c.joints) {
          if (has("base hinge") && has(": axis")) key = c.joints->base_axes ? "base_axes" : "base_mm";
          else if (has("platform hinge") && has(": axis")) key = c.joints->platform_axes ? "platform_axes" : "platform_mm";
          else if (has("coincide") && has("the base hinge of leg")) key = "base_mm";
          else if (has("coincide") || has("platform hinge")) key = "platform_mm";
          else if (has("long at home")) key = "platform_mm";
        }
        if (key.empty()) {
          document.addProblem(geometry.mark(), "geometry", "", problem);
        } else {
          YamlMap joints = geometry.map("joints");
          joints.claimAll();
          document.addProblem(joints.valueMarkOf(key), joints.pathOf(key), "", problem);
        }
      }
    }
  }
  c.assumptions = document.assumptions();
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
