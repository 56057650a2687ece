// Profile curves (smoothing spline, conditioning errors), Hertz contact and the two
// equivalent-conicity methods (models/contact/).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "models/contact/conicity.hpp"
#include "models/contact/hertz.hpp"
#include "models/contact/profile_curve.hpp"

using namespace vdsim;
using namespace vdsim::contact;

namespace {

ProfilePoints sampled(double from, double to, double h, double (*f)(double)) {
  ProfilePoints p;
  p.origin = "test.csv";
  int line = 2;
  for (double s = from; s <= to + 1e-12; s += h) {
    p.s.push_back(s);
    p.z.push_back(f(s));
    p.line.push_back(line++);
  }
  return p;
}

double circle(double s) {
  return 0.3 - std::sqrt(0.09 - s * s);
}  // crown R = 0.3 m

std::string message_of(const ProfilePoints& p) {
  try {
    ProfileCurve c(p, 0.0);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// The interpolating spline (L = 0) through a sampled circle: value and curvature errors of a
// cubic spline are O(h⁴ f'''') and O(h² f''''); for R = 0.3 m, h = 0.5 mm inside |s| < 30 mm
// (away from the natural ends, whose f'' = 0 disturbs a few knots) h⁴/R³ ≈ 2e-12 m and
// h²/R³ ≈ 1e-5 1/m; tolerances 1e-10 m and 1e-3 1/m (curvature 3.33 1/m) leave margin.
TEST(ProfileCurve, InterpolatingSplineFollowsACircle) {
  const ProfileCurve c(sampled(-0.04, 0.04, 5e-4, circle), 0.0);
  for (double s = -0.03; s <= 0.03; s += 0.00037) {
    const CurvePoint p = c.at(s);
    EXPECT_NEAR(p.z, circle(s), 1e-10) << s;
    const double exact_d2 = 0.09 / std::pow(0.09 - s * s, 1.5);
    EXPECT_NEAR(p.d2z, exact_d2, 1e-3) << s;
    EXPECT_NEAR(p.dz, s / std::sqrt(0.09 - s * s), 1e-6) << s;
  }
}

// Smoothing removes a short-wavelength ripple and keeps the long shape: a 0.02 mm ripple of
// wavelength 1 mm on the circle, L = 0.5 mm. The spline's transfer at wavenumber k is
// 1/(1 + (kL)⁴) (the continuous analogue of the weighted objective): the ripple (kL = π) is
// attenuated ~98 %, the circle (curvature scale 0.3 m) passes; tolerance 2e-6 m on the value
// (10 % of the ripple).
TEST(ProfileCurve, SmoothingSplineFiltersRipple) {
  ProfilePoints p = sampled(-0.04, 0.04, 5e-5, circle);
  for (std::size_t i = 0; i < p.s.size(); ++i)
    p.z[i] += 2e-5 * std::sin(2 * std::numbers::pi * p.s[i] / 1e-3);
  const ProfileCurve c(p, 5e-4);
  for (double s = -0.03; s <= 0.03; s += 0.00041) EXPECT_NEAR(c.at(s).z, circle(s), 2e-6) << s;
}

TEST(ProfileCurve, ErrorsNameFileAndLine) {
  ProfilePoints p = sampled(-0.04, 0.04, 5e-4, circle);
  p.s[10] = p.s[8];  // turns back
  std::string m = message_of(p);
  EXPECT_NE(m.find("test.csv:12"), std::string::npos) << m;
  EXPECT_NE(m.find("must increase"), std::string::npos) << m;
  p = sampled(-0.04, 0.04, 5e-4, circle);
  p.z[20] = NAN;
  m = message_of(p);
  EXPECT_NE(m.find("test.csv:22"), std::string::npos) << m;
  EXPECT_NE(m.find("not a finite"), std::string::npos) << m;
  p = sampled(-0.04, 0.04, 5e-4, circle);
  for (std::size_t i = 30; i < p.s.size(); ++i) p.s[i] += 0.01;  // a 10 mm hole
  m = message_of(p);
  EXPECT_NE(m.find("test.csv:32"), std::string::npos) << m;
  EXPECT_NE(m.find("gap"), std::string::npos) << m;
}

// Steep ends are cut: a profile that ends in a vertical wall keeps only its flat part.
TEST(ProfileCurve, SteepEndsAreTrimmed) {
  ProfilePoints p = sampled(-0.04, 0.04, 5e-4, circle);
  p.s.insert(p.s.begin(), -0.04 - 1e-5);
  p.z.insert(p.z.begin(), 0.03);  // slope ~ 2000
  p.line.insert(p.line.begin(), 1);
  const ProfileCurve c(p, 0.0);
  EXPECT_DOUBLE_EQ(c.begin(), -0.04);
  EXPECT_EQ(c.first_line(), 2);
}

// Hertz, circle: a³ = 3NR/(4E*), δ = a²/R (Johnson 4.22, 4.23), for A = B = 1/(2R).
// Steel sphere R = 0.46 m on a plane-like partner: the formulas are exact; tolerance 1e-9
// relative (the root of the ellipse equation is found to 1e-13 in log k).
TEST(Hertz, CircleClosedForm) {
  const double R = 0.46, N = 5e4, E = 2.1e11, nu = 0.28;
  const double Es = E / (2 * (1 - nu * nu));
  const HertzContact h = hertz_contact(0.5 / R, 0.5 / R, N, E, nu);
  const double a = std::cbrt(3 * N * R / (4 * Es));
  EXPECT_NEAR(h.a, a, 1e-9 * a);
  EXPECT_NEAR(h.b, a, 1e-9 * a);
  EXPECT_NEAR(h.approach, a * a / R, 1e-9 * a * a / R);
  EXPECT_NEAR(h.stiffness, N / std::pow(h.approach, 1.5), 1e-9 * h.stiffness);
}

// Hertz, ellipse: an independent check of the three defining equations at the result (the
// curvature ratio from the elliptic integrals, the load from the pressure integral
// N = (2/3) π a b p0, and A = p0 b (K − E)/(E* e² a²)); and the N^{1/3} scaling; symmetric in
// swapping A and B (axes swap). Tolerance 1e-9 relative (root tolerance).
TEST(Hertz, EllipseSatisfiesItsEquations) {
  const double A = 0.5 / 0.46, B = 0.5 * (1 / 0.3 - 1 / 2.0), E = 2.1e11, nu = 0.27;
  const double Es = E / (2 * (1 - nu * nu));
  const HertzContact h = hertz_contact(A, B, 6e4, E, nu);
  ASSERT_GT(h.a, h.b);  // A < B: long axis along the rolling direction
  const double e = std::sqrt(1 - std::pow(h.b / h.a, 2));
  const double K = std::comp_ellint_1(e), Ee = std::comp_ellint_2(e);
  EXPECT_NEAR(B / A, (std::pow(h.a / h.b, 2) * Ee - K) / (K - Ee), 1e-8 * B / A);
  const double p0 = 3 * 6e4 / (2 * std::numbers::pi * h.a * h.b);
  EXPECT_NEAR(A, p0 * h.b * (K - Ee) / (Es * e * e * h.a * h.a), 1e-8 * A);
  const HertzContact h8 = hertz_contact(A, B, 8 * 6e4, E, nu);
  EXPECT_NEAR(h8.a, 2 * h.a, 1e-9 * h.a);
  EXPECT_NEAR(h8.approach, 4 * h.approach, 1e-9 * h.approach);
  const HertzContact s = hertz_contact(B, A, 6e4, E, nu);
  EXPECT_NEAR(s.a, h.b, 1e-9 * h.b);
  EXPECT_NEAR(s.b, h.a, 1e-9 * h.a);
}

// For Δr = 2αy both methods give α: the harmonic integral of sin² is exact on the trapezoidal
// rule (tolerance 1e-12), the RK4 period of a harmonic oscillator with 4000 steps per period
// has a relative phase error ~ (2π/4000)⁴/120 ≈ 5e-14, plus the linear interpolation of the
// zero crossing, O(h²) ≈ (2π/4000)²/8 ≈ 3e-7 in the period → tolerance 1e-6 relative.
TEST(Conicity, ConeIsExactByBothMethods) {
  std::vector<double> y, dr;
  for (int i = -200; i <= 200; ++i) {
    y.push_back(i * 1e-4);
    dr.push_back(2 * 0.05 * i * 1e-4);
  }
  for (double a : {1e-3, 3e-3, 10e-3}) {
    EXPECT_NEAR(equivalent_conicity_harmonic(y, dr, a), 0.05, 1e-12);
    EXPECT_NEAR(equivalent_conicity_kinematic(y, dr, a, 0.75, 0.46), 0.05, 5e-8);
  }
  EXPECT_THROW(equivalent_conicity_harmonic(y, dr, 0.03), Error);
}

// A cubic Δr = 2α y + c y³: the describing function is α + (3/8)c ŷ² exactly (∫ sin⁴ = 3π/4);
// the kinematic method, for the Duffing oscillator y'' + k(y + (c/2α) y³) = 0, has the period
// shortened to first order by the factor 1 − (3/8)(c/2α) ŷ²·... i.e. tanγe = α + (3/8) c ŷ²
// + O(c² ŷ⁴) too: they agree to first order in the nonlinearity and differ at second. With
// ε ŷ² = c ŷ²/(2α) = 0.05 the second-order terms are ~ (εŷ²)² α ≈ 2.5e-3 α at most: the
// kinematic method is checked to 3e-3 α. The harmonic one is exact but for the linear
// interpolation of Δr between the 0.01 mm samples: ≤ h²/8 |Δr''| = 1e-10/8 · 6cŷ ≈ 8e-11 m,
// over 2ŷ: 1e-8 → tolerance 2e-8.
TEST(Conicity, CubicAgreesToFirstOrder) {
  const double alpha = 0.05, amp = 5e-3, c = 0.1 * alpha / (amp * amp);
  std::vector<double> y, dr;
  for (int i = -1000; i <= 1000; ++i) {
    const double v = i * 1e-5;
    y.push_back(v);
    dr.push_back(2 * alpha * v + c * v * v * v);
  }
  const double ref = alpha + 3.0 / 8.0 * c * amp * amp;
  EXPECT_NEAR(equivalent_conicity_harmonic(y, dr, amp), ref, 2e-8);
  EXPECT_NEAR(equivalent_conicity_kinematic(y, dr, amp, 0.75, 0.46), ref, 3e-3 * alpha);
  // and they differ by more than the harmonic method's error: a real second-order difference
  EXPECT_GT(std::abs(equivalent_conicity_kinematic(y, dr, amp, 0.75, 0.46) - ref), 1e-7);
}
