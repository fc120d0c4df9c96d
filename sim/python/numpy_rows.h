// Arguments of the bindings: arrays of rows for the vectorised functions, one row (shape (k,)) or
// many (shape (n, k)), read in place from a C-contiguous float64 array (others are converted once
// by pybind11); and one pose, checked.
#pragma once

#include <pybind11/numpy.h>

#include <cmath>
#include <string>

#include "kinematics/pose.h"

namespace hexbench::python {

namespace py = pybind11;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

struct Rows {
  const double* data = nullptr;
  py::ssize_t count = 0;  // rows
  bool single = false;    // given as one row: results are one row too
  kinematics::Vector6d row6(py::ssize_t r) const { return Eigen::Map<const kinematics::Vector6d>(data + r * 6); }
};

/// The rows of `a`, each of `width` finite numbers; a ValueError naming `what` otherwise.
inline Rows rowsOf(const Array& a, py::ssize_t width, const char* what) {
  const auto shape = [&] {
    std::string s = "(";
    for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
    return s + (a.ndim() == 1 ? ",)" : ")");
  };
  Rows rows;
  if (a.ndim() == 1 && a.shape(0) == width) {
    rows.count = 1;
    rows.single = true;
  } else if (a.ndim() == 2 && a.shape(1) == width) {
    rows.count = a.shape(0);
  } else {
    throw py::value_error(std::string("a ") + what + " is " + std::to_string(width) + " numbers: give shape (" +
                          std::to_string(width) + ",) or (n, " + std::to_string(width) + "), not " + shape());
  }
  rows.data = a.data();
  for (py::ssize_t i = 0; i < rows.count * width; ++i)
    if (!std::isfinite(rows.data[i]))
      throw py::value_error(std::string("the ") + what + (rows.single ? "" : " in row " + std::to_string(i / width)) +
                            " has a value that is not a finite number");
  return rows;
}

/// `pose`, or a ValueError naming `what` when a number of it is not finite.
inline kinematics::Pose finitePose(const kinematics::Pose& pose, const char* what) {
  if (!pose.allFinite())
    throw py::value_error(std::string(what) + " must be 6 finite numbers [x, y, z (m), alpha, beta, gamma (rad)]");
  return pose;
}

/// A result of `width` numbers per row, shaped as the rows were given.
inline py::array_t<double> rowsLike(const Rows& rows, py::ssize_t width) {
  if (rows.single) return py::array_t<double>(width);
  return py::array_t<double>({rows.count, width});
}

}  // namespace hexbench::python
