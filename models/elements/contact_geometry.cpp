// Wheel/rail contact geometry: conical wheels, Weinstock's polynomial profile and contact tables
// (shared/models/wheel_rail_elements.md §3; Weinstock 3-1 … 3-19).
//
// ---- The gravitational force, from the potential energy --------------------------------------
//
// Quasi-statically, without friction, a wheelset under axle load W (acting at its centre) stays
// in contact with both rails; its one free coordinate is u, and the centre height z0(u) and the
// roll φ(u) follow from the two contact constraints. The normal loads do no work along that
// motion (frictionless, no separation), so virtual work gives their lateral resultant as
//   F(u) = −dU/du,   U(u) = W [z0(u) − z0(0)]                                  (3-4, 3-5)
// — the force that holds a displaced wheelset in equilibrium is Weinstock's F_yg = +dU/du; the
// rails push back with F = −F_yg, restoring when U rises with |u|.
//
// Knife-edge rails (contacts fixed on the rails at ±l). The axle line passes through the
// wheels' axle points at heights r1, r2 above the left and right contacts; so the roll is
// φ = (r1 − r2)/(2l) (3-2) and the centre, displaced by u, sits at
//   z0 = (r1 + r2)/2 + u φ                                                    (3-1)
// (heights relative to the centred wheelset, small angles). Hence
//   U/W = u (r1 − r2)/(2l) + (r1 + r2)/2 − r0                                 (3-3)
//   F/W = −[(r1 − r2)/(2l) + u (r1' − r2')/(2l) + (r1' + r2')/2]               (−3-5)
//   dF/du / W = −[(r1' − r2')/l + u (r1'' − r2'')/(2l) + (r1'' + r2'')/2]      (−3-6)
// Cone, r1,2 = r0 ± α u (3-7): U = α W u²/l, F = −2αW u/l, Kg = 2αW/l (3-8), restoring.
//
// The same force as the resultant of the normal loads. With t_L = tan(γ_L + φ),
// t_R = tan(γ_R − φ) (contact angles in the track frame), b_L, b_R the contact points' lateral
// distances from the centre and r_L, r_R the rolling radii, a small rotation δφ and lift δz0
// move the wheel's material point at a contact by (δu + r δφ, δz0 ± b δφ); contact is kept when
// that motion is tangent to the rail:
//    t_L (1 + r_L φ') = z0' + b_L φ',       −t_R (1 + r_R φ') = z0' − b_R φ'.
// Solving,
//   φ'  = (t_L + t_R) / (b_L + b_R − t_L r_L − t_R r_R)
//   F/W = −z0' = −[b_R t_L (1 + r_L φ') − b_L t_R (1 + r_R φ')] / (b_L + b_R).
// To first order this is −(N_L t_L − N_R t_R)/W with the lever-rule vertical loads
// N_L = W b_R/(b_L + b_R), N_R = W b_L/(b_L + b_R): the lateral components of the two normal
// loads. For the knife-edge cone (b = l ∓ u, γ = α, φ = αu/l) it gives
// −(2αu/l)(1 + α r0/l + O(α²)): 3-8, the relative α r0/l coming from the contact point lying r0
// below the centre (second order, dropped in 3-1). Note what gives 3-8 its factor 2: with equal
// loads W/2 the normals only give −W φ = −αW u/l; the other half is the load transfer
// N_L − N_R = W u/l towards the side the centre moved to, times the contact angle α.
//
// In flange contact r φ' is of order one (the roll changes fast), so tables with contact
// positions and a rolling radius use the rigid-contact form; other tables use the knife-edge
// potential 3-1/3-3 with their tabulated roll.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"
#include "core/format.hpp"
#include "models/elements/contact.hpp"

namespace vdsim::elements {
namespace {

void require(bool ok, const std::string& who, const std::string& what, double v) {
  if (!ok) throw Error(who + ": " + what + ", got " + format_number(v) + ".");
}

// ---- Monotone piecewise-cubic Hermite interpolation (Fritsch & Butland 1984; Moler's pchip) ---
//
// Knot slopes: the weighted harmonic mean of the neighbouring secants where they have the same
// sign, else 0; so monotone data give a monotone interpolant and no overshoot at a flange jump.
// The ends use the three-point formula limited as in pchip. Linear data are reproduced exactly
// (every slope equals the common secant), which makes a conical table exact.
std::vector<double> pchip_slopes(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  std::vector<double> d(n, 0.0);
  std::vector<double> h(n - 1), del(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    h[k] = x[k + 1] - x[k];
    del[k] = (y[k + 1] - y[k]) / h[k];
  }
  if (n == 2) {
    d[0] = d[1] = del[0];
    return d;
  }
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (del[k - 1] * del[k] > 0.0) {
      const double w1 = 2.0 * h[k] + h[k - 1], w2 = h[k] + 2.0 * h[k - 1];
      d[k] = (w1 + w2) / (w1 / del[k - 1] + w2 / del[k]);
    }
  }
  auto end_slope = [](double h0, double h1, double del0, double del1) {
    double s = ((2.0 * h0 + h1) * del0 - h0 * del1) / (h0 + h1);
    if (s * del0 <= 0.0)
      s = 0.0;
    else if (del0 * del1 < 0.0 && std::abs(s) > 3.0 * std::abs(del0))
      s = 3.0 * del0;
    return s;
  };
  d[0] = end_slope(h[0], h[1], del[0], del[1]);
  d[n - 1] = end_slope(h[n - 2], h[n - 3], del[n - 2], del[n - 3]);
  return d;
}

// Derivative at the knots of the parabola through each three neighbouring points (one-sided at
// the ends): second-order accurate, exact for quadratics, so the knife-edge potential of a
// cone (U ∝ u²) gives its force exactly.
std::vector<double> knot_derivative(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  std::vector<double> d(n);
  if (n == 2) {
    d[0] = d[1] = (y[1] - y[0]) / (x[1] - x[0]);
    return d;
  }
  auto three_point = [&](std::size_t a, double at) {  // parabola through a, a+1, a+2 at `at`
    const double x0 = x[a], x1 = x[a + 1], x2 = x[a + 2];
    return y[a] * (2.0 * at - x1 - x2) / ((x0 - x1) * (x0 - x2)) +
           y[a + 1] * (2.0 * at - x0 - x2) / ((x1 - x0) * (x1 - x2)) +
           y[a + 2] * (2.0 * at - x0 - x1) / ((x2 - x0) * (x2 - x1));
  };
  d[0] = three_point(0, x[0]);
  for (std::size_t k = 1; k + 1 < n; ++k) d[k] = three_point(k - 1, x[k]);
  d[n - 1] = three_point(n - 3, x[n - 1]);
  return d;
}

// Hermite basis on [x_i, x_i + h] at t = (u − x_i)/h, for values and for d/du.
struct Hermite {
  double h00, h10, h01, h11;  // value weights (h10, h11 already times h)
  double d00, d10, d01, d11;  // derivative weights (per unit u)
  Hermite(double t, double h) {
    const double t2 = t * t, t3 = t2 * t;
    h00 = 2 * t3 - 3 * t2 + 1;
    h10 = (t3 - 2 * t2 + t) * h;
    h01 = -2 * t3 + 3 * t2;
    h11 = (t3 - t2) * h;
    d00 = (6 * t2 - 6 * t) / h;
    d10 = 3 * t2 - 4 * t + 1;
    d01 = (-6 * t2 + 6 * t) / h;
    d11 = 3 * t2 - 2 * t;
  }
  double value(const std::vector<double>& y, const std::vector<double>& d, std::size_t i) const {
    return h00 * y[i] + h10 * d[i] + h01 * y[i + 1] + h11 * d[i + 1];
  }
  double slope(const std::vector<double>& y, const std::vector<double>& d, std::size_t i) const {
    return d00 * y[i] + d10 * d[i] + d01 * y[i + 1] + d11 * d[i + 1];
  }
};

// Column indices of TabulatedGeometry::slopes_.
enum Col : std::size_t {
  kDrL,
  kDrR,
  kGamL,
  kGamR,
  kRoll,
  kForce,
  kAL,
  kAR,
  kBL,
  kBR,
  kC11L,
  kC11R,
  kC22L,
  kC22R,
  kC23L,
  kC23R,
  kNL,
  kNR,
  kNumCols
};

}  // namespace

// ---- ConicalGeometry ----------------------------------------------------------------------

ConicalGeometry::ConicalGeometry(double conicity, double contact_half_distance,
                                 double gravitational_stiffness)
    : alpha_(conicity), l_(contact_half_distance), kg_(gravitational_stiffness) {
  const std::string who = "ConicalGeometry";
  require(alpha_ >= 0.0 && std::isfinite(alpha_), who, "conicity must be zero or positive", alpha_);
  require(l_ > 0.0 && std::isfinite(l_), who, "contact_half_distance must be a positive number (m)",
          l_);
  require(kg_ >= 0.0 && std::isfinite(kg_), who,
          "gravitational_stiffness must be zero (use 2αW/l) or positive (N/m)", kg_);
}

WheelsetContact ConicalGeometry::at(double u, double axle_load) const {
  WheelsetContact c;
  c.delta_r_left = alpha_ * u;    // 3-7a
  c.delta_r_right = -alpha_ * u;  // 3-7b
  c.gamma_left = c.gamma_right = alpha_;
  c.roll = alpha_ * u / l_;  // 3-2: (r1 − r2)/(2l)
  // 3-8: U = αW u²/l, so F = −dU/du = −(2αW/l) u; or the seed program's kg given directly.
  const double kg = kg_ > 0.0 ? kg_ : 2.0 * alpha_ * axle_load / l_;
  c.gravitational_force = -kg * u;
  c.gravitational_force_slope = -kg;
  return c;
}

std::string ConicalGeometry::describe() const {
  std::string s = "conical wheels on knife-edge rails, conicity " + format_number(alpha_) +
                  ", l = " + format_number(l_) + " m, ";
  s += kg_ > 0.0 ? "gravitational stiffness " + format_number(kg_) + " N/m"
                 : "gravitational stiffness 2αW/l (Weinstock 3-8)";
  return s;
}

// ---- PolynomialProfileGeometry ------------------------------------------------------------

PolynomialProfileGeometry::PolynomialProfileGeometry(double a1, double aN, double n, double delta0,
                                                     double contact_half_distance,
                                                     double rolling_radius, double gauge_stiffness)
    : a1_(a1),
      aN_(aN),
      n_(n),
      d0_(delta0),
      l_(contact_half_distance),
      r0_(rolling_radius),
      ktg_(gauge_stiffness) {
  const std::string who = "PolynomialProfileGeometry";
  require(a1_ >= 0.0 && std::isfinite(a1_), who, "a1 (the tread conicity) must be zero or positive",
          a1_);
  require(std::isfinite(aN_), who, "aN must be a finite number (m^(1-n))", aN_);
  require(n_ >= 1.0 && std::isfinite(n_), who, "the exponent n must be a number >= 1", n_);
  require(d0_ > 0.0 && std::isfinite(d0_), who, "delta0 must be a positive number (m)", d0_);
  require(l_ > 0.0 && std::isfinite(l_), who, "contact_half_distance must be a positive number (m)",
          l_);
  require(r0_ > 0.0 && std::isfinite(r0_), who, "rolling_radius must be a positive number (m)",
          r0_);
  require(ktg_ >= 0.0 && std::isfinite(ktg_), who,
          "gauge_stiffness must be zero (rigid gauge) or a positive number (N/m)", ktg_);
}

double PolynomialProfileGeometry::u_min() const {
  return n_ == std::round(n_) ? -1.0 : -d0_;
}
double PolynomialProfileGeometry::u_max() const {
  return n_ == std::round(n_) ? 1.0 : d0_;
}

namespace {

// g(v) = a1 v + aN vⁿ (3-10) and its derivatives (3-11, 3-12). n = 1 has g'' = 0 (avoid
// 0 · pow(0, −1)).
struct Profile {
  double a1, aN, n;
  double g(double v) const { return a1 * v + aN * std::pow(v, n); }
  double g1(double v) const { return a1 + n * aN * std::pow(v, n - 1.0); }
  double g2(double v) const { return n == 1.0 ? 0.0 : n * (n - 1.0) * aN * std::pow(v, n - 2.0); }
};

}  // namespace

double PolynomialProfileGeometry::contact_offset(double u, double axle_load) const {
  if (ktg_ == 0.0 || axle_load == 0.0 || aN_ == 0.0) return d0_;  // cones do not spread it
  const Profile p{a1_, aN_, n_};
  const double W = axle_load, l = l_;
  // ∂U/∂δ / W, the bracket S of the header (re-derived 3-21), and its δ-derivative.
  auto S = [&](double d, double x) {
    return 0.5 * (p.g1(d + x) + p.g1(d - x)) + x / (2.0 * l) * (p.g1(d + x) - p.g1(d - x));
  };
  auto S_d = [&](double d, double x) {
    return 0.5 * (p.g2(d + x) + p.g2(d - x)) + x / (2.0 * l) * (p.g2(d + x) - p.g2(d - x));
  };
  const double s0 = S(d0_, 0.0);
  // h(δ) = 4 K (δ − δ0) + W [S(δ, u) − S(δ0, 0)] = 0 by Newton from δ0; h is convex for the
  // profiles of interest, and each step is checked to stay where vⁿ is defined.
  const bool integer_n = n_ == std::round(n_);
  double d = d0_;
  for (int it = 0; it < 50; ++it) {
    const double h = 4.0 * ktg_ * (d - d0_) + W * (S(d, u) - s0);
    const double hd = 4.0 * ktg_ + W * S_d(d, u);
    if (!(hd > 0.0))
      throw RecoverableError(
          "PolynomialProfileGeometry: the gauge stiffness " + format_number(ktg_) +
          " N/m is too soft for the profile's curvature at u = " + format_number(u) +
          " m (no stable gauge spread).");
    const double step = h / hd;
    d -= step;
    if (!integer_n && !(d - std::abs(u) >= 0.0))
      throw RecoverableError("PolynomialProfileGeometry: with gauge spreading the contact at u = " +
                             format_number(u) + " m leaves the profile (δ0 − |u| < 0).");
    if (std::abs(step) <= 1e-15 * d0_ + 1e-300) return d;
  }
  throw RecoverableError("PolynomialProfileGeometry: gauge spreading did not converge at u = " +
                         format_number(u) + " m.");
}

WheelsetContact PolynomialProfileGeometry::at(double u, double axle_load) const {
  if (!(u >= u_min() && u <= u_max()))
    throw RecoverableError("PolynomialProfileGeometry: u = " + format_number(u) +
                           " m is outside the profile's range [" + format_number(u_min()) + ", " +
                           format_number(u_max()) + "] m (|u| <= delta0 for a non-integer n).");
  const Profile p{a1_, aN_, n_};
  const double d = contact_offset(u, axle_load);
  const double vl = d + u, vr = d - u;
  const double dr1 = p.g(vl) - p.g(d0_), dr2 = p.g(vr) - p.g(d0_);  // 3-9a/b
  const double r1p = p.g1(vl), r2p = -p.g1(vr);                     // 3-11a/b
  const double r1pp = p.g2(vl), r2pp = p.g2(vr);                    // 3-12a/b
  WheelsetContact c;
  c.delta_r_left = dr1;
  c.delta_r_right = dr2;
  c.gamma_left = p.g1(vl);  // the profile slope at each contact (small angles, as in 3-17)
  c.gamma_right = p.g1(vr);
  c.roll = (dr1 - dr2) / (2.0 * l_);  // 3-2
  const double W = axle_load;
  // −(3-5) and −(3-6), from U/W = u (r1 − r2)/(2l) + (r1 + r2)/2 − r0 (3-3), at fixed δ.
  c.gravitational_force =
      -W * ((dr1 - dr2) / (2.0 * l_) + u * (r1p - r2p) / (2.0 * l_) + 0.5 * (r1p + r2p));
  c.gravitational_force_slope =
      -W * ((r1p - r2p) / l_ + u * (r1pp - r2pp) / (2.0 * l_) + 0.5 * (r1pp + r2pp));
  if (ktg_ > 0.0 && aN_ != 0.0 && W != 0.0) {
    // The gauge's give (header): + (∂²U/∂u∂δ)² / ∂²U/∂δ².
    const double U_ud = W * (0.5 * (r1pp - r2pp) + (p.g1(vl) - p.g1(vr)) / (2.0 * l_) +
                             u / (2.0 * l_) * (r1pp + r2pp));
    const double U_dd = 4.0 * ktg_ + W * (0.5 * (r1pp + r2pp) + u / (2.0 * l_) * (r1pp - r2pp));
    c.gravitational_force_slope += U_ud * U_ud / U_dd;
  }
  return c;
}

std::string PolynomialProfileGeometry::describe() const {
  return "Weinstock polynomial profile g(v) = " + format_number(a1_) + " v + " +
         format_number(aN_) + " v^" + format_number(n_) + ", delta0 = " + format_number(d0_) +
         " m, l = " + format_number(l_) + " m, r0 = " + format_number(r0_) + " m" +
         (ktg_ > 0.0 ? ", gauge stiffness " + format_number(ktg_) + " N/m" : std::string());
}

// ---- TabulatedGeometry --------------------------------------------------------------------

TabulatedGeometry::TabulatedGeometry(ContactTable table) : t_(std::move(table)) {
  const std::string who =
      "contact table" + (t_.origin.empty() ? std::string() : " '" + t_.origin + "'");
  const std::vector<double>& u = t_.u;
  const std::size_t n = u.size();
  if (n < 2) throw Error(who + ": needs at least 2 rows, got " + std::to_string(n) + ".");
  auto row = [&](std::size_t i) {
    return "row " + std::to_string(i + 1) + " (u = " + format_number(u[i]) + " m)";
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(u[i]))
      throw Error(who + ": u at row " + std::to_string(i + 1) + " is not finite (" +
                  format_number(u[i]) + ").");
    if (i > 0 && !(u[i] > u[i - 1]))
      throw Error(who + ": u must increase from row to row, but " + row(i) +
                  " does not exceed row " + std::to_string(i) + " (u = " + format_number(u[i - 1]) +
                  " m).");
  }
  auto check = [&](const std::vector<double>& c, const char* name, bool optional) {
    if (optional && c.empty()) return;
    if (c.size() != n)
      throw Error(who + ": column " + name + " has " + std::to_string(c.size()) + " values for " +
                  std::to_string(n) + " rows of u.");
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(c[i]))
        throw Error(who + ": " + name + " at " + row(i) + " is not finite (" + format_number(c[i]) +
                    ").");
  };
  check(t_.delta_r_left, "delta_r_left", false);
  check(t_.delta_r_right, "delta_r_right", false);
  check(t_.gamma_left, "gamma_left", false);
  check(t_.gamma_right, "gamma_right", false);
  check(t_.roll, "roll", false);

  // Optional column groups: all or none.
  const bool rigid = !t_.contact_position_left.empty() || !t_.contact_position_right.empty();
  if (rigid) {
    check(t_.contact_position_left, "contact_position_left", false);
    check(t_.contact_position_right, "contact_position_right", false);
    require(t_.rolling_radius > 0.0 && std::isfinite(t_.rolling_radius), who,
            "rolling_radius must be given (> 0, m) with the contact positions", t_.rolling_radius);
  }
  const std::vector<std::pair<const std::vector<double>*, const char*>> patch = {
      {&t_.semi_axis_a_left, "semi_axis_a_left"},
      {&t_.semi_axis_a_right, "semi_axis_a_right"},
      {&t_.semi_axis_b_left, "semi_axis_b_left"},
      {&t_.semi_axis_b_right, "semi_axis_b_right"},
      {&t_.c11_left, "c11_left"},
      {&t_.c11_right, "c11_right"},
      {&t_.c22_left, "c22_left"},
      {&t_.c22_right, "c22_right"},
      {&t_.c23_left, "c23_left"},
      {&t_.c23_right, "c23_right"},
      {&t_.normal_force_left, "normal_force_left"},
      {&t_.normal_force_right, "normal_force_right"}};
  const bool any_patch =
      std::any_of(patch.begin(), patch.end(), [](const auto& p) { return !p.first->empty(); });
  if (any_patch)
    for (const auto& [c, name] : patch) {
      if (c->empty())
        throw Error(who + ": the contact-patch columns go together, but " + name + " is missing.");
      check(*c, name, false);
    }

  // Nodal lateral force per unit axle load, f = F/W = −dz0/du (see the top of this file).
  force_per_load_.assign(n, 0.0);
  if (rigid) {
    for (std::size_t i = 0; i < n; ++i) {
      const double bl = t_.contact_position_left[i], br = t_.contact_position_right[i];
      const double rl = t_.rolling_radius + t_.delta_r_left[i];
      const double rr = t_.rolling_radius + t_.delta_r_right[i];
      if (!(bl > 0.0) || !(br > 0.0))
        throw Error(who +
                    ": contact positions must be positive distances from the wheelset "
                    "centre, got " +
                    format_number(bl) + " m (left) and " + format_number(br) + " m (right) at " +
                    row(i) + ".");
      if (!(rl > 0.0) || !(rr > 0.0))
        throw Error(who + ": rolling radius r0 + delta_r is not positive at " + row(i) + ".");
      const double phi = t_.roll[i];
      const double tl = std::tan(t_.gamma_left[i] + phi), tr = std::tan(t_.gamma_right[i] - phi);
      const double den = bl + br - tl * rl - tr * rr;
      // den -> 0: the contact normals pass through a common point on the centre's vertical, the
      // wheelset could roll without lifting its centre; no quasi-static geometry there.
      if (!(den > 1e-3 * (bl + br)))
        throw Error(who + ": the roll kinematics are singular at " + row(i) +
                    " (b_L + b_R − r_L tan(γ_L + φ) − r_R tan(γ_R − φ) = " + format_number(den) +
                    " m); check the contact angles and positions.");
      const double dphi = (tl + tr) / den;
      force_per_load_[i] = -(br * tl * (1.0 + rl * dphi) - bl * tr * (1.0 + rr * dphi)) / (bl + br);
    }
  } else {
    // Knife-edge potential (3-1/3-3) with the tabulated roll: U/W = (Δr_L + Δr_R)/2 + u φ.
    std::vector<double> z(n);
    for (std::size_t i = 0; i < n; ++i)
      z[i] = 0.5 * (t_.delta_r_left[i] + t_.delta_r_right[i]) + u[i] * t_.roll[i];
    force_per_load_ = knot_derivative(u, z);
    for (double& f : force_per_load_) f = -f;
  }

  slopes_.assign(kNumCols, {});
  slopes_[kDrL] = pchip_slopes(u, t_.delta_r_left);
  slopes_[kDrR] = pchip_slopes(u, t_.delta_r_right);
  slopes_[kGamL] = pchip_slopes(u, t_.gamma_left);
  slopes_[kGamR] = pchip_slopes(u, t_.gamma_right);
  slopes_[kRoll] = pchip_slopes(u, t_.roll);
  slopes_[kForce] = pchip_slopes(u, force_per_load_);
  if (any_patch)
    for (std::size_t k = 0; k < patch.size(); ++k)
      slopes_[kAL + k] = pchip_slopes(u, *patch[k].first);
}

double TabulatedGeometry::u_min() const {
  return t_.u.front();
}
double TabulatedGeometry::u_max() const {
  return t_.u.back();
}

namespace {
// Interval index i with u[i] <= x <= u[i+1], or throws RecoverableError.
std::size_t interval(const ContactTable& t, double x) {
  const auto& u = t.u;
  if (!(x >= u.front() && x <= u.back()))
    throw RecoverableError("contact table '" + t.origin + "': u = " + format_number(x) +
                           " m is outside the table's range [" + format_number(u.front()) + ", " +
                           format_number(u.back()) + "] m (derailment, or a step that overshot).");
  const auto it = std::upper_bound(u.begin(), u.end(), x);
  const std::size_t i = static_cast<std::size_t>(it - u.begin());
  return std::min(i == 0 ? 0 : i - 1, u.size() - 2);
}
}  // namespace

WheelsetContact TabulatedGeometry::at(double u, double axle_load) const {
  const std::size_t i = interval(t_, u);
  const Hermite H((u - t_.u[i]) / (t_.u[i + 1] - t_.u[i]), t_.u[i + 1] - t_.u[i]);
  WheelsetContact c;
  c.delta_r_left = H.value(t_.delta_r_left, slopes_[kDrL], i);
  c.delta_r_right = H.value(t_.delta_r_right, slopes_[kDrR], i);
  c.gamma_left = H.value(t_.gamma_left, slopes_[kGamL], i);
  c.gamma_right = H.value(t_.gamma_right, slopes_[kGamR], i);
  c.roll = H.value(t_.roll, slopes_[kRoll], i);
  c.gravitational_force = axle_load * H.value(force_per_load_, slopes_[kForce], i);
  c.gravitational_force_slope = axle_load * H.slope(force_per_load_, slopes_[kForce], i);
  return c;
}

std::pair<WheelContactPatch, WheelContactPatch> TabulatedGeometry::contact_patches(double u) const {
  if (!has_contact_patches())
    throw Error("contact table '" + t_.origin +
                "' has no contact-patch columns (semi-axes, Kalker coefficients).");
  const std::size_t i = interval(t_, u);
  const Hermite H((u - t_.u[i]) / (t_.u[i + 1] - t_.u[i]), t_.u[i + 1] - t_.u[i]);
  auto v = [&](const std::vector<double>& y, std::size_t k) { return H.value(y, slopes_[k], i); };
  WheelContactPatch L, R;
  L.semi_axis_a = v(t_.semi_axis_a_left, kAL);
  R.semi_axis_a = v(t_.semi_axis_a_right, kAR);
  L.semi_axis_b = v(t_.semi_axis_b_left, kBL);
  R.semi_axis_b = v(t_.semi_axis_b_right, kBR);
  L.c11 = v(t_.c11_left, kC11L);
  R.c11 = v(t_.c11_right, kC11R);
  L.c22 = v(t_.c22_left, kC22L);
  R.c22 = v(t_.c22_right, kC22R);
  L.c23 = v(t_.c23_left, kC23L);
  R.c23 = v(t_.c23_right, kC23R);
  L.normal_force = v(t_.normal_force_left, kNL);
  R.normal_force = v(t_.normal_force_right, kNR);
  return {L, R};
}

std::string TabulatedGeometry::describe() const {
  return "contact table '" + t_.origin + "': " + std::to_string(t_.u.size()) + " rows, u from " +
         format_number(t_.u.front() * 1e3) + " to " + format_number(t_.u.back() * 1e3) + " mm, " +
         (t_.contact_position_left.empty()
              ? "gravitational force from the knife-edge potential (Weinstock 3-1/3-3)"
              : "gravitational force from the rigid-contact roll kinematics") +
         (has_contact_patches() ? ", with contact patches" : "");
}

}  // namespace vdsim::elements
