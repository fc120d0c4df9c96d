// The kinds of scenario, one unit each (or one per small family); registry.cc lists them.
#pragma once

#include "sim/kinds/scenario.h"

namespace hexbench::sim {

// Kinematics only.
ScenarioKind ikTableKind();     // ik_table.cc
ScenarioKind stiffnessKind();   // stiffness.cc
ScenarioKind workspaceKind();   // workspace.cc
// The compliant Simbody model.
ScenarioKind movesKind();              // moves.cc
ScenarioKind table3Kind();             // moves.cc (a preset of moves)
ScenarioKind lateralStiffnessKind();   // lateral_stiffness.cc
ScenarioKind helixKind();              // helix.cc
ScenarioKind elevationSweepKind();     // elevation_sweep.cc
ScenarioKind hingeSweepKind();         // hinge_sweep.cc
ScenarioKind modesKind();              // modes.cc
ScenarioKind compensationTableKind();  // compensation_table.cc
ScenarioKind monteCarloKind();         // monte_carlo.cc
ScenarioKind calibrationKind();        // calibration.cc
ScenarioKind measurementSimulationKind();  // calibration.cc
ScenarioKind measurementPlanKind();    // calibration.cc
// The virtual test rig of the paper's section 6.
ScenarioKind resolutionKind();     // positioning.cc
ScenarioKind repeatabilityKind();  // positioning.cc
// One hinge alone.
ScenarioKind notchDesignKind();  // notch_design.cc

}  // namespace hexbench::sim
