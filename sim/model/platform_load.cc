// Tests: tests/sim/model/compliant_model_test.cc and modal_test.cc (the load acts through a
//  workspace).
#include "sim/model/platform_load.h"

namespace hexbench::sim {

PlatformLoad::PlatformLoad(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& platform)
    : platform_(platform),
      force_(forces, SimTK::Stage::Dynamics, SimTK::Vec3(0)),
      moment_(forces, SimTK::Stage::Dynamics, SimTK::Vec3(0)),
      station_(forces, SimTK::Stage::Dynamics, SimTK::Vec3(0)) {}

void PlatformLoad::set(SimTK::State& state, const SimTK::Vec3& force_G, const SimTK::Vec3& moment_G,
                       const SimTK::Vec3& p_CoQ_C) const {
  force_.setValue(state, force_G);
  moment_.setValue(state, moment_G);
  station_.setValue(state, p_CoQ_C);
}

void PlatformLoad::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                             SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  platform_.applyForceToBodyPoint(state, station_.getValue(state), force_.getValue(state), body_forces);
  platform_.applyBodyTorque(state, moment_.getValue(state), body_forces);
}

}  // namespace hexbench::sim
