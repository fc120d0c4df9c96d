// The resolution and repeatability experiments (registered in scenario_registry.cc).
#pragma once

#include "sim/kinds/scenario.h"

namespace hexbench::sim {

const ScenarioKind& resolutionKind();
const ScenarioKind& repeatabilityKind();

}  // namespace hexbench::sim
