// What the compliant-model kinds share (sim/kinds/table3_moves.h): the Table 3 worst of four,
// a move checked against the requirements, one move summarised, and the plot title of a hexapod.
#include "sim/kinds/table3_moves.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/paper.h"
#include "common/units.h"
#include "sim/config/hexapod_reader.h"
#include "sim/config/requirements_reader.h"

namespace hexbench::sim {
namespace {

using kinematics::Vector6d;

const std::string kHexapod = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/hexapod.yaml";

MoveResult move(double error_um, double error_arcsec, double parasitic_um, double parasitic_arcsec, double safety) {
  MoveResult r;
  r.converged = true;
  r.error_um = error_um;
  r.error_arcsec = error_arcsec;
  r.parasitic_um = parasitic_um;
  r.parasitic_arcsec = parasitic_arcsec;
  r.min_safety_factor = safety;
  return r;
}

// Translation moves give the error in um and the parasitic rotation; rotation moves the error in
// arcsec and the parasitic translation; each the largest, the safety factor the smallest.
TEST(Table3Moves, TheWorstOfFourTakesEachFigureFromItsOwnMoves) {
  Table3Worst w;
  w.add(0, move(3.0, NAN, 0.0, 0.2, 2.0));
  w.add(2, move(4.5, NAN, 0.0, 0.1, 1.8));
  w.add(3, move(NAN, 0.5, 1.1, 0.0, 3.0));
  w.add(5, move(NAN, 0.3, 1.2, 0.0, 2.5));
  EXPECT_DOUBLE_EQ(w.translationError(), 4.5);
  EXPECT_DOUBLE_EQ(w.parasiticRotation(), 0.2);
  EXPECT_DOUBLE_EQ(w.rotationError(), 0.5);
  EXPECT_DOUBLE_EQ(w.parasiticTranslation(), 1.2);
  EXPECT_DOUBLE_EQ(w.min_safety_factor, 1.8);
  // Per commanded axis: the move's own figure, NaN for a move not added.
  EXPECT_DOUBLE_EQ(w.of(Quantity::kTranslationError, 2), 4.5);
  EXPECT_DOUBLE_EQ(w.of(Quantity::kParasiticRotation, 0), 0.2);
  EXPECT_TRUE(std::isnan(w.of(Quantity::kTranslationError, 1)));
  EXPECT_DOUBLE_EQ(w.of(Quantity::kParasiticTranslation, -1), 1.2);
}

// The default hexapod's file declares the paper's Table 3 figures (common/paper.h, written
// independently of the file) as its requirements, per load case and move kind.
TEST(Table3Moves, TheDefaultHexapodRequiresThePapersTable3Figures) {
  const Requirements r = loadHexapodConfig(kHexapod).requirements;
  Vector6d x = Vector6d::Zero(), alpha = Vector6d::Zero();
  x[0] = 1e-3;
  alpha[3] = 1e-3;
  EXPECT_DOUBLE_EQ(moveBounds(r, LoadCase::kPlatformAlone, x).um, paper::kTranslationMoveError.value);
  EXPECT_DOUBLE_EQ(moveBounds(r, LoadCase::kPlatformAlone, x).arcsec, paper::kTranslationMoveParasitic.value);
  EXPECT_DOUBLE_EQ(moveBounds(r, LoadCase::kWithPayload, x).um, paper::kTranslationMoveErrorLoaded.value);
  EXPECT_DOUBLE_EQ(moveBounds(r, LoadCase::kWithPayload, x).arcsec, paper::kTranslationMoveParasiticLoaded.value);
  EXPECT_DOUBLE_EQ(moveBounds(r, LoadCase::kPlatformAlone, alpha).um, paper::kRotationMoveParasitic.value);
  EXPECT_DOUBLE_EQ(moveBounds(r, LoadCase::kPlatformAlone, alpha).arcsec, paper::kRotationMoveError.value);
  EXPECT_DOUBLE_EQ(moveBounds(r, LoadCase::kWithPayload, alpha).um, paper::kRotationMoveParasiticLoaded.value);
  EXPECT_DOUBLE_EQ(moveBounds(r, LoadCase::kWithPayload, alpha).arcsec, paper::kRotationMoveErrorLoaded.value);
  EXPECT_EQ(r.find(Quantity::kLateralStiffness, LoadCase::kWithPayload)->reported(), paper::kRequiredLateralStiffness.value);
  EXPECT_EQ(r.find(Quantity::kHingeSafetyFactor, LoadCase::kPlatformAlone)->reported(), paper::kRequiredSafetyFactor.value);
  EXPECT_EQ(r.reference(ReferenceId::kLateralStiffnessSimulated)->reported(), paper::kSimulatedLateralStiffness.value);
}

// A single-axis move is checked as Table 3 bounds it: its error along the axis and the largest
// of the other kind's components; the components of its own kind it does not command are free.
TEST(Table3Moves, ASingleAxisMoveIsCheckedAsTable3BoundsIt) {
  const Requirements r = loadHexapodConfig(kHexapod).requirements;
  Vector6d z = Vector6d::Zero();
  z[2] = 6e-3;
  Vector6d error = Vector6d::Zero();
  error[2] = 3.9 * units::kUm;        // within 4.0
  error[0] = 50 * units::kUm;         // an uncommanded translation: not bounded for a translation move
  error[4] = 0.59 * units::kArcsec;   // within 0.6
  MoveVerdict v = checkMove(r, LoadCase::kPlatformAlone, z, error);
  ASSERT_EQ(v.checks.size(), 2u);
  EXPECT_TRUE(v.met()) << v.failures();
  EXPECT_EQ(v.text(), "yes");
  error[5] = -0.61 * units::kArcsec;  // the largest rotation, now beyond 0.6
  v = checkMove(r, LoadCase::kPlatformAlone, z, error);
  EXPECT_FALSE(v.met());
  EXPECT_EQ(v.checks[1].axis, 5);
  EXPECT_NEAR(v.checks[1].measured, 0.61, 1e-12);
  EXPECT_THAT(v.failures(), ::testing::HasSubstr("parasitic rotation 0.61 arcsec > 0.6 arcsec"));
  // With the payload the bounds are the loaded ones: 17.2 um and 0.65 arcsec.
  EXPECT_TRUE(checkMove(r, LoadCase::kWithPayload, z, error).met());
}

// A combined move: each commanded axis its error requirement; the uncommanded rotations the
// tightest parasitic-rotation requirement of the commanded translations, the uncommanded
// translations that of the commanded rotations. Per-axis requirements pick their axis.
TEST(Table3Moves, ACombinedMoveIsCheckedOnEveryAxisItCommands) {
  YamlDocument doc = YamlDocument::parse(
      "requirements:\n"
      "  translation_error_max_um: [1, 2, 3]\n"
      "  parasitic_rotation_max_arcsec: [0.5, 0.4, 0.9]\n"
      "  rotation_error_max_arcsec: 1.0\n"
      "  parasitic_translation_max_um: 7\n",
      "r.yaml");
  YamlMap root = doc.root();
  const Requirements r = readRequirements(doc, root);
  ASSERT_TRUE(doc.problems().empty());
  Vector6d move = Vector6d::Zero();
  move[0] = 1e-3;   // x
  move[2] = -1e-3;  // z
  move[3] = 1e-4;   // alpha
  Vector6d error = Vector6d::Zero();
  error[0] = 0.9 * units::kUm, error[1] = 6.9 * units::kUm, error[2] = 2.9 * units::kUm;
  error[3] = 0.95 * units::kArcsec, error[4] = 0.45 * units::kArcsec, error[5] = 0.1 * units::kArcsec;
  const MoveVerdict v = checkMove(r, LoadCase::kWithPayload, move, error);
  // x, z, alpha along; beta/gamma against min(0.5, 0.9); y against 7.
  ASSERT_EQ(v.checks.size(), 5u);
  EXPECT_TRUE(v.met()) << v.failures();
  // beta 0.55 arcsec is within the z moves' 0.9 but not the x moves' 0.5: the tightest applies.
  error[4] = 0.55 * units::kArcsec;
  const MoveVerdict tighter = checkMove(r, LoadCase::kWithPayload, move, error);
  EXPECT_FALSE(tighter.met());
  EXPECT_THAT(tighter.failures(), ::testing::HasSubstr("parasitic rotation of the x moves 0.55 arcsec > 0.5 arcsec"));
  // y 7.1 um is beyond alpha's parasitic-translation requirement of 7.
  error[4] = 0.45 * units::kArcsec, error[1] = 7.1 * units::kUm;
  EXPECT_THAT(checkMove(r, LoadCase::kWithPayload, move, error).failures(), ::testing::HasSubstr("parasitic translation"));
  EXPECT_DOUBLE_EQ(moveBounds(r, LoadCase::kWithPayload, move).um, 1.0);       // the tightest of x and z
  EXPECT_DOUBLE_EQ(moveBounds(r, LoadCase::kWithPayload, move).arcsec, 1.0);   // alpha's error
}

// One move on the real model, summarised: the commanded axis's error and the largest of the
// others, each in its unit, from the same pose error.
TEST(Table3Moves, AMoveIsSummarisedFromItsPoseError) {
  const CompliantModel model(loadHexapodConfig(kHexapod));
  ModelWorkspace workspace(model);
  const MoveResult r = solveMove(workspace, 3, 0.6 * units::kDeg, true);
  ASSERT_TRUE(r.converged) << r.status;
  EXPECT_DOUBLE_EQ(r.error_arcsec, std::abs(r.error[3]) / units::kArcsec);
  EXPECT_TRUE(std::isnan(r.error_um));
  EXPECT_DOUBLE_EQ(r.parasitic_um, std::max({std::abs(r.error[0]), std::abs(r.error[1]), std::abs(r.error[2])}) / units::kUm);
  EXPECT_DOUBLE_EQ(r.parasitic_arcsec, std::max(std::abs(r.error[4]), std::abs(r.error[5])) / units::kArcsec);
  EXPECT_GT(r.min_safety_factor, 1.0);
  EXPECT_EQ(workspace.counters().solves, 1);
}

// A plot title names the hexapod by its file, with only the characters a gnuplot string takes.
TEST(Table3Moves, TheHexapodIsTitledByItsFileName) {
  HexapodConfig c = loadHexapodConfig(kHexapod);
  EXPECT_EQ(hexapodTitle(c), "hexapod hexapod.yaml");
  c.source = "/somewhere/my `rm` hexapod.yaml";
  EXPECT_EQ(hexapodTitle(c), "hexapod my__rm__hexapod.yaml");
}

}  // namespace
}  // namespace hexbench::sim
