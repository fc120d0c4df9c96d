#include "sim/app/hexapod_template.h"

#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "common/files.h"
#include "common/units.h"
#include "kinematics/geometry.h"

namespace hexbench::sim {
namespace {

// The template's layout: the default hexapod's (scenarios/hexapod.yaml), in SI.
kinematics::SymmetricParameters templateLayout() {
  kinematics::SymmetricParameters p;
  p.base_radius = 550 * units::kMm;
  p.platform_radius = 400 * units::kMm;
  p.base_pair_separation = 20 * units::kDeg;
  p.platform_pair_separation = 20 * units::kDeg;
  p.height = 541.3 * units::kMm;
  p.azimuth_offset = 0.0;
  return p;
}

constexpr const char* kFrom = "template value, the paper's hexapod (scenarios/hexapod.yaml)";

std::string symmetricGeometry() {
  return std::string(
             "geometry:\n"
             "  # The symmetric 6-6 layout: base pairs centred at azimuth offset + 120 deg * k, platform pairs at\n"
             "  # offset + 60 deg + 120 deg * k. `hexbench init NAME --joints` writes the hinge centres instead.\n"
             "  base_radius_mm: {value: 550, assumption: \"") + kFrom + "; replace with your base hinge circle\"}\n"
             "  platform_radius_mm: {value: 400, assumption: \"" + kFrom + "; replace with your platform hinge circle\"}\n"
             "  base_pair_separation_deg: {value: 20, assumption: \"" + kFrom + "\"}\n"
             "  platform_pair_separation_deg: {value: 20, assumption: \"" + kFrom + "\"}\n"
             "  height_mm: {value: 541.3, assumption: \"" + kFrom +
             "; calibrated there so that the compliant model's lateral stiffness is the paper's 139.7 N/um\"}\n"
             "  azimuth_offset_deg: {value: 0, assumption: \"" + kFrom + "; base pair 1 centred on x\"}\n"
             "  # pivot_mm: [0, 0, 0]   # the point of P whose pose is commanded (default P's origin)\n";
}

std::string point(const Eigen::Vector3d& p) {
  char text[96];
  std::snprintf(text, sizeof text, "[%.6f, %.6f, %.6f]", p.x() / units::kMm, p.y() / units::kMm, p.z() / units::kMm);
  return text;
}

std::string jointsGeometry() {
  const kinematics::ExplicitParameters e = kinematics::symmetricCoordinates(templateLayout());
  std::string base, platform;
  for (std::size_t i = 0; i < e.p_BoBi_B.size(); ++i) {
    base += "        - " + point(e.p_BoBi_B[i]) + "   # leg " + std::to_string(i + 1) + "\n";
    platform += "        - " + point(e.home_pose.head<3>() + e.p_PoAi_P[i]) + "\n";
  }
  return std::string(
             "geometry:\n"
             "  # The twelve hinge centres, as a drawing or a vendor gives them: leg i joins base_mm[i] to\n"
             "  # platform_mm[i]; B's origin at the centre of the base hinge plane, z toward the mirror. The\n"
             "  # values are the paper's symmetric layout written out (") + kFrom + "): replace them with yours.\n"
             "  joints:\n"
             "    base_mm:\n      assumption: \"" + kFrom + "; replace with your base hinge centres\"\n      value:\n" + base +
             "    platform_mm:   # in B, at home\n      assumption: \"" + kFrom + "; replace with your platform hinge centres\"\n      value:\n" + platform +
             "    # platform_origin_mm: [x, y, z]   # P's origin at home, in B (default the centroid of platform_mm)\n"
             "    # base_axes, platform_axes: each hinge's first axis (default horizontal, perpendicular to the leg)\n"
             "  # pivot_mm: [0, 0, 0]   # the point of P whose pose is commanded (default P's origin)\n";
}

// A value of the template: `{value: V, assumption: "template value ...; why"}`.
std::string assumed(const std::string& key, const std::string& value, const std::string& why, int indent = 2) {
  return std::string(std::size_t(indent), ' ') + key + ": {value: " + value + ", assumption: \"" + kFrom + "; " + why + "\"}\n";
}

}  // namespace

std::string hexapodTemplate(const std::string& name, bool joints) {
  std::string t =
      "# " + name + ": a hexapod for hexbench, written by `hexbench init`.\n"
      "#\n"
      "# Every value below is a template value taken from the paper's hexapod and marked as an\n"
      "# assumption, with what it was calibrated for: replace each with your hexapod's and drop the\n"
      "# {value, assumption} wrapper (or keep it, with your own reason, for a value you assume). Units\n"
      "# are in the key names. Until you declare requirements, no result passes or fails.\n"
      "# Check it with `hexbench ik --hexapod hexapod.yaml`, run everything with `hexbench run .`\n"
      "# (docs/reference.md lists every key).\n"
      "schema_version: 1\n\n";
  t += joints ? jointsGeometry() : symmetricGeometry();
  t += "\nactuator:\n";
  t += assumed("screw_lead_mm", "1.0", "a planetary roller screw of 1 mm lead");
  t += assumed("screw_hand", "right", "the common hand; eq. 13 takes either");
  t += assumed("stroke_min_mm", "-10", "covers the paper's 6 mm moves with margin");
  t += assumed("stroke_max_mm", "10", "covers the paper's 6 mm moves with margin");
  t += "  # axial_stiffness_N_per_m: leave out for a rigid actuator in series with the hinges\n";
  t += "\nhinge:      # every one of the twelve flexure hinges\n";
  t += assumed("material", "17-4PH", "the paper's hinge material; 17-4PH or Ti-6Al-4V");
  t += assumed("axial_stiffness_N_per_m", "3.15e8", "the paper's FEA of its hinge");
  t += assumed("bending_stiffness_Nm_per_rad", "1.17e3", "the paper's FEA of its hinge, about each bending axis");
  t += assumed("torsion_stiffness_Nm_per_rad", "7.7e2", "Saint-Venant torsion of the notch design sized to the paper's hinge (1.2e3 with the throat's warping held)");
  t += assumed("shear_stiffness_N_per_m", "1.0e8", "Timoshenko shear of the notch design sized to the paper's hinge (3.4e7 with its S-bending)");
  t += assumed("rotation_limit_deg", "2.5", "the paper's mechanical stop");
  t += assumed("stop_stiffness_Nm_per_rad", "1.17e5", "100 times the paper's bending stiffness");
  t += assumed("stress_at_limit_MPa", "574", "the paper's FEA stress of its hinge at its stop: with another hinge this is wrong");
  t += assumed("throat_area_mm2", "60", "the throat of the paper's hinge");
  t += assumed("torsion_section_modulus_mm3", "60", "the throat of the paper's hinge");
  t += "  # notch: {radius_mm: ..., min_thickness_mm: ..., width_mm: ...} instead of the four stiffness values\n"
       "  #   and the three stress keys: stiffness and stress both follow the notch (hexbench list: notch_design)\n";
  t += "  pivot_drift_along_m_per_rad: 0\n  pivot_drift_across_m_per_rad: 0\n";
  t += assumed("damping_ratio", "0.02", "a typical structural damping ratio for steel flexures");
  t += assumed("damping_reference_frequency_Hz", "50", "near the paper's hexapod's first loaded modes");
  t += "\nplatform:   # the moving platform alone, in frame P\n";
  t += assumed("mass_kg", "100", "a steel ring for a 1.2 t mirror");
  t += assumed("center_of_mass_mm", "[0, 0, 30]", "a plate above the hinge plane");
  t += assumed("principal_inertia_kg_m2", "[12, 12, 24]", "a 100 kg plate of 0.7 m radius");
  t += "\npayload:    # mirror and cell, in frame P\n";
  t += assumed("mass_kg", "1200", "the paper's 1.2 t mirror");
  t += assumed("center_of_mass_mm", "[0, 0, 300]", "the paper's mirror and cell");
  t += assumed("principal_inertia_kg_m2", "[133, 133, 254]", "a uniform disc of 1.3 m by 0.25 m");
  t += "\ndrive:      # per leg: motor, harmonic drive, roller screw, motor encoder\n";
  t += assumed("harmonic_ratio", "100", "1 nm of leg per count with the next line");
  t += assumed("encoder_counts_per_rev", "10000", "a 2500-line encoder in quadrature");
  t += assumed("dead_band_counts", "1", "a loop that settles within one count");
  t += assumed("transmission_error_arcsec", "30", "a precision harmonic drive");
  t += assumed("lost_motion_arcsec", "20", "a preloaded harmonic drive");
  t += assumed("smallest_step_nm", "20", "stick-slip of a preloaded roller screw");
  t += assumed("lead_error_periodic_um", "0.5", "a ground roller screw");
  t += assumed("lead_error_cumulative_ratio", "2.0e-5", "a G1 lead accuracy");
  t += assumed("thermal_expansion_um_per_K", "7.2", "a 0.65 m steel leg");
  t += assumed("homing_repeatability_um", "1.0", "a hall switch");
  t += "  magnetic_scale_resolution_um: 0   # 0: no absolute leg scale\n";
  t += "\nleg_bodies:\n";
  t += assumed("housing_mass_kg", "12", "the paper's motor, drive and housing");
  t += assumed("screw_mass_kg", "2", "a 40 mm roller screw");
  t += assumed("nut_mass_kg", "3", "a roller nut and rod");
  t += "\n# What this hexapod must meet: every pass or fail hexbench reports comes from here, and\n"
       "# nothing is judged until you declare it. Each a number in the key's unit or\n"
       "# {value: ..., source: \"your error budget, section ...\"}; move and mode requirements for both\n"
       "# load cases here, or per case under platform_alone: / with_payload:; a move requirement one\n"
       "# number for every axis or a list of three for the commanded axis. Uncomment the section and\n"
       "# the lines you need, and set your values:\n"
       "# requirements:\n"
       "#   translation_error_max_um: 4            # along a commanded translation\n"
       "#   parasitic_rotation_max_arcsec: 0.6     # uncommanded rotations of a translation move\n"
       "#   rotation_error_max_arcsec: 0.65        # along a commanded rotation\n"
       "#   parasitic_translation_max_um: 1.3      # uncommanded translations of a rotation move\n"
       "#   with_payload: {translation_error_max_um: [4, 4, 20]}\n"
       "#   lateral_stiffness_min_N_per_um: 80\n"
       "#   hinge_safety_factor_min: 1.4           # at the stop and at the commanded poses\n"
       "#   first_mode_min_Hz: 40\n"
       "#   first_platform_mode_min_Hz: 40\n"
       "#   workspace_translation_min_mm: 6        # reach +- from home along each axis\n"
       "#   workspace_rotation_min_deg: 0.6\n"
       "#   compensated_translation_max_um: 0.01   # what compensation leaves\n"
       "#   compensated_rotation_max_arcsec: 0.01\n"
       "#   resolution_max_um: 0.5\n"
       "#   resolution_max_arcsec: 0.5\n"
       "#   repeatability_max_um: 0.5              # +-\n"
       "#   repeatability_max_arcsec: 0.5\n"
       "\n# Published or measured figures to compare with, each with its source (optional):\n"
       "# references:\n"
       "#   lateral_stiffness_x_measured_N_per_um: {value: 131.6, source: \"acceptance test 2026-03\"}\n";
  return t;
}

std::vector<TemplateFile> templateFiles(const std::string& name, bool joints, const std::string& scenarios_dir) {
  std::vector<TemplateFile> files{{"hexapod.yaml", hexapodTemplate(name, joints)}};
  // One scenario per kind, the default suite's, which names hexapod.yaml beside it.
  const char* scenarios[] = {"ik_table3_poses", "stiffness",    "workspace_xy",       "table3",        "moves",
                             "lateral_stiffness", "helix",      "elevation_sweep",    "hinge_sweep",   "modes",
                             "compensation_table", "monte_carlo", "resolution",        "repeatability", "notch_design"};
  for (const char* scenario : scenarios) {
    const std::string path = (std::filesystem::path(scenarios_dir) / (std::string(scenario) + ".yaml")).string();
    const std::optional<std::string> text = readFile(path);
    if (!text) throw std::runtime_error("cannot read the default scenario " + path);
    std::string copy = *text;
    // notch_design needs a safety factor to design for: the template's own, marked, until the
    // hexapod declares its requirement.
    if (std::string(scenario) == "notch_design") {
      const std::string at = "parameters:\n";
      const std::size_t where = copy.find(at);
      if (where == std::string::npos) throw std::runtime_error("the default scenario " + path + " has no parameters");
      copy.insert(where + at.size(), std::string("  required_safety_factor: {value: 1.4, assumption: \"") + kFrom +
                                         ": its section 3; declare requirements.hinge_safety_factor_min in hexapod.yaml "
                                         "and remove this line\"}\n");
    }
    files.push_back({std::string(scenario) + ".yaml", copy});
  }
  // The calibration kinds, from the examples: a built hexapod simulated, its measurements (for
  // the default hexapod: a start, to be replaced by the lab's), their calibration and a plan.
  const std::filesystem::path examples = std::filesystem::path(scenarios_dir) / "examples" / "calibration";
  for (const auto& [source, target] : std::vector<std::pair<std::string, std::string>>{
           {"as_built.yaml", "measurement_simulation.yaml"},
           {"calibration.yaml", "calibration.yaml"},
           {"plan.yaml", "measurement_plan.yaml"},
           {"measurements.csv", "measurements.csv"}}) {
    const std::optional<std::string> text = readFile((examples / source).string());
    if (!text) throw std::runtime_error("cannot read the example " + (examples / source).string());
    std::string copy = *text;
    for (std::size_t at = copy.find("../../hexapod.yaml"); at != std::string::npos; at = copy.find("../../hexapod.yaml"))
      copy.replace(at, 18, "hexapod.yaml");
    files.push_back({target, copy});
  }
  // The moves kind from a pointing model's export: a CSV of poses beside a scenario that reads it.
  files.push_back({"pointing_model.csv",
                   "# Poses from home as a pointing model exports them: a header naming the columns (x, y, z with a\n"
                   "# length unit, alpha, beta, gamma with an angle unit; name optional), one pose per line.\n"
                   "name,x_um,y_um,z_um,alpha_arcsec,beta_arcsec,gamma_arcsec\n"
                   "elevation 80,12,-3,40,0.5,-1.2,0\n"
                   "elevation 60,35,-8,110,1.4,-3.5,0\n"
                   "elevation 40,52,-12,170,2.1,-5.3,0\n"});
  files.push_back({"moves_pointing_model.yaml",
                   "# The poses of pointing_model.csv commanded through the compliant model, rigid and compensated,\n"
                   "# with and without the payload, against the requirements of hexapod.yaml.\n"
                   "schema_version: 1\nkind: moves\ndescription: The pointing model's poses on this hexapod.\n"
                   "hexapod: hexapod.yaml\nparameters:\n  csv: pointing_model.csv\n  elevation_deg: 60\n"});
  return files;
}

}  // namespace hexbench::sim
