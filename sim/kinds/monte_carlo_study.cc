// The monte_carlo study's inputs and metrics (monte_carlo_study.h).
//
// Tests: tests/sim/kinds/monte_carlo_test.cc.
#include "sim/kinds/monte_carlo_study.h"

#include <algorithm>


namespace hexbench::sim::monte_carlo {

const std::vector<std::string> kMetricGroups = {"table3",      "table3_compensated", "lateral_stiffness",
                                                "payload_sag", "safety",             "first_mode"};

// The compensated tolerances: a tighter re-solve of the default study moves the compensated
// translation error by up to 2.4e-5 um (the compensation converges to 1e-3 um only), the
// parasitic rotation by 2.0e-6 arcsec, the rotation error by 5.4e-9 arcsec and the parasitic
// translation by 2.3e-8 um; about ten times each.
const Table3Column kTable3Columns[4] = {{"translation_error_um", Quantity::kTranslationError, 3e-4},
                                        {"parasitic_rotation_arcsec", Quantity::kParasiticRotation, 5e-5},
                                        {"rotation_error_arcsec", Quantity::kRotationError, 1e-7},
                                        {"parasitic_translation_um", Quantity::kParasiticTranslation, 5e-7}};

bool Study::chosen(const std::string& group) const {
  return std::find(groups.begin(), groups.end(), group) != groups.end();
}

namespace {
// A metric without a requirement yet.
Metric make(std::string name, std::string group, bool upper, int digits, double abs_tolerance, double rel_tolerance) {
  Metric m;
  m.name = std::move(name);
  m.group = std::move(group);
  m.upper = upper;
  m.digits = digits;
  m.abs_tolerance = abs_tolerance;
  m.rel_tolerance = rel_tolerance;
  return m;
}

// A metric's bound and its description from the requirement that applies (none: NaN, "").
void bind(Metric& m, const Requirement* r) {
  if (r == nullptr) return;
  m.bound = r->reported();
  m.requirement = r->whatAndLoad() + " " + r->bound();
}
}  // namespace

std::vector<Metric> metricsOf(const std::vector<std::string>& groups, const Requirements& requirements) {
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
        const LoadCase load = loadCaseOf(loaded);
        const int first = infoOf(c.quantity).first_axis;
        const std::string prefix = std::string(compensated ? "compensated_" : "") + (loaded ? "loaded_" : "alone_");
        // Per axis when the requirement is, else the worst of the three.
        const Requirement* every = requirements.find(c.quantity, load, -1);
        const bool per_axis = every == nullptr && requirements.find(c.quantity, load, first) != nullptr;
        for (int axis = per_axis ? first : -1; axis < (per_axis ? first + 3 : 0); ++axis) {
          Metric m = make(prefix + (axis < 0 ? std::string("max") : std::string(kinematics::kPoseAxisNames[std::size_t(axis)])) + "_" +
                       c.name,
                   group, true, 4, compensated ? c.compensated_tolerance : 5e-9, 0.0);
          m.figure = c.quantity;
          m.axis = axis;
          m.loaded = loaded;
          const Requirement* r = requirements.find(c.quantity, load, axis);
          if (compensated) {
            // A compensated move meets the move's requirement and what compensation may leave of
            // every component of its kind: the tighter of the two bounds the figure.
            const bool translation = c.quantity == Quantity::kTranslationError || c.quantity == Quantity::kParasiticTranslation;
            const Quantity left = translation ? Quantity::kCompensatedTranslation : Quantity::kCompensatedRotation;
            for (int k = translation ? 0 : 3; k < (translation ? 3 : 6); ++k)
              if (const Requirement* q = requirements.find(left, load, k); q != nullptr && (r == nullptr || q->value < r->value)) r = q;
          }
          bind(m, r);
          out.push_back(m);
        }
      }
  }
  if (chosen("lateral_stiffness")) {
    for (const char* axis : {"x", "y"}) {
      Metric m = make(std::string("lateral_stiffness_") + axis + "_N_per_um", "lateral_stiffness", false, 3, 1e-7, 0.0);
      bind(m, requirements.find(Quantity::kLateralStiffness, LoadCase::kWithPayload));
      out.push_back(m);
    }
  }
  if (chosen("payload_sag")) {
    out.push_back(make("payload_sag_um", "payload_sag", true, 4, 5e-9, 0.0));
    out.push_back(make("payload_decenter_um", "payload_sag", true, 4, 5e-9, 0.0));
    out.push_back(make("payload_tilt_arcsec", "payload_sag", true, 4, 5e-9, 0.0));
  }
  if (chosen("safety")) {
    Metric m = make("min_safety_factor_at_moves", "safety", false, 4, 1e-9, 0.0);
    bind(m, requirements.find(Quantity::kHingeSafetyFactor, LoadCase::kWithPayload));
    out.push_back(m);
    Metric stop = make("safety_factor_at_stop", "safety", false, 4, 1e-12, 1e-12);
    bind(stop, requirements.find(Quantity::kHingeSafetyFactor, LoadCase::kWithPayload));
    out.push_back(stop);
  }
  if (chosen("first_mode")) {
    // The study's modes are those with the payload.
    Metric first = make("first_mode_Hz", "first_mode", false, 3, 1e-5, 0.0);
    bind(first, requirements.find(Quantity::kFirstMode, LoadCase::kWithPayload));
    out.push_back(first);
    Metric platform = make("first_platform_mode_Hz", "first_mode", false, 3, 1e-5, 0.0);
    bind(platform, requirements.find(Quantity::kFirstPlatformMode, LoadCase::kWithPayload));
    out.push_back(platform);
  }
  return out;
}

}  // namespace hexbench::sim::monte_carlo
