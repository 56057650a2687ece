// Hertz's elliptical contact of two elastic bodies of the same material (Johnson, Contact
// Mechanics, 1985, §4.2, eqs 4.39–4.42 in the notation there).
//
// The undeformed gap near the contact point is A x² + B y² (x along the rolling direction,
// y across it, in the common tangent plane; A, B > 0, 1/m: half the sums of the principal
// curvatures of the two surfaces). Under the normal load N the contact is an ellipse with
// semi-axes a (along x) and b (along y). With the eccentricity e of the ellipse (e² = 1 − b²/a²
// for a >= b) and the complete elliptic integrals K(e), E(e):
//   B/A = [(a/b)² E(e) − K(e)] / [K(e) − E(e)]                   (fixes e; A <= B ⇔ a >= b)
//   a³  = 3N [K(e) − E(e)] / (2π E* e² A),   b = a √(1 − e²)
//   δ   = (3N / (2π a E*)) K(e)                                   (the normal approach)
// E* = E / (2(1 − ν²)) for two bodies of modulus E and Poisson's ratio ν. For A > B the roles
// of x and y swap. For e → 0 (A = B) it is the circle a³ = 3NR/(4E*), R = 1/(2A), δ = a²/R.
// Hence a, b ∝ N^{1/3} and δ ∝ N^{2/3}: N = K δ^{3/2} with K independent of N.
#pragma once

namespace vdsim::contact {

struct HertzContact {
  double a = 0.0, b = 0.0;  // semi-axes, m (a along the rolling direction)
  double approach = 0.0;    // normal approach δ, m
  double stiffness = 0.0;   // K in N = K δ^{3/2}, N/m^{3/2}
};

// Throws vdsim::Error for A, B <= 0, N < 0, E <= 0 or ν outside [0, 0.5) (or not finite).
// N = 0 gives a = b = δ = 0 and the stiffness of the geometry.
HertzContact hertz_contact(double A, double B, double normal_load, double young_modulus,
                           double poisson_ratio);

}  // namespace vdsim::contact
