// What a hexapod must meet (its requirements) and the published figures it is compared with
// (its references), as its file declares them under `requirements:` and `references:`.
//
// A requirement is a bound with a unit and an optional source; every verdict, crossing, yield,
// plot line and report sentence about pass or fail takes its bound from here and nowhere else.
// A hexapod without requirements gets no pass or fail. A reference is a figure to compare with
// (a simulated or measured result) and always names its source; reports quote one only where
// the hexapod's own file declares it. Plain structs in SI: no yaml-cpp here.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace hexbench::sim {

/// The two load cases of every static kind: the platform alone, and with the payload on it.
enum class LoadCase { kPlatformAlone, kWithPayload };
inline LoadCase loadCaseOf(bool loaded) { return loaded ? LoadCase::kWithPayload : LoadCase::kPlatformAlone; }

/// What a requirement bounds. The axis of a move quantity is the commanded axis (0 to 2 for x,
/// y, z; 3 to 5 for α, β, γ); of a compensated residual, workspace, resolution or repeatability
/// quantity the axis it is about.
enum class Quantity {
  kTranslationError,        // |error| along a commanded translation axis, m (maximum)
  kParasiticRotation,       // largest uncommanded rotation of a move commanding that translation, rad
  kRotationError,           // |error| along a commanded rotation axis, rad
  kParasiticTranslation,    // largest uncommanded translation of a move commanding that rotation, m
  kCompensatedTranslation,  // |translation| left after compensation, m
  kCompensatedRotation,     // |rotation| left after compensation, rad
  kFirstMode,               // lowest natural frequency at home, Hz (minimum)
  kFirstPlatformMode,       // lowest platform mode at home, Hz (minimum)
  kLateralStiffness,        // at the pose point along x and y, N/m (minimum)
  kHingeSafetyFactor,       // yield over von Mises (eq. 2), at the stop and at the commanded poses (minimum)
  kWorkspaceTranslation,    // reach from home along the axis, both ways, m (minimum)
  kWorkspaceRotation,       // reach from home about the axis, both ways, rad (minimum)
  kResolutionTranslation,   // smallest step resolved, m (maximum)
  kResolutionRotation,      // rad
  kRepeatabilityTranslation,  // ± bidirectional repeatability, m (maximum)
  kRepeatabilityRotation,     // rad
};

/// How a quantity is written: its key in `requirements:` (a load-dependent one also under
/// `platform_alone:` or `with_payload:`), what reports call it, its unit, and its form.
struct QuantityInfo {
  Quantity quantity;
  const char* key;
  const char* name;      // "translation error"
  const char* unit;      // the key's unit as reports write it: "um", "arcsec", "N/um", "Hz", "mm", "deg", ""
  double to_si;          // SI per unit
  bool upper;            // a maximum (errors) or a minimum (stiffness, frequency, safety, reach)
  bool per_load;         // may differ between the load cases
  int first_axis;        // 0 (translations), 3 (rotations), or −1: no axis (one value)
};
const std::vector<QuantityInfo>& requirementQuantities();
const QuantityInfo& infoOf(Quantity quantity);

/// One declared bound.
struct Requirement {
  Quantity quantity;
  std::optional<LoadCase> load;  // nothing: both load cases
  int axis = -1;                 // −1: every axis of the quantity (or it has none)
  double value = 0.0;            // SI
  std::string key;               // where it was declared: "requirements.with_payload.translation_error_max_um[2]"
  std::string source;            // as declared; empty when none was given

  const QuantityInfo& info() const { return infoOf(quantity); }
  bool upper() const { return info().upper; }
  /// The bound in its report unit.
  double reported() const { return value / info().to_si; }
  /// Whether `measured` (SI) meets it: at most a maximum, at least a minimum.
  bool met(double measured) const { return upper() ? measured <= value : measured >= value; }
  /// "translation error of the z moves", "lateral stiffness" — what it bounds (its load case is
  /// the caller's to say), for tables and crossings.
  std::string what() const;
  /// what(), and the load case when the requirement is one case's: "..., with the payload".
  std::string whatAndLoad() const;
  /// "at most 4 um (paper section 5)" — the bound with its unit and source.
  std::string bound() const;
};

/// A published figure to compare with.
enum class ReferenceId {
  kLateralStiffnessSimulated,   // N/m, both axes
  kLateralStiffnessMeasuredX,   // N/m
  kLateralStiffnessMeasuredY,
  kResolutionTranslation,       // m, measured
  kResolutionRotation,          // rad
  kRepeatabilityTranslation,    // m, ± measured
  kRepeatabilityRotation,       // rad
};
struct ReferenceInfo {
  ReferenceId id;
  const char* key;
  const char* unit;
  double to_si;
};
const std::vector<ReferenceInfo>& referenceQuantities();

struct Reference {
  ReferenceId id;
  double value = 0.0;  // SI
  std::string key, source;
  /// The figure in the key's unit.
  double reported() const;
  /// "139.71 N/um (paper section 5)".
  std::string quoted() const;
};

/// Everything a hexapod's file declares it must meet, and the figures it compares with.
struct Requirements {
  std::vector<Requirement> bounds;
  std::vector<Reference> references;

  bool empty() const { return bounds.empty(); }
  /// The requirement on `quantity` for `load` and `axis` (−1: the quantity has no axis): the
  /// load's own over one for both loads, an axis's own over one for every axis. Nothing when
  /// none is declared.
  const Requirement* find(Quantity quantity, LoadCase load, int axis = -1) const;
  /// The requirements that apply to `load`, each once (a load's own replaces the one for both).
  std::vector<const Requirement*> applying(LoadCase load) const;
  const Reference* reference(ReferenceId id) const;
};

/// What reports say where a verdict would be and no requirement applies.
inline constexpr const char* kNoRequirement = "no requirement declared";

}  // namespace hexbench::sim
