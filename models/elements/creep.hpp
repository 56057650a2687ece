// Creep laws: tangential wheel/rail contact forces from creepages, per wheel.
//
// Conventions (shared/models/wheel_rail_elements.md §1): creepages are dimensionless
// (ξx longitudinal, ξy lateral) and the spin φ is in 1/m. Linear (Kalker) theory:
//   Fx = −f11 ξx,   Fy = −f22 ξy − f23 φ,   Mz = f23 ξy − f33 φ
// with the forces in N acting on the wheel. A saturating law keeps the small-creepage limit of
// the linear law and saturates the resultant |(Fx, Fy)| at μN.
//
// Contract: laws are immutable, thread-safe, pure functions of their arguments; continuous in
// the creepages (and C1 where the law is smooth); odd: forces(−ξ) = −forces(ξ). Constructors
// throw vdsim::Error naming the argument for μ <= 0 (or not finite), a load oscillation outside
// [0, 1) and Polach reduction factors outside (0, 1]. A normal load <= 0 (wheel lifted) gives
// zero force from the saturating laws; a NaN load propagates as NaN.
#pragma once

#include <memory>
#include <string>

namespace vdsim::elements {

struct Creepages {
  double longitudinal = 0.0;  // ξx
  double lateral = 0.0;       // ξy
  double spin = 0.0;          // φ, 1/m
};

struct CreepCoefficients {
  double f11 = 0.0;  // N      (longitudinal; Weinstock's fT)
  double f22 = 0.0;  // N      (lateral; Weinstock's fL)
  double f23 = 0.0;  // N*m    (lateral/spin)
  double f33 = 0.0;  // N*m^2  (spin)
};

struct CreepForces {
  double longitudinal = 0.0;  // Fx, N
  double lateral = 0.0;       // Fy, N
  double spin_moment = 0.0;   // Mz, N*m
};

// Derivatives of the forces with respect to the creepages: d[i][j] = ∂F_i/∂ξ_j, rows
// (Fx, Fy, Mz), columns (ξx, ξy, φ).
struct CreepJacobian {
  double d[3][3] = {};
};

class CreepLaw {
 public:
  virtual ~CreepLaw() = default;
  // Forces on the wheel for creepages `xi` under normal load `normal_load` (N, >= 0; zero load
  // gives zero force for the saturating laws), with linear coefficients `f`.
  virtual CreepForces forces(const Creepages& xi, double normal_load,
                             const CreepCoefficients& f) const = 0;
  virtual std::string describe() const = 0;
};

// Kalker's linear law: exactly the seed models' creep terms. Does not saturate and does not use
// the normal load.
class LinearCreep final : public CreepLaw {
 public:
  CreepForces forces(const Creepages& xi, double normal_load,
                     const CreepCoefficients& f) const override;
  std::string describe() const override { return "linear (Kalker)"; }
};

// Johnson–Vermeulen (Weinstock 3-24 … 3-28), inverted for forces: with the linear-theory force
// vector F_lin (Fx, Fy; spin not included) and u = |F_lin|/(μN),
//   F_res/(μN) = u − u²/3 + u³/27 for u < 3, 1 for u >= 3,
// each component scaled by F_res/|F_lin|. The law ignores the spin φ altogether: it equals
// ShenHedrickElkinsCreep at φ = 0, and the spin moment returned is the linear f23 ξy scaled by
// the same factor. The curve is C2 at u = 3 (first and second u-derivatives vanish there).
// Edges: zero load (N <= 0) gives zero forces; zero creepage gives zero forces; large creepage
// gives |(Fx, Fy)| = μN exactly.
//
// Optionally the normal-load-oscillation variant (Weinstock 3-29 … 3-32): N = N0(1 + a sin θ),
// with the creepage averaged over a cycle at a fixed force (3-31, 3-32), then inverted for the
// force. `normal_load` is N0 and `f` the coefficients at N0; `load_oscillation` is a
// (0 <= a < 1); 0 is the plain law, bit for bit. Since Weinstock's creep compliance scales with
// N^{1/3} (f ∝ N^{2/3}, as Kalker's coefficients with Hertzian ab ∝ N^{2/3}), the oscillation
// lowers both the initial slope, to 1/<(1 + a sin θ)^{-2/3}> times the linear law, and the
// adhesion limit, to μN0(1 − a) (the force the contact holds at its load minimum); the curve
// reaches that limit with zero slope (C1). Details and the closed form in creep.cpp.
class JohnsonVermeulenCreep final : public CreepLaw {
 public:
  explicit JohnsonVermeulenCreep(double friction_coefficient, double load_oscillation = 0.0);
  CreepForces forces(const Creepages& xi, double normal_load,
                     const CreepCoefficients& f) const override;
  std::string describe() const override;
  double friction_coefficient() const { return mu_; }
  // The exact derivative of forces() with respect to the creepages (for analytic vehicle
  // Jacobians: finite differences of the law lose about half the digits):
  //   ∂F/∂ξ = k L + F_lin k'(u) ∂u/∂ξ,  ∂u/∂ξ_j = (Fx_lin L_xj + Fy_lin L_yj)/(μN |F_lin|),
  // L = ∂F_lin/∂ξ, k' = −1/3 + 2u/27 (u < 3), −1/u² (u >= 3). At zero creepage it is k(0) L = L
  // (the |F_lin| kink multiplies F_lin = 0); zero load gives zero; the spin column is zero.
  // Throws vdsim::Error for the load-oscillation variant (a > 0), known only implicitly.
  CreepJacobian jacobian(const Creepages& xi, double normal_load, const CreepCoefficients& f) const;

 private:
  double mu_, a_;
  // Load-oscillation cycle averages, fixed by a (creep.cpp): ū(φ) = Σ taylor_[j] φ^{j+1} for
  // small φ = F_res/(μN0), <(1 + a sin θ)^{1/3}>, and the ū at which φ reaches 1 − a.
  double taylor_[4] = {1.0, 1.0 / 3.0, 5.0 / 27.0, 10.0 / 81.0};
  double mean_cbrt_ = 1.0;
  double u_limit_ = 3.0;
};

// Shen–Hedrick–Elkins (1983): the Johnson–Vermeulen cubic applied to the linear forces
// including the spin term of Fy (u = |(−f11 ξx, −f22 ξy − f23 φ)|/(μN)); the spin moment
// f23 ξy − f33 φ is scaled by the same factor. Edges as Johnson–Vermeulen.
class ShenHedrickElkinsCreep final : public CreepLaw {
 public:
  explicit ShenHedrickElkinsCreep(double friction_coefficient);
  CreepForces forces(const Creepages& xi, double normal_load,
                     const CreepCoefficients& f) const override;
  std::string describe() const override;

 private:
  double mu_;
};

// Polach (1999) without spin: μ_c = (2μ/π)(ε/(1 + ε²) + arctan ε), with the gradient
// ε = π G a b C s /(4 Q μ) expressed through the linear coefficients: G a b C s = |F_lin| with
// F_lin = (−f11 ξx, −f22 ξy), i.e. ε = (π/4) u, u = |F_lin|/(μQ) (Polach's C = |(C11 ξx,
// C22 ξy)|/s). The force acts along F_lin (Polach directs it along the creepage, which differs
// when f11 != f22; along F_lin the small-creepage limit is the linear law per component). The
// optional reduction factors kA, kS (0 < k <= 1) of Polach 2005 enter as
// (2μ/π)(kA ε/(1 + (kA ε)²) + arctan(kS ε)), initial slope (kA + kS)/2 times the linear law;
// they default to 1 (which is the 1999 law). Spin ignored; the spin moment is f23 ξy scaled by
// the same factor. Edges: zero load or creepage gives zero; |F| -> μN as u -> ∞ (from below,
// 1 − 4/(3π ε³), for kA = kS = 1).
class PolachCreep final : public CreepLaw {
 public:
  explicit PolachCreep(double friction_coefficient, double k_adhesion = 1.0, double k_slip = 1.0);
  CreepForces forces(const Creepages& xi, double normal_load,
                     const CreepCoefficients& f) const override;
  std::string describe() const override;

 private:
  double mu_, kA_, kS_;
};

// Kalker's coefficients C11, C22, C23 (Kalker 1990, Table E.3; the table in
// wheel_rail_elements.md), interpolated linearly in g (a/b <= 1: g = a/b; a/b > 1: g = b/a)
// and quadratically in ν through the three columns ν = 0, 0.25, 0.5 of 1/C. The table spans
// 0.1 <= a/b <= 10; it is extended linearly down to g = 0.05 (0.05 <= a/b <= 20, accuracy a
// few per cent there). Throws vdsim::Error for a/b <= 0, g < 0.05 or ν outside [0, 0.5].
struct KalkerCoefficients {
  double c11 = 0.0, c22 = 0.0, c23 = 0.0;
};
KalkerCoefficients kalker_coefficients(double a_over_b, double poisson_ratio);

// f11 = G a b C11, f22 = G a b C22, f23 = G (ab)^{3/2} C23, f33 = 0 (C33 is not tabulated).
// a, b: contact-ellipse semi-axes (a along the rolling direction), m; G shear modulus, Pa.
// Throws vdsim::Error unless a, b, G are positive (and as kalker_coefficients).
CreepCoefficients kalker_linear_coefficients(double a, double b, double shear_modulus,
                                             double poisson_ratio);

}  // namespace vdsim::elements
