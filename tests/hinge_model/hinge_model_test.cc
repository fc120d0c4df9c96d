#include "hinge_model/hinge_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace hexbench::hinge {
namespace {

constexpr double kDeg = M_PI / 180.0;
using ::testing::ElementsAre;

TEST(HingeModel, StressAtTheStopIsTheFeaPoint) {
  const HingeModel hinge = HingeModel::paperDefault();
  EXPECT_DOUBLE_EQ(hinge.vonMisesAtStop(), 574e6);  // section 3: 574 MPa at 2.5°
  const HingeResponse r = hinge.evaluate((Vector6d() << 2.5 * kDeg, 0, 0, 0, 0, 0).finished());
  EXPECT_DOUBLE_EQ(r.von_mises, 574e6);
  // eq. 2 with 17-4 PH at the low end of its yield range: 1100/574 = 1.92.
  EXPECT_NEAR(r.safety_factor, 1.92, 0.005);  // figure as printed; measured 3.6e-3
  EXPECT_TRUE(r.meetsRequiredSafety());
  // At the top of the range, 1300/574 = 2.26.
  // figure as printed; measured 4.8e-3
  EXPECT_NEAR(hinge.parameters().material.yield_strength_max / r.von_mises, 2.26, 0.005);
}

TEST(HingeModel, TitaniumAtTheSameGeometry) {
  // The same notches in Ti-6Al-4V: the stress at 2.5° scales with E (113.8/196.5), so
  // σ = 332 MPa and SF = 880/332 = 2.65, which passes 1.4; what fails is the stiffness, which
  // drops to 58 % of the paper's (axial 1.82e8 N/m, bending 678 N·m/rad): the paper's stated
  // reason for leaving titanium.
  const HingeModel ti = HingeModel::paperDefault().withMaterial(materialTi6Al4V());
  EXPECT_NEAR(ti.vonMisesAtStop() / 1e6, 332.4, 0.1);  // figure as printed; measured 2.3e-2
  const HingeResponse r = ti.evaluate((Vector6d() << 0, -2.5 * kDeg, 0, 0, 0, 0).finished());
  EXPECT_NEAR(r.safety_factor, 2.647, 0.001);  // figure as printed; measured 2.3e-4
  EXPECT_TRUE(r.meetsRequiredSafety());
  EXPECT_NEAR(ti.parameters().stiffness(kAxial, kAxial), 1.824e8, 0.001e8);  // figure as printed; measured 2.8e4
  EXPECT_NEAR(ti.parameters().stiffness(kBendX, kBendX), 677.6, 0.1);  // figure as printed; measured 1.2e-2
}

TEST(HingeModel, ElasticBelowTheStop) {
  const HingeModel hinge = HingeModel::paperDefault();
  Vector6d d;
  d << 1.0 * kDeg, -2.0 * kDeg, 1e-4, 1e-7, -2e-7, 5e-6;
  const HingeResponse r = hinge.evaluate(d);
  EXPECT_FALSE(r.stopEngaged());
  EXPECT_LT((r.force + hinge.parameters().stiffness.matrix() * d).norm(), 1e-12);  // measured exactly 0; the tolerance allows for rounding of the value
  EXPECT_EQ(r.tangent, hinge.parameters().stiffness.matrix());
}

TEST(HingeModel, StopEngagesExactlyAtTheLimit) {
  const HingeModel hinge = HingeModel::paperDefault();
  const double limit = 2.5 * kDeg;
  const double k_b = 1.17e3, k_stop = hinge.parameters().stop.stopStiffness();
  auto bend = [&](double angle) { return hinge.evaluate((Vector6d() << angle, 0, 0, 0, 0, 0).finished()); };
  EXPECT_FALSE(bend(std::nextafter(limit, 0.0)).stop_x.engaged);
  const HingeResponse at = bend(limit);
  EXPECT_TRUE(at.stop_x.engaged);
  EXPECT_EQ(at.stop_x.penetration, 0.0);
  EXPECT_DOUBLE_EQ(at.force[kBendX], -k_b * limit);  // continuous moment at the limit
  EXPECT_DOUBLE_EQ(at.tangent(kBendX, kBendX), k_b + k_stop);
  const HingeResponse beyond = bend(-(limit + 0.1 * kDeg));
  EXPECT_TRUE(beyond.stop_x.engaged);
  EXPECT_FALSE(beyond.stop_y.engaged);
  // measured 2.4e-18 (rounding), about a tenth of the tolerance
  EXPECT_NEAR(beyond.stop_x.penetration, 0.1 * kDeg, 3e-17);
  // measured 2.3e-13 (rounding), about a tenth of the tolerance
  EXPECT_NEAR(beyond.force[kBendX], k_b * (limit + 0.1 * kDeg) + k_stop * 0.1 * kDeg, 3e-12);
}

TEST(HingeModel, TangentMatchesFiniteDifferences) {
  const HingeModel hinge = HingeModel::paperDefault();
  Vector6d d;
  d << 2.6 * kDeg, 1.0 * kDeg, 1e-4, 1e-7, -2e-7, 5e-6;  // x beyond the stop
  const HingeResponse r = hinge.evaluate(d);
  for (int k = 0; k < 6; ++k) {
    const double h = k < 3 ? 1e-7 : 1e-10;
    Vector6d plus = d, minus = d;
    plus[k] += h;
    minus[k] -= h;
    const Vector6d column = -(hinge.evaluate(plus).force - hinge.evaluate(minus).force) / (2 * h);
    // The law is piecewise linear away from the stop, so differences are exact up to rounding
    // of forces near 3e8·5e-6 = 1.6e3 N: relative 1e-9 of the largest entry.
    EXPECT_LT((column - r.tangent.col(k)).cwiseAbs().maxCoeff(), 1e-6 * r.tangent.cwiseAbs().maxCoeff()) << k;
  }
}

TEST(HingeModel, StressCombinesBendingAxialAndTorsion) {
  const HingeModel hinge = HingeModel::paperDefault();
  const StressParameters& s = hinge.parameters().stress.parameters();
  Vector6d d = Vector6d::Zero();
  d[kBendY] = 1.0 * kDeg;
  d[kTorsion] = 0.01;
  d[kAxial] = 1e-5;  // stretched
  const HingeResponse r = hinge.evaluate(d);
  const double bending = 574e6 * 1.0 / 2.5;
  const double axial = 3.15e8 * 1e-5 / s.throat_area;
  const double shear = 7.7e2 * 0.01 / s.torsion_section_modulus;
  EXPECT_NEAR(r.von_mises, std::sqrt(std::pow(bending + axial, 2) + 3 * shear * shear), 1e-3);  // measured exactly 0; the tolerance allows for rounding of the value
}

TEST(HingeModel, InvalidStopAndStressParametersAreReported) {
  try {
    MechanicalStop(0.0, -1.0);
    FAIL();
  } catch (const InvalidHinge& e) {
    EXPECT_THAT(e.problems(), ElementsAre("stop limit = 0 rad: must lie between 0 and 90 deg",
                                          "stop stiffness = -1 N·m/rad: must be positive and finite"));
  }
  try {
    StressModel(StressParameters{});
    FAIL();
  } catch (const InvalidHinge& e) {
    EXPECT_EQ(e.problems().size(), 5u);
    EXPECT_EQ(e.problems()[3], "throat area = 0 m²: must be positive and finite");
  }
}

TEST(Pivot, IdealPivotIsAPlainRotationOfPointF) {
  // Fig. 5: F at OF = 64.1 mm on the hinge axis, turned about the two bending axes.
  for (double a : {-2.5, -1.0, 0.0, 1.5, 2.5}) {
    for (double b : {-2.5, 0.0, 2.0}) {
      const Eigen::Vector3d F = checkPointPosition(PivotDrift{}, a * kDeg, b * kDeg);
      const Eigen::Vector3d plain = Eigen::AngleAxisd(a * kDeg, Eigen::Vector3d::UnitX()) *
                                    (Eigen::AngleAxisd(b * kDeg, Eigen::Vector3d::UnitY()) *
                                     Eigen::Vector3d(0, 0, 64.1e-3));
      // Two rotation products of rounded trig values: a few ulp of 0.064 m (1.4e-17 each).
      EXPECT_LT((F - plain).norm(), 1e-16);
      EXPECT_NEAR(F.norm(), 64.1e-3, 1e-16);  // F stays on its sphere about O
    }
  }
  const Eigen::Vector3d F = checkPointPosition(PivotDrift{}, 2.5 * kDeg, 0.0);
  // 2.797 mm sideways; measured 4.3e-19 (rounding), about a tenth of the tolerance
  EXPECT_NEAR(F.y(), -64.1e-3 * std::sin(2.5 * kDeg), 5e-18);
  EXPECT_NEAR(F.z(), 64.1e-3 * std::cos(2.5 * kDeg), 1e-16);  // measured 1.4e-17 (rounding)
}

TEST(Pivot, DriftMovesTheCentreLinearlyWithTheAngle) {
  const PivotDrift drift{1e-3, 2e-3};  // 1 mm/rad along, 2 mm/rad across
  const double a = 2.0 * kDeg;
  const Eigen::Vector3d shift = checkPointPosition(drift, a, 0.0) - checkPointPosition(PivotDrift{}, a, 0.0);
  // The shift is a difference of two positions near 0.064 m: rounding ~1e-17.
  EXPECT_NEAR(shift.x(), 0.0, 1e-16);
  EXPECT_NEAR(shift.y(), -2e-3 * a, 1e-16);  // toward the side the leg tilts to
  EXPECT_NEAR(shift.z(), 1e-3 * a, 1e-16);
  EXPECT_EQ(pivotPosition(drift, 0.0, 0.0), Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace hexbench::hinge
