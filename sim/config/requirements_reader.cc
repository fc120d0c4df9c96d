// Reading `requirements:` and `references:` of a hexapod file (sim/config/requirements.h).
//
//   requirements:
//     translation_error_max_um: 4.0                  # both load cases; a number for every axis ...
//     with_payload:                                  # ... or a load case's own, which replaces it
//       translation_error_max_um: {value: [17.2, 17.2, 17.2], source: "paper section 5"}  # [x, y, z]
//     lateral_stiffness_min_N_per_um: {value: 80, source: "paper section 6.2"}
//   references:
//     lateral_stiffness_simulated_N_per_um: {value: 139.71, source: "paper section 5"}
//
// Tests: tests/sim/config/requirements_test.cc.
#include "sim/config/requirements_reader.h"

#include <cmath>
#include <optional>

#include "common/text.h"

namespace hexbench::sim {
namespace {

// The accepted values of each quantity, in its key's unit: wide enough for any hexapod, narrow
// enough to catch a value in the wrong unit.
Range rangeOf(const QuantityInfo& q) {
  switch (q.quantity) {
    case Quantity::kFirstMode:
    case Quantity::kFirstPlatformMode:
      return Range::physical(0.01, 1e5, "a structural frequency between 0.01 Hz and 100 kHz");
    case Quantity::kLateralStiffness: return Range::physical(1e-6, 1e7, "a stiffness between 1 N/m and 1e13 N/m");
    case Quantity::kHingeSafetyFactor: return Range::physical(0.1, 100.0, "a safety factor between 0.1 and 100");
    case Quantity::kWorkspaceTranslation: return Range::physical(1e-4, 1e4, "a reach between 0.1 um and 10 m");
    case Quantity::kWorkspaceRotation: return Range::physical(1e-6, 90.0, "a reach between 1e-6 and 90 deg");
    default:
      return std::string(q.unit) == "um" ? Range::physical(1e-6, 1e6, "an error between 1 pm and 1 m")
                                         : Range::physical(1e-6, 1e6, "an angle between 1e-6 and 1e6 arcsec");
  }
}

// One quantity's key of `map`: a number (every axis) or, for a quantity with axes, a list of
// three (one per axis, in the order x, y, z or α, β, γ).
void readBound(YamlDocument& document, YamlMap& map, const QuantityInfo& q, std::optional<LoadCase> load,
               Requirements& out) {
  if (!map.has(q.key)) return;
  const Range range = rangeOf(q);
  Requirement r{q.quantity, load, -1, 0.0, map.pathOf(q.key), ""};
  if (q.first_axis >= 0 && map.holdsList(q.key)) {
    const std::optional<Eigen::Vector3d> v = map.optionalVector3(q.key, range);
    r.source = document.sourceOf(r.key);
    if (!v || !v->allFinite()) return;
    for (int k = 0; k < 3; ++k) {
      Requirement each = r;
      each.axis = q.first_axis + k;
      each.value = (*v)[k];
      each.key = r.key + "[" + std::to_string(k) + "]";
      out.bounds.push_back(each);
    }
    return;
  }
  const std::optional<double> v = map.optionalQuantity(q.key, range);
  if (!v || !std::isfinite(*v)) return;
  r.value = *v;
  r.source = document.sourceOf(r.key);
  out.bounds.push_back(r);
}

const char* loadKey(LoadCase load) { return load == LoadCase::kWithPayload ? "with_payload" : "platform_alone"; }

}  // namespace

Requirements readRequirements(YamlDocument& document, YamlMap& root) {
  Requirements out;
  if (root.has("requirements")) {
    YamlMap map = root.map("requirements");
    map.allowSources();
    // Every key it could hold is known, so that a misspelt one is told them all.
    for (const QuantityInfo& q : requirementQuantities())
      if (!map.has(q.key)) map.claim(q.key);
    for (const char* load : {"platform_alone", "with_payload"})
      if (!map.has(load)) map.claim(load);
    for (const QuantityInfo& q : requirementQuantities()) readBound(document, map, q, std::nullopt, out);
    for (const LoadCase load : {LoadCase::kPlatformAlone, LoadCase::kWithPayload}) {
      if (!map.has(loadKey(load))) continue;
      YamlMap section = map.map(loadKey(load));
      for (const QuantityInfo& q : requirementQuantities())
        if (q.per_load && !section.has(q.key)) section.claim(q.key);
      for (const QuantityInfo& q : requirementQuantities()) {
        if (q.per_load) {
          readBound(document, section, q, load, out);
        } else if (section.has(q.key)) {
          section.claim(q.key);
          document.addProblem(section.markOf(q.key), section.pathOf(q.key), "",
                              std::string("the ") + q.name + " requirement is one for both load cases: give it in "
                              "requirements directly");
        }
      }
      section.finish();
    }
    map.finish();
  }
  if (root.has("references")) {
    YamlMap map = root.map("references");
    map.allowSources();
    for (const ReferenceInfo& info : referenceQuantities()) {
      if (!map.has(info.key)) map.claim(info.key);
      const std::optional<double> v =
          map.optionalQuantity(info.key, Range::physical(1e-9, 1e9, "a published figure in the key's unit"));
      if (!v || !std::isfinite(*v)) continue;
      Reference r{info.id, *v, map.pathOf(info.key), document.sourceOf(map.pathOf(info.key))};
      if (r.source.empty()) {
        document.addProblem(map.valueMarkOf(info.key), r.key, formatNumber(r.reported()),
                            "a reference says where it was published: write {value: ..., source: \"...\"}");
        continue;
      }
      out.references.push_back(r);
    }
    map.finish();
  }
  return out;
}

}  // namespace hexbench::sim
