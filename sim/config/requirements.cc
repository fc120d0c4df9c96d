#include "sim/config/requirements.h"

#include <algorithm>
#include <stdexcept>

#include "common/text.h"
#include "common/units.h"

namespace hexbench::sim {

const std::vector<QuantityInfo>& requirementQuantities() {
  using units::kArcsec;
  using units::kDeg;
  using units::kMm;
  using units::kNPerUm;
  using units::kUm;
  static const std::vector<QuantityInfo> table = {
      {Quantity::kTranslationError, "translation_error_max_um", "translation error", "um", kUm, true, true, 0},
      {Quantity::kParasiticRotation, "parasitic_rotation_max_arcsec", "parasitic rotation", "arcsec", kArcsec, true, true, 0},
      {Quantity::kRotationError, "rotation_error_max_arcsec", "rotation error", "arcsec", kArcsec, true, true, 3},
      {Quantity::kParasiticTranslation, "parasitic_translation_max_um", "parasitic translation", "um", kUm, true, true, 3},
      {Quantity::kCompensatedTranslation, "compensated_translation_max_um", "compensated translation residual", "um", kUm,
       true, true, 0},
      {Quantity::kCompensatedRotation, "compensated_rotation_max_arcsec", "compensated rotation residual", "arcsec", kArcsec,
       true, true, 3},
      {Quantity::kFirstMode, "first_mode_min_Hz", "first natural frequency", "Hz", 1.0, false, true, -1},
      {Quantity::kFirstPlatformMode, "first_platform_mode_min_Hz", "first platform mode", "Hz", 1.0, false, true, -1},
      {Quantity::kLateralStiffness, "lateral_stiffness_min_N_per_um", "lateral stiffness", "N/um", kNPerUm, false, false, -1},
      {Quantity::kHingeSafetyFactor, "hinge_safety_factor_min", "hinge safety factor", "", 1.0, false, false, -1},
      {Quantity::kWorkspaceTranslation, "workspace_translation_min_mm", "translation reach", "mm", kMm, false, false, 0},
      {Quantity::kWorkspaceRotation, "workspace_rotation_min_deg", "rotation reach", "deg", kDeg, false, false, 3},
      {Quantity::kResolutionTranslation, "resolution_max_um", "translation resolution", "um", kUm, true, false, 0},
      {Quantity::kResolutionRotation, "resolution_max_arcsec", "rotation resolution", "arcsec", kArcsec, true, false, 3},
      {Quantity::kRepeatabilityTranslation, "repeatability_max_um", "translation repeatability (+-)", "um", kUm, true, false, 0},
      {Quantity::kRepeatabilityRotation, "repeatability_max_arcsec", "rotation repeatability (+-)", "arcsec", kArcsec, true,
       false, 3},
  };
  return table;
}

const QuantityInfo& infoOf(Quantity quantity) {
  for (const QuantityInfo& q : requirementQuantities())
    if (q.quantity == quantity) return q;
  throw std::logic_error("infoOf: a quantity without an entry in requirementQuantities()");
}

namespace {
constexpr const char* kAxisNames[6] = {"x", "y", "z", "alpha", "beta", "gamma"};

std::string withUnit(double value, const char* unit) {
  return formatNumber(value, 6) + (unit[0] != '\0' ? std::string(" ") + unit : std::string());
}
}  // namespace

std::string Requirement::what() const {
  std::string s = info().name;
  if (axis >= 0) {
    const bool move = quantity == Quantity::kTranslationError || quantity == Quantity::kParasiticRotation ||
                      quantity == Quantity::kRotationError || quantity == Quantity::kParasiticTranslation;
    s += (move ? std::string(" of the ") + kAxisNames[axis] + " moves" : std::string(" along ") + kAxisNames[axis]);
  }
  return s;
}

std::string Requirement::whatAndLoad() const {
  return what() + (!load ? "" : *load == LoadCase::kWithPayload ? ", with the payload" : ", platform alone");
}

std::string Requirement::bound() const {
  return std::string(upper() ? "at most " : "at least ") + withUnit(reported(), info().unit) +
         (source.empty() ? std::string() : " (" + source + ")");
}

const std::vector<ReferenceInfo>& referenceQuantities() {
  static const std::vector<ReferenceInfo> table = {
      {ReferenceId::kLateralStiffnessSimulated, "lateral_stiffness_simulated_N_per_um", "N/um", units::kNPerUm},
      {ReferenceId::kLateralStiffnessMeasuredX, "lateral_stiffness_x_measured_N_per_um", "N/um", units::kNPerUm},
      {ReferenceId::kLateralStiffnessMeasuredY, "lateral_stiffness_y_measured_N_per_um", "N/um", units::kNPerUm},
      {ReferenceId::kResolutionTranslation, "resolution_measured_um", "um", units::kUm},
      {ReferenceId::kResolutionRotation, "resolution_measured_arcsec", "arcsec", units::kArcsec},
      {ReferenceId::kRepeatabilityTranslation, "repeatability_measured_um", "um", units::kUm},
      {ReferenceId::kRepeatabilityRotation, "repeatability_measured_arcsec", "arcsec", units::kArcsec},
  };
  return table;
}

namespace {
const ReferenceInfo& referenceInfo(ReferenceId id) {
  for (const ReferenceInfo& r : referenceQuantities())
    if (r.id == id) return r;
  throw std::logic_error("referenceInfo: a reference without an entry in referenceQuantities()");
}
}  // namespace

double Reference::reported() const { return value / referenceInfo(id).to_si; }

std::string Reference::quoted() const { return withUnit(reported(), referenceInfo(id).unit) + " (" + source + ")"; }

std::vector<const Requirement*> Requirements::applying(LoadCase load) const {
  std::vector<const Requirement*> out;
  for (const Requirement& r : bounds) {
    if (r.load && *r.load != load) continue;
    // One for both loads gives way to the load's own of the same quantity.
    if (!r.load && std::any_of(bounds.begin(), bounds.end(),
                               [&](const Requirement& o) { return o.quantity == r.quantity && o.load == load; }))
      continue;
    out.push_back(&r);
  }
  // In the order of the quantity table, whatever order the file gives them in.
  std::stable_sort(out.begin(), out.end(), [](const Requirement* a, const Requirement* b) { return a->quantity < b->quantity; });
  return out;
}

const Requirement* Requirements::find(Quantity quantity, LoadCase load, int axis) const {
  for (const Requirement* r : applying(load))
    if (r->quantity == quantity && (r->axis == axis || r->axis == -1)) return r;
  return nullptr;
}

const Reference* Requirements::reference(ReferenceId id) const {
  for (const Reference& r : references)
    if (r.id == id) return &r;
  return nullptr;
}

}  // namespace hexbench::sim
