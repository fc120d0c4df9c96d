// The hinge force element on its own: a body on a Free mobilizer held to Ground by one hinge,
// at deformations of about 20° in every angle, where the Euler-angle rate matrix E is far from
// the identity.
#include "sim/model/hinge_force.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <memory>

#include "common/units.h"
#include "sim/model/simbody_conversions.h"

namespace hexbench::sim {
namespace {

using units::kDeg;

// A hinge model with the given stiffness, stop limit and pivot drift (stress values are not
// used by the force).
hinge::HingeModel hingeWith(const hinge::HingeStiffness& stiffness, double stop_limit, hinge::PivotDrift drift = {}) {
  const hinge::HingeModel paper = hinge::HingeModel::paperDefault();
  hinge::HingeModelParameters p = paper.parameters();
  p.stiffness = stiffness;
  p.stop = hinge::MechanicalStop(stop_limit, 1.17e5);
  p.pivot = drift;
  return hinge::HingeModel(p);
}

hinge::HingeStiffness paperDiagonal() { return hinge::HingeModel::paperDefault().parameters().stiffness; }

// A full symmetric positive definite 6×6 with torsion, shear and axial coupling, of the paper
// hinge's magnitudes.
hinge::HingeStiffness coupled() {
  hinge::Matrix6d K = paperDiagonal().matrix();
  K(hinge::kTorsion, hinge::kAxial) = K(hinge::kAxial, hinge::kTorsion) = 2.0e4;   // N/rad
  K(hinge::kBendX, hinge::kShearY) = K(hinge::kShearY, hinge::kBendX) = -3.0e4;   // N/rad
  K(hinge::kShearX, hinge::kAxial) = K(hinge::kAxial, hinge::kShearX) = 1.0e7;    // N/m
  K(hinge::kBendX, hinge::kTorsion) = K(hinge::kTorsion, hinge::kBendX) = 50.0;    // N·m/rad
  return hinge::HingeStiffness::fromMatrix(K);
}

// Frame F on Ground and M on the body, neither at the body origin nor aligned with it.
const SimTK::Transform kX_GF(SimTK::Rotation(SimTK::BodyRotationSequence, 0.3, SimTK::XAxis, -0.4, SimTK::YAxis, 0.2,
                                             SimTK::ZAxis),
                             SimTK::Vec3(0.1, -0.2, 0.5));
const SimTK::Transform kX_BM(SimTK::Rotation(SimTK::BodyRotationSequence, -0.1, SimTK::XAxis, 0.25, SimTK::YAxis, 0.6,
                                             SimTK::ZAxis),
                             SimTK::Vec3(0.03, 0.02, -0.15));

// The deformation used throughout: about 20° in every angle, shear and axial offsets of a few
// tenths of a millimetre.
hinge::Vector6d twentyDegrees() {
  hinge::Vector6d q;
  q << 20.0 * kDeg, -19.0 * kDeg, 21.0 * kDeg, 2e-4, -3e-4, 1.5e-4;
  return q;
}

// One body held by one force element (the hinge under test, or Simbody's LinearBushing).
struct Rig {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::MobilizedBody::Free body;
  const HingeForce* hinge = nullptr;
  SimTK::State state;

  explicit Rig(const hinge::HingeModel* model, const SimTK::Vec6* bushing_stiffness = nullptr) {
    body = SimTK::MobilizedBody::Free(matter.Ground(), SimTK::Body::Rigid(SimTK::MassProperties(1.0, SimTK::Vec3(0),
                                                                                             SimTK::UnitInertia(1.0))));
    if (model != nullptr) {
      auto* h = new HingeForce(*model, matter.Ground(), kX_GF, body, kX_BM);
      SimTK::Force::Custom(forces, h);
      hinge = h;
    } else {
      SimTK::Force::LinearBushing(forces, matter.Ground(), kX_GF, body, kX_BM, *bushing_stiffness, SimTK::Vec6(0));
    }
    state = system.realizeTopology();
    matter.setUseEulerAngles(state, true);
    system.realizeModel(state);
  }

  // Puts M at bushing coordinates q relative to F.
  void place(const hinge::Vector6d& q) {
    const SimTK::Rotation R_FM(SimTK::BodyRotationSequence, q[0], SimTK::XAxis, q[1], SimTK::YAxis, q[2], SimTK::ZAxis);
    const SimTK::Transform X_FM(R_FM, SimTK::Vec3(q[3], q[4], q[5]));
    body.setQToFitTransform(state, kX_GF * X_FM * ~kX_BM);
    system.realize(state, SimTK::Stage::Dynamics);
  }

  // The generalized forces on the body's six mobilities.
  Eigen::Matrix<double, 6, 1> generalizedForces() {
    system.realize(state, SimTK::Stage::Dynamics);
    SimTK::Vector f;
    matter.multiplyBySystemJacobianTranspose(state, system.getRigidBodyForces(state, SimTK::Stage::Dynamics), f);
    f += system.getMobilityForces(state, SimTK::Stage::Dynamics);
    Eigen::Matrix<double, 6, 1> out;
    for (int k = 0; k < 6; ++k) out[k] = f[k];
    return out;
  }

  double energy() {
    system.realize(state, SimTK::Stage::Dynamics);
    return system.calcPotentialEnergy(state);
  }

  // −∂U/∂u by central differences along q ← q ± N·h·e_k, in generalized-speed space.
  Eigen::Matrix<double, 6, 1> energyGradientForce(double h) {
    const SimTK::Vector q0 = state.getQ();
    Eigen::Matrix<double, 6, 1> out;
    for (int k = 0; k < 6; ++k) {
      SimTK::Vector du(6, 0.0), dq;
      du[k] = h;
      state.updQ() = q0;  // N at q0, not at the last perturbed configuration
      system.realize(state, SimTK::Stage::Position);
      matter.multiplyByN(state, false, du, dq);
      state.updQ() = q0 + dq;
      const double plus = energy();
      state.updQ() = q0 - dq;
      const double minus = energy();
      out[k] = -(plus - minus) / (2.0 * h);
    }
    state.updQ() = q0;
    system.realize(state, SimTK::Stage::Dynamics);
    return out;
  }
};

double relativeDifference(const Eigen::Matrix<double, 6, 1>& a, const Eigen::Matrix<double, 6, 1>& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

// Energy and force against each other: f = −∂U/∂u.
double gradientResidual(const hinge::HingeModel& model) {
  Rig rig(&model);
  rig.place(twentyDegrees());
  return relativeDifference(rig.generalizedForces(), rig.energyGradientForce(1e-6));
}

TEST(HingeForce, ForceIsMinusTheEnergyGradientWithTheStopEngaged) {
  const hinge::HingeModel model = hingeWith(paperDiagonal(), 2.5 * kDeg);
  Rig rig(&model);
  rig.place(twentyDegrees());
  const hinge::HingeResponse r = rig.hinge->response(rig.state);
  ASSERT_TRUE(r.stop_x.engaged && r.stop_y.engaged);
  // The stop's energy is part of the potential: ½·k_stop·(|θ| − limit)² per engaged axis.
  const hinge::Vector6d d = rig.hinge->deformation(rig.state);
  const double elastic = 0.5 * d.dot(model.parameters().stiffness.matrix() * d);
  EXPECT_GT(rig.energy(), elastic + 10.0);
  // Central differences with h = 1e-6 (rad and m in u-space): the residual falls as h² from
  // 1.3e-7 at h = 1e-4 to 9.4e-11 relative at 1e-6, where rounding takes over; 1e-9 asserted.
  EXPECT_LT(gradientResidual(model), 1e-9);
}

TEST(HingeForce, ForceIsMinusTheEnergyGradientWithTheStopOpen) {
  const hinge::HingeModel model = hingeWith(paperDiagonal(), 30.0 * kDeg);
  Rig rig(&model);
  rig.place(twentyDegrees());
  ASSERT_FALSE(rig.hinge->response(rig.state).stopEngaged());
  // Measured 2.9e-11 relative (h = 1e-6); 3e-10 asserted.
  EXPECT_LT(gradientResidual(model), 3e-10);
}

TEST(HingeForce, ForceIsMinusTheEnergyGradientForACoupledMatrixAndADriftingPivot) {
  // Measured 6.8e-11 and 3.0e-11 relative (h = 1e-6); 7e-10 and 3e-10 asserted.
  EXPECT_LT(gradientResidual(hingeWith(coupled(), 2.5 * kDeg)), 7e-10);
  EXPECT_LT(gradientResidual(hingeWith(coupled(), 2.5 * kDeg, {0.02, -0.01})), 3e-10);
}

TEST(HingeForce, EqualsSimbodysLinearBushingForADiagonalStiffness) {
  const hinge::HingeModel model = hingeWith(paperDiagonal(), 60.0 * kDeg);  // stop far away
  const hinge::Matrix6d& K = model.parameters().stiffness.matrix();
  SimTK::Vec6 k;
  for (int i = 0; i < 6; ++i) k[i] = K(i, i);
  Rig ours(&model), simbody(nullptr, &k);
  ours.place(twentyDegrees());
  simbody.place(twentyDegrees());
  // The two differ only by rounding in E⁻ᵀ (an LU solve here, Simbody's own inverse there):
  // measured 1.0e-17 relative in force and 0 in energy. 1e-15 is asserted, not ten times the
  // measured value, because that would sit below one unit of rounding of the largest component.
  EXPECT_LT(relativeDifference(ours.generalizedForces(), simbody.generalizedForces()), 1e-15);
  EXPECT_NEAR(ours.energy(), simbody.energy(), 1e-15 * simbody.energy());
}

TEST(HingeForce, AppliesAFullMatrixAsComputedByHand) {
  const hinge::HingeModel model = hingeWith(coupled(), 60.0 * kDeg);
  Rig rig(&model);
  const hinge::Vector6d q = twentyDegrees();
  rig.place(q);

  // By hand, in Eigen: R_FM = Rx·Ry·Rz, its x-y-z angles, d, τ = −K·d, ω = E·θ̇ with E written
  // from the rotation sequence (ω = θ̇x·x + θ̇y·Rx·y + θ̇z·Rx·Ry·z), moment = E⁻ᵀ·τ_rot.
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d Ry = Eigen::AngleAxisd(q[1], Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d R_FM = Rx * Ry * Eigen::AngleAxisd(q[2], Eigen::Vector3d::UnitZ()).toRotationMatrix();
  hinge::Vector6d d;
  d << std::atan2(-R_FM(1, 2), R_FM(2, 2)), std::asin(R_FM(0, 2)), std::atan2(-R_FM(0, 1), R_FM(0, 0)), q[3], q[4], q[5];
  EXPECT_LT((d - rig.hinge->deformation(rig.state)).cwiseAbs().maxCoeff(), 2e-15);  // measured 1.7e-16
  const hinge::Vector6d tau = -(model.parameters().stiffness.matrix() * d);
  Eigen::Matrix3d E;
  E.col(0) = Eigen::Vector3d::UnitX();
  E.col(1) = Rx * Eigen::Vector3d::UnitY();
  E.col(2) = Rx * Ry * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d moment_F = E.transpose().inverse() * tau.head<3>();
  const Eigen::Matrix3d R_GF = toEigen(kX_GF.R());
  const Eigen::Vector3d force_G = R_GF * tau.tail<3>();
  // About the body origin: the force acts at Mo.
  const SimTK::Transform& X_GB = rig.body.getBodyTransform(rig.state);
  const Eigen::Vector3d r_BoMo_G = toEigen(X_GB.R() * kX_BM.p());
  const Eigen::Vector3d torque_G = R_GF * moment_F + r_BoMo_G.cross(force_G);

  SimTK::Vector_<SimTK::SpatialVec> body_forces(rig.matter.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  SimTK::Vector_<SimTK::Vec3> particles;
  SimTK::Vector mobility;
  rig.hinge->calcForce(rig.state, body_forces, particles, mobility);
  const SimTK::SpatialVec& F = body_forces[rig.body.getMobilizedBodyIndex()];
  // Measured 1.5e-14 (torque) and 2.1e-14 (force) relative to the largest component: the hand
  // route composes the rotations in another order. 2e-13 and 3e-13 asserted.
  EXPECT_LT((toEigen(F[0]) - torque_G).cwiseAbs().maxCoeff(), 2e-13 * torque_G.cwiseAbs().maxCoeff());
  EXPECT_LT((toEigen(F[1]) - force_G).cwiseAbs().maxCoeff(), 3e-13 * force_G.cwiseAbs().maxCoeff());
  EXPECT_NEAR(rig.energy(), 0.5 * d.dot(model.parameters().stiffness.matrix() * d), 1e-12 * rig.energy());
}

TEST(HingeForce, PivotDriftMovesTheRotationCentreAsTheHingeModelDescribes) {
  const hinge::PivotDrift drift{0.02, -0.01};  // m/rad, along the leg and across it
  const hinge::HingeModel model = hingeWith(paperDiagonal(), 2.5 * kDeg, drift);
  Rig rig(&model);
  const double bend_x = 2.0 * kDeg, bend_y = -1.5 * kDeg;
  // With the nut side at the drifted centre of hinge_model/pivot.h, bent and not twisted, the
  // hinge carries no force along or across the leg: that is where its rotation centre is.
  const Eigen::Vector3d c = hinge::pivotPosition(drift, bend_x, bend_y);
  hinge::Vector6d at_centre;
  at_centre << bend_x, bend_y, 0.0, c.x(), c.y(), c.z();
  rig.place(at_centre);
  const hinge::Vector6d tau = rig.hinge->generalizedForce(at_centre);
  // What Simbody applies to the body agrees: no force on its translations (the Free
  // mobilizer's last three generalized forces are the force on the body, in Ground). Placing the
  // body through transforms leaves about 1e-17 m of rounding times 3e8 N/m: measured 1.1e-8 N,
  // 1e-7 N asserted, against more than 1e4 N at the undrifted centre below.
  EXPECT_LT(rig.generalizedForces().tail<3>().cwiseAbs().maxCoeff(), 1e-7);
  // Measured exactly 0 N; the rounding floor of 3e8 N/m times 1e-4 m offsets is about 1e-11 N,
  // so 1e-10 N is asserted (against more than 1e4 N at the undrifted centre below).
  EXPECT_LT(tau.tail<3>().cwiseAbs().maxCoeff(), 1e-10);
  hinge::Vector6d undrifted = at_centre;
  undrifted.tail<3>().setZero();
  EXPECT_GT(rig.hinge->generalizedForce(undrifted).tail<3>().cwiseAbs().maxCoeff(), 1e4);
  // The deformation the hinge model sees there is pure bending: the drift is taken out.
  const hinge::Vector6d d = rig.hinge->deformation(rig.state);
  EXPECT_LT(d.tail<3>().cwiseAbs().maxCoeff(), 1e-15);  // rounding of the 1e-4 m offsets
}

}  // namespace
}  // namespace hexbench::sim
