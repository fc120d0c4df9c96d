// An external force at a point of the platform and a moment, kept in the State (a Simbody
// Measure::Variable each), so that the force element itself never changes: one System serves
// any number of States with different loads. Re-evaluated at every configuration: the point
// moves with the platform, the force and moment stay fixed in Ground.
#pragma once

#include <Simbody.h>

namespace hexbench::sim {

class PlatformLoad : public SimTK::Force::Custom::Implementation {
 public:
  /// Allocates the three load variables in `forces` (zero by default).
  PlatformLoad(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& platform);

  /// Force (N, in Ground) at the platform point p_CoQ_C (m, from the pivot C, in C: the platform body's frame) and a moment (N·m, in Ground);
  /// invalidates the State's Dynamics stage.
  void set(SimTK::State& state, const SimTK::Vec3& force_G, const SimTK::Vec3& moment_G,
           const SimTK::Vec3& p_CoQ_C) const;

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  /// Zero: a dead load without a potential (docs/simbody-traps.md: LocalEnergyMinimizer ignores it).
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  SimTK::MobilizedBody platform_;
  SimTK::Measure_<SimTK::Vec3>::Variable force_, moment_, station_;
};

}  // namespace hexbench::sim
