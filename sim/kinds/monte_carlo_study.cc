// The monte_carlo study's inputs and metrics (monte_carlo_study.h).
//
// Tests: tests/sim/kinds/monte_carlo_test.cc.
#include "sim/kinds/monte_carlo_study.h"

#include <algorithm>

#include "common/paper.h"

namespace hexbench::sim::monte_carlo {

const char* nameOf(Distribution d) {
  switch (d) {
    case Distribution::kNormal: return "normal";
    case Distribution::kTruncatedNormal: return "truncated_normal";
    case Distribution::kUniform: return "uniform";
  }
  return "";
}

double Input::draw(RandomStream& rng) const {
  switch (distribution) {
    case Distribution::kNormal: return mean + spread * rng.normal();
    case Distribution::kTruncatedNormal:
      return spread == 0.0 ? mean : mean + spread * rng.truncatedNormal(lower / spread, upper / spread);
    case Distribution::kUniform: return rng.uniform(mean - spread, mean + spread);
  }
  return kNaN;
}

std::string unitSymbol(const std::string& key) {
  const std::optional<units::UnitSuffix> u = units::unitOfKey(key);
  return u ? std::string(u->symbol) : "";
}

double unitFactor(const std::string& key) {
  const std::optional<units::UnitSuffix> u = units::unitOfKey(key);
  return u ? u->to_si : 1.0;
}

std::string dimensionOf(const std::string& symbol) {
  for (const char* length : {"mm", "µm", "nm", "m"})
    if (symbol == length) return "length";
  for (const char* angle : {"deg", "rad", "arcsec"})
    if (symbol == angle) return "angle";
  return symbol;
}

const std::vector<std::string> kMetricGroups = {"table3",      "table3_compensated", "lateral_stiffness",
                                                "payload_sag", "safety",             "first_mode"};

// The compensated tolerances: a tighter re-solve of the default study moves the compensated
// translation error by up to 2.4e-5 um (the compensation converges to 1e-3 um only), the
// parasitic rotation by 2.0e-6 arcsec, the rotation error by 5.4e-9 arcsec and the parasitic
// translation by 2.3e-8 um; about ten times each.
const Table3Column kTable3Columns[4] = {
    {"max_translation_error_um", true, true, &Table3Worst::translation_error_um, 3e-4},
    {"max_parasitic_rotation_arcsec", true, false, &Table3Worst::parasitic_rotation_arcsec, 5e-5},
    {"max_rotation_error_arcsec", false, false, &Table3Worst::rotation_error_arcsec, 1e-7},
    {"max_parasitic_translation_um", false, true, &Table3Worst::parasitic_translation_um, 5e-7}};

bool Study::chosen(const std::string& group) const {
  return std::find(groups.begin(), groups.end(), group) != groups.end();
}

std::vector<Metric> metricsOf(const std::vector<std::string>& groups) {
  std::vector<Metric> out;
  const auto chosen = [&](const std::string& g) { return std::find(groups.begin(), groups.end(), g) != groups.end(); };
  // Tolerances about ten times the residuals of a tighter re-solve (--update-golden) of the default
  // study: errors 3.3e-10 um and arcsec, sag 3e-10 um, stiffness 5e-9 N/um, safety 5e-11, modes
  // 5.4e-7 Hz; the compensated errors' per quantity (kTable3Columns).
  for (const char* group : {"table3", "table3_compensated"}) {
    if (!chosen(group)) continue;
    const bool compensated = std::string(group) == "table3_compensated";
    for (const bool loaded : {false, true})
      for (const Table3Column& c : kTable3Columns) {
        const PaperBound b = paperBound(loaded, c.translation_move);
        out.push_back({std::string(compensated ? "compensated_" : "") + (loaded ? "loaded_" : "alone_") + c.name, group,
                       c.um ? b.um : b.arcsec, true, 4, compensated ? c.compensated_tolerance : 5e-9, 0.0});
      }
  }
  if (chosen("lateral_stiffness")) {
    for (const char* axis : {"x", "y"})
      out.push_back({std::string("lateral_stiffness_") + axis + "_N_per_um", "lateral_stiffness",
                     paper::kRequiredLateralStiffness.value, false, 3, 1e-7, 0.0});
  }
  if (chosen("payload_sag")) {
    out.push_back({"payload_sag_um", "payload_sag", kNaN, true, 4, 5e-9, 0.0});
    out.push_back({"payload_decenter_um", "payload_sag", kNaN, true, 4, 5e-9, 0.0});
    out.push_back({"payload_tilt_arcsec", "payload_sag", kNaN, true, 4, 5e-9, 0.0});
  }
  if (chosen("safety")) out.push_back({"min_safety_factor", "safety", paper::kRequiredSafetyFactor.value, false, 4, 1e-9, 0.0});
  if (chosen("first_mode")) {
    out.push_back({"first_mode_Hz", "first_mode", kNaN, false, 3, 1e-5, 0.0});
    out.push_back({"first_platform_mode_Hz", "first_mode", kNaN, false, 3, 1e-5, 0.0});
  }
  return out;
}

}  // namespace hexbench::sim::monte_carlo
