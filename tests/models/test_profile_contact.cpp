// Contact geometry of a wheelset from profiles (models/contact/wheel_rail_pair.hpp) against
// closed forms: a conical wheel on a knife-edge rail, circular-arc wheels on circular-arc rails.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "models/contact/conicity.hpp"
#include "models/contact/sweep_summary.hpp"
#include "models/contact/wheel_rail_pair.hpp"

using namespace vdsim::contact;

namespace {

template <class F>
ProfilePoints sampled(double from, double to, double h, F f, const char* name) {
  ProfilePoints p;
  p.origin = name;
  const int n = static_cast<int>(std::lround((to - from) / h));
  for (int i = 0; i <= n; ++i) {
    const double s = from + i * h;
    p.s.push_back(s);
    p.z.push_back(f(s));
    p.line.push_back(i + 1);
  }
  return p;
}

// Newton on two equations in (z0, φ), Jacobian by central differences: the references below
// are small systems solved to 1e-15, independent of the contact search.
template <class F>
Eigen::Vector2d newton2(F f, Eigen::Vector2d x) {
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector2d r = f(x);
    Eigen::Matrix2d J;
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d h = Eigen::Vector2d::Zero();
      h[k] = 1e-7;
      J.col(k) = (f(x + h) - f(x - h)) / 2e-7;
    }
    const Eigen::Vector2d dx = J.inverse() * r;
    x -= dx;
    if (dx.norm() < 1e-15) break;
  }
  return x;
}

// A rail whose head is a circle of radius rho (top at s = 0), continued by its tangents at
// ±60° down to 20 mm: the gauge point lies on the tangent.
ProfilePoints crown_rail(double rho) {
  const double t = std::numbers::pi / 3, st = rho * std::sin(t), zt = rho * (1 - std::cos(t));
  const double send = st + (0.02 - zt) / std::tan(t);
  return sampled(
      -send, send, 2.5e-5,
      [=](double s) {
        const double u = std::abs(s);
        return u <= st ? rho - std::sqrt(rho * rho - s * s) : zt + (u - st) * std::tan(t);
      },
      "crown_rail");
}

}  // namespace

// ---- A conical wheel on a knife-edge rail ----------------------------------------------------
//
// Wheel: r(s) = r0 − α s (z = −α s), a cone of half-angle β = atan α. Rail: a crown of radius
// ρ = 2 mm, a knife edge to within ρ: a line is tangent to a circle iff the line offset by ρ
// passes through the circle's centre C, so the contact is exactly that of the knife edge C on
// the cone offset by ρ, i.e. r0 → r0 + ρ√(1 + α²), while the rolling radii (on the real cone)
// differ from the offset cone's by the same ρ sin β on both wheels: Δr is the knife-edge's.
// With C_L = (Yc, −ρ) and C_R = (−Yc, −ρ) in the track frame, the centre at (y, z0) rolled
// by φ, each C seen from the wheelset, (b, z) = Rot(−φ)(C − (y, z0)), lies on its offset
// generator: z = −r0' + α(|b| − l). Two equations for (z0, φ), solved by Newton; then
// Δr = −α(b_L + b_R) and the centre rise z0(y) − z0(0). To first order Δr = 2αy, φ = αy/l and
// the rise is αy²/l (Weinstock 3-1 … 3-8: U = αW y²/l, Kg = 2αW/l), all with relative
// corrections O(α r0/l) (the contact points lie r0 below the centre).
//
// The elastic approach is made negligible with E = 1e16 Pa: δ ∝ E^{-2/3}, ~7e-8 m here, and
// only the small difference between the two wheels' approaches (loads differ by ~y/l) moves
// the roll: ≤ 1e-8 m over 2l. Tolerances: Δr 2e-8 m, roll 2e-8 rad, rise 2e-8 m.
TEST(ProfileContact, ConeOnKnifeEdgeMatchesTheExactRigidSolution) {
  const double alpha = 0.05, rho = 2e-3, r0 = 0.46;
  PairSettings set;
  set.gauge = 1.435;
  set.flange_back_distance = 1.36;
  set.rolling_radius = r0;
  set.axle_load = 1e5;
  set.young_modulus = 1e16;
  const ProfilePoints wheel = sampled(
      -0.06, 0.06, 5e-4, [=](double s) { return -alpha * s; }, "cone");
  const ProfilePoints rail = crown_rail(rho);
  const WheelRailPair pair(wheel, rail, set);
  const double Yc = pair.rail_lateral(0.0);   // crown centre, lateral
  const double l = pair.wheel_position(0.0);  // where the cone has radius r0
  const double r0p = r0 + rho * std::sqrt(1 + alpha * alpha);
  auto exact = [&](double y) {
    auto res = [&](const Eigen::Vector2d& x) {
      const double z0 = x[0], c = std::cos(x[1]), s = std::sin(x[1]);
      Eigen::Vector2d r;
      for (int w = 0; w < 2; ++w) {
        const double X = (w == 0 ? Yc : -Yc) - y, Z = -rho - z0;
        const double b = c * X + s * Z, z = -s * X + c * Z;
        r[w] = z - (-r0p + alpha * (std::abs(b) - l));
      }
      return r;
    };
    const Eigen::Vector2d x = newton2(res, Eigen::Vector2d(r0, 0.0));
    const double c = std::cos(x[1]), s = std::sin(x[1]);
    const double bL = c * (Yc - y) + s * (-rho - x[0]), bR = c * (-Yc - y) + s * (-rho - x[0]);
    return std::array<double, 3>{x[0], x[1], -alpha * (bL + bR)};  // z0, φ, Δr
  };
  const auto e0 = exact(0.0);
  const ShiftResult c0 = pair.solve(0.0);
  const double lc = c0.left.equivalent.contact_position;
  const double rp = c0.left.equivalent.rolling_radius + rho * std::sqrt(1 + alpha * alpha);
  for (double y : {-8e-3, -3e-3, 1e-3, 2e-3, 5e-3, 9e-3}) {
    const ShiftResult r = pair.solve(y);
    const auto e = exact(y);
    const double dr = r.left.equivalent.rolling_radius - r.right.equivalent.rolling_radius;
    EXPECT_NEAR(dr, e[2], 2e-8) << y;
    EXPECT_NEAR(r.roll, e[1], 2e-8) << y;
    EXPECT_NEAR(r.centre_height - c0.centre_height, e[0] - e0[0], 2e-8) << y;
    // Closed form (Weinstock 3-1 … 3-8 carried to the next order). For knife edges 2lc apart
    // at the height of the offset cone's contact (lc, rc: the centred contact's distance and
    // radius, r' = rc + ρ√(1+α²)), the two equations above reduce to
    //   Δr = 2 lc sin φ,  tan φ = α y / (lc − α z0),  z0 = (2 y sin φ + 2 r' + 2α lc (1 − cos φ)) /
    //   (2 cos φ)
    // so φ = (α y / lc)(1 + α r'/lc + O(α²r'²/lc², y²)), Δr = 2αy (1 + α r'/lc + …): checked
    // to 0.3 % of the value (the dropped terms are (αr'/lc)² ≈ 0.1 % and α y²/… ≈ 1e-5).
    const double corr = 1.0 + alpha * rp / lc;
    EXPECT_NEAR(dr, 2 * alpha * y * corr, 3e-3 * 2 * alpha * std::abs(y)) << y;
    EXPECT_NEAR(r.roll, alpha * y / lc * corr, 3e-3 * alpha * std::abs(y) / lc) << y;
    // Contact angles: the cone's β on both wheels in the wheelset frame.
    EXPECT_NEAR(r.left.equivalent.angle, std::atan(alpha), 1e-9);
    EXPECT_NEAR(r.right.equivalent.angle, std::atan(alpha), 1e-9);
  }
  // Gravitational stiffness at the centre: −dF/dy of the normals' lateral force against
  // W d²z0/dy² of the exact rigid solution (central differences over ±0.5 mm on both: the
  // O(h²) error of the rise's fourth derivative is far below 1e-4 relative) and against the
  // closed form: expanding z0 above to y², U/W = z0 − z0(0) = k y² + (α lc + r') k² y²/2 with
  // k = α/(lc − α r'), so Kg = (2αW/lc)(1 + 1.5 α r'/lc + O(α², (αr'/lc)²)) — Weinstock's 3-8,
  // 2αW/l, with its next-order term; checked to 0.5 % (α²/2 ≈ 0.13 %, (αr'/lc)² ≈ 0.1 %).
  std::vector<double> ys = {-1e-3, -5e-4, 0.0, 5e-4, 1e-3};
  const auto sw = pair.sweep(ys);
  const double kg = gravitational_stiffness(sw, 2);
  const double h = 5e-4;
  const double kg_exact = set.axle_load * (exact(h)[0] - 2 * e0[0] + exact(-h)[0]) / (h * h);
  EXPECT_NEAR(kg, kg_exact, 1e-3 * kg_exact);
  const double kg38 = 2 * alpha * set.axle_load / lc;
  EXPECT_NEAR(kg, kg38 * (1 + 1.5 * alpha * rp / lc), 5e-3 * kg38);
  // And the force from the potential −dU*/dy equals the normals' at every row (envelope
  // theorem; central differences over 0.5 mm of a U* quadratic to O(y⁴): 1e-4 relative).
  for (std::size_t i = 1; i + 1 < sw.size(); ++i)
    EXPECT_NEAR(potential_force(sw, i), sw[i].lateral_force,
                1e-4 * std::abs(kg * sw[i].y) + 1e-6 * set.axle_load * 1e-3);
  // Equivalent conicity of the cone: the O(α r0/l) corrected α.
  std::vector<double> yy;
  for (int i = -40; i <= 40; ++i) yy.push_back(i * 2.5e-4);
  const auto sw2 = pair.sweep(yy);
  const auto y = shifts(sw2);
  const auto dr = rolling_radius_difference(sw2);
  // tanγe = α (1 + α r'/lc) by the same expansion (Δr is linear in y to 1e-5).
  const double te = equivalent_conicity_harmonic(y, dr, 5e-3);
  EXPECT_NEAR(te, alpha * (1 + alpha * rp / lc), 3e-3 * alpha);
  EXPECT_NEAR(equivalent_conicity_kinematic(y, dr, 5e-3, lc, c0.left.equivalent.rolling_radius), te,
              1e-5 * alpha);
}

// ---- Gravitational yaw stiffness: a cone on a knife edge ---------------------------------
//
// Derivation (wheel_rail_pair.hpp): yawed by ψ about the vertical, the left wheel's profile point
// (b, r) sweeps X = −b sin ψ + r sin θ cos ψ, Y = y + b cos ψ + r sin θ sin ψ, Z = z0 − r cos θ;
// the rail is a prism along X, so its gap g = Z − H(Y) is least at tan θ = H' sin ψ, and there
// g = g0 + (ψ²/2)(b tan γ − r tan² γ) + O(ψ⁴). A cone (tan γ = α) centred on two knife edges
// (the 2 mm crown: contact where its slope is α) carries W/2 per wheel at b = lc, r = rc, and
// sinks by (ψ²/2)(α lc − α² rc) — both wheels alike (the mirror image of the right wheel at ψ
// is the left at −ψ, and g is even in ψ), so no roll. The potential W z0 then has
//   k_ψ = W d²z0/dψ² = −W α (lc − α rc),
// the known destabilising −W l α with its O(α r/l) correction. The reference here is neither
// that expansion nor the search: the rise z0(ψ) computed directly, by minimising the gap over
// the yawed cone's surface (b, θ) above the exact circle of the crown (nested golden sections
// to 1e-13 m and 1e-12 rad), at ψ = ±2 mrad, k = 2 W Δz0/ψ². Its error: the O(ψ⁴) rest,
// relative ψ² ≈ 4e-6, and the minimisation, 1e-16 m in g against Δz0 ≈ 7e-8 m. The search's
// value differs from it by the elastic approach (E = 1e16 Pa: ~7e-8 m, changing lc by ~α·7e-8)
// and the spline of the sampled crown (slope to ~1e-7 rad, so lc to ~1e-7 rho / α ... ≲ 1e-8 m):
// 1e-5 relative; checked to 1e-4. The closed form (with the exact lc, rc of the ψ = 0 minimum)
// is checked to the same.
TEST(ProfileContact, ConeOnKnifeEdgeYawStiffnessMatchesTheYawedSurface) {
  const double alpha = 0.05, rho = 2e-3, r0 = 0.46, W = 1e5;
  PairSettings set;
  set.gauge = 1.435;
  set.flange_back_distance = 1.36;
  set.rolling_radius = r0;
  set.axle_load = W;
  set.young_modulus = 1e16;
  const WheelRailPair pair(sampled(
                               -0.06, 0.06, 5e-4, [=](double s) { return -alpha * s; }, "cone"),
                           crown_rail(rho), set);
  const double Yc = pair.rail_lateral(0.0), l = pair.wheel_position(0.0);
  auto golden = [](auto f, double a, double b, double tol) {
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double c = b - g * (b - a), d = a + g * (b - a), fc = f(c), fd = f(d);
    while (b - a > tol) {
      if (fc < fd) {
        b = d, d = c, fd = fc, c = b - g * (b - a), fc = f(c);
      } else {
        a = c, c = d, fc = fd, d = a + g * (b - a), fd = f(d);
      }
    }
    return 0.5 * (a + b);
  };
  // Least gap of the yawed left wheel (centre at y = 0, z0 = 0, no roll) over the crown circle,
  // and where: b of the minimum.
  auto least_gap = [&](double psi, double* b_at) {
    auto gap = [&](double b, double th) {
      const double R = r0 - alpha * (b - l);
      const double Y = b * std::cos(psi) + R * std::sin(th) * std::sin(psi) - Yc;
      if (std::abs(Y) >= rho) return 1.0;
      return -R * std::cos(th) - (-rho + std::sqrt(rho * rho - Y * Y));
    };
    auto over_b = [&](double th) {
      return golden([&](double b) { return gap(b, th); }, Yc - 1e-3, Yc + 1e-3, 1e-13);
    };
    const double th = golden([&](double t) { return gap(over_b(t), t); }, -0.01, 0.01, 1e-12);
    const double b = over_b(th);
    if (b_at) *b_at = b;
    return gap(b, th);
  };
  const double psi = 2e-3;
  double lc = 0.0;
  const double g0 = least_gap(0.0, &lc);
  const double rise = -0.5 * (least_gap(psi, nullptr) + least_gap(-psi, nullptr)) + g0;
  const double k_surface = 2.0 * W * rise / (psi * psi);
  const double rc = r0 - alpha * (lc - l);
  const double k_closed = -W * alpha * (lc - alpha * rc);
  EXPECT_NEAR(k_surface, k_closed, 1e-4 * std::abs(k_closed));
  const ShiftResult c0 = pair.solve(0.0);
  EXPECT_NEAR(c0.yaw_stiffness, k_surface, 1e-4 * std::abs(k_surface));
  EXPECT_LT(c0.yaw_stiffness, 0.0);  // destabilising
  std::printf("k_psi: surface %.8g, closed form %.8g, search %.8g N m/rad\n", k_surface, k_closed,
              c0.yaw_stiffness);
}

// ---- Circular-arc wheels on circular-arc rails ------------------------------------------------
//
// Wheel profile: an arc of radius Rw (concave towards the rail), rail head: an arc of radius
// Rr < Rw, touching at the contact angle δ0 when centred. Two circles touch internally iff
// their centres are Rw − Rr apart, so the rigid wheelset is a four-bar linkage: each wheel's
// arc centre Cw (fixed in the wheelset) stays at d = Rw − Rr from its rail's arc centre Cr.
// Exact reference: Newton on |Cw_L − Cr_L| = |Cw_R − Cr_R| = d. First order (derived here):
// with l, r0 the centred contact's distance from the centre and radius, p = l + Rw sin δ0,
// q = −r0 − Rw cos δ0 (Cw in the wheelset frame),
//   φ/y = tan δ0 / (l − r0 tan δ0),
//   Δδ_L/y (track frame) = [cos δ0 + (φ/y)(l sin δ0 + r0 cos δ0 + Rw)] / d,
//   Δr = 2 Rw sin δ0 (Δδ_L − φ)  ⇒  tanγe = Rw sin δ0 [cos δ0 + (φ/y)(l sin δ0 + r0 cos δ0
//        + Rr)] / (Rw − Rr),
// which for small δ0 is the classical λ_e = δ0 Rw/(Rw − Rr) (Weinstock §3; Wickens). The
// gravitational force to first order, from the lateral components of the normals with the
// lever-rule loads (P_L (b_L − r0 t_L) = P_R (b_R − r0 t_R), t = tan of the track angle):
//   F = −W [Δ sec²δ0 + tan δ0 (Rw cos δ0 (Δ − φ) + r0 Δ sec²δ0) / (l − r0 tan δ0)],  Δ = Δδ_L.
TEST(ProfileContact, CircularArcsMatchTheLinkageAndTheClosedForm) {
  const double Rw = 0.2, Rr = 0.08, d0 = 0.05, r0 = 0.46, W = 1e5;
  const double swc = Rw * std::sin(d0), zwc = Rw * std::cos(d0);  // wheel arc centre (profile)
  const ProfilePoints wheel = sampled(
      -0.06, 0.06, 2.5e-4,
      [=](double s) { return zwc - std::sqrt(Rw * Rw - (s - swc) * (s - swc)); }, "arc_wheel");
  const ProfilePoints rail = sampled(
      -0.05, 0.05, 2.5e-4, [=](double s) { return Rr - std::sqrt(Rr * Rr - s * s); }, "arc_rail");
  PairSettings set;
  set.rolling_radius = r0;
  set.axle_load = W;
  set.young_modulus = 1e16;
  set.gauge = 1.5;
  // Place the wheel so that its s = 0 (contact angle δ0) touches the rail where its slope is
  // tan δ0 (s = −Rr sin δ0): b0 = rail_lateral(−Rr sin δ0), b0 = FB/2 + 0.06.
  {
    const WheelRailPair probe(wheel, rail, set);
    set.flange_back_distance = 2 * (probe.rail_lateral(-Rr * std::sin(d0)) - 0.06);
  }
  const WheelRailPair pair(wheel, rail, set);
  const double l = pair.wheel_position(0.0), d = Rw - Rr;
  // Linkage: Cw in the wheelset frame, Cr in the track frame (left; right mirrored).
  const Eigen::Vector2d cw(l + Rw * std::sin(d0), -r0 - Rw * std::cos(d0));
  const Eigen::Vector2d cr(pair.rail_lateral(0.0), -Rr);
  auto link = [&](double y) {
    auto res = [&](const Eigen::Vector2d& x) {
      const double z0 = x[0], c = std::cos(x[1]), s = std::sin(x[1]);
      const Eigen::Vector2d L(y + c * cw[0] - s * cw[1], z0 + s * cw[0] + c * cw[1]);
      const Eigen::Vector2d R(y - c * cw[0] - s * cw[1], z0 - s * cw[0] + c * cw[1]);
      return Eigen::Vector2d((L - cr).norm() - d, (R - Eigen::Vector2d(-cr[0], cr[1])).norm() - d);
    };
    return newton2(res, Eigen::Vector2d(r0, 0.0));
  };
  const ShiftResult c0 = pair.solve(0.0);
  const Eigen::Vector2d x0 = link(0.0);
  EXPECT_NEAR(c0.left.equivalent.angle, d0, 1e-6);  // placement as intended
  for (double y : {-4e-3, 1e-3, 3e-3, 6e-3}) {
    const ShiftResult r = pair.solve(y);
    const Eigen::Vector2d x = link(y);
    // Same elastic-approach argument as for the cone (E = 1e16): 2e-8.
    EXPECT_NEAR(r.roll, x[1], 2e-8) << y;
    EXPECT_NEAR(r.centre_height - c0.centre_height, x[0] - x0[0], 2e-8) << y;
  }
  // First-order closed forms at y = ±0.1 mm: the linkage's nonlinearity is O(y/d) ≈ 1e-3
  // relative; tolerance 3e-3 relative.
  const double t0 = std::tan(d0), phi_y = t0 / (l - r0 * t0);
  const double Dd = (std::cos(d0) + phi_y * (l * std::sin(d0) + r0 * std::cos(d0) + Rw)) / d;
  const double lam = Rw * std::sin(d0) * (Dd - phi_y);
  const double F_y =
      -W * (Dd / (std::cos(d0) * std::cos(d0)) +
            t0 * (Rw * std::cos(d0) * (Dd - phi_y) + r0 * Dd / std::pow(std::cos(d0), 2)) /
                (l - r0 * t0));
  const auto sw = pair.sweep({-1e-4, 0.0, 1e-4});
  const double dr = sw[2].left.equivalent.rolling_radius - sw[2].right.equivalent.rolling_radius;
  EXPECT_NEAR(dr / (2e-4), lam, 3e-3 * lam);
  EXPECT_NEAR(sw[2].roll / 1e-4, phi_y, 3e-3 * phi_y);
  EXPECT_NEAR(gravitational_stiffness(sw, 1), -F_y, 3e-3 * std::abs(F_y));
  // The classical small-angle value, for orientation: δ0 Rw/(Rw − Rr) within O(δ0 ...) terms.
  EXPECT_NEAR(lam, d0 * Rw / (Rw - Rr), 0.1 * lam);
}

// Symmetry of the mirrored pair: Δr(−y) = −Δr(y), the angles swap, roll and force are odd,
// and the right wheel at −y is the left wheel at y (the table of the mirrored pair is the
// mirrored table). Tolerances: the roll is solved to 1e-14 rad, the contact search to 1e-13
// m; 1e-11 covers both through the Hertz load sharing.
TEST(ProfileContact, MirroredShiftIsTheMirroredResult) {
  const double Rw = 0.2, Rr = 0.08, d0 = 0.05;
  const double swc = Rw * std::sin(d0), zwc = Rw * std::cos(d0);
  const ProfilePoints wheel = sampled(
      -0.06, 0.06, 2.5e-4,
      [=](double s) {
        return zwc - std::sqrt(Rw * Rw - (s - swc) * (s - swc)) +
               0.3 * std::max(0.0, -s - 0.03) * std::max(0.0, -s - 0.03) / 0.03;
      },
      "arc_wheel_with_rise");
  const ProfilePoints rail = sampled(
      -0.05, 0.05, 2.5e-4, [=](double s) { return Rr - std::sqrt(Rr * Rr - s * s); }, "arc_rail");
  PairSettings set;
  set.axle_load = 1e5;
  set.gauge = 1.5;
  set.flange_back_distance = 1.36;
  const WheelRailPair pair(wheel, rail, set);
  for (double y : {1e-3, 4e-3, 7e-3}) {
    const ShiftResult p = pair.solve(y), m = pair.solve(-y);
    const auto &pl = p.left.equivalent, &pr = p.right.equivalent;
    const auto &ml = m.left.equivalent, &mr = m.right.equivalent;
    EXPECT_NEAR(pl.rolling_radius - pr.rolling_radius, -(ml.rolling_radius - mr.rolling_radius),
                1e-11);
    EXPECT_NEAR(pl.angle, mr.angle, 1e-11);
    EXPECT_NEAR(pr.angle, ml.angle, 1e-11);
    EXPECT_NEAR(p.roll, -m.roll, 1e-11);
    EXPECT_NEAR(p.lateral_force, -m.lateral_force, 1e-9 * set.axle_load);
    EXPECT_NEAR(pl.contact_position, mr.contact_position, 1e-11);
    EXPECT_NEAR(pl.normal_force, mr.normal_force, 1e-9 * set.axle_load);
    EXPECT_NEAR(pl.a, mr.a, 1e-11);
  }
}
