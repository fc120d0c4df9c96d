// Tests: tests/hinge_model/fea_files_test.cc (parsers on hand-written files, the deck's cards,
//  the Jacobian check); tests/hinge_model/fea_hinge_test.cc runs gmsh and ccx.
#include "hinge_model/fea_files.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include <Eigen/LU>

#include "common/text.h"
#include "common/units.h"

namespace hexbench::hinge {
namespace {

// A number for gmsh's parser and CalculiX's cards: CalculiX reads at most 20 characters a field.
std::string number(double value) { return formatNumber(value, 13); }

constexpr int kArcElementsPerLevel = 6;

[[noreturn]] void fail(const std::string& file, std::size_t line, const std::string& what) {
  throw FeaFileError(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what);
}

// Shape-function derivatives of the 10-node tetrahedron (C3D10 order) at natural coordinates
// (r, s, t), L0 = 1 − r − s − t; rows d/dr, d/ds, d/dt.
Eigen::Matrix<double, 3, 10> quadraticTetDerivatives(double r, double s, double t) {
  const double l0 = 1.0 - r - s - t;
  Eigen::Matrix<double, 3, 10> d = Eigen::Matrix<double, 3, 10>::Zero();
  // Corners: N0 = L0(2L0−1), N1 = r(2r−1), N2 = s(2s−1), N3 = t(2t−1).
  for (int k = 0; k < 3; ++k) d(k, 0) = -(4.0 * l0 - 1.0);
  d(0, 1) = 4.0 * r - 1.0;
  d(1, 2) = 4.0 * s - 1.0;
  d(2, 3) = 4.0 * t - 1.0;
  // Mid-side: N4 = 4 L0 r (0-1), N5 = 4 r s (1-2), N6 = 4 s L0 (2-0), N7 = 4 L0 t (0-3),
  // N8 = 4 r t (1-3), N9 = 4 s t (2-3).
  d(0, 4) = 4.0 * (l0 - r);
  d(1, 4) = -4.0 * r;
  d(2, 4) = -4.0 * r;
  d(0, 5) = 4.0 * s;
  d(1, 5) = 4.0 * r;
  d(0, 6) = -4.0 * s;
  d(1, 6) = 4.0 * (l0 - s);
  d(2, 6) = -4.0 * s;
  d(0, 7) = -4.0 * t;
  d(1, 7) = -4.0 * t;
  d(2, 7) = 4.0 * (l0 - t);
  d(0, 8) = 4.0 * t;
  d(2, 8) = 4.0 * r;
  d(1, 9) = 4.0 * t;
  d(2, 9) = 4.0 * s;
  return d;
}

}  // namespace

double throatElementSize(const HingeGeometry& g, const MeshLevel& mesh) {
  return (g.plain() ? g.smallerSide() : g.throat) / mesh.level;  // a plain bar: `level` across its smaller side
}

double maxElementSize(const HingeGeometry& g, const MeshLevel& mesh) {
  if (mesh.max_size > 0.0) return mesh.max_size;
  return std::max(g.smallerSide() / mesh.level, throatElementSize(g, mesh));
}

std::string gmshScript(const HingeGeometry& g, const MeshLevel& mesh) {
  validate(g);
  const double L = g.length(), R = g.radius, t = g.throat;
  const double offset = 0.5 * t + R;  // the notch cylinders' axes from the part's axis
  std::ostringstream s;
  s << "// hexbench: a " << g.kindName() << " hinge, level " << mesh.level << "\n"
    << "SetFactory(\"OpenCASCADE\");\n"
    << "General.NumThreads = 1;\n"
    << "L = " << number(L) << ";\n";
  // The cutters reach past the blank on both sides, so that no face of theirs lies on one of its.
  double reach = 0.0;
  if (g.kind == HingeGeometry::Kind::kSingleNotch || g.kind == HingeGeometry::Kind::kPlainPrism) {
    s << "Box(1) = {" << number(-0.5 * g.width) << ", " << number(-0.5 * g.thickness) << ", " << number(-0.5 * L) << ", "
      << number(g.width) << ", " << number(g.thickness) << ", " << number(L) << "};\n";
    reach = std::max(g.width, g.thickness) + 2.0 * R;
  } else if (g.kind == HingeGeometry::Kind::kTwoAxisSquare) {
    s << "Box(1) = {" << number(-0.5 * g.thickness) << ", " << number(-0.5 * g.thickness) << ", " << number(-0.5 * L) << ", "
      << number(g.thickness) << ", " << number(g.thickness) << ", " << number(L) << "};\n";
    reach = g.thickness + 2.0 * R;
  } else {  // a rod or a plain cylinder
    s << "Cylinder(1) = {0, 0, " << number(-0.5 * L) << ", 0, 0, " << number(L) << ", " << number(0.5 * g.thickness) << "};\n";
    reach = g.thickness + 2.0 * R;
  }
  const std::vector<double> centres = g.notchCentres();
  int tag = 2;
  for (std::size_t k = 0; k < centres.size(); ++k) {
    const double z = centres[k];
    for (const double side : {1.0, -1.0}) {
      // The first notch's cylinders run along x (it bends about x), the second's along y.
      if (k == 0)
        s << "Cylinder(" << tag++ << ") = {" << number(-0.5 * reach) << ", " << number(side * offset) << ", " << number(z) << ", "
          << number(reach) << ", 0, 0, " << number(R) << "};\n";
      else
        s << "Cylinder(" << tag++ << ") = {" << number(side * offset) << ", " << number(-0.5 * reach) << ", " << number(z)
          << ", 0, " << number(reach) << ", 0, " << number(R) << "};\n";
    }
  }
  if (tag > 2)
    s << "v() = BooleanDifference{ Volume{1}; Delete; }{ Volume{2:" << tag - 1 << "}; Delete; };\n";
  else
    s << "v() = {1};\n";  // a plain bar
  // Well over OpenCASCADE's bounding-box tolerance, and far below any face's distance from a
  // plane or an end face it does not lie on.
  s << "eps = " << number(0.01 * std::min({g.land, g.smallerSide(), g.plain() ? g.smallerSide() : g.throat})) << ";\n"
    << "big = " << number(2.0 * reach) << ";\n";
  // The quarter x ≥ 0, y ≥ 0: a box whose faces x = 0 and y = 0 cut the part, the others outside it.
  s << "Box(" << tag << ") = {0, 0, -L, big, big, 2 * L};\n"
      << "v() = BooleanIntersection{ Volume{v()}; Delete; }{ Volume{" << tag << "}; Delete; };\n";
  s << "If (#v() != 1)\n  Error(\"hexbench: the cut left %g volumes, not one\", #v());\n  Exit;\nEndIf\n"
    << "fix() = Surface In BoundingBox{-big, -big, -L/2 - eps, big, big, -L/2 + eps};\n"
    << "tie() = Surface In BoundingBox{-big, -big, L/2 - eps, big, big, L/2 + eps};\n"
    << "If (#fix() < 1 || #tie() < 1)\n  Error(\"hexbench: no end face found\");\n  Exit;\nEndIf\n"
    << "Physical Surface(\"FIX\", 1) = {fix()};\n"
    << "Physical Surface(\"TIE\", 2) = {tie()};\n";
  s << "symx() = Surface In BoundingBox{-eps, -big, -L, eps, big, L};\n"
      << "symy() = Surface In BoundingBox{-big, -eps, -L, big, eps, L};\n"
      << "If (#symx() < 1 || #symy() < 1)\n  Error(\"hexbench: no plane of symmetry found\");\n  Exit;\nEndIf\n"
      << "Physical Surface(\"SYMX\", 4) = {symx()};\n"
      << "Physical Surface(\"SYMY\", 5) = {symy()};\n";
  s << "Physical Volume(\"SOLID\", 3) = {v()};\n";
  // The size: the local thickness over the level, between t/level (> 0) and the largest size.
  std::string thickness;
  for (const double z : centres) {
    const std::string u = "(z - (" + number(z) + "))";
    const std::string one = number(t + 2.0 * R) + " - 2 * Sqrt(Max(0, " + number(R * R) + " - " + u + " * " + u + "))";
    thickness = thickness.empty() ? one : "Min(" + thickness + ", " + one + ")";
  }
  if (thickness.empty()) thickness = number(g.smallerSide());  // a plain bar: one size
  s << "Field[1] = MathEval;\n"
    << "Field[1].F = \"Max(" << number(throatElementSize(g, mesh)) << ", Min(" << number(maxElementSize(g, mesh)) << ", ("
    << thickness << ") / " << mesh.level << "))\";\n"
    << "Background Field = 1;\n"
    << "Mesh.MeshSizeExtendFromBoundary = 0;\n"
    << "Mesh.MeshSizeFromPoints = 0;\n"
    // The notch arcs in 6·level elements around the circle: coarser arcs curve into inverted
    // elements (the default notch at level 2 without it), and the whole mesh refines with the level.
    << "Mesh.MeshSizeFromCurvature = " << kArcElementsPerLevel * mesh.level << ";\n"
    << "Mesh.ElementOrder = 2;\n"
    << "Mesh.Optimize = 1;\n"
    << "Mesh.RandomSeed = 1;\n";
  return s.str();
}

// The size field of gmshScript at height z: the thinnest notch's thickness over the level, between
// t/level and the largest size.
double sizeAt(const HingeGeometry& g, const MeshLevel& mesh, double z) {
  double thickness = g.throat + 2.0 * g.radius;
  for (const double zc : g.notchCentres()) {
    const double u = z - zc;
    thickness = std::min(thickness, g.throat + 2.0 * g.radius - 2.0 * std::sqrt(std::max(0.0, g.radius * g.radius - u * u)));
  }
  double size = std::max(throatElementSize(g, mesh), std::min(maxElementSize(g, mesh), thickness / mesh.level));
  for (const double zc : g.notchCentres())
    if (std::abs(z - zc) <= g.radius) size = std::min(size, 2.0 * units::kPi * g.radius / (kArcElementsPerLevel * mesh.level));
  return size;
}

MeshTerms meshTerms(const HingeGeometry& g, const MeshLevel& mesh) {
  validate(g);
  const int slices = 4000;
  const double L = g.length(), dz = L / slices;
  MeshTerms t;
  for (int k = 0; k < slices; ++k) {
    const double z = -0.5 * L + (k + 0.5) * dz;
    const HingeSection s = hingeSection(g, z);
    const double size = sizeAt(g, mesh, z);
    t.volume += s.area / (size * size * size) * dz / 4.0;  // the quarter
    t.surface += 2.0 * (s.extent_x + s.extent_y) / (size * size) * dz / 4.0;
  }
  return t;
}

double estimatedNodes(const HingeGeometry& g, const MeshLevel& mesh) {
  // Fitted by least squares (relative) to gmsh 4.8.4's quarters: the default notch at levels 1
  // to 8, the notch at t/R = 0.05 to 0.8, the tests' rod and four square bars at level 4, 17
  // meshes of 508 to 47890 nodes (tests/hinge_model/fea_files_test.cc holds them). Within 0.90
  // to 1.18 of the count from level 2 on; 0.74 at level 1, where the surface is nearly all.
  constexpr double kPerVolume = 2.28, kPerSurface = 17.5;
  const MeshTerms t = meshTerms(g, mesh);
  return kPerVolume * t.volume + kPerSurface * t.surface;
}

int FeaMesh::largestNodeId() const { return node_ids.empty() ? 0 : *std::max_element(node_ids.begin(), node_ids.end()); }

FeaMesh readGmshMesh(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  std::string line;
  std::size_t line_number = 0;
  const auto next = [&]() {
    if (!std::getline(in, line)) fail(file, line_number, "ends early");
    ++line_number;
    return line;
  };
  FeaMesh mesh;
  std::vector<std::pair<std::string, int>> physical;  // name, tag
  bool format = false, nodes = false, elements = false;
  while (std::getline(in, line)) {
    ++line_number;
    if (line == "$MeshFormat") {
      std::istringstream f(next());
      double version = 0.0;
      int binary = -1;
      f >> version >> binary;
      if (!(version >= 2.0 && version < 3.0) || binary != 0) fail(file, line_number, "not an ASCII MSH 2 file: " + line);
      format = true;
    } else if (line == "$PhysicalNames") {
      const long count = std::strtol(next().c_str(), nullptr, 10);
      for (long k = 0; k < count; ++k) {
        std::istringstream f(next());
        int dimension = 0, tag = 0;
        std::string name;
        if (!(f >> dimension >> tag >> name)) fail(file, line_number, "a physical name that does not read: " + line);
        if (name.size() >= 2 && name.front() == '"' && name.back() == '"') name = name.substr(1, name.size() - 2);
        physical.emplace_back(name, tag);
      }
    } else if (line == "$Nodes") {
      const long count = std::strtol(next().c_str(), nullptr, 10);
      if (count <= 0) fail(file, line_number, "no nodes");
      mesh.node_ids.reserve(std::size_t(count));
      mesh.positions.reserve(std::size_t(count));
      for (long k = 0; k < count; ++k) {
        std::istringstream f(next());
        int id = 0;
        double x = 0.0, y = 0.0, z = 0.0;
        if (!(f >> id >> x >> y >> z) || id <= 0 || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
          fail(file, line_number, "a node that does not read: " + line);
        mesh.node_ids.push_back(id);
        mesh.positions.emplace_back(x, y, z);
      }
      nodes = true;
    } else if (line == "$Elements") {
      const auto tagOf = [&](const char* name) {
        for (const auto& [n, tag] : physical)
          if (n == name) return tag;
        fail(file, line_number, std::string("no physical group ") + name);
      };
      const int fix_tag = tagOf("FIX"), tie_tag = tagOf("TIE");
      const bool quarter = std::any_of(physical.begin(), physical.end(), [](const auto& p) { return p.first == "SYMX"; });
      const int symx_tag = quarter ? tagOf("SYMX") : -1, symy_tag = quarter ? tagOf("SYMY") : -1;
      const long count = std::strtol(next().c_str(), nullptr, 10);
      for (long k = 0; k < count; ++k) {
        std::istringstream f(next());
        int id = 0, type = 0, tags = 0;
        if (!(f >> id >> type >> tags) || tags < 1) fail(file, line_number, "an element that does not read: " + line);
        int group = 0;
        for (int j = 0; j < tags; ++j) {
          int value = 0;
          f >> value;
          if (j == 0) group = value;
        }
        const int count_nodes = type == 11 ? 10 : type == 9 ? 6 : 0;
        if (count_nodes == 0) continue;  // points, lines, first-order elements: not the model's
        std::array<int, 10> n{};
        for (int j = 0; j < count_nodes; ++j)
          if (!(f >> n[std::size_t(j)]) || n[std::size_t(j)] <= 0) fail(file, line_number, "an element's node that does not read: " + line);
        if (type == 11) {
          std::swap(n[8], n[9]);  // gmsh's edges (2,3) and (1,3) are C3D10's (1,3) and (2,3)
          mesh.tetrahedra.push_back(n);
        } else {
          std::vector<int>* set = group == fix_tag    ? &mesh.fixed
                                  : group == tie_tag  ? &mesh.tied
                                  : group == symx_tag ? &mesh.symmetry_x
                                  : group == symy_tag ? &mesh.symmetry_y
                                                      : nullptr;
          if (set != nullptr) set->insert(set->end(), n.begin(), n.begin() + 6);
        }
      }
      elements = true;
    }
  }
  if (!format || !nodes || !elements) fail(file, 0, "no $MeshFormat, $Nodes or $Elements section");
  if (mesh.tetrahedra.empty()) fail(file, 0, "no second-order tetrahedra (type 11)");
  for (std::vector<int>* set : {&mesh.fixed, &mesh.tied, &mesh.symmetry_x, &mesh.symmetry_y}) {
    std::sort(set->begin(), set->end());
    set->erase(std::unique(set->begin(), set->end()), set->end());
  }
  if (mesh.fixed.empty() || mesh.tied.empty()) fail(file, 0, "no nodes on the end face FIX or TIE");
  if (mesh.symmetry_x.empty() != mesh.symmetry_y.empty()) fail(file, 0, "nodes on one plane of symmetry (SYMX or SYMY) only");
  return mesh;
}

namespace {

// Node id to index into the mesh's positions; −1 for an id it lacks.
std::vector<int> nodeIndex(const FeaMesh& mesh) {
  std::vector<int> index(std::size_t(mesh.largestNodeId()) + 1, -1);
  for (std::size_t k = 0; k < mesh.node_ids.size(); ++k) index[std::size_t(mesh.node_ids[k])] = int(k);
  return index;
}

// The ten nodes' positions of element e as rows; false when one of them is not in the mesh.
bool elementNodes(const FeaMesh& mesh, const std::vector<int>& index, std::size_t e, Eigen::Matrix<double, 10, 3>& x) {
  for (int j = 0; j < 10; ++j) {
    const int id = mesh.tetrahedra[e][std::size_t(j)];
    if (id <= 0 || id >= int(index.size()) || index[std::size_t(id)] < 0) return false;
    x.row(j) = mesh.positions[std::size_t(index[std::size_t(id)])].transpose();
  }
  return true;
}

}  // namespace

double meshVolume(const FeaMesh& mesh) {
  // Keast's five points: the centroid with weight −4/5, and (1/2, 1/6, 1/6) and its permutations
  // (with the fourth barycentric coordinate) with 9/20 each, times the reference volume 1/6.
  static const std::array<std::array<double, 4>, 5> rule{
      {{0.25, 0.25, 0.25, -0.8}, {0.5, 1.0 / 6, 1.0 / 6, 0.45}, {1.0 / 6, 0.5, 1.0 / 6, 0.45}, {1.0 / 6, 1.0 / 6, 0.5, 0.45},
       {1.0 / 6, 1.0 / 6, 1.0 / 6, 0.45}}};
  static const std::array<Eigen::Matrix<double, 3, 10>, 5> derivatives = [] {
    std::array<Eigen::Matrix<double, 3, 10>, 5> d;
    for (std::size_t p = 0; p < rule.size(); ++p) d[p] = quadraticTetDerivatives(rule[p][0], rule[p][1], rule[p][2]);
    return d;
  }();
  const std::vector<int> index = nodeIndex(mesh);
  double volume = 0.0;
  Eigen::Matrix<double, 10, 3> x;
  for (std::size_t e = 0; e < mesh.tetrahedra.size(); ++e) {
    if (!elementNodes(mesh, index, e, x)) continue;
    for (std::size_t p = 0; p < rule.size(); ++p) volume += rule[p][3] / 6.0 * (derivatives[p] * x).determinant();
  }
  return volume;
}

std::vector<std::size_t> invertedTetrahedra(const FeaMesh& mesh) {
  const std::vector<int> index = nodeIndex(mesh);
  static const std::array<std::array<double, 3>, 5> points{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.25, 0.25, 0.25}}};
  static const std::array<Eigen::Matrix<double, 3, 10>, 5> derivatives = [] {
    std::array<Eigen::Matrix<double, 3, 10>, 5> d;
    for (std::size_t p = 0; p < points.size(); ++p) d[p] = quadraticTetDerivatives(points[p][0], points[p][1], points[p][2]);
    return d;
  }();
  std::vector<std::size_t> inverted;
  for (std::size_t e = 0; e < mesh.tetrahedra.size(); ++e) {
    Eigen::Matrix<double, 10, 3> x;
    bool bad = !elementNodes(mesh, index, e, x);
    for (std::size_t p = 0; p < derivatives.size() && !bad; ++p) bad = !((derivatives[p] * x).determinant() > 0.0);
    if (bad) inverted.push_back(e);
  }
  return inverted;
}

FeaMesh mirroredQuarter(const FeaMesh& q) {
  if (!q.quarter()) throw std::invalid_argument("a mesh to mirror that is not a quarter's");
  const int copy = q.largestNodeId();
  std::vector<char> on_x(std::size_t(copy) + 1, 0), on_y(std::size_t(copy) + 1, 0);
  for (const int id : q.symmetry_x) on_x[std::size_t(id)] = 1;
  for (const int id : q.symmetry_y) on_y[std::size_t(id)] = 1;
  // Copy k mirrors x when k is odd and y when k ≥ 2; a node on a mirrored plane stays itself.
  const auto id_in = [&](int k, int id) {
    const int mx = (k & 1) && !on_x[std::size_t(id)] ? 1 : 0, my = (k & 2) && !on_y[std::size_t(id)] ? 2 : 0;
    return id + (mx + my) * copy;
  };
  FeaMesh whole;
  for (int k = 0; k < 4; ++k) {
    for (std::size_t n = 0; n < q.node_ids.size(); ++n) {
      const int id = q.node_ids[n];
      if (id_in(k, id) != id + k * copy) continue;  // a node on a plane this copy mirrors: the first copy's
      Eigen::Vector3d p = q.positions[n];
      if (k & 1) p.x() = -p.x();
      if (k & 2) p.y() = -p.y();
      whole.node_ids.push_back(id + k * copy);
      whole.positions.push_back(p);
    }
    for (const std::array<int, 10>& t : q.tetrahedra) {
      std::array<int, 10> m;
      for (std::size_t j = 0; j < 10; ++j) m[j] = id_in(k, t[j]);
      // One mirror turns an element inside out: corners 1 and 2 change places, with their edges.
      if (k == 1 || k == 2) m = {m[0], m[2], m[1], m[3], m[6], m[5], m[4], m[7], m[9], m[8]};
      whole.tetrahedra.push_back(m);
    }
    for (const int id : q.fixed) whole.fixed.push_back(id_in(k, id));
    for (const int id : q.tied) whole.tied.push_back(id_in(k, id));
  }
  for (std::vector<int>* set : {&whole.fixed, &whole.tied}) {
    std::sort(set->begin(), set->end());
    set->erase(std::unique(set->begin(), set->end()), set->end());
  }
  return whole;
}

int straightenInverted(FeaMesh& mesh) {
  // C3D10's mid-side nodes 4–9 and the corners of their edges.
  static const std::array<std::array<int, 3>, 6> edges{{{4, 0, 1}, {5, 1, 2}, {6, 0, 2}, {7, 0, 3}, {8, 1, 3}, {9, 2, 3}}};
  const std::vector<int> index = nodeIndex(mesh);
  std::vector<char> straightened(mesh.tetrahedra.size(), 0);
  int count = 0;
  // A pass straightens what is inverted; a neighbour whose shared node moved may invert in turn.
  for (int pass = 0; pass < 10; ++pass) {
    const std::vector<std::size_t> inverted = invertedTetrahedra(mesh);
    bool moved = false;
    for (const std::size_t e : inverted) {
      if (straightened[e]) continue;  // straight and still inverted: its corners are, no fix of ours
      straightened[e] = 1;
      ++count;
      const std::array<int, 10>& n = mesh.tetrahedra[e];
      for (const auto& [mid, a, b] : edges) {
        const auto at = [&](int j) -> Eigen::Vector3d* {
          const int id = n[std::size_t(j)];
          if (id <= 0 || id >= int(index.size()) || index[std::size_t(id)] < 0) return nullptr;
          return &mesh.positions[std::size_t(index[std::size_t(id)])];
        };
        Eigen::Vector3d *m = at(mid), *pa = at(a), *pb = at(b);
        if (m == nullptr || pa == nullptr || pb == nullptr) continue;
        *m = 0.5 * (*pa + *pb);
        moved = true;
      }
    }
    if (!moved) break;
  }
  return count;
}

SymmetryClass symmetryClass(int load_case) {
  switch (load_case) {
    case 0: case 4: return {false, true};   // Mx, Fy
    case 1: case 3: return {true, false};   // My, Fx
    case 2: return {true, true};            // Mz
    case 5: return {false, false};          // Fz
    default: throw std::invalid_argument("a load case outside 0 to 5: " + std::to_string(load_case));
  }
}

std::vector<std::vector<int>> deckGroups(const FeaMesh& mesh) {
  if (!mesh.quarter()) return {{0, 1, 2, 3, 4, 5}};
  return {{0, 4}, {1, 3}, {2}, {5}};
}

ReferenceNodes referenceNodes(const FeaMesh& mesh) {
  const int last = mesh.largestNodeId();
  return {last + 1, last + 2};
}

std::string calculixDeck(const FeaMesh& mesh, const Material& m, const std::vector<int>& steps, double load) {
  const ReferenceNodes refs = referenceNodes(mesh);
  std::string deck = "** hexbench: a hinge's compliance at its centre, one unit load per step\n*NODE, NSET=NALL\n";
  deck.reserve(mesh.positions.size() * 64 + mesh.tetrahedra.size() * 80);
  for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
    const Eigen::Vector3d& p = mesh.positions[k];
    deck += std::to_string(mesh.node_ids[k]) + ", " + number(p.x()) + ", " + number(p.y()) + ", " + number(p.z()) + "\n";
  }
  deck += "*NODE, NSET=REFS\n" + std::to_string(refs.reference) + ", 0, 0, 0\n" + std::to_string(refs.rotation) + ", 0, 0, 0\n";
  deck += "*ELEMENT, TYPE=C3D10, ELSET=EALL\n";
  for (std::size_t e = 0; e < mesh.tetrahedra.size(); ++e) {
    deck += std::to_string(e + 1);
    for (const int n : mesh.tetrahedra[e]) deck += ", " + std::to_string(n);
    deck += "\n";
  }
  const auto set = [&](const char* name, const std::vector<int>& ids) {
    deck += std::string("*NSET, NSET=") + name + "\n";
    for (std::size_t k = 0; k < ids.size(); ++k) deck += std::to_string(ids[k]) + (k % 8 == 7 || k + 1 == ids.size() ? ",\n" : ", ");
  };
  set("FIX", mesh.fixed);
  set("TIE", mesh.tied);
  deck += "*MATERIAL, NAME=HINGE\n*ELASTIC\n" + number(m.youngs_modulus) + ", " + number(m.poisson_ratio) + "\n" +
          "*SOLID SECTION, ELSET=EALL, MATERIAL=HINGE\n" + "*RIGID BODY, NSET=TIE, REF NODE=" + std::to_string(refs.reference) +
          ", ROT NODE=" + std::to_string(refs.rotation) + "\n";
  std::string boundary = "*BOUNDARY\nFIX, 1, 3\n";
  if (mesh.quarter()) {
    if (steps.empty()) throw std::invalid_argument("a quarter's deck without a load case");
    const SymmetryClass c = symmetryClass(steps.front());
    for (const int step : steps)
      if (!(symmetryClass(step) == c)) throw std::invalid_argument("a quarter's deck with load cases of two symmetry classes");
    // The planes' nodes, but those of the clamp (held already) and of the tie (the rigid body's:
    // a constraint on them as well would be one too many; the reference nodes hold the class).
    const auto free = [&](const std::vector<int>& plane) {
      std::vector<int> kept;
      for (const int id : plane)
        if (!std::binary_search(mesh.fixed.begin(), mesh.fixed.end(), id) && !std::binary_search(mesh.tied.begin(), mesh.tied.end(), id))
          kept.push_back(id);
      return kept;
    };
    set("SYMX", free(mesh.symmetry_x));
    set("SYMY", free(mesh.symmetry_y));
    // Symmetric about x = 0: no u_x on it, and O neither moves along x nor turns about y or z.
    // Antisymmetric: no u_y, u_z on it, and O neither moves along y, z nor turns about x. Likewise
    // about y = 0. (The rotation node's translations are the rotations.)
    const std::string ref = std::to_string(refs.reference), rot = std::to_string(refs.rotation);
    boundary += c.antisymmetric_x ? "SYMX, 2, 3\n" + ref + ", 2, 3\n" + rot + ", 1, 1\n" : "SYMX, 1, 1\n" + ref + ", 1, 1\n" + rot + ", 2, 3\n";
    boundary += c.antisymmetric_y ? "SYMY, 1, 1\nSYMY, 3, 3\n" + ref + ", 1, 1\n" + ref + ", 3, 3\n" + rot + ", 2, 2\n"
                              : "SYMY, 2, 2\n" + ref + ", 2, 2\n" + rot + ", 1, 1\n" + rot + ", 3, 3\n";
    load *= 0.25;  // the quarter's share
  }
  deck += boundary;  // after every *NSET: a card ends the block before it
  for (const int step : steps) {
    // Moments on the rotation node's translations, forces on the reference node's.
    const int node = step < 3 ? refs.rotation : refs.reference;
    deck += "*STEP\n*STATIC\n*CLOAD, OP=NEW\n" + std::to_string(node) + ", " + std::to_string(step % 3 + 1) + ", " + number(load) +
            "\n*NODE PRINT, NSET=REFS\nU\n*EL FILE\nS\n*END STEP\n";
  }
  return deck;
}

std::vector<Eigen::Matrix<double, 6, 1>> readCalculixDisplacements(const std::string& text, const ReferenceNodes& nodes,
                                                                   const std::string& file) {
  std::vector<Eigen::Matrix<double, 6, 1>> steps;
  std::istringstream in(text);
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find("displacements (vx,vy,vz) for set REFS") == std::string::npos) continue;
    Eigen::Matrix<double, 6, 1> column = Eigen::Matrix<double, 6, 1>::Constant(std::nan(""));
    int found = 0;
    while (found < 2 && std::getline(in, line)) {
      ++line_number;
      std::istringstream f(line);
      int id = 0;
      double v[3];
      if (!(f >> id)) continue;  // the blank line after the heading
      if (!(f >> v[0] >> v[1] >> v[2])) fail(file, line_number, "a displacement that does not read: " + line);
      const int offset = id == nodes.rotation ? 0 : id == nodes.reference ? 3 : -1;
      if (offset < 0) fail(file, line_number, "a node not of the tie: " + line);
      for (int k = 0; k < 3; ++k) column(offset + k) = v[k];
      ++found;
    }
    if (found < 2 || !column.allFinite()) fail(file, line_number, "a displacement block without both reference nodes");
    steps.push_back(column);
  }
  return steps;
}

std::vector<PeakStress> readCalculixPeakStresses(const std::string& text, const std::function<bool(int)>& counted,
                                                 const std::string& file) {
  std::vector<PeakStress> steps;
  std::istringstream in(text);
  std::string line;
  std::size_t line_number = 0;
  bool in_stress = false;
  const auto field = [&](std::size_t at, std::size_t width) {
    if (line.size() < at + width) fail(file, line_number, "a stress record shorter than its fields: " + line);
    const std::string piece = line.substr(at, width);
    char* end = nullptr;
    const double value = std::strtod(piece.c_str(), &end);
    if (end == piece.c_str() || !std::isfinite(value)) fail(file, line_number, "a stress that does not read: " + line);
    return value;
  };
  while (std::getline(in, line)) {
    ++line_number;
    if (line.rfind(" -4  STRESS", 0) == 0) {
      in_stress = true;
      steps.push_back({});
      continue;
    }
    if (!in_stress) continue;
    if (line.rfind(" -3", 0) == 0) {
      in_stress = false;
      continue;
    }
    if (line.rfind(" -1", 0) != 0) continue;  // the -5 component headers
    // -1, the node (I10), then SXX SYY SZZ SXY SYZ SZX (6E12.5).
    const int node = int(field(3, 10));
    if (!counted(node)) continue;
    double s[6];
    for (std::size_t k = 0; k < 6; ++k) s[k] = field(13 + 12 * k, 12);
    const double von_mises = std::sqrt(0.5 * ((s[0] - s[1]) * (s[0] - s[1]) + (s[1] - s[2]) * (s[1] - s[2]) + (s[2] - s[0]) * (s[2] - s[0])) +
                                       3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
    if (von_mises > steps.back().von_mises) steps.back() = {von_mises, node};
  }
  for (const PeakStress& step : steps)
    if (step.node == 0) fail(file, 0, "a stress block without a node in the notches");
  return steps;
}

}  // namespace hexbench::hinge
