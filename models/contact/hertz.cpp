// Hertz elliptical contact (formulas and sources in hertz.hpp).
#include "models/contact/hertz.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/errors.hpp"

namespace vdsim::contact {
namespace {

// For a >= b: the curvature ratio B/A as a function of k = b/a in (0, 1]; and a³ A E*/N,
// δ a E*/N for that k. Near k = 1 (e² < 1e-4) the series of K − E and E/(1−e²) − K (both
// π e²/4 to first order) are used, so the ratio 0/0 does not lose its digits.
struct Shape {
  double ratio, a3, delta_a;
};
Shape shape(double k) {
  const double e2 = 1.0 - k * k;
  const double pi = std::numbers::pi;
  double KmE, EoverK;  // K − E and E/(1−e²) − K
  double K;
  if (e2 < 1e-4) {
    // K = π/2 (1 + e²/4 + 9e⁴/64), E = π/2 (1 − e²/4 − 3e⁴/64)
    K = pi / 2 * (1 + e2 / 4 + 9 * e2 * e2 / 64);
    KmE = pi / 2 * (e2 / 2 + 12 * e2 * e2 / 64);
    // E/(1−e²) = π/2 (1 − e²/4 − 3e⁴/64)(1 + e² + e⁴) = π/2 (1 + 3e²/4 + 45e⁴/64)
    EoverK = pi / 2 * (e2 / 2 + 36 * e2 * e2 / 64);
  } else {
    const double e = std::sqrt(e2);
    K = std::comp_ellint_1(e);
    const double E = std::comp_ellint_2(e);
    KmE = K - E;
    EoverK = E / (k * k) - K;
  }
  Shape s;
  s.ratio = EoverK / KmE;
  // a³ A E*/N = 3 (K − E) / (2π e²); near the circle with (K − E)/e² from the series.
  s.a3 =
      e2 < 1e-4 ? 3.0 / (2.0 * pi) * (pi / 2 * (0.5 + 12 * e2 / 64)) : 3.0 * KmE / (2.0 * pi * e2);
  s.delta_a = 3.0 / (2.0 * pi) * K;  // δ a E*/N
  return s;
}

}  // namespace

HertzContact hertz_contact(double A, double B, double N, double E, double nu) {
  auto bad = [](const std::string& what, double v) {
    throw Error("Hertz contact: " + what + ", got " + std::to_string(v) + ".");
  };
  if (!(A > 0.0) || !std::isfinite(A)) bad("curvature sum A must be > 0 (1/m)", A);
  if (!(B > 0.0) || !std::isfinite(B)) bad("curvature sum B must be > 0 (1/m)", B);
  if (!(N >= 0.0) || !std::isfinite(N)) bad("normal load must be >= 0 N", N);
  if (!(E > 0.0) || !std::isfinite(E)) bad("Young's modulus must be > 0 Pa", E);
  if (!(nu >= 0.0 && nu < 0.5)) bad("Poisson's ratio must be in [0, 0.5)", nu);
  const double Estar = E / (2.0 * (1.0 - nu * nu));
  const bool swap = A > B;  // the long axis across the rolling direction
  const double Amin = swap ? B : A, ratio = swap ? A / B : B / A;
  // The root of ratio(k) = B/A in x = log k on [log 1e-6, 0], where ratio falls from ∞ to 1:
  // Illinois (regula falsi) on log ratio, started from Hertz's k ≈ (A/B)^{2/3}; about 6
  // iterations to 1e-13 instead of 45 for bisection.
  auto f = [&](double x) { return std::log(shape(std::exp(x)).ratio / ratio); };
  double lo = std::log(1e-6), hi = 0.0;
  double flo = f(lo), fhi = std::log(1.0 / ratio);  // ratio(1) = 1 exactly
  if (flo < 0.0)
    throw Error("Hertz contact: the curvature ratio " + std::to_string(ratio) +
                " is beyond the range handled (ellipse axis ratio below 1e-6).");
  double x = std::clamp(-2.0 / 3.0 * std::log(ratio), lo, hi);
  int side = 0;
  for (int it = 0; it < 100 && hi - lo > 1e-13; ++it) {
    const double fx = f(x);
    if (std::abs(fx) < 1e-15) {
      lo = hi = x;
      break;
    }
    if (fx > 0.0) {
      lo = x, flo = fx;
      if (side == 1) fhi *= 0.5;
      side = 1;
    } else {
      hi = x, fhi = fx;
      if (side == -1) flo *= 0.5;
      side = -1;
    }
    x = (lo * fhi - hi * flo) / (fhi - flo);
    if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
  }
  const double k = std::exp(0.5 * (lo + hi));
  const Shape s = shape(k);
  // Dimensionless: a = (s.a3 N / (Amin E*))^{1/3}; δ = s.delta_a N / (a E*).
  const double a1 = std::cbrt(s.a3 / (Amin * Estar));  // a at N = 1
  const double d1 = s.delta_a / (a1 * Estar);          // δ at N = 1
  HertzContact h;
  const double c = std::cbrt(N);
  const double along = a1 * c, across = a1 * k * c;
  h.a = swap ? across : along;
  h.b = swap ? along : across;
  h.approach = d1 * c * c;
  h.stiffness = 1.0 / std::pow(d1, 1.5);
  return h;
}

}  // namespace vdsim::contact
