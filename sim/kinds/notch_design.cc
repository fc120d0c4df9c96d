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
#include "sim/config/fea_hinges.h"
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
  bool refine = false;        // refine each material's best design by FEA (the `fea` section)
  double fea_land = 0.0;      // m, the notch part's lands
  int fea_level = hinge::kDefaultFeaLevel;
};

// The FEA's refinement of each material's best design, a table of its own, and its key figures.
class FeaRefinementTable {
 public:
  explicit FeaRefinementTable(const NotchDesignParameters& p) : p_(p) {
    // FE results change with the mesher's version by up to about 1 % (fea_hinge.h): the tolerance
    // of every FE column.
    const double fe = 1e-2;
    table_.name = "notch_design_fea";
    table_.title = "Each material's best design refined by FEA: the throat that meets the bending target";
    table_.columns = {{"material", 0},
                      {"radius_mm", 3, 0, 1e-11},
                      {"closed_form_min_thickness_mm", 4, 0, 1e-11},
                      {"min_thickness_mm", 4, 0, fe},
                      {"width_mm", 3, 0, 1e-11},
                      {"land_mm", 3},
                      {"fea_level", 0},
                      {"fea_solves", 0},
                      {"bending_Nm_per_rad", 1, 0, fe},
                      {"bending_discretisation_error", 5, 1e-3},
                      {"axial_N_per_m", 0, 0, fe},
                      {"axial_over_target", 4, 0, fe},
                      {"torsion_Nm_per_rad", 1, 0, fe},
                      {"shear_N_per_m", 0, 0, fe},
                      {"stress_at_stop_MPa", 1, 0, fe},
                      {"stress_concentration", 3, 0, fe},
                      {"safety_factor", 3, 0, fe}};
  }

  /// Refines `d`, the best design in `target.material`, or says why it cannot be.
  void add(const hinge::NotchDesignTarget& target, const hinge::NotchDesign& d, ResultSet& result) {
    const double nan = std::nan("");
    hinge::NotchFeaRefinement r;
    std::string status;
    if (!(d.safety_factor > 0.0)) {
      status = "no design to refine: " + d.reason;
    } else {
      ++result.solves;
      try {
        r = hinge::refineNotchByFea(d, target, p_.bounds, p_.fea_land, [&](const hinge::HingeGeometry& g) {
          return *feaHinge(g, target.material, target.stop_angle, p_.fea_level);
        });
        status = r.converged ? "ok" : r.reason;
      } catch (const hinge::FeaFailed& e) {
        throw FeaHingeFailed("notch_design's FEA of the " + target.material.name + " design failed: " + e.what() +
                             (e.logTail().empty() ? "" : "\n" + e.logTail()));
      }
      if (status != "ok") ++result.failed_solves;
    }
    const bool ok = status == "ok";
    const auto fe = [&](double value) { return Cell::of(ok ? value : nan); };
    table_.addRow({Cell::of(target.material.name), Cell::of(d.notch.radius / kMm), Cell::of(d.notch.min_thickness / kMm),
                   fe(r.part.throat / kMm), Cell::of(d.notch.width / kMm), Cell::of(p_.fea_land / kMm), Cell::of(double(p_.fea_level)),
                   Cell::of(double(r.solves)), fe(r.bending_stiffness), fe(r.error), fe(r.axial_stiffness),
                   fe(r.axial_stiffness / target.axial_stiffness), fe(r.torsion_stiffness), fe(r.shear_stiffness),
                   fe(r.stress_at_stop / units::kMPa), fe(r.stress_concentration), fe(r.safety_factor)},
                  status);
    KeyFigure f;
    f.what = "FEA-refined design's safety factor at the stop, " + target.material.name;
    f.value = ok ? formatNumber(r.safety_factor, 3) + " (throat " + formatNumber(r.part.throat / kMm, 4) + " mm, FEA level " +
                       std::to_string(p_.fea_level) + ")"
                 : status;
    f.required = "at least " + formatNumber(target.required_safety, 3) + ", " + p_.safety_source;
    f.verdict = !ok ? KeyFigure::Verdict::kNotShown
                    : r.safety_factor >= target.required_safety ? KeyFigure::Verdict::kMeets : KeyFigure::Verdict::kFails;
    figures_.push_back(std::move(f));
  }

  void finish(ResultSet& result) {
    table_.notes = "Each material's best design (notch_design) meshed as a single notch in a blank t + 2R thick with lands of " +
                   formatNumber(p_.fea_land / kMm, 4) + " mm, its FEA at level " + std::to_string(p_.fea_level) +
                   " (a convergence study from level " + std::to_string(std::max(1, p_.fea_level - 3)) +
                   "): the throat is iterated until the hinge's FEA bending stiffness, one part about its axis in series with the "
                   "other about its stiff axis (1/(C_θxθx + C_θyθy) of one part, lands included), is within " +
                   formatNumber(100.0 * hinge::kFeaRefinementTolerance, 2) +
                   " % of the target, the width held. Axial and torsion are two such parts in series, as the closed forms take "
                   "the hinge, and the shear two parts at the centre, one across its throat and one along its width, as the "
                   "closed forms' diagonal; the stress is the FEA's peak von Mises bent "
                   "to the stop about the notch axis (linear), and the stress concentration that over the beam's throat stress. "
                   "The closed forms are 8 to 18 % stiff in axial (docs/physics.md), so axial_over_target says how far the "
                   "refined hinge falls short of the axial target.";
    result.tables.push_back(std::move(table_));
  }
  /// After the closed forms' figures: the refined designs' safety factors.
  void addFigures(ResultSet& result) {
    for (KeyFigure& f : figures_) result.figures.push_back(std::move(f));
  }

 private:
  const NotchDesignParameters& p_;
  ResultTable table_;
  std::vector<KeyFigure> figures_;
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
    ResultSet result;
    std::optional<FeaRefinementTable> refined;
    if (p_.refine) refined.emplace(p_);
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
      if (refined) refined->add(target, d, result);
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
                 "factor above 1 would lower every safety factor here). Torsion holds the throat's warping and the shear "
                 "has its S-bending (hinge_model/notch_flexure.h); against the FEA the axial is 8 to 18 % stiff, which a "
                 "`fea` section measures. For comparison, the hexapod file's hinge "
                 "reaches " + formatNumber(std::round(current_stress_ / units::kMPa), 6) + " MPa at its stop.";
    if (!at_largest_radius.empty())
      best.notes += " Best design at the largest radius allowed (" + at_largest_radius +
                    "): the safety factor is highest at the upper radius bound, so a larger bound (a longer "
                    "notch, 2R) may do better.";
    scan.notes = "Throat and width that meet both stiffness targets at each radius (log-spaced over the bounds); "
                 "a row whose status is not ok says which condition fails there.";
    result.tables.push_back(std::move(best));
    result.tables.push_back(std::move(scan));
    if (refined) refined->finish(result);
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
    if (refined) refined->addFigures(result);
    result.summary = std::to_string(found) + " of " + std::to_string(hinge::knownMaterials().size()) +
                     " materials reach the required safety factor with circular notches";
    return result;
  }
  Json inputs() const override {
    Json j = {{"bending_stiffness_Nm_per_rad", p_.target.bending_stiffness},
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
    if (p_.refine) j["fea"] = {{"land_mm", p_.fea_land / kMm}, {"level", p_.fea_level}};
    return j;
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
            // `fea`: each material's best design refined by FEA (hinge_model/notch_design.h).
            if (in.parameters.has("fea")) {
              YamlMap fea = in.parameters.map("fea");
              p.refine = true;
              p.fea_land = fea.quantity("land_mm", Range::physical(0.01, 1e3, "a land between 10 um and 1 m"));
              p.fea_level = fea.has("level") ? fea.integer("level", Range::closed(3, 12)) : hinge::kDefaultFeaLevel;
              fea.finish();
              try {
                (void)hinge::findFeaTools();
              } catch (const hinge::FeaUnavailable& e) {
                in.problem(in.parameters, "fea", "", e.what());
              }
            }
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
