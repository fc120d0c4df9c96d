// Tests: tests/hinge_model/notch_test.cc (WarpingTorsion).
#include "hinge_model/warping_torsion.h"

#include <cmath>
#include <stdexcept>
#include <utility>
#include <Eigen/Core>

#include "common/units.h"

namespace hexbench::hinge {

double warpingRestrainedTwist(double from, double to, const std::function<TorsionSection(double z)>& section, int nodes,
                              const TorsionEnd& left, const TorsionEnd& right) {
  if (!(to > from) || nodes < 3) throw std::invalid_argument("warpingRestrainedTwist: an empty bar or fewer than 3 nodes");
  for (const TorsionEnd* end : {&left, &right})
    if (!end->holds && !(end->section.saint_venant > 0.0 && end->section.warping > 0.0 && std::isfinite(end->section.saint_venant) &&
                         std::isfinite(end->section.warping)))
      throw std::invalid_argument("warpingRestrainedTwist: a blank end needs positive G·J and E·Γ");
  const int n = nodes - 1;  // steps
  const double step = (to - from) / n;
  // ψ_0 … ψ_n with T = 1. An inner node i, the equation integrated over its cell and divided by
  // the step:
  //   −half_{i−1}·ψ_{i−1} + (half_{i−1} + half_i + GJ_i)·ψ_i − half_i·ψ_{i+1} = 1,
  // half_i = EΓ_{i+½}/step². A held end: ψ = 0. A blank end, over its half cell, with the flux
  // E·Γ·ψ′ = ±E·Γ_b·μ·(ψ − ψ∞) where the blank meets it (ψ∞ = 1/GJ_b):
  //   (half + EΓ_b·μ/step + GJ/2)·ψ_end − half·ψ_next = ½ + EΓ_b·μ·ψ∞/step.
  // Symmetric, tridiagonal and positive definite: Thomas's elimination.
  Eigen::VectorXd half(n), sub = Eigen::VectorXd::Zero(n + 1), diagonal(n + 1), super = Eigen::VectorXd::Zero(n + 1), rhs(n + 1);
  for (int i = 0; i < n; ++i) half[i] = section(from + (i + 0.5) * step).warping / (step * step);
  for (int i = 0; i <= n; ++i) {
    const double GJ = section(from + i * step).saint_venant;
    const TorsionEnd* end = i == 0 ? &left : i == n ? &right : nullptr;
    if (end == nullptr) {
      sub[i] = -half[i - 1], super[i] = -half[i];
      diagonal[i] = half[i - 1] + half[i] + GJ;
      rhs[i] = 1.0;
    } else if (end->holds) {
      diagonal[i] = 1.0;
      rhs[i] = 0.0;
    } else {
      const double inner = i == 0 ? half[0] : half[n - 1];
      const double mu = std::sqrt(end->section.saint_venant / end->section.warping);
      const double flux = end->section.warping * mu / step;
      (i == 0 ? super[i] : sub[i]) = -inner;
      diagonal[i] = inner + flux + 0.5 * GJ;
      rhs[i] = 0.5 + flux / end->section.saint_venant;
    }
  }
  // A held end's row is ψ = 0; its neighbour's coupling to it drops out.
  if (left.holds) sub[1] = 0.0;
  if (right.holds) super[n - 1] = 0.0;
  for (int i = 1; i <= n; ++i) {
    const double factor = sub[i] / diagonal[i - 1];
    diagonal[i] -= factor * super[i - 1];
    rhs[i] -= factor * rhs[i - 1];
  }
  Eigen::VectorXd psi(n + 1);
  psi[n] = rhs[n] / diagonal[n];
  for (int i = n - 1; i >= 0; --i) psi[i] = (rhs[i] - super[i] * psi[i + 1]) / diagonal[i];
  // φ = ∫ψ dz by the trapezium rule over the same nodes, and each blank's excess beyond its free twist.
  double twist = 0.5 * (psi[0] + psi[n]) * step;
  for (int i = 1; i < n; ++i) twist += psi[i] * step;
  for (const auto& [end, value] : {std::pair{&left, psi[0]}, std::pair{&right, psi[n]}})
    if (!end->holds)
      twist += (value - 1.0 / end->section.saint_venant) * std::sqrt(end->section.warping / end->section.saint_venant);
  return twist;
}

double rectangleWarpingConstant(double b, double h) {
  // With a = b/2 and c = h/2, ω = −xy + χ, χ harmonic with ∂χ/∂y = 0 on y = ±c and ∂χ/∂x = 2y on
  // x = ±a: χ = Σ A_n sinh(k x) sin(k y), k = (2n + 1)π/(2c), A_n = 4(−1)ⁿ/(k³·c·cosh(k a)).
  // Then ∫ω² = b³h³/144 − Σ 32/(c k⁵)·(a/k − tanh(ka)/k²) + Σ 16/(c k⁶)·(tanh(ka)/k − a/cosh²(ka)),
  // Where tanh(ka) = 1 and sech(ka) = 0 the terms are −32a/(c k⁶) + 48/(c k⁷), summed over all n
  // in closed form: Σ 1/(2n + 1)⁶ = π⁶/960 and Σ 1/(2n + 1)⁷ = (127/128)·ζ(7). The rest, which
  // falls as e^(−2ka), is added term by term until it is below rounding.
  if (!(std::isfinite(b) && std::isfinite(h) && b > 0.0 && h > 0.0))
    throw std::invalid_argument("rectangleWarpingConstant: the sides must be positive and finite");
  if (h > b) std::swap(b, h);  // Γ is symmetric; the series converges fastest along the short side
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
