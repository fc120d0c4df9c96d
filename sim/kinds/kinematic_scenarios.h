// Scenario kinds that need only the kinematics (registered in scenario_registry.cc).
#pragma once

#include "sim/kinds/scenario.h"

namespace hexbench::sim {

const ScenarioKind& ikTableKind();
const ScenarioKind& stiffnessKind();
const ScenarioKind& workspaceKind();

}  // namespace hexbench::sim
