// hinge_sweep: the hinge study. The stiffnesses a user names (bending, axial, torsion, shear,
// alone or together) swept in absolute units or as factors, linear or log spaced, with the
// payload on, off or both: Table 3's largest errors and parasitics, the smallest hinge safety
// factor, the lateral stiffness, the payload sag and the first modes against the swept value,
// and where each bound is crossed, found by bisection between the grid points that bracket it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "common/text.h"
#include "common/units.h"
#include "hinge_model/hinge_geometry.h"
#include "sim/config/fea_hinges.h"
#include "sim/config/hexapod_reader.h"
#include "sim/kinds/key_figures.h"
#include "sim/kinds/kinds.h"
#include "sim/report/plot.h"
#include "sim/kinds/table3_moves.h"
#include "sim/report/progress.h"

namespace hexbench::sim {
namespace {

using units::kDeg;
using units::kMm;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A hinge stiffness that can be swept, the coordinates it sets and the unit of its absolute value.
struct StiffnessKind {
  const char* name;
  int coordinates[2];  // hinge coordinates (−1: none)
  bool rotational;     // N·m/rad (bending, torsion) or N/m (axial, shear)
};
constexpr StiffnessKind kStiffnesses[] = {{"bending", {hinge::kBendX, hinge::kBendY}, true},
                                          {"torsion", {hinge::kTorsion, -1}, true},
                                          {"axial", {hinge::kAxial, -1}, false},
                                          {"shear", {hinge::kShearX, hinge::kShearY}, false}};

// A dimension of the hinges' notch that can be swept (hinge_model/notch_flexure.h).
constexpr const char* kNotchParts[] = {"radius", "min_thickness", "width"};
double& notchPart(hinge::CircularNotch& n, int part) { return part == 0 ? n.radius : part == 1 ? n.min_thickness : n.width; }

// A dimension of a hinge given by its geometry (hinge_model/hinge_geometry.h), its FEA giving
// stiffness and stress at each value.
constexpr const char* kGeometryParts[] = {"radius", "throat", "width", "thickness", "notch_distance", "land"};
double& geometryPart(hinge::HingeGeometry& g, int part) {
  double* parts[] = {&g.radius, &g.throat, &g.width, &g.thickness, &g.notch_distance, &g.land};
  return *parts[part];
}

// One swept set: which stiffnesses, and the values (absolute, in SI, or factors on each hinge's
// own); or one dimension of the hinges' notch or geometry (values in m), stiffness and stress
// following it.
struct Sweep {
  std::vector<int> stiffnesses;  // indices into kStiffnesses
  int notch = -1;                // index into kNotchParts, or −1
  int geometry = -1;             // index into kGeometryParts, or −1
  std::shared_ptr<const hinge::FeaHingeResult> part;  // with `geometry`: the shared hinge's FEA, whose part it varies
  bool absolute = false;
  std::vector<double> values;
  bool dimension() const { return notch >= 0 || geometry >= 0; }
  std::string label() const {
    if (notch >= 0) return std::string("notch ") + kNotchParts[notch];
    if (geometry >= 0) return std::string("geometry ") + kGeometryParts[geometry];
    std::string s;
    for (const int k : stiffnesses) s += (s.empty() ? "" : "+") + std::string(kStiffnesses[k].name);
    return s;
  }
  bool rotational() const { return !dimension() && kStiffnesses[stiffnesses.front()].rotational; }
};

// The FEA of the hexapod's shared hinge, when it is given by its geometry; null otherwise.
std::shared_ptr<const hinge::FeaHingeResult> sharedFea(const HexapodConfig& h) {
  for (const auto& [where, result] : h.fea_hinges)
    if (where == "hinge") return result;
  return nullptr;
}

// What one hinge variant gives at one load.
struct Metrics {
  bool ok = false;
  std::string status = "ok";
  Table3Worst worst;  // the six moves' figures (report units), when every move converged
  double safety = kNaN, safety_at_stop = kNaN, lateral_N_per_um = kNaN, sag_um = kNaN;
  FirstModes modes;
};

// The y range of a panel whose values need not start at zero: the data's own range, widened about
// its middle to at least `share` of the largest magnitude and `least` (in the axis's unit).
struct AxisSpan {
  double low = kNaN, high = kNaN;
  void add(double v) {
    if (!std::isfinite(v)) return;
    low = std::isnan(low) ? v : std::min(low, v);
    high = std::isnan(high) ? v : std::max(high, v);
  }
  std::string range(double share, double least) const {
    if (std::isnan(low)) return "set yrange [*:*]\n";
    const double span = std::max({high - low, share * std::max(std::abs(low), std::abs(high)), least});
    const double middle = 0.5 * (low + high);
    return "set yrange [" + formatNumber(middle - 0.55 * span, 9) + ":" + formatNumber(middle + 0.55 * span, 9) + "]\n";
  }
};

// The quantities of the requirements this study evaluates.
bool evaluated(Quantity q) {
  switch (q) {
    case Quantity::kTranslationError:
    case Quantity::kParasiticRotation:
    case Quantity::kRotationError:
    case Quantity::kParasiticTranslation:
    case Quantity::kLateralStiffness:
    case Quantity::kHingeSafetyFactor:
    case Quantity::kFirstMode:
    case Quantity::kFirstPlatformMode: return true;
    default: return false;
  }
}

// One requirement as the study checks it. The safety factor requirement is checked twice: at the
// stop (the design case: the stress model's stress at the stop angle, which a stiffness change
// without a geometry leaves as it is) and at the commanded moves.
struct Bounded {
  const Requirement* requirement;
  bool at_stop = false;
  std::string what() const {
    return requirement->what() + (requirement->quantity != Quantity::kHingeSafetyFactor ? ""
                                  : at_stop                                          ? " at the stop"
                                                                                     : " at the moves");
  }
  double bound() const { return requirement->reported(); }
  bool upper() const { return requirement->upper(); }
  /// The quantity at one grid point, in the requirement's report unit (NaN when not computed).
  double valueOf(const Metrics& m) const {
    if (!m.ok) return kNaN;
    switch (requirement->quantity) {
      case Quantity::kTranslationError:
      case Quantity::kParasiticRotation:
      case Quantity::kRotationError:
      case Quantity::kParasiticTranslation: return m.worst.of(requirement->quantity, requirement->axis);
      case Quantity::kLateralStiffness: return m.lateral_N_per_um;
      case Quantity::kHingeSafetyFactor: return at_stop ? m.safety_at_stop : m.safety;
      case Quantity::kFirstMode: return m.modes.frequency;
      case Quantity::kFirstPlatformMode: return m.modes.platform_frequency;
      default: return kNaN;
    }
  }
};

// The requirements the study checks at `load`, in the hexapod file's order.
std::vector<Bounded> checked(const Requirements& requirements, bool loaded) {
  std::vector<Bounded> out;
  for (const Requirement* r : requirements.applying(loadCaseOf(loaded))) {
    if (!evaluated(r->quantity)) continue;
    if (r->quantity == Quantity::kHingeSafetyFactor) out.push_back({r, true});
    out.push_back({r, false});
  }
  return out;
}

// The worst over its axes of one of the four Table 3 figures (NaN unless every move converged).
double worstOf(const Metrics& m, Quantity q) { return m.ok ? m.worst.of(q, -1) : kNaN; }

// Okabe–Ito colours (colour-blind safe).
constexpr const char* kBlue = "#0072B2";
constexpr const char* kOrange = "#E69F00";
constexpr const char* kGreen = "#009E73";
constexpr const char* kVermillion = "#D55E00";
constexpr const char* kPurple = "#CC79A7";

class HingeSweepJob : public ScenarioJob {
 public:
  HingeSweepJob(HexapodConfig config, StaticOptions solver, std::vector<Sweep> sweeps, std::vector<bool> loads,
                bool log_spacing, double translation, double rotation, double push)
      : config_(std::move(config)), solver_(solver), sweeps_(std::move(sweeps)), loads_(std::move(loads)),
        log_(log_spacing), translation_(translation), rotation_(rotation), push_(push) {}

  ResultSet run() const override {
    ResultSet result;
    ResultTable t;
    t.name = "hinge_sweep";
    t.title = "Table 3 errors, safety, lateral stiffness, sag and first modes against hinge stiffness";
    // Residuals of a tighter re-solve (--update-golden), the tolerances about ten times them: errors
    // up to 1.9e-9 um (the sag) and 2.4e-10 arcsec, the safety factor 4.8e-10, lateral stiffness
    // 7.4e-6 N/um at its largest (axial 10x, 1400 N/um: 5e-9 relative), the first mode 3.3e-7 Hz
    // and the first platform mode 1.8e-5 Hz (1.8e-7 relative).
    const double um = 2e-8, arcsec = 5e-9;
    t.columns = {{"sweep", 0},
                 {"factor", 6, 1e-12, 1e-12},
                 {"value_Nm_per_rad", 6, 1e-9, 1e-12},
                 {"value_N_per_m", 6, 1e-3, 1e-12},
                 {"value_mm", 6, 1e-12, 1e-12},
                 {"load", 0},
                 {"max_translation_error_um", 4, um},
                 {"max_parasitic_rotation_arcsec", 4, arcsec},
                 {"max_rotation_error_arcsec", 4, arcsec},
                 {"max_parasitic_translation_um", 4, um},
                 {"safety_factor_at_stop", 4, 1e-12, 1e-12},
                 {"min_safety_factor_at_moves", 4, 5e-9},
                 {"lateral_stiffness_N_per_um", 3, 0.0, 1e-7},
                 {"payload_sag_um", 4, um},
                 {"first_mode_Hz", 3, 5e-6},
                 {"first_mode", 0},
                 {"first_platform_mode_Hz", 3, 1e-6, 2e-6},
                 {"first_platform_mode", 0}};
    ResultTable crossings;
    crossings.name = "hinge_sweep_crossings";
    crossings.title = "Where each bound is crossed (bisection between the bracketing grid points)";
    crossings.columns = {{"sweep", 0},         {"load", 0},
                         {"quantity", 0},      {"requirement", 4},   {"source", 0},
                         {"at_factor", 6, 0.0, 1e-3},
                         {"at_Nm_per_rad", 6, 0.0, 1e-3},
                         {"at_N_per_m", 6, 0.0, 1e-3},
                         {"at_mm", 6, 0.0, 1e-3},
                         {"crossing", 0}};
    const std::size_t total = [&] {
      std::size_t n = 0;
      for (const Sweep& s : sweeps_) n += s.values.size();
      return n;
    }();
    std::size_t done = 0;
    for (std::size_t w = 0; w < sweeps_.size(); ++w) {
      const Sweep& sweep = sweeps_[w];
      // grid[l][k]: the metrics of value k at load l.
      std::vector<std::vector<Metrics>> grid(loads_.size());
      for (std::size_t k = 0; k < sweep.values.size(); ++k) {
        reportProgress(done++, total);
        const std::vector<Metrics> at = evaluate(sweep, sweep.values[k], result);
        for (std::size_t l = 0; l < loads_.size(); ++l) grid[l].push_back(at[l]);
      }
      for (std::size_t l = 0; l < loads_.size(); ++l)
        for (std::size_t k = 0; k < sweep.values.size(); ++k) addRow(t, sweep, sweep.values[k], loads_[l], grid[l][k]);
      for (std::size_t l = 0; l < loads_.size(); ++l) findCrossings(crossings, sweep, l, grid[l], result);
      result.plots.push_back(plot(sweep, w, grid, crossings));
    }
    t.notes = "A notch sweep sets one dimension of the twelve hinges' notch (value_mm; factor on the hexapod's), and the "
              "notch model gives their stiffness and their stress together; a geometry sweep sets one dimension of the "
              "part (hinge.geometry), and each point's FEA gives its 6x6 and its stress. Otherwise each row sets the named stiffness of "
              "all twelve hinges (a leg's own hinges too): an absolute value "
              "replaces each hinge's (bending and shear set both axes), a factor multiplies each hinge's own. The "
              "factor and value columns are given against the hexapod's shared hinge and the first stiffness named "
              "(where legs have hinges of their own, their factor on them is the one applied). The "
              "Table 3 moves (" + formatNumber(translation_ / kMm) + " mm, " + formatNumber(rotation_ / kDeg) +
              " deg) are commanded with the passive-spiral correction at zenith; errors and parasitics are the largest "
              "over the moves. min_safety_factor_at_moves is the smallest over the hinges and moves (eq. 2); "
              "safety_factor_at_stop the smallest over the hinges bent to their stop, the design case. Without a notch "
              "geometry the stress model is anchored to a stress at the stop angle (stress_at_limit_MPa), so a swept "
              "stiffness leaves the stress per degree, and the safety factor at the stop, as they are; a hinge given by "
              "its notch or its geometry changes both with it. The lateral stiffness "
              "is a " + formatNumber(push_) + " N push along x at " + config_.posePointName() + "; the payload sag is the home equilibrium "
              "with the payload minus without it; the first mode and first platform mode are those at the home "
              "command's equilibrium at that load (kind modes).";
    crossings.notes = "A crossing is searched wherever two neighbouring grid points lie on either side of a requirement, "
                      "and located by bisection on the swept value (in log space for log spacing) to 1e-4 of it (for a "
                      "geometry sweep, whose points are FEA solves, by linear interpolation between the two); a failed "
                      "solve at a grid point leaves its two intervals unsearched. One row per crossing of each requirement "
                      "this study evaluates (the move errors, lateral stiffness, hinge safety factor and first modes; a "
                      "requirement per axis on that axis's move, one for every axis on the worst of them), or one saying it "
                      "is outside over the whole range; a requirement met over the whole range has no row. The safety factor "
                      "requirement is checked at the stop (the design case) and at the moves. " +
                      requirementsSentence(config_.requirements, {Quantity::kTranslationError, Quantity::kParasiticRotation,
                                                                  Quantity::kRotationError, Quantity::kParasiticTranslation,
                                                                  Quantity::kLateralStiffness, Quantity::kHingeSafetyFactor,
                                                                  Quantity::kFirstMode, Quantity::kFirstPlatformMode});
    if (crossings.rows.empty())
      crossings.notes = std::string(config_.requirements.empty() ? "No requirement declared, so no crossing to find. "
                                                                 : "No requirement is crossed within the swept ranges. ") +
                        crossings.notes;
    result.tables.push_back(std::move(t));
    result.tables.push_back(std::move(crossings));
    // Only the crossings found count as crossings (not the rows of a bound outside over the whole
    // range or undetermined).
    int found = 0;
    std::string first;
    const ResultTable& found_crossings = result.table("hinge_sweep_crossings");
    for (std::size_t r = 0; r < found_crossings.rows.size(); ++r)
      if (std::isfinite(found_crossings.cell(r, "at_factor").number)) {
        if (found++ == 0) first = found_crossings.cell(r, "crossing").text;
        // A study's key figures are where its requirements are crossed, no pass or fail.
        result.figures.push_back(informativeFigure(
            found_crossings.cell(r, "sweep").text + " sweep, " + found_crossings.cell(r, "quantity").text,
            found_crossings.cell(r, "crossing").text));
      }
    result.summary = std::to_string(total) + " hinge variants, " +
                     (config_.requirements.empty() ? std::string(kNoRequirement)
                                                   : std::to_string(found) + " requirement crossings" + (first.empty() ? "" : ": " + first));
    return result;
  }

  Json inputs() const override {
    Json sweeps = Json::array();
    for (const Sweep& s : sweeps_)
      sweeps.push_back(s.notch >= 0      ? Json{{"notch", kNotchParts[s.notch]}, {"values_m", s.values}}
                       : s.geometry >= 0 ? Json{{"geometry", kGeometryParts[s.geometry]}, {"values_m", s.values}}
                                         : Json{{"stiffness", s.label()}, {"absolute", s.absolute}, {"values_SI_or_factor", s.values}});
    Json loads = Json::array();
    for (const bool l : loads_) loads.push_back(l ? "on" : "off");
    return {{"sweep", sweeps}, {"spacing", log_ ? "log" : "linear"}, {"payload", loads},
            {"translation_mm", translation_ / kMm}, {"rotation_deg", rotation_ / kDeg}, {"push_N", push_}};
  }

 private:
  // The hexapod with the swept stiffnesses at `value` (absolute SI, or a factor).
  HexapodConfig variant(const Sweep& sweep, double value) const {
    HexapodConfig c = config_;
    if (sweep.geometry >= 0) {
      // The part with one dimension changed, solved by FEA (once per value and process, and
      // cached): every hinge is the shared one, the base's as it holds it, the platform's turned.
      const std::shared_ptr<const hinge::FeaHingeResult>& shared = sweep.part;
      hinge::HingeGeometry g = shared->geometry;
      geometryPart(g, sweep.geometry) = value;
      std::shared_ptr<const hinge::FeaHingeResult> fea;
      try {
        fea = feaHinge(g, shared->material, config_.hinge.parameters().stop.limit(), shared->levels.back().level);
      } catch (const hinge::FeaFailed& e) {
        throw FeaHingeFailed("the hinge study's FEA at " + sweep.label() + " " + formatNumber(value / kMm) + " mm failed: " + e.what() +
                             (e.logTail().empty() ? "" : "\n" + e.logTail()));
      } catch (const std::exception& e) {
        throw FeaHingeFailed("the hinge study's FEA at " + sweep.label() + " " + formatNumber(value / kMm) + " mm failed: " + e.what());
      }
      c.hinge = withFea(config_.hinge, *fea, false);
      c.hinge_platform_side = withFea(config_.sharedPlatformHinge(), *fea, true);
      return c;
    }
    if (sweep.notch >= 0) {
      // The notch with one dimension changed: its stiffness and its stress at a bend, together
      // (the reader checked that every hinge is the shared notch).
      hinge::CircularNotch n = *config_.hinge_notch;
      notchPart(n, sweep.notch) = value;
      c.hinge_notch = n;
      const auto with_notch = [&](const hinge::HingeModel& h, bool platform_side) {
        hinge::HingeModelParameters p = h.parameters();
        p.stiffness = hinge::asHeldAt(hinge::notchHingeStiffnessMatrix({n, n, p.material}, config_.hinge_notch_distance), platform_side);
        p.stress = hinge::StressModel(hinge::notchStressParameters(n, p.material, p.stop.limit()));
        return hinge::HingeModel(p);
      };
      c.hinge = with_notch(config_.hinge, false);
      if (config_.hinge_platform_side) c.hinge_platform_side = with_notch(*config_.hinge_platform_side, true);
      return c;
    }
    c.changeEveryHinge([&](const hinge::HingeModel& h) {
      hinge::HingeModelParameters p = h.parameters();
      hinge::Vector6d scale = hinge::Vector6d::Ones();
      for (const int s : sweep.stiffnesses)
        for (const int index : kStiffnesses[s].coordinates)
          if (index >= 0) scale[index] = sweep.absolute ? value / p.stiffness(index, index) : value;
      p.stiffness = p.stiffness.scaledPerCoordinate(scale);
      return hinge::HingeModel(p);
    });
    return c;
  }

  // The metrics of one value at every load of the study; with `only`, at that index of loads_
  // alone and without the payload sag (for the bisection of a bound the sag does not enter).
  std::vector<Metrics> evaluate(const Sweep& sweep, double value, ResultSet& result, int only = -1) const {
    const HexapodConfig c = variant(sweep, value);
    std::vector<Metrics> out;
    if (only >= 0) {
      ModelOptions options;
      options.payload = loads_[std::size_t(only)];
      const CompliantModel model(c, options);
      ModelWorkspace workspace(model, solver_);
      out.assign(loads_.size(), Metrics{});
      out[std::size_t(only)] = moves(workspace);
      tally(result, workspace);
      return out;
    }
    double home_z[2] = {kNaN, kNaN};  // the home equilibrium's z error, without and with the payload
    std::string home_status[2];
    for (const bool loaded : {false, true}) {
      const bool wanted = std::find(loads_.begin(), loads_.end(), loaded) != loads_.end();
      ModelOptions options;
      options.payload = loaded;
      const CompliantModel model(c, options);
      ModelWorkspace workspace(model, solver_);
      if (wanted) {
        Metrics m = moves(workspace);
        out.push_back(m);
      }
      const MoveResult home = solveMove(workspace, -1, 0.0, true);
      if (home.converged) home_z[loaded ? 1 : 0] = home.error[2];
      else home_status[loaded ? 1 : 0] = home.status;
      tally(result, workspace);
    }
    // In the order of loads_: off before on when both, as the loop above.
    const double sag = std::abs(home_z[1] - home_z[0]) / units::kUm;
    for (Metrics& m : out) {
      m.sag_um = sag;
      if (m.ok && !std::isfinite(sag)) {
        m.ok = false;
        m.status = "the home equilibrium for the payload sag did not converge: " + home_status[0] + home_status[1];
      }
    }
    return out;
  }

  Metrics moves(ModelWorkspace& workspace) const {
    Metrics m;
    Table3Worst worst;
    for (int axis = 0; axis < 6; ++axis) {
      const MoveResult r = solveMove(workspace, axis, axis < 3 ? translation_ : rotation_, true);
      if (!r.converged) {
        m.status = r.status;
        continue;
      }
      worst.add(axis, r);
    }
    m.safety_at_stop = safetyFactorAtStop(workspace.model().config());
    m.lateral_N_per_um = pushStiffness(workspace, 0, push_);
    m.modes = firstModesAtHome(workspace);
    if (m.status == "ok" && !std::isfinite(m.lateral_N_per_um)) m.status = "the lateral push did not converge";
    if (m.status == "ok" && !std::isfinite(m.modes.frequency)) m.status = "the home equilibrium for the modes did not converge";
    m.ok = m.status == "ok";
    // The largest errors over the six moves exist only when every move converged.
    if (m.ok) {
      m.worst = worst;
      m.safety = worst.min_safety_factor;
    } else {
      m.lateral_N_per_um = kNaN;
    }
    return m;
  }

  // The swept value as the table writes it: factor, N·m/rad, N/m (the absolute one that applies).
  std::array<double, 4> valueCells(const Sweep& sweep, double value) const {
    if (sweep.geometry >= 0) {
      hinge::HingeGeometry g = sweep.part->geometry;
      return {value / geometryPart(g, sweep.geometry), kNaN, kNaN, value / kMm};
    }
    if (sweep.notch >= 0) {
      hinge::CircularNotch n = *config_.hinge_notch;
      return {value / notchPart(n, sweep.notch), kNaN, kNaN, value / kMm};
    }
    const auto& shared = config_.hinge.parameters().stiffness;
    const int index = kStiffnesses[sweep.stiffnesses.front()].coordinates[0];
    const double factor = sweep.absolute ? value / shared(index, index) : value;
    const double si = sweep.absolute ? value : value * shared(index, index);
    // An absolute sweep has one unit; factors on several stiffnesses have none in common.
    const bool one = sweep.absolute || sweep.stiffnesses.size() == 1;
    return {factor, one && sweep.rotational() ? si : kNaN, one && !sweep.rotational() ? si : kNaN, kNaN};
  }

  void addRow(ResultTable& t, const Sweep& sweep, double value, bool loaded, const Metrics& m) const {
    const std::array<double, 4> v = valueCells(sweep, value);
    t.addRow({Cell::of(sweep.label()), Cell::of(v[0]), Cell::of(v[1]), Cell::of(v[2]), Cell::of(v[3]),
              Cell::of(loaded ? config_.payloadLabel() : std::string("platform alone")), Cell::of(worstOf(m, Quantity::kTranslationError)),
              Cell::of(worstOf(m, Quantity::kParasiticRotation)), Cell::of(worstOf(m, Quantity::kRotationError)),
              Cell::of(worstOf(m, Quantity::kParasiticTranslation)), Cell::of(m.safety_at_stop), Cell::of(m.safety),
              Cell::of(m.lateral_N_per_um), Cell::of(m.ok ? m.sag_um : kNaN), Cell::of(m.modes.frequency),
              Cell::of(m.modes.name.empty() ? std::string("-") : m.modes.name), Cell::of(m.modes.platform_frequency),
              Cell::of(m.modes.platform_name.empty() ? std::string("-") : m.modes.platform_name)},
             m.status);
  }

  // Bisection on [a, b] (a's side of the bound is below iff `below_a`), in log space for log
  // spacing, to 1e-4 of the value; NaN when a solve inside fails.
  double bisect(const Sweep& sweep, std::size_t load, const Bounded& b, double a, double c, bool below_a, ResultSet& result) const {
    for (int iteration = 0; iteration < 60 && std::abs(c - a) > 1e-4 * std::abs(c); ++iteration) {
      const double mid = log_ ? std::sqrt(a * c) : 0.5 * (a + c);
      const Metrics m = evaluate(sweep, mid, result, int(load))[load];
      if (!m.ok) return kNaN;
      ((b.valueOf(m) < b.bound()) == below_a ? a : c) = mid;
    }
    return log_ ? std::sqrt(a * c) : 0.5 * (a + c);
  }

  // One row per requirement the study checks at this load: where the quantity crosses it, that
  // it stays outside it over the whole range, or (no row) that it stays within.
  void findCrossings(ResultTable& crossings, const Sweep& sweep, std::size_t load, const std::vector<Metrics>& grid,
                     ResultSet& result) const {
    const bool loaded = loads_[load];
    const std::string load_name = loaded ? config_.payloadLabel() : std::string("platform alone");
    for (const Bounded& b : checked(config_.requirements, loaded)) {
      const double bound = b.bound();
      const std::string what = b.what();
      const std::string unit = b.requirement->info().unit[0] != '\0' ? std::string(" ") + b.requirement->info().unit : "";
      const auto start = [&]() {
        return std::vector<Cell>{Cell::of(sweep.label()), Cell::of(load_name), Cell::of(what), Cell::of(bound),
                                 Cell::of(b.requirement->source.empty() ? std::string("-") : b.requirement->source)};
      };
      // A bound outside which the quantity stays over the whole range: no stiffness in it helps.
      bool outside = true;
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const Metrics& m : grid) {
        const double v = b.valueOf(m);
        outside = outside && m.ok && !b.requirement->met(v * b.requirement->info().to_si);
        lo = std::min(lo, v), hi = std::max(hi, v);
      }
      const int failed = int(std::count_if(grid.begin(), grid.end(), [](const Metrics& m) { return !m.ok; }));
      if (failed > 0 && !outside) {
        // A crossing may hide next to a point that failed: the table says what was not searched.
        std::vector<Cell> cells = start();
        for (const double nan : {kNaN, kNaN, kNaN, kNaN}) cells.push_back(Cell::of(nan));
        cells.push_back(Cell::of(std::to_string(failed) + " of " + std::to_string(grid.size()) +
                                 " grid points did not converge; the intervals beside them were not searched"));
        crossings.addRow(std::move(cells), "not converged: " + std::to_string(failed) + " grid points");
      }
      if (outside) {
        std::vector<Cell> cells = start();
        for (const double nan : {kNaN, kNaN, kNaN, kNaN}) cells.push_back(Cell::of(nan));
        cells.push_back(Cell::of(what + " is outside its requirement (" + b.requirement->bound() + ") over the whole range (" +
                                 formatNumber(lo, 4) + " to " + formatNumber(hi, 4) + unit + ")"));
        crossings.addRow(std::move(cells));
        continue;
      }
      for (std::size_t k = 0; k + 1 < grid.size(); ++k) {
        if (!grid[k].ok || !grid[k + 1].ok) continue;
        const bool below0 = b.valueOf(grid[k]) < bound, below1 = b.valueOf(grid[k + 1]) < bound;
        if (below0 == below1) continue;
        // A geometry sweep's points are FEA solves: the crossing is interpolated linearly between
        // the two that bracket it (a bisection would solve a part per step, and locate the
        // crossing finer than the FEA's own scatter of about 0.1 %).
        const double at = sweep.geometry >= 0
                              ? sweep.values[k] + (bound - b.valueOf(grid[k])) / (b.valueOf(grid[k + 1]) - b.valueOf(grid[k])) *
                                                      (sweep.values[k + 1] - sweep.values[k])
                              : bisect(sweep, load, b, sweep.values[k], sweep.values[k + 1], below0, result);
        const std::array<double, 4> v = valueCells(sweep, at);
        // "passes" when the quantity leaves the side the requirement allows as the stiffness
        // rises, "comes within" when it reaches it.
        const bool leaves = b.upper() ? below0 : !below0;
        const std::string where =
            sweep.dimension() ? sweep.label() + " " + formatNumber(at / kMm, 4) + " mm"
            : sweep.absolute ? sweep.label() + " stiffness " + formatNumber(at, 3) + (sweep.rotational() ? " N·m/rad" : " N/m")
                             : sweep.label() + " stiffness " + formatNumber(v[0], 3) + " times the hexapod's";
        std::string text = std::isfinite(at) ? what + (leaves ? " passes " : " comes within ") + formatNumber(bound, 4) + unit +
                                                   " at " + where + " (" + load_name +
                                                   (leaves ? "; within it below" : "; within it above") + ")"
                                             : "a solve failed inside the bracket";
        std::vector<Cell> cells = start();
        for (const double x : v) cells.push_back(Cell::of(x));
        cells.push_back(Cell::of(text));
        crossings.addRow(std::move(cells), std::isfinite(at) ? "ok" : "not converged: a solve inside the bracket failed");
      }
    }
  }

  // Four panels against the swept value: errors in um, errors in arcsec, lateral stiffness
  // (N/um) with the payload sag (um) on its own axis, the smallest safety factor at the moves and
  // at the stop; each requirement a dashed line, each crossing a point on it.
  Plot plot(const Sweep& sweep, std::size_t index, const std::vector<std::vector<Metrics>>& grid,
            const ResultTable& crossings) const {
    Plot p;
    p.name = sweeps_.size() == 1 ? "hinge_sweep" : "hinge_sweep_" + std::to_string(index + 1);
    p.title = "Hinge study: " + sweep.label() + (sweep.dimension() ? "" : " stiffness") +
              " against Table 3, safety, lateral stiffness, the first modes and sag";
    std::string data;
    AxisSpan sag, modes;
    for (std::size_t l = 0; l < loads_.size(); ++l) {
      for (std::size_t k = 0; k < sweep.values.size(); ++k) {
        const Metrics& m = grid[l][k];
        const double x = sweep.dimension() ? sweep.values[k] / kMm : sweep.values[k];  // as the x axis says
        char line[400];
        std::snprintf(line, sizeof line, "%.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", x,
                      worstOf(m, Quantity::kTranslationError), worstOf(m, Quantity::kParasiticTranslation),
                      worstOf(m, Quantity::kRotationError), worstOf(m, Quantity::kParasiticRotation), m.lateral_N_per_um,
                      m.sag_um, m.safety, m.safety_at_stop, m.modes.frequency, m.modes.platform_frequency);
        data += line;
        sag.add(m.sag_um);
        modes.add(m.modes.frequency);
        modes.add(m.modes.platform_frequency);
      }
      data += "\n\n";
    }
    // The panel a requirement's line and crossings go to: 0 um, 1 arcsec, 2 lateral stiffness, 3
    // safety, 4 the modes; −1 none.
    const auto panelOf = [](Quantity q) {
      switch (q) {
        case Quantity::kTranslationError:
        case Quantity::kParasiticTranslation: return 0;
        case Quantity::kRotationError:
        case Quantity::kParasiticRotation: return 1;
        case Quantity::kLateralStiffness: return 2;
        case Quantity::kHingeSafetyFactor: return 3;
        case Quantity::kFirstMode:
        case Quantity::kFirstPlatformMode: return 4;
        default: return -1;
      }
    };
    // Crossings: one block per panel (x, requirement).
    std::string marks[5];
    const std::string label = sweep.label();
    for (std::size_t r = 0; r < crossings.rows.size(); ++r) {
      if (crossings.cell(r, "sweep").text != label || crossings.status[r] != "ok") continue;
      const double x =
          crossings.cell(r, sweep.dimension() ? "at_mm" : !sweep.absolute ? "at_factor" : sweep.rotational() ? "at_Nm_per_rad" : "at_N_per_m").number;
      for (const bool loaded : loads_)
        for (const Bounded& b : checked(config_.requirements, loaded))
          if (crossings.cell(r, "quantity").text == b.what() && panelOf(b.requirement->quantity) >= 0)
            marks[panelOf(b.requirement->quantity)] +=
                formatNumber(x, 9) + " " + formatNumber(crossings.cell(r, "requirement").number, 9) + "\n";
    }
    for (const std::string& m : marks) data += (m.empty() ? "nan nan\n" : m) + "\n\n";
    const std::size_t marks_at = loads_.size();
    const std::string xlabel =
        sweep.dimension() ? sweep.label() + " of every hinge (mm)"
        : sweep.absolute ? sweep.label() + " stiffness of every hinge (" + (sweep.rotational() ? "N m/rad" : "N/m") + ")"
                         : sweep.label() + " stiffness, factor on each hinge value";
    const double x_scale = sweep.dimension() ? 1.0 / kMm : 1.0;
    p.width = 1500;
    p.height = 1650;
    std::string s = "set multiplot layout 3,2 title TITLE font ',14'\nset grid\n"
                    "set key outside below left Left reverse maxrows 4 font ',9' samplen 2\n"
                    "set xrange [" + formatNumber(sweep.values.front() * x_scale, 9) + ":" + formatNumber(sweep.values.back() * x_scale, 9) + "]\n"
                    "set yrange [0:*]\n";  // from zero, so that every requirement line shows
    if (log_) s += "set logscale x\n";
    s += "set xlabel " + gnuplotString(xlabel) + "\n";
    const auto dash = [](const char* colour) { return std::string(" lc rgb '") + colour + "' dt 2 lw 1.5"; };
    const auto solid = [](const char* colour) { return std::string(" lc rgb '") + colour + "' lw 2 pt 7 ps 0.6"; };
    const auto loadName = [&](std::size_t l) { return loads_[l] ? std::string("with payload") : std::string("platform alone"); };
    const auto block = [](std::size_t i) { return "'DATA' index " + std::to_string(i); };
    // The dashed lines of a panel's requirements at every load, each in its curve's colour; their
    // key names the requirement.
    const auto requirementLines = [&](int panel, const std::function<const char*(const Bounded&, std::size_t)>& colour) {
      std::string lines;
      std::vector<const Requirement*> drawn;  // one for both loads, or checked twice, is drawn once
      for (std::size_t l = 0; l < loads_.size(); ++l)
        for (const Bounded& b : checked(config_.requirements, loads_[l])) {
          if (panelOf(b.requirement->quantity) != panel ||
              std::find(drawn.begin(), drawn.end(), b.requirement) != drawn.end())
            continue;
          drawn.push_back(b.requirement);
          const std::string unit = b.requirement->info().unit;
          lines += ", " + formatNumber(b.bound()) + dash(colour(b, l)) + " title " +
                   gnuplotString("required: " + b.requirement->what() + " " + formatNumber(b.bound()) + (unit.empty() ? "" : " " + unit) +
                                 (b.requirement->load ? std::string(", ") + loadName(l) : std::string()));
        }
      return lines;
    };
    const auto crossingMarks = [&](int panel) {
      return ", " + block(marks_at + std::size_t(panel)) + " using 1:2 with points pt 6 ps 1.5 lc rgb 'black' title 'crossing'";
    };
    // Panels 1 and 2: a unit's error along the commanded axes and the parasitic of that unit,
    // each load's pair of lines with its requirements, and the crossings of both.
    const auto errorPanel = [&](int panel, const std::string& title, const char* unit, int error_column,
                                const char* error_name, Quantity error_quantity, const char* parasitic_name) {
      std::string text = "set title '" + title + "'\nset ylabel '" + unit + "'\nplot ";
      for (std::size_t l = 0; l < loads_.size(); ++l) {
        const char* c1 = l == 0 ? kBlue : kVermillion;
        const char* c2 = l == 0 ? kOrange : kPurple;
        text += std::string(l ? ", " : "") + block(l) + " using 1:" + std::to_string(error_column) + " with linespoints" +
                solid(c1) + " title '" + error_name + ", " + loadName(l) + "', " + block(l) + " using 1:" +
                std::to_string(error_column + 1) + " with linespoints" + solid(c2) + " title '" + parasitic_name + ", " +
                loadName(l) + "'";
      }
      text += requirementLines(panel, [&](const Bounded& b, std::size_t l) {
        const bool error = b.requirement->quantity == error_quantity;
        return l == 0 ? (error ? kBlue : kOrange) : (error ? kVermillion : kPurple);
      });
      return text + crossingMarks(panel) + "\n";
    };
    s += errorPanel(0, "Table 3: largest translation error and parasitic translation", "um", 2, "translation error",
                    Quantity::kTranslationError, "parasitic translation");
    s += errorPanel(1, "Table 3: largest rotation error and parasitic rotation", "arcsec", 4, "rotation error",
                    Quantity::kRotationError, "parasitic rotation");
    const auto byLoad = [&](const Bounded&, std::size_t l) { return l == 0 ? kBlue : kVermillion; };
    // Panel 3: lateral stiffness.
    s += "set title 'lateral stiffness at the pivot'\nset ylabel 'lateral stiffness (N/um)'\nplot ";
    for (std::size_t l = 0; l < loads_.size(); ++l)
      s += std::string(l ? ", " : "") + block(l) + " using 1:6 with linespoints" + solid(l == 0 ? kBlue : kVermillion) +
           " title 'lateral stiffness, " + loadName(l) + "'";
    s += requirementLines(2, byLoad) + crossingMarks(2) + "\n";
    // Panel 4: safety factor at the moves, and at the stop.
    s += "set title 'smallest hinge safety factor (eq. 2): at the moves, and at the stop'\nset ylabel 'safety factor'\nplot ";
    for (std::size_t l = 0; l < loads_.size(); ++l)
      s += std::string(l ? ", " : "") + block(l) + " using 1:8 with linespoints" + solid(l == 0 ? kBlue : kVermillion) +
           " title 'at the moves, " + loadName(l) + "'";
    s += ", " + block(0) + " using 1:9 with linespoints" + solid(kGreen) + " title 'at the stop'";
    // One line for the safety requirement (checked twice, at the stop and at the moves).
    std::string safety_lines = requirementLines(3, byLoad);
    s += safety_lines + crossingMarks(3) + "\n";
    // Panel 5: the first mode and the first platform mode at home, per load. Its axis, and the
    // sag's, span at least 5 % of their values, so that a change the eye cannot use (a few
    // thousandths of a hertz, a hundredth of a micrometre) is not drawn across the whole panel.
    for (const bool loaded : loads_)  // the requirements' lines stay inside the range
      for (const Bounded& b : checked(config_.requirements, loaded))
        if (panelOf(b.requirement->quantity) == 4) modes.add(b.bound());
    s += "set title 'first mode and first platform mode at home'\nset ylabel 'frequency (Hz)'\n" + modes.range(0.05, 0.0) + "plot ";
    for (std::size_t l = 0; l < loads_.size(); ++l)
      s += std::string(l ? ", " : "") + block(l) + " using 1:10 with linespoints" + solid(l == 0 ? kBlue : kVermillion) +
           " title 'first mode, " + loadName(l) + "', " + block(l) + " using 1:11 with linespoints" +
           solid(l == 0 ? kOrange : kPurple) + " title 'first platform mode, " + loadName(l) + "'";
    s += requirementLines(4, [&](const Bounded& b, std::size_t l) {
      const bool first = b.requirement->quantity == Quantity::kFirstMode;
      return l == 0 ? (first ? kBlue : kOrange) : (first ? kVermillion : kPurple);
    });
    s += crossingMarks(4) + "\n";
    // Panel 6: the payload's sag at home.
    s += "set title 'payload sag at home (the loaded home minus the unloaded)'\nset ylabel 'payload sag (um)'\n" +
         sag.range(0.05, 0.1) + "plot " + block(0) + " using 1:7 with linespoints" + solid(kGreen) + " title 'payload sag'\n";
    s += "unset multiplot\n";
    p.data = data;
    p.script = s;
    return p;
  }

  HexapodConfig config_;
  StaticOptions solver_;
  std::vector<Sweep> sweeps_;
  std::vector<bool> loads_;
  bool log_;
  double translation_, rotation_;
  double push_;  // N, the lateral push along x
};

}  // namespace

ScenarioKind hingeSweepKind() {
  return {"hinge_sweep",
          "the hinge study: named hinge stiffnesses, the notch's dimensions or the part's (by FEA) swept (absolute or factors, linear or log, "
          "payload on/off/both) against Table 3 errors, safety, lateral stiffness, sag and first modes, with each "
          "requirement's crossing",
          [](KindInput& in) -> std::unique_ptr<ScenarioJob> {
            YamlMap& parameters = in.parameters;
            const int points = parameters.integer("points", Range::closed(2, 200));
            const std::string spacing = parameters.choice("spacing", {"linear", "log"});
            const std::string payload = parameters.choice("payload", {"on", "off", "both"});
            const double translation = parameters.quantity("translation_mm", kMoveRange_mm);
            const double rotation = parameters.quantity("rotation_deg", kTiltRange_deg);
            // The lateral stiffness is linear for a small push; the paper's test pushed 1000 N.
            const double push = parameters.optionalQuantity("push_N", kPushRange_N).value_or(1000.0);
            std::vector<Sweep> sweeps;
            for (YamlMap& entry : parameters.mapList("sweep")) {
              Sweep sweep;
              // A dimension of the part, by FEA at each value.
              if (entry.has("geometry")) {
                const std::string part_name = entry.choice("geometry", {std::begin(kGeometryParts), std::end(kGeometryParts)});
                for (int k = 0; k < int(std::size(kGeometryParts)); ++k)
                  if (part_name == kGeometryParts[k]) sweep.geometry = k;
                const HexapodConfig& h = in.context.hexapod;
                bool own_hinges = false;
                for (const LegOverrides& leg : h.legs) own_hinges = own_hinges || leg.base_hinge || leg.platform_hinge;
                const std::shared_ptr<const hinge::FeaHingeResult> shared = sharedFea(h);
                sweep.part = shared;
                if (!shared || own_hinges)
                  in.problem(entry, "geometry", part_name,
                             "sweeps the geometry of a hexapod whose twelve hinges are the shared hinge given by its geometry "
                             "(hinge.geometry); this hexapod's " +
                                 std::string(!shared ? "hinge is not given by its geometry" : "legs have hinges of their own"));
                const Range range = Range::physical(0.001, 1e3, "a hinge dimension between 1 um and 1 m");
                const double from = entry.quantity("from_mm", range), to = entry.quantity("to_mm", range);
                for (const char* other : {"stiffness", "notch"})
                  if (entry.has(other)) {
                    entry.claim(other);
                    in.problem(entry, other, "", "an entry sweeps one of a stiffness, a notch dimension or a geometry dimension");
                  }
                entry.finish();
                if (std::isfinite(from) && std::isfinite(to) && !(to > from)) {
                  in.problem(entry, "to_mm", formatNumber(to / kMm), "the range must rise: to above from (" + formatNumber(from / kMm) + ")");
                } else if (std::isfinite(from) && std::isfinite(to)) {
                  for (int k = 0; k < points; ++k) {
                    const double s = double(k) / (points - 1);
                    sweep.values.push_back(spacing == "log" ? from * std::pow(to / from, s) : from + (to - from) * s);
                  }
                  // Every value must make a part that can be meshed, in a size the FEA takes: said
                  // here, before any FEA. Each limit is monotone in one dimension, so the ends
                  // stand for the range in the geometry's checks; the node count is estimated at
                  // every value.
                  if (shared && sweep.geometry >= 0) {
                    const hinge::HingeGeometry part = shared->geometry;
                    hinge::HingeGeometry as_given = part;
                    const bool used = geometryPart(as_given, sweep.geometry) > 0.0;
                    if (!used)
                      in.problem(entry, "geometry", part_name,
                                 std::string("the ") + part.kindName() + " has no such dimension: sweeping it changes nothing");
                    for (const double v : {sweep.values.front(), sweep.values.back()}) {
                      hinge::HingeGeometry g = part;
                      geometryPart(g, sweep.geometry) = v;
                      for (const std::string& problem : hinge::geometryProblems(g))
                        in.problem(entry, v == sweep.values.front() ? "from_mm" : "to_mm", formatNumber(v / kMm), "the hinge it makes: " + problem);
                    }
                    const double limit = hinge::FeaSettings{}.max_nodes;
                    for (const double v : sweep.values) {
                      hinge::HingeGeometry g = part;
                      geometryPart(g, sweep.geometry) = v;
                      if (!used || !hinge::geometryProblems(g).empty()) break;
                      const double nodes = hinge::estimatedNodes(g, hinge::MeshLevel{shared->levels.back().level, 0.0});
                      if (nodes > limit) {
                        in.problem(entry, v > sweep.values.front() ? "to_mm" : "from_mm", formatNumber(v / kMm),
                                   "at " + formatNumber(v / kMm) + " mm the part would need about " + formatNumber(nodes, 3) +
                                       " nodes at FEA level " + std::to_string(shared->levels.back().level) + ", over the limit of " +
                                       formatNumber(limit, 3));
                        break;
                      }
                    }
                  }
                }
                sweeps.push_back(std::move(sweep));
                continue;
              }
              // A dimension of the notch: stiffness and stress follow the geometry together.
              if (entry.has("notch")) {
                const std::string part = entry.choice("notch", {"radius", "min_thickness", "width"});
                for (int k = 0; k < 3; ++k)
                  if (part == kNotchParts[k]) sweep.notch = k;
                const HexapodConfig& h = in.context.hexapod;
                bool own_hinges = false;
                for (const LegOverrides& leg : h.legs) own_hinges = own_hinges || leg.base_hinge || leg.platform_hinge;
                if (!h.hinge_notch || own_hinges)
                  in.problem(entry, "notch", part,
                             "sweeps the notch of a hexapod whose twelve hinges are the shared hinge given by its notch "
                             "(hinge.notch: {radius_mm, min_thickness_mm, width_mm}); this hexapod's " +
                                 std::string(!h.hinge_notch ? "hinge gives its stiffness values instead" : "legs have hinges of their own"));
                const Range range = Range::physical(0.001, 1e3, "a notch dimension between 1 um and 1 m");
                const double from = entry.quantity("from_mm", range), to = entry.quantity("to_mm", range);
                if (entry.has("stiffness")) {
                  entry.claim("stiffness");
                  in.problem(entry, "stiffness", "", "an entry sweeps a stiffness or a notch dimension, not both");
                }
                entry.finish();
                if (std::isfinite(from) && std::isfinite(to) && !(to > from))
                  in.problem(entry, "to_mm", formatNumber(to / kMm), "the range must rise: to above from (" + formatNumber(from / kMm) + ")");
                else if (std::isfinite(from) && std::isfinite(to))
                  for (int k = 0; k < points; ++k) {
                    const double s = double(k) / (points - 1);
                    sweep.values.push_back(spacing == "log" ? from * std::pow(to / from, s) : from + (to - from) * s);
                  }
                // Notches a distance apart must not cross at the largest radius swept.
                if (part == "radius" && h.hinge_notch_distance > 0.0 && std::isfinite(to) && 2.0 * to > h.hinge_notch_distance)
                  in.problem(entry, "to_mm", formatNumber(to / kMm),
                             "at this radius the hinge's notches, " + formatNumber(h.hinge_notch_distance / kMm) +
                                 " mm apart (hinge.notch.notch_distance_mm), cross: at most half that");
                sweeps.push_back(std::move(sweep));
                continue;
              }
              std::vector<std::string> names;
              std::vector<std::string> options;
              for (const StiffnessKind& k : kStiffnesses) options.push_back(k.name);
              // One name, or a list of names.
              if (entry.isScalar("stiffness")) {
                names.push_back(entry.choice("stiffness", options));
              } else {
                names = entry.choiceList("stiffness", options);
              }
              for (const std::string& n : names)
                for (int k = 0; k < int(std::size(kStiffnesses)); ++k)
                  if (n == kStiffnesses[k].name && std::find(sweep.stiffnesses.begin(), sweep.stiffnesses.end(), k) == sweep.stiffnesses.end())
                    sweep.stiffnesses.push_back(k);
              // The range: factors, or absolute in the stiffness's unit (one stiffness, or several of one unit).
              const bool factors = entry.has("from_factor") || entry.has("to_factor");
              double from = kNaN, to = kNaN;
              std::string to_key = "to_factor";
              if (factors) {
                const Range factor = Range::physical(1e-3, 1e3, "a factor between 1/1000 and 1000 on each hinge's value");
                from = entry.quantity("from_factor", factor);
                to = entry.quantity("to_factor", factor);
              } else if (!sweep.stiffnesses.empty()) {
                const bool rotational = kStiffnesses[sweep.stiffnesses.front()].rotational;
                for (const int k : sweep.stiffnesses)
                  if (kStiffnesses[k].rotational != rotational)
                    in.problem(entry, "stiffness", "[...]",
                               "stiffnesses of different units (N*m/rad and N/m) can be swept together only as factors "
                               "(from_factor, to_factor)");
                const std::string unit = rotational ? "_Nm_per_rad" : "_N_per_m";
                to_key = "to" + unit;
                // The hexapod file's own ranges of these stiffnesses (sim/config/hexapod_reader.cc).
                const Range range = rotational ? kRotationalStiffnessRange_Nm_per_rad
                                               : kHingeStiffnessRange_N_per_m;
                from = entry.quantity("from" + unit, range);
                to = entry.quantity("to" + unit, range);
                sweep.absolute = true;
              }
              entry.finish();
              if (std::isfinite(from) && std::isfinite(to) && !(to > from))
                in.problem(entry, to_key, formatNumber(to), "the range must rise: to above from (" + formatNumber(from) + ")");
              else if (std::isfinite(from) && std::isfinite(to))
                for (int k = 0; k < points; ++k) {
                  const double s = double(k) / (points - 1);
                  sweep.values.push_back(spacing == "log" ? from * std::pow(to / from, s) : from + (to - from) * s);
                }
              sweeps.push_back(std::move(sweep));
            }
            if (!in.clean()) return nullptr;
            std::vector<bool> loads = payload == "both" ? std::vector<bool>{false, true} : std::vector<bool>{payload == "on"};
            return std::make_unique<HingeSweepJob>(in.context.hexapod, in.context.solver, sweeps, loads, spacing == "log",
                                                   translation, rotation, push);
          }};
}

}  // namespace hexbench::sim
