// notch_design: which two-notch hinge meets a bending and axial stiffness with the safety
// factor at the stop, per material, and how the safety factor trades against the notch radius.
//
// Tests: tests/sim/app/runner_test.cc (NotchDesign...) and tests/hinge_model/notch_test.cc.
#include <cmath>
#include <optional>
#include <cstdio>

#include "common/text.h"
#include "common/units.h"
#include "hinge_model/notch_design.h"
#include "sim/config/hexapod_reader.h"
#include "sim/kinds/kinds.h"
#include "sim/report/plot.h"

namespace hexbench::sim {
namespace {

using units::kDeg;
using units::kMm;

struct NotchDesignParameters {
  hinge::NotchDesignTarget target;  // material filled per row
  hinge::NotchDesignBounds bounds;
  int radii = 12;
  std::string safety_source;  // where the required safety factor comes from, for the notes
};

class NotchDesignJob : public ScenarioJob {
 public:
  NotchDesignJob(NotchDesignParameters p, double current_stress) : p_(p), current_stress_(current_stress) {}

  ResultSet run() const override {
    // Relative: the throat is bisected to 1e-12 of itself and everything else follows from it in
    // closed form, so 1e-11 is ten times the coarsest step.
    const double tol = 1e-11;
    ResultTable best;
    best.name = "notch_design";
    best.title = "Best two-notch hinge per material (largest safety factor at the stop)";
    best.columns = {{"material", 0},
                    {"radius_mm", 3, 0, tol},
                    {"min_thickness_mm", 4, 0, tol},
                    {"width_mm", 3, 0, tol},
                    {"bending_Nm_per_rad", 1, 0, tol},
                    {"axial_N_per_m", 0, 0, tol},
                    {"torsion_Nm_per_rad", 1, 0, tol},
                    {"shear_N_per_m", 0, 0, tol},
                    {"stress_at_stop_MPa", 1, 0, tol},
                    {"safety_factor", 3, 0, tol},
                    {"required_safety_factor", 2}};
    ResultTable scan;
    scan.name = "notch_tradeoff";
    scan.title = "Design at each notch radius";
    scan.columns = {{"material", 0},          {"radius_mm", 3, 0, tol},          {"min_thickness_mm", 4, 0, tol},
                    {"width_mm", 3, 0, tol},  {"stress_at_stop_MPa", 1, 0, tol}, {"safety_factor", 3, 0, tol}};
    Plot plot;
    plot.name = "notch_tradeoff";
    plot.title = "Safety factor at the stop against notch radius";
    std::string plot_lines, at_largest_radius;
    int blocks = 0;  // data blocks in the plot: one per material with at least one design
    for (std::size_t m = 0; m < hinge::knownMaterials().size(); ++m) {
      const hinge::Material& material = hinge::knownMaterials()[m];
      hinge::NotchDesignTarget target = p_.target;
      target.material = material;
      const hinge::NotchDesign d = hinge::designNotchHinge(target, p_.bounds);
      best.addRow({Cell::of(material.name), Cell::of(d.notch.radius / kMm), Cell::of(d.notch.min_thickness / kMm),
                   Cell::of(d.notch.width / kMm), Cell::of(d.stiffness.bending_x), Cell::of(d.stiffness.axial),
                   Cell::of(d.stiffness.torsion), Cell::of(d.stiffness.shear_x), Cell::of(d.stress_at_stop / units::kMPa),
                   Cell::of(d.safety_factor), Cell::of(target.required_safety)},
                  d.found ? "ok" : d.reason);
      if (d.safety_factor > 0.0 && d.notch.radius >= p_.bounds.radius_max * (1.0 - 1e-12))
        at_largest_radius += (at_largest_radius.empty() ? "" : ", ") + material.name;
      std::string block;
      for (int k = 0; k < p_.radii; ++k) {
        const double radius =
            p_.bounds.radius_min * std::pow(p_.bounds.radius_max / p_.bounds.radius_min, k / double(p_.radii - 1));
        const hinge::NotchDesign at = hinge::designNotchAtRadius(target, p_.bounds, radius);
        scan.addRow({Cell::of(material.name), Cell::of(radius / kMm), Cell::of(at.notch.min_thickness / kMm),
                     Cell::of(at.notch.width / kMm), Cell::of(at.stress_at_stop / units::kMPa), Cell::of(at.safety_factor)},
                    at.found ? "ok" : at.reason);
        if (at.safety_factor > 0.0) {
          char line[96];
          std::snprintf(line, sizeof line, "%.9g %.9g\n", radius / kMm, at.safety_factor);
          block += line;
        }
      }
      if (block.empty()) continue;  // no radius meets the stiffness: nothing to draw
      plot.data += block + "\n\n";
      if (!plot_lines.empty()) plot_lines += ", ";
      plot_lines += "'DATA' index " + std::to_string(blocks++) + " using 1:2 with linespoints title " + gnuplotString(material.name);
    }
    best.notes = "Targets: bending " + formatNumber(p_.target.bending_stiffness, 4) + " N·m/rad about each axis, axial " +
                 formatNumber(p_.target.axial_stiffness, 4) + " N/m for the two notches in series, stress checked at " +
                 formatNumber(p_.target.stop_angle / kDeg, 3) + " deg against yield / " +
                 formatNumber(p_.target.required_safety, 2) + " (" + p_.safety_source +
                 "). Stress is the beam value 6M/(b·t²) at the throat, without a notch stress-concentration factor (a "
                 "factor above 1 would lower every safety factor here). For comparison, the hexapod file's hinge "
                 "reaches " + formatNumber(std::round(current_stress_ / units::kMPa), 6) + " MPa at its stop.";
    if (!at_largest_radius.empty())
      best.notes += " Best design at the largest radius allowed (" + at_largest_radius +
                    "): the safety factor is highest at the upper radius bound, so a larger bound (a longer "
                    "notch, 2R) may do better.";
    scan.notes = "Throat and width that meet both stiffness targets at each radius (log-spaced over the bounds); "
                 "a row whose status is not ok says which condition fails there.";
    ResultSet result;
    result.tables.push_back(std::move(best));
    result.tables.push_back(std::move(scan));
    if (blocks > 0 && p_.bounds.radius_max > p_.bounds.radius_min) {
      char tail[192];
      std::snprintf(tail, sizeof tail, ", %.9g with lines dashtype 2 title 'required'\n", p_.target.required_safety);
      char range[96];
      std::snprintf(range, sizeof range, "set xrange [%.9g:%.9g]\n", p_.bounds.radius_min / kMm, p_.bounds.radius_max / kMm);
      plot.script = std::string("set logscale x\n") + range +
                    "set xlabel 'notch radius (mm)'\nset ylabel 'safety factor at the stop'\nset grid\nplot " +
                    plot_lines + tail;
      result.plots.push_back(std::move(plot));
    }
    int found = 0;
    const ResultTable& designs = result.table("notch_design");
    for (std::size_t r = 0; r < designs.rows.size(); ++r) {
      found += designs.status[r] == "ok";
      // Each material's best design: its safety factor at the stop against the one required.
      KeyFigure f;
      f.what = "best design's safety factor at the stop, " + designs.cell(r, "material").text;
      const double safety = designs.cell(r, "safety_factor").number;
      f.value = std::isfinite(safety) ? formatNumber(safety, 3) + " (notch radius " + formatNumber(designs.cell(r, "radius_mm").number, 3) +
                                            " mm, throat " + formatNumber(designs.cell(r, "min_thickness_mm").number, 3) + " mm)"
                                      : "no design: " + designs.status[r];
      f.required = "at least " + formatNumber(p_.target.required_safety, 3) + ", " + p_.safety_source;
      f.verdict = std::isfinite(safety) && safety >= p_.target.required_safety ? KeyFigure::Verdict::kMeets : KeyFigure::Verdict::kFails;
      result.figures.push_back(std::move(f));
    }
    result.summary = std::to_string(found) + " of " + std::to_string(hinge::knownMaterials().size()) +
                     " materials reach the required safety factor with circular notches";
    return result;
  }
  Json inputs() const override {
    return {{"bending_stiffness_Nm_per_rad", p_.target.bending_stiffness},
            {"axial_stiffness_N_per_m", p_.target.axial_stiffness},
            {"stop_angle_deg", p_.target.stop_angle / kDeg},
            {"required_safety_factor", p_.target.required_safety},
            {"radius_min_mm", p_.bounds.radius_min / kMm},
            {"radius_max_mm", p_.bounds.radius_max / kMm},
            {"thickness_min_mm", p_.bounds.thickness_min / kMm},
            {"thickness_max_mm", p_.bounds.thickness_max / kMm},
            {"width_min_mm", p_.bounds.width_min / kMm},
            {"width_max_mm", p_.bounds.width_max / kMm},
            {"radii", p_.radii}};
  }

 private:
  NotchDesignParameters p_;
  double current_stress_;
};

}  // namespace


ScenarioKind notchDesignKind() {
  return {"notch_design",
          "circular-notch hinge meeting a bending and axial stiffness with the safety factor at the stop, per material",
          [](KindInput& in) -> std::unique_ptr<ScenarioJob> {
            // Targets default to the hexapod file's hinge: its stiffness and its stop.
            const hinge::HingeModel& hinge = in.context.hexapod.hinge;
            NotchDesignParameters p;
            p.target.bending_stiffness = in.parameters.optionalQuantity("bending_stiffness_Nm_per_rad", kRotationalStiffnessRange_Nm_per_rad)
                                             .value_or(hinge.parameters().stiffness(hinge::kBendX, hinge::kBendX));
            p.target.axial_stiffness = in.parameters.optionalQuantity("axial_stiffness_N_per_m", kHingeStiffnessRange_N_per_m)
                                           .value_or(hinge.parameters().stiffness(hinge::kAxial, hinge::kAxial));
            p.target.stop_angle =
                in.parameters.optionalQuantity("stop_angle_deg", kStopAngleRange_deg).value_or(hinge.parameters().stop.limit());
            // The safety factor to design for: the scenario's, else the hexapod's requirement.
            const std::optional<double> required =
                in.parameters.optionalQuantity("required_safety_factor", Range::physical(1.0, 100, "a safety factor between 1 and 100"));
            const Requirement* declared = in.context.hexapod.requirements.find(Quantity::kHingeSafetyFactor, LoadCase::kWithPayload);
            if (required && declared != nullptr && std::isfinite(*required) && std::abs(*required - declared->value) > 1e-12 * declared->value)
              in.problem(in.parameters, "required_safety_factor", formatNumber(*required),
                         "differs from the hexapod's requirement hinge_safety_factor_min " + formatNumber(declared->value) +
                             ": remove this key to design for the requirement, or change one of them");
            if (required) p.target.required_safety = *required;
            else if (declared != nullptr) p.target.required_safety = declared->value;
            else
              in.problem(in.parameters, "", "",
                         "a notch is designed for a safety factor: give required_safety_factor, or declare the hexapod's "
                         "requirements.hinge_safety_factor_min");
            p.safety_source = required ? "the scenario's required_safety_factor"
                              : declared != nullptr ? "the hexapod's requirement" + (declared->source.empty() ? "" : " (" + declared->source + ")")
                                                    : "";
            const char* bound_keys[6] = {"radius_min_mm", "radius_max_mm", "thickness_min_mm",
                                         "thickness_max_mm", "width_min_mm", "width_max_mm"};
            double bounds[6];
            for (int k = 0; k < 6; ++k) bounds[k] = in.parameters.quantity(bound_keys[k], Range::physical(1e-3, 1e4, "a notch dimension between 1 um and 10 m"));
            p.radii = in.parameters.integer("radii", Range::closed(2, 1000));
            if (!in.clean()) return nullptr;
            for (int k = 0; k < 6; k += 2) {
              if (bounds[k + 1] >= bounds[k]) continue;
              in.problem(in.parameters, bound_keys[k + 1], formatNumber(bounds[k + 1] / kMm) + " mm",
                         std::string("must not be below ") + bound_keys[k] + " (" + formatNumber(bounds[k] / kMm) + " mm)");
            }
            if (!in.clean()) return nullptr;
            p.bounds = {bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]};
            return std::make_unique<NotchDesignJob>(p, hinge.vonMisesAtStop());
          }};
}

}  // namespace hexbench::sim
