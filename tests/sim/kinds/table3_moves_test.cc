// What the compliant-model kinds share (sim/kinds/table3_moves.h): the Table 3 worst of four,
// the paper's bounds, one move summarised, and the plot title of a hexapod.
#include "sim/kinds/table3_moves.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/paper.h"
#include "common/units.h"
#include "sim/config/hexapod_reader.h"

namespace hexbench::sim {
namespace {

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
  EXPECT_DOUBLE_EQ(w.translation_error_um, 4.5);
  EXPECT_DOUBLE_EQ(w.parasitic_rotation_arcsec, 0.2);
  EXPECT_DOUBLE_EQ(w.rotation_error_arcsec, 0.5);
  EXPECT_DOUBLE_EQ(w.parasitic_translation_um, 1.2);
  EXPECT_DOUBLE_EQ(w.min_safety_factor, 1.8);
}

TEST(Table3Moves, ThePapersBoundsPerLoadAndMove) {
  EXPECT_DOUBLE_EQ(paperBound(false, true).um, paper::kTranslationMoveError.value);
  EXPECT_DOUBLE_EQ(paperBound(false, true).arcsec, paper::kTranslationMoveParasitic.value);
  EXPECT_DOUBLE_EQ(paperBound(true, true).um, paper::kTranslationMoveErrorLoaded.value);
  EXPECT_DOUBLE_EQ(paperBound(false, false).um, paper::kRotationMoveParasitic.value);
  EXPECT_DOUBLE_EQ(paperBound(true, false).arcsec, paper::kRotationMoveErrorLoaded.value);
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
