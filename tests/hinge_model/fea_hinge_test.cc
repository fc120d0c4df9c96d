// The hinge FEA pipeline end to end (issue 27): gmsh and ccx run as programs. Skipped, saying so,
// on a machine without them (dev.sh installs Debian's gmsh and calculix-ccx for the tests).
#include "hinge_model/fea_hinge.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <filesystem>
#include <tuple>

#include <Eigen/LU>

#include "common/units.h"
#include "tests/hinge_model/closed_forms_references.h"
#include "tests/hinge_model/test_geometries.h"

namespace hexbench::hinge {
namespace {

constexpr double kMm = units::kMm;
using testing::defaultNotch;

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
  const Matrix6d K = l.compliance.cwiseInverse();  // each term alone: 1/C_kk
  std::printf("level %d: %.0f nodes (estimated %.0f), %.0f tetrahedra, mesh %.1f s, solve %.1f s, asymmetry %.2g\n", l.level, l.nodes,
              l.estimated_nodes, l.tetrahedra, l.mesh_seconds, l.solve_seconds, l.asymmetry);
  std::printf("  1/C diagonal: %.6g %.6g %.6g N m/rad, %.6g %.6g %.6g N/m; stress per N m %.6g %.6g %.6g Pa\n", K(0, 0), K(1, 1), K(2, 2),
              K(3, 3), K(4, 4), K(5, 5), l.unit_moment_stress(0), l.unit_moment_stress(1), l.unit_moment_stress(2));
}

TEST(FeaHinge, TheDefaultNotchConvergesAndMeetsItsChecks) {
  if (toolsMissing()) GTEST_SKIP() << "gmsh or ccx not installed";
  FeaSettings settings;
  settings.level = 3;  // coarse for CI (levels 1 to 3); the default level is measured apart
  settings.coarser_levels = 2;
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
  // References of this test's own at level 3 (the quarter model; gmsh 4.8.4, ccx 2.20, measured
  // 2026-12-21), held to 1 %: a mesh changes with gmsh's version by more than the solver's error.
  const Matrix6d& C = r.compliance;
  EXPECT_NEAR(1.0 / C(kBendX, kBendX) / 62.9014, 1.0, 0.01);
  EXPECT_NEAR(1.0 / C(kAxial, kAxial) / 2.92364e8, 1.0, 0.01);
  EXPECT_NEAR(1.0 / C(kTorsion, kTorsion) / 342.956, 1.0, 0.01);
  EXPECT_NEAR(r.stop_stress_x / 1652e6, 1.0, 0.01);
  // Symmetric about O: the bend turns about O and the elastic centre is O (measured 1.2e-3 mm for
  // both; held to 10 times that).
  EXPECT_LT(std::abs(r.bending_centre_x), 0.012 * kMm);
  EXPECT_LT(r.elastic_centre.norm(), 0.012 * kMm);
  // The study says how far it is from converged: bending converges monotonically (order 3.0 from
  // levels 1-3); bending and axial are within 1 % of the fit's extrapolation (measured 0.27 % and
  // 0.007 %; the axial's last three do not approach monotonically).
  ASSERT_GE(r.convergence.size(), 6u);
  EXPECT_TRUE(r.convergence[std::size_t(kBendX)].converging);
  for (const int k : {int(kBendX), int(kAxial)}) EXPECT_LT(r.convergence[std::size_t(k)].error, 0.01) << r.convergence[std::size_t(k)].quantity;
}

// The quarter model against the whole part's mesh made by mirroring the same quarter: one mesh,
// solved once with the planes' conditions and once whole. Every term of the compliance (relative
// to √(C_ii·C_jj)) and the unit moments' peak stresses agree to what ccx prints (7 digits): the
// symmetry classes, the planes' conditions and the quarter of the load are right.
TEST(FeaHinge, TheQuarterModelIsTheWholePartSolvedOnTheSameMesh) {
  if (toolsMissing()) GTEST_SKIP() << "gmsh or ccx not installed";
  for (const auto& [geometry, level] : {std::pair{defaultNotch(), 2}, std::pair{testing::twoAxisRod(), 1}}) {
    FeaSettings settings;
    FeaLevelResult quarter, whole;
    try {
      quarter = solveLevel(geometry, material17_4PH(), level, settings);
      settings.quarter = false;
      whole = solveLevel(geometry, material17_4PH(), level, settings);
    } catch (const FeaFailed& e) {
      FAIL() << e.what() << "\n" << e.logTail();
    }
    print(quarter);
    print(whole);
    double worst = 0.0;
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c)
        worst = std::max(worst, std::abs(quarter.compliance(r, c) - whole.compliance(r, c)) /
                                    std::sqrt(whole.compliance(r, r) * whole.compliance(c, c)));
    std::printf("%s: largest difference of the compliance %.3g, of the stresses %.3g\n", geometry.kindName(), worst,
                (quarter.unit_moment_stress - whole.unit_moment_stress).cwiseQuotient(whole.unit_moment_stress).cwiseAbs().maxCoeff());
    // Mirrored: four copies with the planes' nodes shared, so fewer than four quarters' nodes and
    // (the planes' nodes being a small share) more than three.
    EXPECT_GT(whole.nodes, 3 * quarter.nodes);
    EXPECT_LT(whole.nodes, 4 * quarter.nodes);
    EXPECT_LT(worst, 1e-5);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(quarter.unit_moment_stress(k) / whole.unit_moment_stress(k), 1.0, 1e-5) << k;
  }
}

// Beam theory of a uniform bar of length L clamped at one end, its other end rigid, the wrench at
// its middle O: θ = M·L/(E·I) and L/(G·J), u_z = F·L/(E·A), and under a force at O the bending of
// a moment that changes sign at O with Timoshenko's shear, u = F·(L³/(12·E·I) + L/(κ·G·A)), with
// Cowper's shear coefficients κ = 10(1+ν)/(12+11ν) for a rectangle and 6(1+ν)/(7+6ν) for a circle.
// Built here from the section alone, apart from the pipeline's beam model.
Vector6d beamTheory(double L, double A, double Ix, double Iy, double J, double kappa, const Material& m) {
  const double E = m.youngs_modulus, G = m.shearModulus();
  Vector6d c;
  c << L / (E * Ix), L / (E * Iy), L / (G * J), L * L * L / (12 * E * Iy) + L / (kappa * G * A),
      L * L * L / (12 * E * Ix) + L / (kappa * G * A), L / (E * A);
  return c;
}

// Saint-Venant's torsion constant of a b × h rectangle (h ≤ b) by its series.
double rectangleTorsion(double b, double h) {
  double sum = 0.0;
  for (int n = 1; n < 200; n += 2) sum += std::tanh(n * units::kPi * b / (2 * h)) / std::pow(n, 5);
  return b * h * h * h / 3.0 * (1.0 - 192.0 / std::pow(units::kPi, 5) * h / b * sum);
}

// A plain prism and a plain cylinder between the same clamp and tie as every hinge, at the default
// level, against beam theory: bending, axial and torsion within 1 %, the translation under a
// force at O within 1 %, and the stress of a pure moment M·c/I in the middle. (At 200 mm the
// shear's part of that translation is under 1 %, so this does not test κ itself: Cowper's or 5/6
// move it by 2e-4.)
TEST(FeaHinge, PlainBarsAgreeWithBeamTheory) {
  if (toolsMissing()) GTEST_SKIP() << "gmsh or ccx not installed";
  const Material steel = material17_4PH();
  const double nu = steel.poisson_ratio;
  HingeGeometry prism;
  prism.kind = HingeGeometry::Kind::kPlainPrism;
  prism.width = 10 * kMm;
  prism.thickness = 6 * kMm;
  prism.land = 100 * kMm;  // 200 mm long
  HingeGeometry cylinder;
  cylinder.kind = HingeGeometry::Kind::kPlainCylinder;
  cylinder.thickness = 8 * kMm;
  cylinder.land = 100 * kMm;
  const double b = prism.width, h = prism.thickness, D = cylinder.thickness, L = 200 * kMm;
  const Vector6d prism_beam = beamTheory(L, b * h, b * h * h * h / 12, h * b * b * b / 12, rectangleTorsion(b, h),
                                         10 * (1 + nu) / (12 + 11 * nu), steel);
  const double I = units::kPi * std::pow(D, 4) / 64;
  const Vector6d cylinder_beam = beamTheory(L, units::kPi * D * D / 4, I, I, 2 * I, 6 * (1 + nu) / (7 + 6 * nu), steel);
  for (const auto& [bar, beam, c] : {std::tuple{prism, prism_beam, h / 2}, std::tuple{cylinder, cylinder_beam, D / 2}}) {
    FeaLevelResult l;
    try {
      l = solveLevel(bar, steel, kDefaultFeaLevel, FeaSettings{});
    } catch (const FeaFailed& e) {
      FAIL() << e.what() << "\n" << e.logTail();
    }
    print(l);
    std::printf("%s, FE / beam theory:", bar.kindName());
    for (int k = 0; k < 6; ++k) std::printf(" %.5f", l.compliance(k, k) / beam(k));
    const double stress_ratio = l.unit_moment_stress(0) / (c / (bar.kind == HingeGeometry::Kind::kPlainPrism ? b * h * h * h / 12 : I));
    std::printf("; stress %.5f\n", stress_ratio);
    // The 1 %. What is left is the ends' restraint, which beam theory does not have
    // (measured 2026-12-21, FE / beam compliance): the clamp's hold on Poisson's contraction
    // (axial 0.998, bending 0.998-0.999), the moment's largest at the ends under a force (shear
    // terms 0.994-0.996), and in the prism's torsion the warping held at both ends (0.992; 0.982 at
    // 80 mm long: an end effect, ∝ 1/L).
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(l.compliance(k, k) / beam(k), 1.0, 0.01) << bar.kindName() << " " << coordinateName(k);
    EXPECT_NEAR(stress_ratio, 1.0, 0.01) << bar.kindName();  // measured 0.99999 and 1.0024
    // A cylinder does not warp: its torsion is Saint-Venant's (measured within 5e-6).
    if (bar.round()) {
      EXPECT_NEAR(l.compliance(kTorsion, kTorsion) / beam(kTorsion), 1.0, 1e-4);
    }
  }
}

// Linear: half the load, half the displacements. The compliance and the stress per unit load come
// out the same to what ccx prints (measured 3.4e-7 in the compliance, held to 1e-6).
TEST(FeaHinge, HalvingTheLoadHalvesTheDisplacement) {
  if (toolsMissing()) GTEST_SKIP() << "gmsh or ccx not installed";
  FeaSettings settings;
  FeaLevelResult unit, half;
  try {
    unit = solveLevel(defaultNotch(), material17_4PH(), 2, settings);
    settings.load = 0.5;
    half = solveLevel(defaultNotch(), material17_4PH(), 2, settings);
  } catch (const FeaFailed& e) {
    FAIL() << e.what() << "\n" << e.logTail();
  }
  double worst = 0.0;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c)
      worst = std::max(worst, std::abs(unit.compliance(r, c) - half.compliance(r, c)) / std::sqrt(unit.compliance(r, r) * unit.compliance(c, c)));
  std::printf("largest difference per unit load: %.3g\n", worst);
  EXPECT_LT(worst, 1e-6);
  // The .frd prints stresses to 6 digits (E12.5): measured within 2.6e-6, held to 3e-5.
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(half.unit_moment_stress(k) / unit.unit_moment_stress(k), 1.0, 3e-5);
}

// A stand-in for ccx on PATH (a script of the test's own, run as a program like the real one): it
// says the real version and then does what ccx is known to do wrong without saying so.
class FakeCcx {
 public:
  explicit FakeCcx(const std::string& behaviour) {
    std::string name = (std::filesystem::temp_directory_path() / "hexbench_fake_ccx_XXXXXX").string();
    if (mkdtemp(name.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    folder_ = name;
    std::ofstream script(folder_ / "ccx");
    script << "#!/bin/sh\nif [ \"$1\" = -v ]; then echo 'This is Version 2.20'; exit 0; fi\n" << behaviour << "\n";
    script.close();
    std::filesystem::permissions(folder_ / "ccx", std::filesystem::perms::owner_all);
    const char* path = std::getenv("PATH");
    saved_ = path != nullptr ? path : "";
    ::setenv("PATH", (folder_.string() + ":" + saved_).c_str(), 1);
  }
  ~FakeCcx() {
    ::setenv("PATH", saved_.c_str(), 1);
    std::filesystem::remove_all(folder_);
  }

 private:
  std::filesystem::path folder_;
  std::string saved_;
};

std::string failureOf(const std::string& behaviour) {
  const FakeCcx fake(behaviour);
  FeaSettings settings;
  try {
    (void)solveLevel(defaultNotch(), material17_4PH(), 1, settings);
  } catch (const FeaFailed& e) {
    return e.what();
  }
  return "";
}

// closed_forms_fea_test holds level-4 FE results of the notch over t/R (closed_forms_references.h):
// they stay the pipeline's. The t/R = 0.4 notch solved again (3 s) is within 1 % of them in every
// stored term (meshes change with gmsh's version; measured identical on this machine: ccx writes seven
// digits, as they are stored).
TEST(FeaHinge, TheStoredLevelFourResultsAreWhatThePipelineGives) {
  if (toolsMissing()) GTEST_SKIP() << "gmsh or ccx not installed";
  const testing::FeReference stored = testing::notchReferences()[3];
  ASSERT_EQ(stored.throat_over_radius, 0.4);
  FeaLevelResult l;
  try {
    l = solveLevel(testing::notchAtRatio(0.4), material17_4PH(), 4, FeaSettings{});
  } catch (const FeaFailed& e) {
    FAIL() << e.what() << "\n" << e.logTail();
  }
  print(l);
  double worst = 0.0;
  for (int k = 0; k < 6; ++k) {
    worst = std::max(worst, std::abs(l.compliance(k, k) / stored.compliance(k) - 1.0));
    EXPECT_NEAR(l.compliance(k, k) / stored.compliance(k), 1.0, 0.01) << coordinateName(k);
  }
  EXPECT_NEAR(l.unit_moment_stress(0) / stored.stress_per_moment, 1.0, 0.01);
  std::printf("stored level-4 results, largest difference: %.3e\n", worst);
}

// ccx exits 0 on a missing include (an *ERROR in its log, an empty .dat), 0 on a singular model
// (displacements of 1e10) and 201 on warnings: none of them gives a stiffness.
TEST(FeaHinge, NothingTheSolverSaysIsTakenUnchecked) {
  if (toolsMissing()) GTEST_SKIP() << "gmsh or ccx not installed";
  using ::testing::HasSubstr;
  EXPECT_THAT(failureOf("echo ' *ERROR in readinput: cannot open file'; : > job.dat; : > job.frd; exit 0"), HasSubstr("ccx failed (exit 0)"));
  EXPECT_THAT(failureOf("echo 'warning only'; exit 201"), HasSubstr("ccx failed (exit 201)"));
  EXPECT_THAT(failureOf(": > job.frd; exit 0"), HasSubstr("no job.dat was written"));
  // Six blocks of displacements of 1e10, each load moving only along itself, as a model without
  // support gives: symmetric and positive definite, and 1e13 times the beam model's compliance.
  const std::string singular =
      "ref=$(grep -A1 '^\\*NODE, NSET=REFS' job.inp | tail -1 | cut -d, -f1); rot=$((ref + 1)); : > job.dat; : > job.frd; "
      "grep -A1 '^\\*CLOAD' job.inp | grep -v -e CLOAD -e '^--' | while IFS=', ' read node dof one; do "
      "case $dof in 1) x='1E+10 0 0';; 2) x='0 1E+10 0';; *) x='0 0 1E+10';; esac; r='0 0 0'; t='0 0 0'; "
      "if [ $node = $rot ]; then t=$x; else r=$x; fi; "
      "printf ' displacements (vx,vy,vz) for set REFS and time 1\\n\\n %d %s\\n %d %s\\n' $ref \"$r\" $rot \"$t\" >> job.dat; "
      "printf ' -4  STRESS      6    1\\n' >> job.frd; "
      "seq 1 $((ref - 1)) | awk '{printf \" -1%10d 1.00000E+06 0.00000E+00 0.00000E+00 0.00000E+00 0.00000E+00 0.00000E+00\\n\", $1}' >> job.frd; "
      "printf ' -3\\n' >> job.frd; done; exit 0";
  EXPECT_THAT(failureOf(singular), HasSubstr("outside a factor of 2"));
  // Stress blocks that hold no node of the notches: no stress is handed out as zero.
  std::string unstressed = singular;
  unstressed.replace(unstressed.find("seq 1 $((ref - 1))"), 18, "seq $ref $ref");
  EXPECT_THAT(failureOf(unstressed), HasSubstr("a stress block without a node in the notches"));
}

}  // namespace
}  // namespace hexbench::hinge
