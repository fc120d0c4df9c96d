// Tests: tests/hinge_model/hinge_model_test.cc and tests/hinge_model/notch_test.cc.
#include "hinge_model/material.h"

#include <stdexcept>

namespace hexbench::hinge {

Material material17_4PH() {
  return {"17-4PH", 196.5e9, 0.272, 7780.0, 1100e6, 1300e6,
          "yield 1100-1300 MPa: paper, section 3; E, nu, density: AK Steel 17-4 PH data bulletin "
          "(H1025), assumption"};
}

Material materialTi6Al4V() {
  return {"Ti-6Al-4V", 113.8e9, 0.342, 4430.0, 880e6, 950e6,
          "ASM Aerospace Specification Metals data sheet, grade 5 annealed, assumption"};
}

const std::vector<Material>& knownMaterials() {
  static const std::vector<Material> all = {material17_4PH(), materialTi6Al4V()};
  return all;
}

Material materialByName(const std::string& name) {
  std::string known;
  for (const Material& m : knownMaterials()) {
    if (m.name == name) return m;
    known += (known.empty() ? "" : ", ") + m.name;
  }
  throw std::invalid_argument("unknown hinge material '" + name + "' (known: " + known + ")");
}

}  // namespace hexbench::hinge
