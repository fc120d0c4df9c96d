// Scenario kinds that solve the compliant Simbody model (registered in scenario_registry.cc).
#pragma once

#include "sim/kinds/scenario.h"

namespace hexbench::sim {

const ScenarioKind& table3Kind();
const ScenarioKind& lateralStiffnessKind();
const ScenarioKind& helixKind();
const ScenarioKind& elevationSweepKind();
const ScenarioKind& hingeSweepKind();

}  // namespace hexbench::sim
