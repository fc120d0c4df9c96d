// The FEA pipeline's own files (issue 27), without gmsh or ccx: the script's guards, the mesh
// reader's reordering, the Jacobian check, the deck's cards and the readers of ccx's output.
#include "hinge_model/fea_files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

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
  EXPECT_THAT(deck, HasSubstr("*CLOAD, OP=NEW\n12, 1, 1\n"));  // a moment about x: the rotation node
  EXPECT_THAT(deck, HasSubstr("*CLOAD, OP=NEW\n11, 3, 1\n"));  // a force along z: the reference node
  EXPECT_THAT(deck, ::testing::Not(HasSubstr("SYMX")));  // the whole part: no plane is held
  std::size_t steps = 0;
  for (std::size_t at = deck.find("*STEP"); at != std::string::npos; at = deck.find("*STEP", at + 1)) ++steps;
  EXPECT_EQ(steps, 6u);
  // Every field of a card (not a comment) fits CalculiX's 20 characters.
  const std::string cards = deck.substr(deck.find('\n') + 1);
  for (std::size_t at = 0, end = 0; (end = cards.find_first_of(",\n", at)) != std::string::npos; at = end + 1)
    EXPECT_LE(end - at, 21u) << cards.substr(at, end - at);
}

// The same tetrahedron as a quarter's mesh: its face x = 0 (nodes 1 3 4 7 8 9) on SYMX, its face
// y = 0 (1 2 4 5 8 10) on SYMY, z = 0 clamped and the slanted face (2 3 4 6 9 10) tied.
std::string oneQuarterTetrahedron() {
  return "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n5\n2 1 \"FIX\"\n2 2 \"TIE\"\n3 3 \"SOLID\"\n2 4 \"SYMX\"\n"
         "2 5 \"SYMY\"\n$EndPhysicalNames\n$Nodes\n10\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 0.5 0 0\n6 0.5 0.5 0\n7 0 0.5 0\n"
         "8 0 0 0.5\n9 0 0.5 0.5\n10 0.5 0 0.5\n$EndNodes\n$Elements\n5\n1 9 2 1 1 1 2 3 5 6 7\n2 9 2 2 2 2 3 4 6 9 10\n"
         "3 9 2 4 4 1 3 4 7 9 8\n4 9 2 5 5 1 2 4 5 10 8\n5 11 2 3 1 1 2 3 4 5 6 7 8 9 10\n$EndElements\n";
}

TEST(FeaFiles, AQuartersDeckHoldsItsPlanesByTheLoadsSymmetryAndCarriesAQuarterOfTheLoad) {
  const FeaMesh mesh = readGmshMesh(oneQuarterTetrahedron(), "q.msh");
  ASSERT_TRUE(mesh.quarter());
  EXPECT_EQ(mesh.symmetry_x, (std::vector<int>{1, 3, 4, 7, 8, 9}));
  EXPECT_EQ(mesh.symmetry_y, (std::vector<int>{1, 2, 4, 5, 8, 10}));
  EXPECT_FALSE(readGmshMesh(oneTetrahedron(false), "m.msh").quarter());
  // Each load's mirror images: a moment is an axial vector, a force a polar one.
  EXPECT_EQ(symmetryClass(0), (SymmetryClass{false, true}));  // Mx
  EXPECT_EQ(symmetryClass(4), (SymmetryClass{false, true}));  // Fy
  EXPECT_EQ(symmetryClass(1), (SymmetryClass{true, false}));  // My
  EXPECT_EQ(symmetryClass(3), (SymmetryClass{true, false}));  // Fx
  EXPECT_EQ(symmetryClass(2), (SymmetryClass{true, true}));   // Mz
  EXPECT_EQ(symmetryClass(5), (SymmetryClass{false, false}));  // Fz
  EXPECT_THROW((void)symmetryClass(6), std::invalid_argument);
  EXPECT_EQ(deckGroups(mesh), (std::vector<std::vector<int>>{{0, 4}, {1, 3}, {2}, {5}}));
  // Mx and Fy: no u_x across x = 0 and no u_x, u_z within y = 0; O does not move along x or z
  // nor turn about y or z. The planes' sets leave out the clamp's and the tie's nodes (all but 8
  // here), and come before *BOUNDARY, whose block a *NSET card would end.
  const std::string deck = calculixDeck(mesh, material17_4PH(), {0, 4});
  EXPECT_THAT(deck, HasSubstr("*NSET, NSET=SYMX\n8,\n*NSET, NSET=SYMY\n8,\n"));
  EXPECT_THAT(deck, HasSubstr("*BOUNDARY\nFIX, 1, 3\nSYMX, 1, 1\n11, 1, 1\n12, 2, 3\nSYMY, 1, 1\nSYMY, 3, 3\n11, 1, 1\n11, 3, 3\n12, 2, 2\n*STEP"));
  EXPECT_THAT(deck, HasSubstr("*CLOAD, OP=NEW\n12, 1, 0.25\n"));
  EXPECT_THAT(deck, HasSubstr("*CLOAD, OP=NEW\n11, 2, 0.25\n"));
  // Fz: symmetric about both planes.
  EXPECT_THAT(calculixDeck(mesh, material17_4PH(), {5}),
              HasSubstr("*BOUNDARY\nFIX, 1, 3\nSYMX, 1, 1\n11, 1, 1\n12, 2, 3\nSYMY, 2, 2\n11, 2, 2\n12, 1, 1\n12, 3, 3\n*STEP"));
  // Mz: antisymmetric about both.
  EXPECT_THAT(calculixDeck(mesh, material17_4PH(), {2}),
              HasSubstr("*BOUNDARY\nFIX, 1, 3\nSYMX, 2, 3\n11, 2, 3\n12, 1, 1\nSYMY, 1, 1\nSYMY, 3, 3\n11, 1, 1\n11, 3, 3\n12, 2, 2\n*STEP"));
  EXPECT_THROW((void)calculixDeck(mesh, material17_4PH(), {0, 1}), std::invalid_argument);
  // A reader's file with one plane only is not a quarter's.
  std::string one_plane = oneQuarterTetrahedron();
  one_plane.replace(one_plane.find("4 9 2 5 5"), 9, "4 9 2 3 3");
  EXPECT_THROW((void)readGmshMesh(one_plane, "q.msh"), FeaFileError);
}

TEST(FeaFiles, AQuarterMirroredIsTheWholePartWithItsPlanesNodesShared) {
  const FeaMesh whole = mirroredQuarter(readGmshMesh(oneQuarterTetrahedron(), "q.msh"));
  // 10 nodes, 6 on each plane, 3 on both (the axis): 10 + 4 + 4 + 1.
  EXPECT_EQ(whole.positions.size(), 19u);
  ASSERT_EQ(whole.tetrahedra.size(), 4u);
  EXPECT_FALSE(whole.quarter());
  EXPECT_TRUE(invertedTetrahedra(whole).empty());  // the mirrored ones reordered
  EXPECT_NEAR(meshVolume(whole), 4.0 / 6.0, 1e-15);
  // Node 2 (1, 0, 0) is on y = 0: mirrored in x it is copy 1's node 12 at (−1, 0, 0), and copy 3
  // (both mirrors) shares it.
  const auto at = [&](int id) {
    const auto it = std::find(whole.node_ids.begin(), whole.node_ids.end(), id);
    EXPECT_NE(it, whole.node_ids.end()) << id;
    return whole.positions[std::size_t(it - whole.node_ids.begin())];
  };
  EXPECT_EQ(at(12), Eigen::Vector3d(-1, 0, 0));
  EXPECT_EQ(whole.tetrahedra[3][1], 12);  // copy 3's corner 1 (two mirrors keep the order)
  EXPECT_EQ(at(23), Eigen::Vector3d(0, -1, 0));  // node 3 mirrored in y: copy 2
  // The clamp is all four copies' z = 0 faces, the planes' nodes once.
  EXPECT_EQ(whole.fixed.size(), 13u);
  EXPECT_THROW((void)mirroredQuarter(whole), std::invalid_argument);
}

TEST(FeaFiles, CurvedElementsThatInvertAreMadeStraightAndInvertedCornersAreNot) {
  FeaMesh mesh = readGmshMesh(oneTetrahedron(false), "m.msh");
  const Eigen::Vector3d midpoint = mesh.positions[4];  // node 5, the middle of edge 1-2
  mesh.positions[4] = Eigen::Vector3d(0.5, 0.9, 0.9);  // pulled far into the element: it folds
  ASSERT_EQ(invertedTetrahedra(mesh).size(), 1u);
  EXPECT_EQ(straightenInverted(mesh), 1);
  EXPECT_TRUE(invertedTetrahedra(mesh).empty());
  EXPECT_EQ(mesh.positions[4], midpoint);
  EXPECT_NEAR(meshVolume(mesh), 1.0 / 6.0, 1e-15);
  FeaMesh valid = readGmshMesh(oneTetrahedron(false), "m.msh");
  EXPECT_EQ(straightenInverted(valid), 0);
  // Corners turned inside out: straight edges do not mend it, and it is still reported.
  FeaMesh inside_out = readGmshMesh(oneTetrahedron(true), "m.msh");
  EXPECT_EQ(straightenInverted(inside_out), 1);
  EXPECT_EQ(invertedTetrahedra(inside_out).size(), 1u);
}

TEST(FeaFiles, TheScriptIsSingleThreadedGuardedAndItsSizeNeverZero) {
  const std::string script = gmshScript(defaultNotch(), MeshLevel{3, 0.0});
  EXPECT_THAT(script, HasSubstr("General.NumThreads = 1;"));
  EXPECT_THAT(script, HasSubstr("If (#v() != 1)"));
  EXPECT_THAT(script, HasSubstr("Error(\"hexbench: the cut left %g volumes, not one\", #v());\n  Exit;"));
  EXPECT_THAT(script, HasSubstr("Mesh.ElementOrder = 2;"));
  // The quarter: cut by a box at x = 0, y = 0, with both planes' physical surfaces.
  EXPECT_THAT(script, HasSubstr("v() = BooleanIntersection{ Volume{v()}; Delete; }"));
  EXPECT_THAT(script, HasSubstr("Physical Surface(\"SYMX\", 4) = {symx()};"));
  EXPECT_THAT(script, HasSubstr("Physical Surface(\"SYMY\", 5) = {symy()};"));

  // The size field's floor is the throat over the level, never 0.
  EXPECT_THAT(script, HasSubstr("Field[1].F = \"Max(0.0003333333333333"));
  HingeGeometry bad = defaultNotch();
  bad.throat = -1e-3;
  EXPECT_THROW((void)gmshScript(bad, MeshLevel{3, 0.0}), InvalidHinge);
}

// The node estimate against the quarters gmsh 4.8.4 made (counted 2026-12-21; the estimate's
// weights were fitted to these): within 0.90 to 1.18 from level 2 on and 0.74 at level 1, held to
// 0.85 to 1.25 and 0.7 (a change in the size field or the estimate's integrals moves them more).
TEST(FeaFiles, TheNodeEstimateFollowsGmshsMeshes) {
  struct Counted {
    HingeGeometry geometry;
    int level;
    double nodes;
  };
  std::vector<Counted> counted;
  const double notch[8] = {508, 1579, 3155, 7000, 10573, 18396, 25969, 36383};
  for (int level = 1; level <= 8; ++level) counted.push_back({defaultNotch(), level, notch[level - 1]});
  const double ratios[4] = {0.05, 0.1, 0.4, 0.8}, at_ratio[4] = {47890, 17793, 2968, 1641};
  for (int k = 0; k < 4; ++k) {
    HingeGeometry g = defaultNotch();
    g.throat = ratios[k] * g.radius;
    g.thickness = g.throat + 2.0 * g.radius;
    counted.push_back({g, 4, at_ratio[k]});
  }
  counted.push_back({testing::twoAxisRod(), 4, 9038});
  HingeGeometry square;
  square.kind = HingeGeometry::Kind::kTwoAxisSquare;
  square.radius = 20e-3, square.throat = 3.218e-3, square.thickness = 21.29e-3, square.notch_distance = 44e-3, square.land = 5e-3;
  counted.push_back({square, 4, 9725});
  square.thickness = square.throat + 2.0 * square.radius, square.notch_distance = 2.0 * square.radius, square.land = 2e-3;
  counted.push_back({square, 4, 18705});
  square.radius = 5e-3, square.throat = 1e-3, square.thickness = 11e-3, square.notch_distance = 10e-3, square.land = 5e-3;
  counted.push_back({square, 4, 14396});
  square.notch_distance = 20e-3;
  counted.push_back({square, 4, 15074});
  for (const Counted& c : counted) {
    const double ratio = estimatedNodes(c.geometry, MeshLevel{c.level, 0.0}) / c.nodes;
    EXPECT_THAT(ratio, ::testing::AllOf(::testing::Gt(c.level == 1 ? 0.7 : 0.85), ::testing::Lt(1.25)))
        << c.geometry.kindName() << " at level " << c.level;
  }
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
