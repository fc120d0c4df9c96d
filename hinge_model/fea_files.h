// The files of the hinge's finite-element analysis: the gmsh geometry script hexbench writes, the
// mesh gmsh writes back (MSH 2.2, ASCII), the CalculiX input deck, and what ccx writes (the .dat
// displacement blocks, the .frd nodal stresses). Small parsers of our own: gmsh and CalculiX are
// GPL programs, run apart (fea_hinge.h) and never linked.
//
// The model (docs/physics.md, "Hinges from their geometry"): second-order tetrahedra (C3D10),
// the end face at z = −length/2 clamped, the face at +length/2 tied by *RIGID BODY to a reference
// node at the hinge centre O (its translations) and a rotation node (whose translations are the
// rotations), and six load steps: a unit moment about x, y, z, then a unit force along x, y, z, at
// O. Each step's displacements of the two nodes are one column of the compliance, in
// hinge_stiffness.h's order [θx, θy, θz, ux, uy, uz].
//
// Every kind is symmetric about the planes x = 0 and y = 0, so the model is the quarter x ≥ 0,
// y ≥ 0: each load case is symmetric or antisymmetric about each plane, and its quarter is held on
// the planes accordingly (symmetryClass). The quarter carries a quarter of the load, so its
// displacements are the whole part's under the unit load. Six factorisations of a quarter's size
// replace six of the whole part's: the default notch's level 5 solves in 7.3 s where the whole
// part's took 106 s.
#pragma once

#include <array>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hinge_model/hinge_geometry.h"
#include "hinge_model/material.h"

namespace hexbench::hinge {

/// What a file of the pipeline says that cannot be read as what it should be: the file, and
/// where and what in it.
class FeaFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How fine the mesh is: `level` second-order elements through the throat's thickness, the size
/// growing with the local thickness (thickness / level) up to `max_size` away from the notches.
struct MeshLevel {
  int level = 3;
  double max_size = 0.0;  // m; 0: the blank's smaller side over the level
};
/// The element size at the throat, t / level, and the largest one.
double throatElementSize(const HingeGeometry& geometry, const MeshLevel& mesh);
double maxElementSize(const HingeGeometry& geometry, const MeshLevel& mesh);

/// The gmsh script (.geo, OpenCASCADE kernel) of the part's quarter x ≥ 0, y ≥ 0: blank minus the
/// notch cylinders, cut by a box, the physical surfaces FIX (z = −length/2), TIE (z = +length/2),
/// SYMX (x = 0) and SYMY (y = 0), the volume SOLID, and a size field of the local thickness over `level`, never below t/level (so
/// never zero: gmsh would loop on a zero size). When the cut does not leave one volume it stops
/// with an error "hexbench: …" (gmsh 4.8's Exit takes no status; Error makes it exit 1).
/// Single-threaded (General.NumThreads = 1: with more, gmsh's mesh differs from run to run).
std::string gmshScript(const HingeGeometry& geometry, const MeshLevel& mesh);

/// An estimate of the quarter's second-order mesh's node count from the size field: a volume
/// term and a surface term (meshTerms), their weights fitted to gmsh's meshes (fea_files.cc):
/// within 0.90 to 1.18 of the count from level 2 on, 0.74 at level 1.
double estimatedNodes(const HingeGeometry& geometry, const MeshLevel& mesh);
/// The estimate's two integrals over the quarter: ∫A/s³ dz (elements filling the volume) and
/// ∫P/s² dz (the surface's, P the section's perimeter taken as 2·(extent_x + extent_y)), with s
/// the local element size.
struct MeshTerms {
  double volume = 0.0, surface = 0.0;
};
MeshTerms meshTerms(const HingeGeometry& geometry, const MeshLevel& mesh);

struct FeaMesh {
  std::vector<int> node_ids;                 // as gmsh numbered them
  std::vector<Eigen::Vector3d> positions;    // m, of node_ids[k]
  std::vector<std::array<int, 10>> tetrahedra;  // node ids in CalculiX's C3D10 order
  std::vector<int> fixed, tied;              // node ids on FIX and TIE, sorted, unique
  std::vector<int> symmetry_x, symmetry_y;   // node ids on SYMX (x = 0) and SYMY (y = 0): a quarter's
  int largestNodeId() const;
  bool quarter() const { return !symmetry_x.empty(); }
};

/// Reads gmsh's MSH 2.2 ASCII file: its nodes, its 10-node tetrahedra (type 11, reordered to
/// C3D10: gmsh's last two mid-side nodes swapped) and the nodes of the 6-node triangles (type 9)
/// of the physical surfaces FIX, TIE, SYMX and SYMY (the last two only in a quarter's mesh, and
/// then both: a file without them is the whole part's). Other elements are left out (gmsh's own surface
/// elements would be taken as plane-stress elements by ccx). Throws FeaFileError.
FeaMesh readGmshMesh(const std::string& text, const std::string& file_name);

/// The tetrahedra whose Jacobian is not positive at one of their four corners or centroid (a
/// curved element turned inside out), as indices into mesh.tetrahedra.
std::vector<std::size_t> invertedTetrahedra(const FeaMesh& mesh);

/// The whole part's mesh from a quarter's: the quarter mirrored about x = 0, y = 0 and both, the
/// nodes on a plane shared (each copy's ids are the quarter's plus 0, 1, 2 or 3 times its largest),
/// each mirrored element's corners reordered so that it is not inside out, and the end faces'
/// sets of all four. The check of the quarter model: the same mesh solved whole.
FeaMesh mirroredQuarter(const FeaMesh& quarter);

/// Makes the curved elements that invertedTetrahedra reports straight: their mid-side nodes go to
/// the middle of their edges (a straight second-order tetrahedron is valid when its corners are).
/// Neighbours that share a moved node and invert in turn are straightened too. Returns how many
/// elements were straightened; what stays inverted after that is for invertedTetrahedra to say.
/// gmsh's own fallback, Mesh.HighOrderOptimize, left the two-axis rod of the tests inverted at
/// level 2 (HighOrderOptimize = 4) or stopped with an error (2).
int straightenInverted(FeaMesh& mesh);

/// The mesh's volume with its curved elements, m³ (Keast's degree-3 rule on each element's
/// Jacobian, exact for second-order tetrahedra). Nodes the elements name but the mesh lacks count
/// as nothing (invertedTetrahedra reports those elements).
double meshVolume(const FeaMesh& mesh);

/// The reference node (O's translations) and the rotation node of the tie: the two ids after the
/// mesh's largest.
struct ReferenceNodes {
  int reference = 0, rotation = 0;
};
ReferenceNodes referenceNodes(const FeaMesh& mesh);

/// How a load case (0–5: Mx, My, Mz, Fx, Fy, Fz) mirrors in the planes x = 0 and y = 0: its
/// field is symmetric (false) or antisymmetric (true) about each. Mx and Fy are symmetric in x and
/// antisymmetric in y, My and Fx the other way round, Mz antisymmetric and Fz symmetric in both.
struct SymmetryClass {
  bool antisymmetric_x = false, antisymmetric_y = false;
  bool operator==(const SymmetryClass& o) const { return antisymmetric_x == o.antisymmetric_x && antisymmetric_y == o.antisymmetric_y; }
};
SymmetryClass symmetryClass(int load_case);
/// The load cases one deck can run together: all six for the whole part; for a quarter, those of
/// one symmetry class ({Mx, Fy}, {My, Fx}, {Mz}, {Fz}), the pairs first.
std::vector<std::vector<int>> deckGroups(const FeaMesh& mesh);

/// The CalculiX input deck: the mesh, the material (linear elastic), the clamp, the tie to the
/// reference nodes at O, and the unit load steps (each replacing the last: OP=NEW), each
/// printing the two nodes' displacements to the .dat and the nodal stresses to the .frd.
/// `steps` lists the load cases (0–5, the coordinates) this deck runs, in order. For a quarter
/// they must share a symmetry class (throws std::invalid_argument): the planes hold the class's
/// mirror conditions (symmetric: no motion across the plane; antisymmetric: none within it), the
/// reference nodes the motions it excludes, and each load is a quarter of the unit load.
/// `load` scales every load (N, N·m): the linear check, halving it halves the displacements.
std::string calculixDeck(const FeaMesh& mesh, const Material& material, const std::vector<int>& steps, double load = 1.0);

/// The .dat's "displacements (vx,vy,vz) for set REFS" blocks: per step, the rotation node's and
/// the reference node's displacements, [θx, θy, θz, ux, uy, uz]. Throws FeaFileError for a block
/// that lacks a node or a number that does not read.
std::vector<Eigen::Matrix<double, 6, 1>> readCalculixDisplacements(const std::string& text, const ReferenceNodes& nodes,
                                                                   const std::string& file_name);

/// The .frd's nodal stress blocks (-4 STRESS, fixed-width records -1 I10 6E12.5): per step, the
/// largest von Mises stress over the nodes `counted` accepts (the notches: the clamp's corners
/// carry a singular stress no part has), Pa, and the node where it is. Throws FeaFileError.
struct PeakStress {
  double von_mises = 0.0;
  int node = 0;
};
std::vector<PeakStress> readCalculixPeakStresses(const std::string& text, const std::function<bool(int node)>& counted,
                                                 const std::string& file_name);

}  // namespace hexbench::hinge
