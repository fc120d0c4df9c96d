// Scenario kinds about one hinge alone (registered in scenario_registry.cc).
#pragma once

#include "sim/kinds/scenario.h"

namespace hexbench::sim {

/// Circular-notch hinge design (hinge_model/notch_design.h) for every known material.
const ScenarioKind& notchDesignKind();

}  // namespace hexbench::sim
