// The one registry of scenario kinds. A new kind is added here and nowhere else.
//
// Tests: tests/sim/kinds/geometry_forms_test.cc and range_ends_test.cc (every kind the registry
//  lists).
#include "sim/kinds/kinds.h"

namespace hexbench::sim {

const std::vector<ScenarioKind>& scenarioKinds() {
  static const std::vector<ScenarioKind> kinds = {ikTableKind(),     stiffnessKind(),        workspaceKind(),
                                                  table3Kind(),      movesKind(),            lateralStiffnessKind(), helixKind(),
                                                  elevationSweepKind(), hingeSweepKind(),    resolutionKind(),
                                                  repeatabilityKind(), notchDesignKind(), calibrationKind(), measurementSimulationKind(), measurementPlanKind(),  modesKind(),
                                                  compensationTableKind(), monteCarloKind()};
  return kinds;
}

}  // namespace hexbench::sim
