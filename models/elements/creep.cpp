// Creep laws (shared/models/wheel_rail_elements.md §1–2). Every saturating law here has the form
//   (Fx, Fy, Mz) = k(u) · (Fx_lin, Fy_lin, Mz_lin),   u = |(Fx_lin, Fy_lin)| / (μN),
// with k(u) → 1 as u → 0 (the linear law) and k(u)·u → 1 as u → ∞ (|F| → μN). k is computed
// directly as a function of u (never as F_res/|F_lin|), so zero creepage needs no special case
// and tiny creepages lose no digits. Odd symmetry follows from k depending on |F_lin| only.
#include "models/elements/creep.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/errors.hpp"
#include "core/format.hpp"

namespace vdsim::elements {
namespace {

constexpr double kPi = std::numbers::pi;

void require_friction(const char* law, double mu) {
  if (!(mu > 0.0) || !std::isfinite(mu))
    throw Error(std::string(law) + ": friction_coefficient (mu) must be a positive number, got " +
                format_number(mu) + ".");
}

CreepForces scaled(double k, double fx, double fy, double mz) {
  return {k * fx, k * fy, k * mz};
}

// Johnson–Vermeulen, inverted (Weinstock 3-27/3-28 solved for F_R): with s the creepage
// measured in units of its value at saturation, 3-27 reads s = 1 − (1 − F_R/(μN))^{1/3}, and
// the linear limit F_R = 3 s μN identifies u = 3 s. Hence F_R/(μN) = 1 − (1 − u/3)³
// = u − u²/3 + u³/27 (u < 3), and k = F_R/(μN u) = 1 − u/3 + u²/27; k = 1/u beyond u = 3.
// At u = 3 both branches give 1/3 and d(F_R/μN)/du = (1 − u/3)² and its derivative vanish:
// the resultant is C2 in u there.
double jv_ratio(double u) {
  return u < 3.0 ? 1.0 + u * (-1.0 / 3.0 + u / 27.0) : 1.0 / u;
}

// ---- Normal-load oscillation (Weinstock 3-29 … 3-32) -----------------------------------------
//
// With N = N0 n(θ), n = 1 + a sin θ, Weinstock's 3-29 is 3-27 with N^{1/3} = N0^{1/3} n^{1/3} in
// the compliance and μN0 n in the saturation. In the normalised variables of jv_ratio
// (u = 3 s at the nominal load N0, φ = F_R/(μN0)) the creepage during the cycle is
//   u(θ) = 3 n^{1/3} [1 − (1 − φ/n)^{1/3}] = 3 [n^{1/3} − (n − φ)^{1/3}],
// and 3-31/3-32 average the creepage over θ at a fixed force (the force follows the slow
// lateral dynamics, the load oscillates above 40 Hz):
//   ū(φ) = 3 [ M(1) − M(1 − φ) ],   M(c) = <(c + a sin θ)^{1/3}>_θ,   0 <= φ <= 1 − a.
// (Weinstock's 3-30 prints C1 and Fx where C2 and Fy are meant; the direction F/F_R is fixed
// during the cycle, so the averaged creepage vector stays parallel to the force, as in JV.)
// The force law is the inverse, φ(ū), found by Newton's method; forces are φ/ū times F_lin.
//
// Closed form of the cycle mean: <(c + a sin θ)^p> = c^p ₂F₁(−p/2, (1 − p)/2; 1; (a/c)²)
// (expand in powers of a sin θ, <sin^{2k}> = (2k)!/(4^k k!²); valid for a <= c). The series is
// summed directly for z = (a/c)² <= 1/2 and through Abramowitz & Stegun 15.3.6 (the z -> 1 − z
// transformation) above, so it converges geometrically with ratio <= 1/2 up to z = 1.
//
// Consequences, all from Jensen's inequality on the convex c -> c^{1/3} − (c − φ)^{1/3}:
//   - a = 0 gives ū = 3[1 − (1 − φ)^{1/3}], plain JV (the constructor keeps the plain branch);
//   - ū(φ) >= the plain JV creepage at every φ, so the force curve is lower everywhere;
//   - small φ: ū = φ <n^{-2/3}> + ..., so the initial slope is 1/<n^{-2/3}> < 1 (the creep
//     coefficient drops: f ∝ N^{2/3} and the mean compliance <N^{-2/3}> exceeds N0^{-2/3});
//   - the force cannot exceed μN0(1 − a): beyond it the contact slides at the load minimum
//     (ū is finite there, ū_limit = 3[M(1) − M(a)]). dū/dφ = <(1 − φ + a sin θ)^{-2/3}> grows
//     without bound as φ -> 1 − a (the integrand ~ δθ^{-4/3} at θ = 3π/2), so dφ/dū -> 0: the
//     curve meets its limit with zero slope and is C1 in ū, as plain JV is at u = 3.

// ₂F₁(A, B; C; z) by its power series; used for 0 <= z <= 1/2.
double hyp2f1_series(double A, double B, double C, double z) {
  double term = 1.0, sum = 1.0;
  for (int k = 0; k < 200; ++k) {
    term *= (A + k) * (B + k) / ((C + k) * (k + 1.0)) * z;
    sum += term;
    if (std::abs(term) <= 1e-17 * std::abs(sum)) break;
  }
  return sum;
}

// ₂F₁(A, B; 1; z), 0 <= z <= 1, 1 − A − B not an integer (A & S 15.3.6 for z > 1/2).
double hyp2f1_c1(double A, double B, double z) {
  if (z <= 0.5) return hyp2f1_series(A, B, 1.0, z);
  const double w = 1.0 - z;
  const double s = 1.0 - A - B;  // C − A − B
  const double regular = std::tgamma(s) / (std::tgamma(1.0 - A) * std::tgamma(1.0 - B)) *
                         hyp2f1_series(A, B, 1.0 - s, w);
  if (w <= 0.0) return s > 0.0 ? regular : HUGE_VAL;
  return regular + std::pow(w, s) * std::tgamma(-s) / (std::tgamma(A) * std::tgamma(B)) *
                       hyp2f1_series(1.0 - A, 1.0 - B, 1.0 + s, w);
}

// <(c + a sin θ)^p> over a cycle, 0 <= a <= c, c > 0.
double mean_power(double c, double a, double p) {
  const double r = a / c;
  return std::pow(c, p) * hyp2f1_c1(-0.5 * p, 0.5 * (1.0 - p), std::min(r * r, 1.0));
}

// Below this fraction of the limit 1 − a, ū(φ) is summed from its Taylor series in φ (the
// difference M(1) − M(1 − φ) would cancel: relative error ~1e-16/φ). Four terms: truncation
// ~(φ/(1 − a))⁴ <= 1e-12 relative; the difference form above it errs by <= ~5e-13/(1 − a)
// relative (measured against a brute-force cycle average: worst just above the threshold).
constexpr double kTaylorFraction = 1e-3;

struct OscillationCurve {
  double a;             // load oscillation ratio
  const double* kappa;  // Taylor coefficients of ū(φ), φ¹ … φ⁴
  double mean_cbrt;     // M(1)
  double u_limit;       // ū(1 − a)

  double phi_limit() const { return 1.0 - a; }
  bool taylor(double phi) const { return phi < kTaylorFraction * phi_limit(); }

  double ubar(double phi) const {
    if (taylor(phi)) return phi * (kappa[0] + phi * (kappa[1] + phi * (kappa[2] + phi * kappa[3])));
    return 3.0 * (mean_cbrt - mean_power(1.0 - phi, a, 1.0 / 3.0));
  }
  double dubar(double phi) const {
    if (taylor(phi))
      return kappa[0] + phi * (2.0 * kappa[1] + phi * (3.0 * kappa[2] + phi * 4.0 * kappa[3]));
    return mean_power(1.0 - phi, a, -2.0 / 3.0);  // +inf at the limit
  }

  // φ(ū) for ū > 0: safeguarded Newton. ū(φ) is increasing and convex, so φ0 = ū/ū'(0) lies
  // at or above the root and Newton from there descends monotonically; the bracket [lo, hi]
  // and bisection only guard against rounding near the limit, where ū' is unbounded.
  double phi(double u) const {
    if (std::isnan(u)) return u;
    if (u >= u_limit) return phi_limit();
    double lo = 0.0, hi = phi_limit();
    double x = u / kappa[0];
    if (!(x < hi)) x = 0.5 * hi;
    for (int it = 0; it < 100; ++it) {
      const double r = ubar(x) - u;
      if (r == 0.0) return x;
      (r > 0.0 ? hi : lo) = x;
      const double next = x - r / dubar(x);
      // ū carries ~1e-15 absolute rounding off the Taylor branch and ū' >= 1: a Newton step
      // this small is at the resolution of φ.
      if (std::abs(next - x) <= 1e-14 * x + 1e-15) return next;
      x = next > lo && next < hi ? next : 0.5 * (lo + hi);
      if (hi - lo <= 1e-15 * hi) return x;
    }
    return x;
  }
};

}  // namespace

// ---- Linear ----------------------------------------------------------------------------------

CreepForces LinearCreep::forces(const Creepages& xi, double /*normal_load*/,
                                const CreepCoefficients& f) const {
  // wheel_rail_elements.md §1: Fx = −f11 ξx, Fy = −f22 ξy − f23 φ, Mz = f23 ξy − f33 φ.
  return {-f.f11 * xi.longitudinal, -f.f22 * xi.lateral - f.f23 * xi.spin,
          f.f23 * xi.lateral - f.f33 * xi.spin};
}

// ---- Johnson–Vermeulen -----------------------------------------------------------------------

JohnsonVermeulenCreep::JohnsonVermeulenCreep(double friction_coefficient, double load_oscillation)
    : mu_(friction_coefficient), a_(load_oscillation) {
  require_friction("JohnsonVermeulenCreep", mu_);
  if (!(a_ >= 0.0 && a_ < 1.0))
    throw Error(
        "JohnsonVermeulenCreep: load_oscillation (a, the oscillating part of the normal load "
        "over its mean) must be in [0, 1), got " +
        format_number(a_) + ".");
  if (a_ == 0.0) return;  // plain law; the members keep the a = 0 values
  // ū(φ) = Σ_j κ_j φ^j with κ_j = −3 (−1)^j binom(1/3, j) <n^{1/3 − j}> (Taylor expansion of
  // M(1 − φ) in φ): κ1 = <n^{-2/3}>, κ2 = <n^{-5/3}>/3, κ3 = 5<n^{-8/3}>/27, κ4 = 10<n^{-11/3}>/81
  // (a = 0: 1, 1/3, 5/27, 10/81, the series of 3[1 − (1 − φ)^{1/3}]).
  taylor_[0] = mean_power(1.0, a_, -2.0 / 3.0);
  taylor_[1] = mean_power(1.0, a_, -5.0 / 3.0) / 3.0;
  taylor_[2] = mean_power(1.0, a_, -8.0 / 3.0) * 5.0 / 27.0;
  taylor_[3] = mean_power(1.0, a_, -11.0 / 3.0) * 10.0 / 81.0;
  mean_cbrt_ = mean_power(1.0, a_, 1.0 / 3.0);
  u_limit_ = 3.0 * (mean_cbrt_ - mean_power(a_, a_, 1.0 / 3.0));  // ū at φ = 1 − a
}

CreepForces JohnsonVermeulenCreep::forces(const Creepages& xi, double normal_load,
                                          const CreepCoefficients& f) const {
  if (normal_load <= 0.0) return {};  // no contact; NaN falls through and propagates
  // Spin ignored: F_lin = (−f11 ξx, −f22 ξy), Mz_lin = f23 ξy (wheel_rail_elements.md §1).
  const double fx = -f.f11 * xi.longitudinal;
  const double fy = -f.f22 * xi.lateral;
  const double mz = f.f23 * xi.lateral;
  const double u = std::hypot(fx, fy) / (mu_ * normal_load);  // Weinstock 3-26, normalised
  if (a_ == 0.0) return scaled(jv_ratio(u), fx, fy, mz);
  // Load oscillation: k = φ(ū)/ū, with ū the creepage at nominal load in units of μN0/f.
  const OscillationCurve curve{a_, taylor_, mean_cbrt_, u_limit_};
  const double k = u == 0.0 ? 1.0 / taylor_[0] : curve.phi(u) / u;
  return scaled(k, fx, fy, mz);
}

CreepJacobian JohnsonVermeulenCreep::jacobian(const Creepages& xi, double normal_load,
                                              const CreepCoefficients& f) const {
  if (a_ != 0.0)
    throw Error("JohnsonVermeulenCreep::jacobian: not available with load oscillation (a = " +
                format_number(a_) + "); use finite differences of forces()");
  CreepJacobian J;
  if (normal_load <= 0.0) return J;
  const double fx = -f.f11 * xi.longitudinal, fy = -f.f22 * xi.lateral, mz = f.f23 * xi.lateral;
  // L = ∂(Fx_lin, Fy_lin, Mz_lin)/∂(ξx, ξy); the spin column stays zero.
  const double L[3][2] = {{-f.f11, 0.0}, {0.0, -f.f22}, {0.0, f.f23}};
  const double muN = mu_ * normal_load;
  const double r = std::hypot(fx, fy), u = r / muN;
  const double k = jv_ratio(u);
  const double dk = u < 3.0 ? -1.0 / 3.0 + 2.0 * u / 27.0 : -1.0 / (u * u);
  const double lin[3] = {fx, fy, mz};
  for (int j = 0; j < 2; ++j) {
    const double du = r > 0.0 ? (fx * L[0][j] + fy * L[1][j]) / (muN * r) : 0.0;
    for (int i = 0; i < 3; ++i) J.d[i][j] = k * L[i][j] + lin[i] * dk * du;
  }
  return J;
}

std::string JohnsonVermeulenCreep::describe() const {
  std::string s = "Johnson-Vermeulen (mu = " + format_number(mu_);
  if (a_ > 0.0) s += ", normal-load oscillation a = " + format_number(a_);
  return s + ")";
}

// ---- Shen–Hedrick–Elkins ---------------------------------------------------------------------

ShenHedrickElkinsCreep::ShenHedrickElkinsCreep(double friction_coefficient)
    : mu_(friction_coefficient) {
  require_friction("ShenHedrickElkinsCreep", mu_);
}

CreepForces ShenHedrickElkinsCreep::forces(const Creepages& xi, double normal_load,
                                           const CreepCoefficients& f) const {
  if (normal_load <= 0.0) return {};
  // Shen, Hedrick & Elkins (1983): JV's cubic on the full linear forces, spin included.
  const CreepForces lin = LinearCreep{}.forces(xi, normal_load, f);
  const double u = std::hypot(lin.longitudinal, lin.lateral) / (mu_ * normal_load);
  return scaled(jv_ratio(u), lin.longitudinal, lin.lateral, lin.spin_moment);
}

std::string ShenHedrickElkinsCreep::describe() const {
  return "Shen-Hedrick-Elkins (mu = " + format_number(mu_) + ")";
}

// ---- Polach ----------------------------------------------------------------------------------

PolachCreep::PolachCreep(double friction_coefficient, double k_adhesion, double k_slip)
    : mu_(friction_coefficient), kA_(k_adhesion), kS_(k_slip) {
  require_friction("PolachCreep", mu_);
  if (!(kA_ > 0.0 && kA_ <= 1.0))
    throw Error("PolachCreep: k_adhesion (kA) must be in (0, 1], got " + format_number(kA_) + ".");
  if (!(kS_ > 0.0 && kS_ <= 1.0))
    throw Error("PolachCreep: k_slip (kS) must be in (0, 1], got " + format_number(kS_) + ".");
}

CreepForces PolachCreep::forces(const Creepages& xi, double normal_load,
                                const CreepCoefficients& f) const {
  if (normal_load <= 0.0) return {};
  const double fx = -f.f11 * xi.longitudinal;
  const double fy = -f.f22 * xi.lateral;
  const double mz = f.f23 * xi.lateral;
  const double u = std::hypot(fx, fy) / (mu_ * normal_load);
  // Polach (1999) ε = π G a b C s/(4 Q μ) with G a b C s = |F_lin|: ε = (π/4) u.
  const double eps = 0.25 * kPi * u;
  // F/(μQ) = (2/π)(kA ε/(1 + (kA ε)²) + arctan(kS ε))  (Polach 1999; kA, kS of Polach 2005),
  // k = F/(μQ u) = ½ [kA/(1 + (kA ε)²) + arctan(kS ε)/ε], → (kA + kS)/2 as ε → 0.
  const double ka_eps = kA_ * eps;
  const double atan_over_eps = eps > 0.0 ? std::atan(kS_ * eps) / eps : kS_;
  const double k = 0.5 * (kA_ / (1.0 + ka_eps * ka_eps) + atan_over_eps);
  return scaled(k, fx, fy, mz);
}

std::string PolachCreep::describe() const {
  std::string s = "Polach (mu = " + format_number(mu_);
  if (kA_ != 1.0 || kS_ != 1.0)
    s += ", kA = " + format_number(kA_) + ", kS = " + format_number(kS_);
  return s + ")";
}

}  // namespace vdsim::elements
