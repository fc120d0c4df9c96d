#include "kinematics/geometry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "kinematics/inverse_kinematics.h"
#include "tests/kinematics/reference_geometry.h"

namespace hexbench::kinematics {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using testing::referenceActuator;
using testing::referenceGeometry;
using testing::referenceSymmetric;

std::vector<std::string> problemsOf(const SymmetricParameters& s, const ActuatorParameters& a) {
  try {
    HexapodGeometry::fromSymmetric(s, a);
  } catch (const InvalidGeometry& e) {
    return e.problems();
  }
  return {};
}

std::vector<std::string> problemsOf(const ExplicitParameters& e, const ActuatorParameters& a) {
  try {
    HexapodGeometry::fromCoordinates(e, a);
  } catch (const InvalidGeometry& error) {
    return error.problems();
  }
  return {};
}

ExplicitParameters explicitFromReference() {
  const HexapodGeometry g = referenceGeometry();
  ExplicitParameters e;
  for (int i = 0; i < kNumLegs; ++i) {
    const auto k = static_cast<std::size_t>(i);
    e.p_BoBi_B[k] = g.p_BoBi_B(i);
    e.p_PoAi_P[k] = g.p_PoAi_P(i);
    e.n_B[k] = g.n_B(i);
    e.j_P[k] = g.j_P(i);
  }
  e.home_pose = g.homePose();
  return e;
}

TEST(Geometry, SymmetricLayoutMatchesDesignFigures) {
  const HexapodGeometry g = referenceGeometry();
  EXPECT_DOUBLE_EQ(g.homePose()[2], 0.55);
  for (int i = 0; i < kNumLegs; ++i) {
    EXPECT_NEAR(g.p_BoBi_B(i).norm(), 0.55, 1e-15);  // measured exactly 0; the tolerance allows for rounding of the value
    EXPECT_NEAR(g.p_PoAi_P(i).norm(), 0.40, 1e-15);  // measured 5.6e-17 (rounding)
    EXPECT_DOUBLE_EQ(g.p_BoBi_B(i).z(), 0.0);
    const Eigen::Vector3d l0 = g.homePose().head<3>() + g.p_PoAi_P(i) - g.p_BoBi_B(i);
    // docs/physics.md: the leg stands 32.8° from vertical for this layout.
    // figure as printed; measured 2.0e-2
    EXPECT_NEAR(std::acos(l0.normalized().z()) / units::kDeg, 32.8, 0.05) << "leg " << i + 1;
    EXPECT_NEAR(g.homeLength(i), l0.norm(), 1e-15);  // measured exactly 0; the tolerance allows for rounding of the value
    // Hinge axes horizontal and perpendicular to the leg, n = j at home (θ_i0 = 0).
    EXPECT_NEAR(g.n_B(i).z(), 0.0, 1e-15);  // measured 4.7e-17 (rounding)
    EXPECT_NEAR(g.n_B(i).dot(l0), 0.0, 1e-15);  // measured 2.6e-17 (rounding)
    EXPECT_NEAR((g.n_B(i) - g.j_P(i)).norm(), 0.0, 1e-15);  // measured exactly 0; the tolerance allows for rounding of the value
    EXPECT_NEAR(g.homeTwist(i), 0.0, 1e-15);  // measured exactly 0; the tolerance allows for rounding of the value
  }
  // Base pair 1 is centred on x at ±10°, platform pairs at ±60° ∓ 10°.
  EXPECT_NEAR(std::atan2(g.p_BoBi_B(0).y(), g.p_BoBi_B(0).x()) / units::kDeg, -10.0, 1e-12);  // measured exactly 0; the tolerance allows for rounding of the value
  EXPECT_NEAR(std::atan2(g.p_BoBi_B(1).y(), g.p_BoBi_B(1).x()) / units::kDeg, 10.0, 1e-12);  // measured exactly 0; the tolerance allows for rounding of the value
  // measured 1.4e-14 (rounding), about a tenth of the tolerance
  EXPECT_NEAR(std::atan2(g.p_PoAi_P(0).y(), g.p_PoAi_P(0).x()) / units::kDeg, -50.0, 2e-13);
  // measured 1.4e-14 (rounding), about a tenth of the tolerance
  EXPECT_NEAR(std::atan2(g.p_PoAi_P(1).y(), g.p_PoAi_P(1).x()) / units::kDeg, 50.0, 2e-13);
  EXPECT_NEAR(std::atan2(g.p_PoAi_P(2).y(), g.p_PoAi_P(2).x()) / units::kDeg, 70.0, 1e-12);  // measured exactly 0; the tolerance allows for rounding of the value
}

TEST(Geometry, HingeFramesAreRotations) {
  const HexapodGeometry g = referenceGeometry();
  for (int i = 0; i < kNumLegs; ++i) {
    for (const Eigen::Matrix3d& R : {g.R_BHb(i), g.R_PHp(i)}) {
      // measured 4.4e-16 (rounding)
      EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-15);
      EXPECT_NEAR(R.determinant(), 1.0, 1e-15);  // measured 2.2e-16 (rounding)
    }
  }
}

TEST(Geometry, SymmetricParametersAreValidatedTogether) {
  SymmetricParameters s = referenceSymmetric();
  s.base_radius = -0.55;
  s.platform_radius = std::nan("");
  s.height = 0.0;
  s.base_pair_separation = 130.0 * units::kDeg;
  s.platform_pair_separation = 0.0;
  s.azimuth_offset = INFINITY;
  EXPECT_THAT(problemsOf(s, referenceActuator()),
              ElementsAre("base_radius = -550 mm: must be positive and finite",
                          "platform_radius = nan mm: must be positive and finite",
                          "height = 0 mm: must be positive and finite",
                          "base_pair_separation = 130 deg: must lie between 0 and 120 deg (pairs would overlap)",
                          "platform_pair_separation = 0 deg: must lie between 0 and 120 deg (pairs would overlap)",
                          "azimuth_offset = inf deg: must be finite"));
}

TEST(Geometry, ActuatorParametersAreValidatedTogether) {
  ActuatorParameters a = referenceActuator();
  a.screw_lead = 0.0;
  a.stroke_min = 1e-3;
  a.stroke_max = -2e-3;
  a.hinge_angle_limit = 95.0 * units::kDeg;
  EXPECT_THAT(problemsOf(referenceSymmetric(), a),
              ElementsAre("screw_lead = 0 mm: must be positive and finite",
                          "stroke_min = 1 mm: must be finite and at most 0 (home must lie inside the stroke)",
                          "stroke_max = -2 mm: must be finite and at least 0 (home must lie inside the stroke)",
                          "stroke_min = 1 mm and stroke_max = -2 mm: stroke_min must be below stroke_max",
                          "hinge_angle_limit = 95 deg: must lie between 0 and 90 deg"));
}

TEST(Geometry, ErrorTextListsEveryProblem) {
  SymmetricParameters s = referenceSymmetric();
  s.height = -1.0;
  s.base_radius = 0.0;
  try {
    HexapodGeometry::fromSymmetric(s, referenceActuator());
    FAIL() << "expected InvalidGeometry";
  } catch (const InvalidGeometry& e) {
    EXPECT_STREQ(e.what(),
                 "invalid hexapod geometry:\n  base_radius = 0 mm: must be positive and finite\n"
                 "  height = -1000 mm: must be positive and finite");
  }
}

TEST(Geometry, VerticalLegIsRejected) {
  SymmetricParameters s = referenceSymmetric();
  s.base_radius = s.platform_radius = 0.4;
  s.base_pair_separation = s.platform_pair_separation = 60.0 * units::kDeg;  // A_i above B_i
  const auto problems = problemsOf(s, referenceActuator());
  ASSERT_EQ(problems.size(), 6u);
  EXPECT_EQ(problems[0],
            "leg 1 is vertical at home, so a horizontal hinge axis perpendicular to it is not "
            "defined: give explicit coordinates and axes");
}

TEST(Geometry, ExplicitCoordinatesReproduceTheSymmetricHexapod) {
  const HexapodGeometry a = referenceGeometry();
  const HexapodGeometry b = HexapodGeometry::fromCoordinates(explicitFromReference(), referenceActuator());
  for (int i = 0; i < kNumLegs; ++i) {
    EXPECT_EQ(a.homeLength(i), b.homeLength(i));
    // Re-orthogonalising the given axes moves them by rounding only.
    EXPECT_LT((a.R_BHb(i) - b.R_BHb(i)).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((a.R_PHp(i) - b.R_PHp(i)).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(Geometry, ExplicitCoordinatesAreValidated) {
  ExplicitParameters e = explicitFromReference();
  e.p_BoBi_B[0].x() = NAN;
  e.n_B[1] = Eigen::Vector3d::Zero();
  e.j_P[2] = Eigen::Vector3d::UnitZ();
  e.n_B[3] = Eigen::Vector3d(e.n_B[3].x(), e.n_B[3].y(), 0.01);
  EXPECT_THAT(problemsOf(e, referenceActuator()),
              ElementsAre(HasSubstr("base hinge 1: centre (nan, "),
                          "base hinge 2: axis n (0, 0, 0) is zero or not finite",
                          HasSubstr("platform hinge 3: axis j is not perpendicular to the leg at home (j·l/|l| = 0.84"),
                          HasSubstr("base hinge 4: axis n is not perpendicular to the leg at home (n·l/|l| = 0.0084")));
}

// The same problems as data, for a reader to say each at its key: which part of which leg, which
// check, the value it found.
TEST(Geometry, ProblemsAreDataWithPartLegCheckAndValue) {
  ExplicitParameters e = explicitFromReference();
  e.p_BoBi_B[0].x() = NAN;
  e.j_P[2] = Eigen::Vector3d::UnitZ();
  e.p_PoAi_P[4] = e.p_BoBi_B[4] - e.home_pose.head<3>();
  std::vector<GeometryProblem> details;
  try {
    (void)HexapodGeometry::fromCoordinates(e, referenceActuator());
  } catch (const InvalidGeometry& error) {
    details = error.details();
    ASSERT_EQ(details.size(), error.problems().size());
    for (std::size_t k = 0; k < details.size(); ++k) EXPECT_EQ(details[k].message, error.problems()[k]);
  }
  ASSERT_EQ(details.size(), 3u);
  using Part = GeometryProblem::Part;
  using Check = GeometryProblem::Check;
  EXPECT_EQ(details[0].part, Part::kBaseCentre);
  EXPECT_EQ(details[0].check, Check::kNotFinite);
  EXPECT_EQ(details[0].leg, 1);
  EXPECT_EQ(details[1].part, Part::kPlatformAxis);
  EXPECT_EQ(details[1].check, Check::kNotPerpendicular);
  EXPECT_EQ(details[1].leg, 3);
  EXPECT_NEAR(std::abs(details[1].value), 0.84, 0.01);  // j·l/|l|, as the message says
  EXPECT_EQ(details[2].part, Part::kPlatformCentre);
  EXPECT_EQ(details[2].check, Check::kShortLeg);
  EXPECT_EQ(details[2].leg, 5);
  EXPECT_NEAR(details[2].value, 0.0, 1e-12);  // the leg's length at home, m
  // Two hinges at one point: said at the base joints when one of them is a base hinge.
  ExplicitParameters c = explicitFromReference();
  c.p_BoBi_B[1] = c.p_BoBi_B[0];
  try {
    (void)HexapodGeometry::fromCoordinates(c, referenceActuator());
    ADD_FAILURE() << "two base hinges at one point were accepted";
  } catch (const InvalidGeometry& error) {
    bool coincident = false;
    for (const GeometryProblem& p : error.details())
      if (p.check == Check::kCoincident) {
        coincident = true;
        EXPECT_EQ(p.part, Part::kBaseCentre);
        EXPECT_EQ(p.leg, 2);
      }
    EXPECT_TRUE(coincident);
  }
}

TEST(Geometry, NonFiniteExplicitInputIsRejected) {
  ExplicitParameters e = explicitFromReference();
  e.p_PoAi_P[5].z() = INFINITY;
  e.j_P[0].x() = NAN;
  EXPECT_THAT(problemsOf(e, referenceActuator()),
              ElementsAre(HasSubstr("platform hinge 1: axis j (nan, -0.803356, "),
                          "platform hinge 6: centre (0.136808, -0.375877, inf) m is not finite"));
  ExplicitParameters h = explicitFromReference();
  h.home_pose[3] = NAN;
  EXPECT_THAT(problemsOf(h, referenceActuator()), ElementsAre("home_pose: every component must be finite"));
}

TEST(Geometry, PlatformHingesAtTheOriginAreRejected) {
  ExplicitParameters e = explicitFromReference();
  for (auto& p : e.p_PoAi_P) p.setZero();
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    const Eigen::Vector3d l0 = e.home_pose.head<3>() - e.p_BoBi_B[i];
    e.n_B[i] = e.j_P[i] = Eigen::Vector3d::UnitZ().cross(l0).normalized();
  }
  const std::vector<std::string> problems = problemsOf(e, referenceActuator());
  ASSERT_EQ(problems.size(), 5u);  // legs 2 to 6, each with leg 1
  EXPECT_EQ(problems[0], "the platform hinge of leg 1 and the platform hinge of leg 2 coincide at (0, 0, 550) mm in B at home");
}

TEST(Geometry, CoincidentHingesAndSingularLayoutsAreRejected) {
  ExplicitParameters e = explicitFromReference();
  e.p_PoAi_P[4] = e.p_BoBi_B[4] - e.home_pose.head<3>();
  EXPECT_THAT(problemsOf(e, referenceActuator()),
              ElementsAre("leg 5: 0 mm long at home, shorter than 1 mm"));

  // All six legs through one line of the platform (at six distinct points): rotation about it
  // is free.
  ExplicitParameters s = explicitFromReference();
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    s.p_PoAi_P[i] = Eigen::Vector3d(0.0, 0.0, 0.0);
    s.p_PoAi_P[i].x() = ((i % 2 == 0) ? 0.3 : -0.3) + 0.01 * double(i);
  }
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    const Eigen::Vector3d l0 = s.home_pose.head<3>() + s.p_PoAi_P[i] - s.p_BoBi_B[i];
    s.n_B[i] = s.j_P[i] = Eigen::Vector3d::UnitZ().cross(l0).normalized();
  }
  EXPECT_THAT(problemsOf(s, referenceActuator()),
              ElementsAre(HasSubstr("the home pose is singular (inverse condition number of the Jacobian ")));
}

TEST(Geometry, Equation11FlipsABaseAxisThatPointsBackward) {
  ExplicitParameters e = explicitFromReference();
  e.n_B[2] = -e.n_B[2];  // θ_30 = 180°
  const HexapodGeometry flipped = HexapodGeometry::fromCoordinates(e, referenceActuator());
  const HexapodGeometry reference = referenceGeometry();
  // measured 6.8e-18 (rounding); a unit vector's components round at 1.1e-16, so 1e-15 is asserted
  EXPECT_LT((flipped.n_B(2) - reference.n_B(2)).norm(), 1e-15);
  EXPECT_NEAR(flipped.homeTwist(2), 0.0, 1e-15);  // measured exactly 0; the tolerance allows for rounding of the value
}

}  // namespace
}  // namespace hexbench::kinematics
