// The FEA pipeline's own files (issue 27), without gmsh or ccx: the script's guards, the mesh
// reader's reordering, the Jacobian check, the deck's cards and the readers of ccx's output.
#include "hinge_model/fea_files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/units.h"
#include "tests/hinge_model/test_geometries.h"

namespace hexbench::hinge {
namespace {

using ::testing::HasSubstr;
using testing::defaultNotch;

// One straight tetrahedron with its mid-side nodes, in gmsh's order (edges 01 12 20 03 32 13),
// and the two end faces as 6-node triangles on the physical surfaces 1 (FIX) and 2 (TIE).
std::string oneTetrahedron(bool turned_inside_out) {
  std::string nodes =
      "1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 0.5 0 0\n6 0.5 0.5 0\n7 0 0.5 0\n8 0 0 0.5\n9 0 0.5 0.5\n10 0.5 0 0.5\n";
  const std::string corners = turned_inside_out ? "2 1 3 4 5 7 6 10 9 8" : "1 2 3 4 5 6 7 8 9 10";
  return "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n3\n2 1 \"FIX\"\n2 2 \"TIE\"\n3 3 \"SOLID\"\n$EndPhysicalNames\n"
         "$Nodes\n10\n" + nodes + "$EndNodes\n$Elements\n4\n"
         "1 9 2 1 1 1 2 3 5 6 7\n2 9 2 2 2 1 2 4 5 10 8\n3 15 2 3 3 1\n4 11 2 3 1 " + corners + "\n$EndElements\n";
}

TEST(FeaFiles, TheMeshReaderTakesTetrahedraInCalculixOrderAndTheEndFaces) {
  const FeaMesh mesh = readGmshMesh(oneTetrahedron(false), "m.msh");
  ASSERT_EQ(mesh.tetrahedra.size(), 1u);
  // gmsh's 9th and 10th nodes (edges 3-2 and 1-3 in its order) swap: C3D10 has 1-3 then 2-3.
  EXPECT_EQ(mesh.tetrahedra[0], (std::array<int, 10>{1, 2, 3, 4, 5, 6, 7, 8, 10, 9}));
  EXPECT_EQ(mesh.fixed, (std::vector<int>{1, 2, 3, 5, 6, 7}));
  EXPECT_EQ(mesh.tied, (std::vector<int>{1, 2, 4, 5, 8, 10}));
  EXPECT_TRUE(invertedTetrahedra(mesh).empty());
  EXPECT_NEAR(meshVolume(mesh), 1.0 / 6.0, 1e-15);  // the unit tetrahedron, straight-sided
  // The mid-side node of edge 1-2 moved by 0.1 out of the face y = 0: one node along one axis is a
  // rank-one change of the Jacobian, so the volume grows exactly by 0.1 times the node's shape
  // function over that face (a mid-side node's: a third of the face's area 1/2): 1/6 + 1/60.
  FeaMesh bulged = mesh;
  bulged.positions[4].y() = -0.1;
  EXPECT_NEAR(meshVolume(bulged), 11.0 / 60.0, 1e-15);
  EXPECT_EQ(invertedTetrahedra(readGmshMesh(oneTetrahedron(true), "m.msh")).size(), 1u);
  EXPECT_EQ(referenceNodes(mesh).reference, 11);
  EXPECT_EQ(referenceNodes(mesh).rotation, 12);
  // What is not a mesh of the part is said, with the file.
  EXPECT_THROW(readGmshMesh("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n", "m.msh"), FeaFileError);
  std::string no_tie = oneTetrahedron(false);
  no_tie.replace(no_tie.find("2 2 \"TIE\""), 9, "2 2 \"TOP\"");
  try {
    (void)readGmshMesh(no_tie, "m.msh");
    ADD_FAILURE() << "no TIE group was accepted";
  } catch (const FeaFileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("m.msh"));
    EXPECT_THAT(e.what(), HasSubstr("no physical group TIE"));
  }
}

TEST(FeaFiles, TheDeckHasTheTieTheClampAndOneUnitLoadPerStepEachReplacingTheLast) {
  const FeaMesh mesh = readGmshMesh(oneTetrahedron(false), "m.msh");
  const std::string deck = calculixDeck(mesh, material17_4PH(), {0, 1, 2, 3, 4, 5});
  EXPECT_THAT(deck, HasSubstr("*RIGID BODY, NSET=TIE, REF NODE=11, ROT NODE=12\n"));
  EXPECT_THAT(deck, HasSubstr("*BOUNDARY\nFIX, 1, 3\n"));
  EXPECT_THAT(deck, HasSubstr("*ELEMENT, TYPE=C3D10, ELSET=EALL\n1, 1, 2, 3, 4, 5, 6, 7, 8, 10, 9\n"));
  EXPECT_THAT(deck, HasSubstr("*CLOAD, OP=NEW\n12, 1, 1.0\n"));  // a moment about x: the rotation node
  EXPECT_THAT(deck, HasSubstr("*CLOAD, OP=NEW\n11, 3, 1.0\n"));  // a force along z: the reference node
  std::size_t steps = 0;
  for (std::size_t at = deck.find("*STEP"); at != std::string::npos; at = deck.find("*STEP", at + 1)) ++steps;
  EXPECT_EQ(steps, 6u);
  // Every field of a card (not a comment) fits CalculiX's 20 characters.
  const std::string cards = deck.substr(deck.find('\n') + 1);
  for (std::size_t at = 0, end = 0; (end = cards.find_first_of(",\n", at)) != std::string::npos; at = end + 1)
    EXPECT_LE(end - at, 21u) << cards.substr(at, end - at);
}

TEST(FeaFiles, TheScriptIsSingleThreadedGuardedAndItsSizeNeverZero) {
  const std::string script = gmshScript(defaultNotch(), MeshLevel{3, 0.0});
  EXPECT_THAT(script, HasSubstr("General.NumThreads = 1;"));
  EXPECT_THAT(script, HasSubstr("If (#v() != 1)"));
  EXPECT_THAT(script, HasSubstr("Error(\"hexbench: the cut left %g volumes, not one\", #v());\n  Exit;"));
  EXPECT_THAT(script, HasSubstr("Mesh.ElementOrder = 2;"));
  // The size field's floor is the throat over the level, never 0.
  EXPECT_THAT(script, HasSubstr("Field[1].F = \"Max(0.0003333333333333"));
  HingeGeometry bad = defaultNotch();
  bad.throat = -1e-3;
  EXPECT_THROW((void)gmshScript(bad, MeshLevel{3, 0.0}), InvalidHinge);
  // The estimate grows with the level about as its cube.
  const double coarse = estimatedNodes(defaultNotch(), MeshLevel{2, 0.0}), fine = estimatedNodes(defaultNotch(), MeshLevel{4, 0.0});
  EXPECT_GT(fine / coarse, 4.0);
  EXPECT_LT(fine / coarse, 9.0);
}

TEST(FeaFiles, CalculixOutputIsReadBlockByBlockAndAMissingNodeIsAnError) {
  const ReferenceNodes refs{11, 12};
  const std::string dat =
      "\n displacements (vx,vy,vz) for set REFS and time  0.1000000E+01\n\n"
      "        11 -3.390749E-10  5.970745E-10 -2.609931E-10\n        12  1.596062E-02  3.428333E-08  9.495144E-07\n"
      "\n displacements (vx,vy,vz) for set REFS and time  0.2000000E+01\n\n"
      "        11  1.0E-09  2.0E-09  3.0E-09\n        12  4.0E-02  5.0E-02  6.0E-02\n";
  const auto columns = readCalculixDisplacements(dat, refs, "job.dat");
  ASSERT_EQ(columns.size(), 2u);
  EXPECT_DOUBLE_EQ(columns[0](0), 1.596062e-2);  // the rotation node's x: θx
  EXPECT_DOUBLE_EQ(columns[0](4), 5.970745e-10);  // the reference node's y: u_y
  EXPECT_DOUBLE_EQ(columns[1](5), 3.0e-9);
  EXPECT_THROW(readCalculixDisplacements(dat.substr(0, dat.rfind("        12")), refs, "job.dat"), FeaFileError);
  const std::string frd =
      " -4  STRESS      6    1\n -5  SXX         1    4    1    1\n"
      " -1         1 1.00000E+08 0.00000E+00 0.00000E+00 0.00000E+00 0.00000E+00 0.00000E+00\n"
      " -1         2 0.00000E+00 0.00000E+00 0.00000E+00 5.00000E+07 0.00000E+00 0.00000E+00\n"
      " -1         3 9.00000E+08 0.00000E+00 0.00000E+00 0.00000E+00 0.00000E+00 0.00000E+00\n -3\n";
  // Node 3 is outside the notches: not counted. Node 2's pure shear: √3·50 MPa = 86.6 MPa.
  const auto peaks = readCalculixPeakStresses(frd, [](int node) { return node != 3; }, "job.frd");
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_NEAR(peaks[0].von_mises, 1.0e8, 1e-6);
  EXPECT_EQ(peaks[0].node, 1);
  EXPECT_NEAR(readCalculixPeakStresses(frd, [](int node) { return node == 2; }, "job.frd")[0].von_mises, std::sqrt(3.0) * 5e7, 1e-6);
}

}  // namespace
}  // namespace hexbench::hinge
