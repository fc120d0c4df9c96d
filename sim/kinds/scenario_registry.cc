// The one registry of scenario kinds. A new kind is added here and nowhere else.
#include "sim/kinds/compliant_scenarios.h"
#include "sim/kinds/hinge_scenarios.h"
#include "sim/kinds/kinematic_scenarios.h"
#include "sim/kinds/positioning_scenarios.h"
#include "sim/kinds/scenario.h"

namespace hexbench::sim {

const std::vector<const ScenarioKind*>& scenarioKinds() {
  static const std::vector<const ScenarioKind*> kinds = {&ikTableKind(), &stiffnessKind(), &workspaceKind(),
                                                             &table3Kind(), &lateralStiffnessKind(), &helixKind(),
                                                             &elevationSweepKind(), &hingeSweepKind(), &resolutionKind(),
                                                             &repeatabilityKind(), &notchDesignKind()};
  return kinds;
}

}  // namespace hexbench::sim
