// Tests: tests/hinge_model/notch_test.cc (WarpingTorsion).
#include "hinge_model/warping_torsion.h"

#include <cmath>
#include <stdexcept>
#include <Eigen/Core>

#include "common/units.h"

namespace hexbench::hinge {

double warpingRestrainedTwist(double from, double to, const std::function<TorsionSection(double z)>& section, int nodes) {
  if (!(to > from) || nodes < 3) throw std::invalid_argument("warpingRestrainedTwist: an empty bar or fewer than 3 nodes");
  const int n = nodes - 1;  // steps
  const double step = (to - from) / n;
  // Unknowns ψ_1 … ψ_{n−1} (ψ_0 = ψ_n = 0). Row i:
  //   −(EΓ_{i+½}(ψ_{i+1} − ψ_i) − EΓ_{i−½}(ψ_i − ψ_{i−1}))/step² + GJ_i·ψ_i = T (T = 1),
  // a symmetric tridiagonal system, positive definite, solved by Thomas's elimination.
  Eigen::VectorXd half(n);
  for (int i = 0; i < n; ++i) half[i] = section(from + (i + 0.5) * step).warping / (step * step);
  // Thomas's elimination: row i is −half[i−1]·ψ_{i−1} + d_i·ψ_i − half[i]·ψ_{i+1} = 1.
  Eigen::VectorXd upper = Eigen::VectorXd::Zero(n), rhs = Eigen::VectorXd::Zero(n), psi = Eigen::VectorXd::Zero(n + 1);
  for (int i = 1; i < n; ++i) {
    const double lower = i > 1 ? -half[i - 1] : 0.0;
    const double diagonal = half[i - 1] + half[i] + section(from + i * step).saint_venant - lower * upper[i - 1];
    upper[i] = -half[i] / diagonal;
    rhs[i] = (1.0 - lower * rhs[i - 1]) / diagonal;
  }
  for (int i = n - 1; i >= 1; --i) psi[i] = rhs[i] - upper[i] * psi[i + 1];
  // φ = ∫ψ dz by the trapezium rule over the same nodes (ψ is zero at both ends).
  double twist = 0.0;
  for (int i = 1; i < n; ++i) twist += psi[i] * step;
  return twist;
}

double rectangleWarpingConstant(double b, double h) {
  // With a = b/2 and c = h/2, ω = −xy + χ, χ harmonic with ∂χ/∂y = 0 on y = ±c and ∂χ/∂x = 2y on
  // x = ±a: χ = Σ A_n sinh(k x) sin(k y), k = (2n + 1)π/(2c), A_n = 4(−1)ⁿ/(k³·c·cosh(k a)).
  // Then ∫ω² = b³h³/144 − Σ 32/(c k⁵)·(a/k − tanh(ka)/k²) + Σ 16/(c k⁶)·(tanh(ka)/k − a/cosh²(ka)),
  // Where tanh(ka) = 1 and sech(ka) = 0 the terms are −32a/(c k⁶) + 48/(c k⁷), summed over all n
  // in closed form: Σ 1/(2n + 1)⁶ = π⁶/960 and Σ 1/(2n + 1)⁷ = (127/128)·ζ(7). The rest, which
  // falls as e^(−2ka), is added term by term until it is below rounding.
  const double a = 0.5 * b, c = 0.5 * h;
  const double scale = 2.0 * c / units::kPi;                        // 1/k for n = 0
  const double sum6 = std::pow(scale, 6) * std::pow(units::kPi, 6) / 960.0;  // Σ 1/k⁶
  const double sum7 = std::pow(scale, 7) * (127.0 / 128.0) * 1.0083492773819228;  // Σ 1/k⁷
  double gamma = std::pow(b * h, 3) / 144.0 - 32.0 * a / c * sum6 + 48.0 / c * sum7;
  for (int i = 0;; ++i) {
    const double k = (2 * i + 1) / scale;
    if (k * a > 20.0) break;  // e^(−2ka) < 5e-18: the saturated terms are exact
    const double t = std::tanh(k * a), sech = 1.0 / std::cosh(k * a);
    const double k6 = std::pow(k, 6);
    // The exact term minus its saturated form.
    gamma += 32.0 / (c * k6 * k) * (t - 1.0) + 16.0 / (c * k6) * ((t - 1.0) / k - a * sech * sech);
  }
  return gamma;
}

}  // namespace hexbench::hinge
