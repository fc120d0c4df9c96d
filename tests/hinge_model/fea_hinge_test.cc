// The hinge FEA pipeline end to end (issue 27): gmsh and ccx run as programs. Skipped, saying so,
// on a machine without them (dev.sh installs Debian's gmsh and calculix-ccx for the tests).
#include "hinge_model/fea_hinge.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include <Eigen/LU>

#include "common/units.h"

namespace hexbench::hinge {
namespace {

constexpr double kMm = units::kMm;

HingeGeometry defaultNotch() {
  HingeGeometry g;
  g.radius = 5 * kMm;
  g.throat = 1 * kMm;
  g.width = 10 * kMm;
  g.thickness = 11 * kMm;
  g.land = 5 * kMm;
  return g;
}

bool toolsMissing() {
  try {
    (void)findFeaTools();
    return false;
  } catch (const FeaUnavailable& e) {
    std::printf("skipped: %s\n", e.what());
    return true;
  }
}

void print(const FeaLevelResult& l) {
  const Matrix6d K = l.compliance.inverse();
  std::printf("level %d: %.0f nodes (estimated %.0f), %.0f tetrahedra, mesh %.1f s, solve %.1f s, asymmetry %.2g\n", l.level, l.nodes,
              l.estimated_nodes, l.tetrahedra, l.mesh_seconds, l.solve_seconds, l.asymmetry);
  std::printf("  K diagonal: %.6g %.6g %.6g N m/rad, %.6g %.6g %.6g N/m; stress per N m %.6g %.6g %.6g Pa\n", K(0, 0), K(1, 1), K(2, 2),
              K(3, 3), K(4, 4), K(5, 5), l.unit_moment_stress(0), l.unit_moment_stress(1), l.unit_moment_stress(2));
}

TEST(FeaHinge, TheDefaultNotchConvergesAndMeetsItsChecks) {
  if (toolsMissing()) GTEST_SKIP() << "gmsh or ccx not installed";
  FeaSettings settings;
  settings.level = 4;
  FeaHingeResult r;
  try {
    r = analyseHinge(defaultNotch(), material17_4PH(), 2.5 * units::kDeg, settings);
  } catch (const FeaFailed& e) {
    FAIL() << e.what() << "\n" << e.logTail();
  }
  for (const FeaLevelResult& l : r.levels) print(l);
  for (const FeaConvergence& c : r.convergence)
    std::printf("%s: order %.2f, extrapolated %.6g %s, error %.3g %%\n", c.quantity.c_str(), c.order, c.extrapolated, c.unit.c_str(),
                100 * c.error);
  const Matrix6d& B = r.beam_compliance;
  std::printf("FE / beam compliance:");
  for (int k = 0; k < 6; ++k) std::printf(" %.4f", r.compliance(k, k) / B(k, k));
  std::printf("\nstop stress %.4g MPa, Kt %.4f, bending centre %.4g mm, elastic centre %.4g %.4g %.4g mm\n", r.stop_stress_x / 1e6,
              r.stress_concentration_x, r.bending_centre_x / kMm, r.elastic_centre.x() / kMm, r.elastic_centre.y() / kMm,
              r.elastic_centre.z() / kMm);
  EXPECT_GT(r.stress_concentration_x, 1.0);
  EXPECT_LT(r.stress_concentration_x, 1.2);
}

}  // namespace
}  // namespace hexbench::hinge
