#include "hinge_model/hinge_model.h"

#include "common/paper.h"
#include "common/units.h"

namespace hexbench::hinge {

HingeModel HingeModel::paperDefault() {
  DiagonalStiffness k;
  k.bending_x = k.bending_y = paper::kHingeBendingStiffness.value;  // FEA
  k.axial = paper::kHingeAxialStiffness.value;                       // FEA
  // Assumptions (not in the paper): torsion and shear of the circular-notch hinge that
  // designNotchHinge finds for the paper's bending and axial stiffness in 17-4 PH with a 20 mm
  // notch radius (t = 3.36 mm, b = 17.8 mm; tests/hinge_model/notch_test.cc), rounded, by the
  // forms hexbench had then: Saint-Venant's torsion and Timoshenko's shear alone. With the
  // throat's warping held and its S-bending (issue 27) the same notches give 1.2e3 N·m/rad and
  // 3.4e7 N/m; the values are kept so that every result stays comparable, and a hexapod file sets
  // its own.
  k.torsion = 7.7e2;
  k.shear_x = k.shear_y = 1.0e8;
  StressParameters s;
  const double limit = paper::kHingeRotationLimit.value * units::kDeg;
  s.anchor_angle = limit;
  s.anchor_stress = paper::kHingeStressAtLimit.value * units::kMPa;
  s.anchor_youngs_modulus = material17_4PH().youngs_modulus;
  // Assumption: throat of the same designed notch, b·t = 59.7 mm² and the rectangle's torsion
  // modulus 58.9 mm³ (notchStressParameters), rounded.
  s.throat_area = 6.0e-5;
  s.torsion_section_modulus = 6.0e-8;
  return HingeModel({HingeStiffness::diagonal(k), HingeDamping::none(),
                     // Assumption: the closed groove adds 100 times the bending stiffness.
                     MechanicalStop(limit, 100.0 * k.bending_x), StressModel(s), material17_4PH(), PivotDrift{}});
}

HingeModel HingeModel::withMaterial(const Material& material) const {
  const double factor = material.youngs_modulus / p_.material.youngs_modulus;
  HingeModelParameters p = p_;
  p.stiffness = p_.stiffness.scaled(factor);
  p.stop = MechanicalStop(p_.stop.limit(), p_.stop.stopStiffness() * factor);
  p.material = material;
  return HingeModel(std::move(p));
}

HingeResponse HingeModel::evaluate(const Vector6d& d) const {
  HingeResponse r;
  r.stop_x = p_.stop.evaluate(d[kBendX]);
  r.stop_y = p_.stop.evaluate(d[kBendY]);
  r.force = -(p_.stiffness.matrix() * d);
  r.force[kBendX] += r.stop_x.moment;
  r.force[kBendY] += r.stop_y.moment;
  r.tangent = p_.stiffness.matrix();
  r.tangent(kBendX, kBendX) += r.stop_x.stiffness;
  r.tangent(kBendY, kBendY) += r.stop_y.stiffness;
  // The hinge carries the opposite of its restoring force: torque about the leg and the axial
  // force (tension positive when the hinge is stretched, pz > 0).
  r.von_mises = p_.stress.vonMises(d[kBendX], d[kBendY], -r.force[kTorsion], -r.force[kAxial], p_.material);
  r.safety_factor = StressModel::safetyFactor(r.von_mises, p_.material);
  return r;
}

double HingeModel::potentialEnergy(const Vector6d& d) const {
  double energy = 0.5 * d.dot(p_.stiffness.matrix() * d);
  for (const int axis : {kBendX, kBendY}) {
    const StopState stop = p_.stop.evaluate(d[axis]);
    energy += 0.5 * p_.stop.stopStiffness() * stop.penetration * stop.penetration;
  }
  return energy;
}

double HingeModel::vonMisesAtStop() const {
  return p_.stress.vonMises(p_.stop.limit(), 0.0, 0.0, 0.0, p_.material);
}

}  // namespace hexbench::hinge
