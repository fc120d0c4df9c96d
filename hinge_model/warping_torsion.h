// Torsion of a bar whose section varies along it, with its warping held at both ends (Vlasov's
// non-uniform torsion), for the notch formulas and the hinges' beam model.
//
// A notch's throat is a thin strip between two thick blocks. Twisted, a thin strip's sections
// warp out of plane by u = −x·y·φ' (Saint-Venant); the blocks either side cannot follow, so the
// throat's twist rate φ' is held near zero where it meets them and the strip's two halves bend
// in their own planes as it twists. Saint-Venant's GJ alone leaves that out, and for t/R = 0.05
// makes the notch 14 times too compliant (docs/physics.md, "The closed forms against the FEA").
//
// With a constant torque T along the bar and ψ = φ' the twist rate, equilibrium of a section is
//   T = G·J(z)·ψ − (E·Γ(z)·ψ')'   with ψ = 0 at both ends (warping held),
// Γ the section's warping constant ∫ω² dA. The twist between the ends is φ = ∫ψ dz, and the
// compliance φ/T. Γ → 0 gives back Saint-Venant's ∫ dz/(G·J).
#pragma once

#include <functional>

namespace hexbench::hinge {

/// G·J and E·Γ of the section at z.
struct TorsionSection {
  double saint_venant = 0.0;  // N·m², G·J
  double warping = 0.0;       // N·m⁴, E·Γ
};

/// What lies beyond an end of the bar: a clamp or a rigid face that holds the warping (ψ = 0), or a
/// semi-infinite prismatic blank of the end's own section, in which the twist rate relaxes to its
/// free value 1/(G·J) as e^(−μ·distance), μ² = G·J/(E·Γ): at the end, ψ′ = ±μ·(ψ − 1/(G·J)).
struct TorsionEnd {
  static TorsionEnd held() { return {}; }
  static TorsionEnd blank(const TorsionSection& section) { return {false, section}; }
  bool holds = true;
  TorsionSection section;  // the blank's, when not held
};

/// The twist per unit torque, rad/(N·m), of the bar from z = `from` to `to`, with its ends as
/// given (held unless said). Where an end is a blank, the blank's twist beyond its free twist is
/// included, ∫(ψ − 1/GJ) = (ψ_end − 1/GJ)/μ, and its free twist is not: the result is what the
/// bar adds to a long blank. Solved by conservative second-order finite differences on `nodes`
/// equal steps (ψ at the nodes, E·Γ at the mid-steps); the error falls as the step squared
/// (measured 6e-7 for a notch at t/R = 0.05 at the default 4001 nodes, and 1.7e-7 against a
/// prismatic bar's closed form). A boundary layer √(EΓ/GJ) thinner than a step is not resolved:
/// the twist then comes out short by about a step over the length. Throws std::invalid_argument
/// for an empty bar, fewer than 3 nodes, or a blank without positive G·J and E·Γ.
double warpingRestrainedTwist(double from, double to, const std::function<TorsionSection(double z)>& section,
                              int nodes = 4001, const TorsionEnd& left = TorsionEnd::held(),
                              const TorsionEnd& right = TorsionEnd::held());

/// The warping constant Γ = ∫ω² dA, m⁶, of a b × h rectangle about its centre, from
/// Saint-Venant's warping function of the rectangle, ω = −x·y + Σ_n A_n·sinh(k_n x)·sin(k_n y)
/// with k_n = (2n + 1)π/h (x across b, y across h; the series meets the free sides x = ±b/2).
/// A thin strip's b³h³/144 is its limit; a square has 0.0194 of that. The series runs along the
/// shorter side. Throws std::invalid_argument unless both sides are positive and finite.
double rectangleWarpingConstant(double b, double h);

}  // namespace hexbench::hinge
