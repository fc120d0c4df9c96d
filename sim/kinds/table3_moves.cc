#include "sim/kinds/table3_moves.h"

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "common/text.h"
#include "common/units.h"
#include "sim/kinds/pose_input.h"
#include "sim/model/modal.h"

namespace hexbench::sim {

namespace {
// The requirement on `q` that is tightest over the commanded axes of [first, first + 3).
const Requirement* tightest(const Requirements& requirements, LoadCase load, Quantity q, int first,
                            const kinematics::Vector6d& commanded) {
  const Requirement* best = nullptr;
  for (int k = first; k < first + 3; ++k) {
    if (commanded[k] == 0.0) continue;
    const Requirement* r = requirements.find(q, load, k);
    if (r != nullptr && (best == nullptr || r->value < best->value)) best = r;
  }
  return best;
}
bool commandsAny(const kinematics::Vector6d& commanded, int first) {
  return commanded.segment<3>(first).cwiseAbs().maxCoeff() > 0.0;
}
}  // namespace

AxisBounds moveBounds(const Requirements& requirements, LoadCase load, const kinematics::Vector6d& commanded) {
  const auto value = [](const Requirement* r) { return r != nullptr ? r->reported() : std::numeric_limits<double>::quiet_NaN(); };
  const Requirement* um = commandsAny(commanded, 0)
                              ? tightest(requirements, load, Quantity::kTranslationError, 0, commanded)
                              : tightest(requirements, load, Quantity::kParasiticTranslation, 3, commanded);
  const Requirement* arcsec = commandsAny(commanded, 3)
                                  ? tightest(requirements, load, Quantity::kRotationError, 3, commanded)
                                  : tightest(requirements, load, Quantity::kParasiticRotation, 0, commanded);
  return {value(um), value(arcsec)};
}

bool MoveVerdict::met() const {
  return std::all_of(checks.begin(), checks.end(), [](const RequirementCheck& c) { return c.met; });
}

std::string MoveVerdict::text() const { return !declared() ? kNoRequirement : met() ? "yes" : "no"; }

std::string MoveVerdict::failures() const {
  std::string s;
  for (const RequirementCheck& c : checks) {
    if (c.met) continue;
    const std::string unit = c.requirement->info().unit[0] != '\0' ? std::string(" ") + c.requirement->info().unit : "";
    s += (s.empty() ? "" : "; ") + c.requirement->what() + " " + formatNumber(c.measured, 4) + unit +
         (c.requirement->upper() ? " > " : " < ") + formatNumber(c.requirement->reported(), 4) + unit;
  }
  return s;
}

MoveVerdict checkMove(const Requirements& requirements, LoadCase load, const kinematics::Vector6d& commanded,
                      const kinematics::Vector6d& error, double safety_factor) {
  MoveVerdict v;
  const auto check = [&](const Requirement* r, double measured_si, int axis) {
    if (r == nullptr) return;
    v.checks.push_back({r, measured_si / r->info().to_si, r->met(measured_si), axis});
  };
  for (int k = 0; k < 6; ++k)
    if (commanded[k] != 0.0)
      check(requirements.find(k < 3 ? Quantity::kTranslationError : Quantity::kRotationError, load, k), std::abs(error[k]), k);
  // Uncommanded components of the other kind: rotations of a translation move, translations of a
  // rotation move.
  for (const int first : {0, 3}) {
    const Requirement* r = tightest(requirements, load, first == 0 ? Quantity::kParasiticRotation : Quantity::kParasiticTranslation,
                                    first, commanded);
    if (r == nullptr) continue;
    const int other = first == 0 ? 3 : 0;
    double worst = 0.0;
    int at = other;
    for (int k = other; k < other + 3; ++k)
      if (commanded[k] == 0.0 && std::abs(error[k]) > worst) worst = std::abs(error[k]), at = k;
    check(r, worst, at);
  }
  if (std::isfinite(safety_factor)) check(requirements.find(Quantity::kHingeSafetyFactor, load), safety_factor, -1);
  return v;
}

void checkCompensated(const Requirements& requirements, LoadCase load, const kinematics::Vector6d& error, MoveVerdict& verdict) {
  for (const int first : {0, 3}) {
    const Quantity q = first == 0 ? Quantity::kCompensatedTranslation : Quantity::kCompensatedRotation;
    std::vector<RequirementCheck> checks;  // one per requirement, the worst of its components
    for (int k = first; k < first + 3; ++k) {
      const Requirement* r = requirements.find(q, load, k);
      if (r == nullptr) continue;
      const double measured = std::abs(error[k]) / r->info().to_si;
      auto same = std::find_if(checks.begin(), checks.end(), [&](const RequirementCheck& c) { return c.requirement == r; });
      if (same == checks.end()) checks.push_back({r, measured, true, k});
      else if (measured > same->measured) same->measured = measured, same->axis = k;
    }
    for (RequirementCheck& c : checks) {
      c.met = c.requirement->met(c.measured * c.requirement->info().to_si);
      verdict.checks.push_back(c);
    }
  }
}

std::string requirementsSentence(const Requirements& requirements, const std::vector<Quantity>& quantities) {
  std::string s;
  for (const Requirement& r : requirements.bounds)
    if (std::find(quantities.begin(), quantities.end(), r.quantity) != quantities.end())
      s += (s.empty() ? "" : "; ") + r.whatAndLoad() + (r.load || !r.info().per_load ? "" : " (both load cases, unless one gives its own)") + " " +
           r.bound();
  return s.empty() ? std::string("This hexapod declares no requirement on these results (") + kNoRequirement + ")."
                   : "This hexapod's requirements: " + s + ".";
}

std::string referencesSentence(const Requirements& requirements, const std::vector<ReferenceId>& ids) {
  std::string s;
  for (const ReferenceId id : ids)
    if (const Reference* r = requirements.reference(id)) s += (s.empty() ? "" : "; ") + r->key.substr(r->key.rfind('.') + 1) + " " + r->quoted();
  return s.empty() ? s : "References declared for this hexapod: " + s + ".";
}

std::string lateralVerdict(const Requirements& requirements, double x, double y) {
  const Requirement* r = requirements.find(Quantity::kLateralStiffness, LoadCase::kWithPayload);
  if (r == nullptr) return std::string("; ") + kNoRequirement;
  if (!std::isfinite(x) || !std::isfinite(y)) return "; not converged, so no verdict on the requirement " + r->bound();
  const bool mx = r->met(x * units::kNPerUm), my = r->met(y * units::kNPerUm);
  return std::string("; ") + (mx && my ? "both meet" : !mx && !my ? "neither meets" : mx ? "y does not meet" : "x does not meet") +
         " the lateral stiffness requirement, " + r->bound();
}

LateralStiffnessColumns::LateralStiffnessColumns(const Requirements& requirements)
    : simulated(requirements.reference(ReferenceId::kLateralStiffnessSimulated) != nullptr),
      measured(requirements.reference(ReferenceId::kLateralStiffnessMeasuredX) != nullptr ||
               requirements.reference(ReferenceId::kLateralStiffnessMeasuredY) != nullptr) {}

std::vector<Column> LateralStiffnessColumns::columns() const {
  std::vector<Column> c;
  if (simulated) c.push_back({"reference_simulated_N_per_um", 2});
  if (measured) c.push_back({"reference_measured_N_per_um", 1});
  c.push_back({"required_min_N_per_um", 2});
  c.push_back({"meets_requirement", 0});
  return c;
}

std::vector<Cell> LateralStiffnessColumns::cells(const Requirements& requirements, int axis, double value) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto figure = [&](ReferenceId id) {
    const Reference* r = requirements.reference(id);
    return Cell::of(r != nullptr ? r->reported() : nan);
  };
  std::vector<Cell> out;
  if (simulated) out.push_back(figure(ReferenceId::kLateralStiffnessSimulated));
  if (measured) out.push_back(figure(axis == 0 ? ReferenceId::kLateralStiffnessMeasuredX : ReferenceId::kLateralStiffnessMeasuredY));
  const Requirement* required = requirements.find(Quantity::kLateralStiffness, LoadCase::kWithPayload);
  out.push_back(Cell::of(required != nullptr ? required->reported() : nan));
  out.push_back(Cell::of(std::string(required == nullptr       ? kNoRequirement
                                     : !std::isfinite(value)   ? "-"
                                     : required->met(value * units::kNPerUm) ? "yes"
                                                                             : "no")));
  return out;
}

MoveResult summarize(const StaticSolution& s, const kinematics::Pose& desired, int axis) {
  kinematics::Vector6d commanded = kinematics::Vector6d::Zero();
  if (axis >= 0) commanded[axis] = 1.0;
  return summarize(s, desired, commanded);
}

MoveResult summarize(const StaticSolution& s, const kinematics::Pose& desired, const kinematics::Vector6d& commanded) {
  MoveResult r;
  r.converged = s.converged();
  if (!r.converged) {
    r.status = std::string(toString(s.status)) + ": " + s.message;
    return r;
  }
  r.status = "ok";
  r.error = kinematics::poseError(s.pose, desired);
  for (int k = 0; k < 6; ++k) {
    const double v = std::abs(r.error[k]) / units::poseAxisUnit(k).to_si;
    double& along = k < 3 ? r.error_um : r.error_arcsec;
    double& parasitic = k < 3 ? r.parasitic_um : r.parasitic_arcsec;
    if (commanded[k] != 0.0) along = std::isnan(along) ? v : std::max(along, v);
    else parasitic = std::max(parasitic, v);
  }
  r.min_safety_factor = std::numeric_limits<double>::infinity();
  r.max_stress = 0.0;
  for (const auto& h : s.hinges) {
    r.min_safety_factor = std::min(r.min_safety_factor, h.safety_factor);
    r.max_stress = std::max(r.max_stress, h.von_mises);
    r.stop_engaged = r.stop_engaged || h.stop_engaged;
  }
  if (r.stop_engaged) r.status = "a hinge is on its mechanical stop";
  return r;
}

void Table3Worst::add(int axis, const MoveResult& move) {
  assert(move.converged && axis >= 0 && axis < 6);
  error[std::size_t(axis)] = axis < 3 ? move.error_um : move.error_arcsec;
  parasitic[std::size_t(axis)] = axis < 3 ? move.parasitic_arcsec : move.parasitic_um;
  min_safety_factor = std::min(min_safety_factor, move.min_safety_factor);
}

double Table3Worst::worst(const std::array<double, 6>& v, int first) {
  double w = 0.0;
  for (int k = first; k < first + 3; ++k)
    if (std::isfinite(v[std::size_t(k)])) w = std::max(w, v[std::size_t(k)]);
  return w;
}

double Table3Worst::of(Quantity quantity, int axis) const {
  const bool along = quantity == Quantity::kTranslationError || quantity == Quantity::kRotationError;
  const int first = quantity == Quantity::kTranslationError || quantity == Quantity::kParasiticRotation ? 0 : 3;
  const std::array<double, 6>& v = along ? error : parasitic;
  return axis < 0 ? worst(v, first) : v[std::size_t(axis)];
}

MoveResult solveMove(ModelWorkspace& workspace, int axis, double amount, bool corrected) {
  const CompliantModel& model = workspace.model();
  kinematics::Pose desired = model.geometry().homePose();
  if (axis >= 0) desired[axis] += amount;
  return summarize(workspace.solve(model.motorAngles(desired, corrected), desired), desired, axis);
}

std::string hexapodTitle(const HexapodConfig& config) {
  std::string name = std::filesystem::path(config.source).filename().string();
  for (char& ch : name)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_' || ch == '-')) ch = '_';
  return "hexapod " + name;
}

FirstModes firstModesAtHome(ModelWorkspace& workspace) {
  FirstModes first;
  if (!solveMove(workspace, -1, 0.0, true).converged) return first;
  const ModalAnalysis modal = modalAnalysis(workspace.linearize(), workspace.model().geometry().characteristicLength());
  first.frequency = modal.modes.front().frequency;
  first.name = modal.modes.front().name;
  for (const Mode& m : modal.modes)
    if (m.platformMode()) {
      first.platform_frequency = m.frequency;
      first.platform_name = m.name;
      break;
    }
  return first;
}

double safetyFactorAtStop(const HexapodConfig& config) {
  double lowest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kinematics::kNumLegs; ++i)
    for (const hinge::HingeModel* h : {&config.baseHinge(i), &config.platformHinge(i)})
      lowest = std::min(lowest, hinge::StressModel::safetyFactor(h->vonMisesAtStop(), h->parameters().material));
  return lowest;
}

void tally(ResultSet& result, const ModelWorkspace::Counters& counters) {
  result.solves += int(counters.solves);
  result.failed_solves += int(counters.failed_solves);
}

double pushStiffness(ModelWorkspace& workspace, int axis, double force) {
  const CompliantModel& model = workspace.model();
  const kinematics::Pose home = model.geometry().homePose();
  const kinematics::Vector6d motors = model.motorAngles(home, true);
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  workspace.setExternalLoad(none, none, none);
  const StaticSolution rest = workspace.solve(motors, home);
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  f[axis] = force;
  workspace.setExternalLoad(f, none, none);
  const StaticSolution pushed = workspace.solve(motors, home);
  workspace.setExternalLoad(none, none, none);
  if (!rest.converged() || !pushed.converged()) return std::numeric_limits<double>::quiet_NaN();
  return force / (pushed.pose[axis] - rest.pose[axis]) / units::kNPerUm;
}

}  // namespace hexbench::sim
