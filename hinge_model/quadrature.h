// Gauss–Legendre quadrature on [−1, 1], shared by the notch formulas and the hinges' beam model.
#pragma once

#include <cmath>

#include "common/units.h"

namespace hexbench::hinge {

// Gauss–Legendre nodes and weights on [−1, 1], from Newton iteration on P_n.
struct GaussLegendre {
  static constexpr int kOrder = 24;
  double node[kOrder], weight[kOrder];
  GaussLegendre() {
    for (int i = 0; i < kOrder; ++i) {
      double x = std::cos(units::kPi * (i + 0.75) / (kOrder + 0.5));
      double derivative = 0.0;
      for (int iteration = 0; iteration < 100; ++iteration) {
        double p0 = 1.0, p1 = x;
        for (int k = 2; k <= kOrder; ++k) {
          const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        derivative = kOrder * (x * p1 - p0) / (x * x - 1.0);
        const double step = p1 / derivative;
        x -= step;
        if (std::abs(step) < 1e-16) break;
      }
      node[i] = x;
      weight[i] = 2.0 / ((1.0 - x * x) * derivative * derivative);
    }
  }
};

}  // namespace hexbench::hinge
