// Contact search and quasi-elastic equilibrium of a wheelset on two profiles (the derivations
// are in wheel_rail_pair.hpp).
#include "models/contact/wheel_rail_pair.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/errors.hpp"
#include "core/format.hpp"
#include "models/contact/hertz.hpp"
#include "models/elements/creep.hpp"

namespace vdsim::contact {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Minima of the gap separated by a bump lower than this are one (numerical twins), m.
constexpr double kMergeBump = 1e-9;
// Prominence over which a contact zone's spring fades in (m): small against the Hertz
// approach of a wheel load (~0.1 mm), large against the spline's noise.
constexpr double kProminence = 1e-5;
// Candidates more than this above the lowest gap cannot carry load (Hertz approaches of
// wheel/rail contacts are a fraction of a millimetre), so they are not followed (m).
constexpr double kCandidateWindow = 5e-4;
// Smallest lateral curvature sum used for Hertz (1/m): a conformal or slightly concave gap
// (flange root) would give an unbounded ellipse.
constexpr double kMinCurvatureSum = 0.5;

// Numbers in messages: 8 significant digits.
std::string num(double v) {
  return format_number(v, 8);
}

}  // namespace

struct WheelRailPair::Candidate {
  double s = 0, sr = 0;         // wheel and rail profile coordinates
  double G = 0;                 // gap − z0 (m)
  double dGdphi = 0, dGdy = 0;  // partial derivatives at fixed s
  double Y = 0, Zr = 0;         // lateral position, height − z0
  double R = 0, b = 0;          // radius and distance from the centre
  double wdz = 0, wd2z = 0;     // wheel profile slope and curvature
  double Hp = 0, Hpp = 0;       // rail height slope and second derivative (track frame)
  double Kv = 0;                // vertical Hertz stiffness, N/m^{3/2}
  double A = 0, B = 0;
};

WheelRailPair::WheelRailPair(const ProfilePoints& wheel, const ProfilePoints& rail,
                             const PairSettings& s)
    : set_(s),
      wheel_(wheel, s.smoothing_length, s.max_slope),
      rail_(rotated(rail, s.inclination), s.smoothing_length, s.max_slope) {
  auto bad = [](const std::string& what, double v) {
    throw Error("wheel/rail profiles: " + what + ", got " + num(v) + ".");
  };
  if (!(s.gauge > 0.0) || !std::isfinite(s.gauge)) bad("the gauge must be > 0 m", s.gauge);
  if (!(s.gauge_depth > 0.0)) bad("the gauge depth must be > 0 m", s.gauge_depth);
  if (!(s.flange_back_distance > 0.0))
    bad("the flange-back distance must be > 0 m", s.flange_back_distance);
  if (!(s.rolling_radius > 0.0)) bad("the rolling radius must be > 0 m", s.rolling_radius);
  if (!(s.axle_load > 0.0) || !std::isfinite(s.axle_load))
    bad("the axle load must be > 0 N", s.axle_load);
  if (!(s.young_modulus > 0.0)) bad("Young's modulus must be > 0 Pa", s.young_modulus);
  if (!(s.poisson_ratio >= 0.0 && s.poisson_ratio < 0.5))
    bad("Poisson's ratio must be in [0, 0.5)", s.poisson_ratio);
  if (!(s.scan_step > 0.0 && s.scan_step <= 1e-3))
    bad("the scan step must be in (0, 1 mm]", s.scan_step);
  if (!(std::abs(s.inclination) < 0.2))
    bad("the rail inclination must be below 0.2 rad", s.inclination);

  // Rail top and gauge point on the polyline of the (rotated) points.
  const ProfilePoints r = rotated(rail, s.inclination);
  std::size_t top = 0;
  for (std::size_t i = 1; i < r.z.size(); ++i)
    if (r.z[i] < r.z[top]) top = i;
  top_s_ = r.s[top];
  top_z_ = r.z[top];
  const double zg = top_z_ + s.gauge_depth;
  bool found = false;
  for (std::size_t i = top; i > 0; --i)
    if (r.z[i - 1] >= zg) {  // crossing between i−1 and i
      const double w = (zg - r.z[i]) / (r.z[i - 1] - r.z[i]);
      gauge_s_ = r.s[i] + w * (r.s[i - 1] - r.s[i]);
      found = true;
      break;
    }
  if (!found)
    throw InputError({{rail.origin, rail.line.empty() ? 0 : rail.line.front(), 0, "",
                       "the rail profile does not reach " + num(s.gauge_depth * 1e3) +
                           " mm below its top on the gauge side (negative s), so the gauge "
                           "point is not defined; is the profile mirrored?"}});
  // The wheel's back face and its flange side.
  back_s_ = s.flange_back_at ? *s.flange_back_at : wheel.s.front();
  std::size_t tip = 0;
  for (std::size_t i = 1; i < wheel.z.size(); ++i)
    if (wheel.z[i] > wheel.z[tip]) tip = i;
  if (wheel.s[tip] > 0.5 * (wheel.s.front() + wheel.s.back()))
    throw InputError({{wheel.origin, wheel.line.empty() ? 0 : wheel.line[tip], 0, "",
                       "the wheel's flange (its largest radius, here) is on the field side "
                       "(positive s); the profile frame has the flange at negative s: mirror "
                       "the wheel profile"}});
  b0_ = 0.5 * s.flange_back_distance - back_s_;
  // The wheel's scan points and radii, computed once.
  const int K =
      std::max(2, static_cast<int>(std::floor((wheel_.end() - wheel_.begin()) / s.scan_step)));
  scan_ds_ = (wheel_.end() - wheel_.begin()) / K;
  scan_R_.resize(static_cast<std::size_t>(K) + 1);
  for (int k = 0; k <= K; ++k)
    scan_R_[k] = s.rolling_radius + wheel_.at(wheel_.begin() + k * scan_ds_).z;
}

double WheelRailPair::shear_modulus() const {
  return set_.young_modulus / (2.0 * (1.0 + set_.poisson_ratio));
}

void WheelRailPair::candidates(double y, double phi, std::vector<Candidate>& out) const {
  out.clear();
  const double c = std::cos(phi), sn = std::sin(phi);
  const double r0 = set_.rolling_radius, hg = 0.5 * set_.gauge;
  const double s0 = wheel_.begin();
  const int K = static_cast<int>(scan_R_.size()) - 1;
  const double ds = scan_ds_;
  // Gap on the scan (kInf where the rail is not below the wheel point).
  thread_local std::vector<double> g;
  g.assign(static_cast<std::size_t>(K) + 1, kInf);
  double gmin = kInf;
  for (int k = 0; k <= K; ++k) {
    const double R = scan_R_[k], b = b0_ + s0 + k * ds;
    const double Y = y + b * c + R * sn;
    const double sr = Y - hg + gauge_s_;
    if (sr < rail_.begin() || sr > rail_.end()) continue;
    const double H = top_z_ - rail_.at(sr).z;
    g[k] = (b * sn - R * c) - H;
    gmin = std::min(gmin, g[k]);
  }
  if (!std::isfinite(gmin)) return;
  // Discrete local minima within the window (numerical twins across bumps below 1 nm are one),
  // each with its topographic prominence: the rise to the lowest pass towards a lower minimum
  // (infinite for the lowest). A minimum is born or dies (fold) with zero prominence, so its
  // spring is faded in over the first kProminence of prominence: the load moves continuously
  // between contact zones instead of jumping when a zone appears inside a penetrated region.
  std::vector<int> mins;
  for (int k = 0; k <= K; ++k) {
    const double gk = g[k];
    if (!(gk <= gmin + kCandidateWindow)) continue;
    const double gl = k > 0 ? g[k - 1] : kInf, gr = k < K ? g[k + 1] : kInf;
    if (!(gk <= gl && gk < gr)) continue;
    if (!mins.empty()) {
      const int p = mins.back();
      double bump = -kInf;
      for (int j = p + 1; j < k; ++j) bump = std::max(bump, g[j]);
      if (bump - std::max(g[p], gk) < kMergeBump) {
        if (gk < g[p]) mins.back() = k;
        continue;
      }
    }
    mins.push_back(k);
  }
  std::vector<double> weight(mins.size(), 1.0);
  for (std::size_t m = 0; m < mins.size(); ++m) {
    const int k = mins[m];
    double pass = kInf;
    for (int dir : {-1, 1}) {
      double top = g[k];
      for (int j = k + dir; j >= 0 && j <= K; j += dir) {
        if (!std::isfinite(g[j])) break;
        top = std::max(top, g[j]);
        if (g[j] < g[k]) {
          pass = std::min(pass, top);
          break;
        }
      }
    }
    weight[m] = std::clamp((pass - g[k]) / kProminence, 0.0, 1.0);
  }
  for (std::size_t m = 0; m < mins.size(); ++m) {
    const int k = mins[m];
    if (weight[m] <= 0.0) continue;
    Candidate cd;
    double s = s0 + k * ds;
    const double lo = s0 + std::max(0, k - 1) * ds, hi = s0 + std::min(K, k + 1) * ds;
    (void)r0;
    CurvePoint w, rp;
    for (int it = 0; it < 8; ++it) {
      w = wheel_.at(s);
      const double R = r0 + w.z, b = b0_ + s;
      const double Y = y + b * c + R * sn;
      rp = rail_.at(Y - hg + gauge_s_);
      const double Hp = -rp.dz, Hpp = -rp.d2z;
      const double Yp = c + w.dz * sn, Zp = sn - w.dz * c;
      const double gp = Zp - Hp * Yp;
      const double gpp = -w.d2z * c - Hpp * Yp * Yp - Hp * w.d2z * sn;
      if (!(gpp > 0.0) || k == 0 || k == K) break;
      const double sn_new = std::clamp(s - gp / gpp, lo, hi);
      const bool done = std::abs(sn_new - s) < 1e-13;
      s = sn_new;
      if (done) break;
    }
    w = wheel_.at(s);
    cd.s = s;
    cd.R = r0 + w.z;
    cd.b = b0_ + s;
    cd.Y = y + cd.b * c + cd.R * sn;
    cd.sr = cd.Y - hg + gauge_s_;
    if (cd.sr < rail_.begin() || cd.sr > rail_.end()) continue;
    rp = rail_.at(cd.sr);
    cd.Hp = -rp.dz;
    cd.Hpp = -rp.d2z;
    cd.wdz = w.dz;
    cd.wd2z = w.d2z;
    cd.Zr = cd.b * sn - cd.R * c;
    cd.G = cd.Zr - (top_z_ - rp.z);
    cd.dGdphi = (cd.b * c + cd.R * sn) - cd.Hp * (-cd.b * sn + cd.R * c);
    cd.dGdy = -cd.Hp;
    // Hertz curvature sums: rolling direction cos γ_w / r (rail straight), across the sum of the
    // two profile curvatures (positive convex).
    const double cw = 1.0 / std::sqrt(1.0 + w.dz * w.dz);
    cd.A = 0.5 * cw / cd.R;
    const double kw = -w.d2z * cw * cw * cw;
    const double kr = -cd.Hpp / std::pow(1.0 + cd.Hp * cd.Hp, 1.5);
    cd.B = std::max(0.5 * (kw + kr), kMinCurvatureSum);
    const double K =
        hertz_contact(cd.A, cd.B, 0.0, set_.young_modulus, set_.poisson_ratio).stiffness;
    const double ct = 1.0 / std::sqrt(1.0 + cd.Hp * cd.Hp);  // cos γt
    cd.Kv = weight[m] * K * std::pow(ct, 2.5);
    out.push_back(cd);
  }
}

namespace {

// Depth d = −z0 at which the springs of the candidates of `left` and `right` carry the load P:
// Σ Kv (d − G)_+^{3/2} = P (monotone, convex in d; Newton from above converges monotonically).
template <class C>
double solve_depth(const std::vector<C>& left, const std::vector<C>& right, double P) {
  double gmin = kInf, kv = 0.0;
  for (const auto* cs : {&left, &right})
    for (const auto& c : *cs)
      if (c.G < gmin) gmin = c.G, kv = c.Kv;
  double d = gmin + std::pow(P / kv, 2.0 / 3.0);
  for (int it = 0; it < 60; ++it) {
    double f = -P, fp = 0.0;
    for (const auto* cs : {&left, &right})
      for (const auto& c : *cs) {
        const double p = d - c.G;
        if (p > 0.0) {
          const double sp = std::sqrt(p);
          f += c.Kv * p * sp;
          fp += 1.5 * c.Kv * sp;
        }
      }
    const double step = f / fp;
    d -= step;
    if (std::abs(step) < 1e-16 + 1e-13 * std::abs(d)) break;
  }
  return d;
}

// Σ P_j ∂G_j/∂φ̃ of one wheel's springs at depth d (the mirrored right wheel's roll is −φ).
template <class C>
double spring_roll_moment(const std::vector<C>& cands, double d) {
  double m = 0.0;
  for (const auto& c : cands)
    if (d > c.G) m += c.Kv * std::pow(d - c.G, 1.5) * c.dGdphi;
  return m;
}

// Root of f near `guess`: bracket by steps growing from 2e-6 rad up to `reach`, then Illinois
// to 1e-14 rad.
template <class F>
double find_root(F& f, double guess, double y, double reach = 0.3) {
  double a = guess, fa = f(a);
  if (fa == 0.0) return a;
  double b = a, fb = fa;
  bool ok = false;
  for (double h = 2e-6; h < reach && !ok; h *= 4.0)
    for (double sgn : {fa > 0 ? -1.0 : 1.0, fa > 0 ? 1.0 : -1.0}) {
      const double x = guess + sgn * h;
      const double fx = f(x);
      if ((fx > 0) != (fa > 0) || fx == 0.0) {
        b = x, fb = fx, ok = true;
        break;
      }
    }
  if (!ok)
    throw Error("wheel/rail profiles: no roll found at lateral shift " + num(y * 1e3) +
                " mm that lets both wheels touch their rails (searched to " + num(reach) +
                " rad).");
  int side = 0;
  for (int it = 0; it < 200 && std::abs(b - a) > 1e-14 && fb != 0.0; ++it) {
    const double x = (a * fb - b * fa) / (fb - fa);
    const double fx = f(x);
    if ((fx > 0) == (fb > 0)) {
      b = x, fb = fx;
      if (side == -1) fa *= 0.5;
      side = -1;
    } else {
      a = b, fa = fb;
      b = x, fb = fx;
      side = 1;
    }
  }
  return b;
}

}  // namespace

ShiftResult WheelRailPair::solve(double y, double roll_guess, bool free_allowed) const {
  const double W = set_.axle_load;
  std::vector<Candidate> L, R;
  auto check = [&](double phi) {
    if (L.empty() || R.empty())
      throw Error("wheel profile '" + wheel_.origin() + "' does not reach the rail '" +
                  rail_.origin() + "' at lateral shift " + num(y * 1e3) + " mm (roll " + num(phi) +
                  " rad): the " + (L.empty() ? "left" : "right") +
                  " wheel is nowhere above the rail; check the gauge, the flange-back distance "
                  "and the profiles' lateral frames.");
  };
  ShiftResult r;
  r.y = y;
  double dL = 0.0, dR = 0.0, phi = roll_guess;
  // 1. The free wheelset (wheel_rail_pair.hpp): the springs of both wheels carry W at one
  // depth (Σ P = W) and put no roll moment on it (∂Π/∂φ = 0, a root in φ).
  bool free = false;
  if (free_allowed) {
    double d = 0.0;
    auto moment = [&](double ph) {
      candidates(y, ph, L);
      candidates(-y, -ph, R);
      check(ph);
      d = solve_depth(L, R, W);
      return spring_roll_moment(L, d) - spring_roll_moment(R, d);
    };
    try {
      phi = find_root(moment, roll_guess, y, 0.02);  // farther is refused below anyway
      // A root to 1e-14 rad leaves a moment of ~ k b² 1e-14 ≈ 1e-5 N m (k ~ 1e9 N/m per wheel);
      // 1e-6 W · 1 m is far above that and far below a sign change without a root (a wheel
      // lifting: the load moving away from it over ~1 mm of lever arm, ~1e-3 W m).
      const double miss = moment(phi);
      auto loaded = [d](const std::vector<Candidate>& cs) {
        for (const auto& c : cs)
          if (d > c.G) return true;
        return false;
      };
      free = std::abs(miss) < 1e-6 * W * 1.0 && loaded(L) && loaded(R) &&
             std::abs(phi - roll_guess) < 0.02;
      dL = dR = d;
    } catch (const Error&) {
      free = false;
    }
  }
  r.free = free;
  r.continuous = free;
  if (!free) {
    // 2. Where the free wheelset would lift a wheel (steep flange contact): each wheel pressed
    // into its rail by the static wheel load W/2 (the usual assumption of contact tables; the
    // axle boxes carry the roll moment that is left), both at the same centre height:
    // d_L(φ) − d_R(φ) = 0 (d = −z0 per wheel).
    const double P0 = 0.5 * W;
    const std::vector<Candidate> none;
    auto mismatch = [&](double ph) {
      candidates(y, ph, L);
      candidates(-y, -ph, R);
      check(ph);
      dL = solve_depth(L, none, P0);
      dR = solve_depth(R, none, P0);
      return dL - dR;
    };
    phi = find_root(mismatch, roll_guess, y);
    // At a fold of the rigid kinematics (a jump of the contact from one zone to another with
    // no continuous path, e.g. flange root → flange face) the mismatch changes sign without a
    // root: the row is marked, and left out of the models' table.
    r.continuous = std::abs(mismatch(phi)) < 1e-9;  // candidates and depths at the root
  }
  r.roll = phi;
  r.centre_height = -0.5 * (dL + dR);
  // The roll moment the axle boxes put on the wheelset, ∂Π/∂φ = Σ_R P ∂G̃/∂φ̃ − Σ_L P ∂G/∂φ
  // (zero to the root's precision for the free wheelset).
  r.roll_moment = spring_roll_moment(R, dR) - spring_roll_moment(L, dL);
  r.left = finish(L, dL, phi, false);
  r.right = finish(R, dR, -phi, true);
  double load = 0.0;
  for (const auto* w : {&r.left, &r.right})
    for (const auto& p : w->points) {
      r.lateral_force += p.lateral_force;
      r.spring_energy += 0.4 * p.vertical_force * p.penetration / std::cos(p.angle_track);
      r.approach += p.vertical_force * p.penetration / std::cos(p.angle_track);
      load += p.vertical_force;
    }
  r.approach /= load;
  // Gravitational yaw stiffness (wheel_rail_pair.hpp): −Σ P ∂²G/∂ψ², ∂²G/∂ψ² = b tan γt − r tan²
  // γt.
  for (const auto* w : {&r.left, &r.right})
    for (const auto& p : w->points) {
      const double tg = std::tan(p.angle_track);
      r.yaw_stiffness += p.vertical_force * (p.rolling_radius * tg * tg - p.contact_position * tg);
    }
  r.potential = W * r.centre_height + r.spring_energy;
  return r;
}

WheelContact WheelRailPair::finish(const std::vector<Candidate>& cands, double d, double phi,
                                   bool mirrored) const {
  WheelContact w;
  const double nu = set_.poisson_ratio, E = set_.young_modulus;
  // Each point carries its spring's load P = Kv δv^{3/2} (the equilibrium of solve()); its
  // share is of the wheel's load. Every candidate is kept as a zone with its spring constant
  // (also the unloaded ones), for the stiffness term of the potential (sweep_summary.hpp).
  double total = 0.0;
  for (const auto& c : cands) {
    w.zones.push_back({c.s, c.Kv});
    if (d > c.G) total += c.Kv * std::pow(d - c.G, 1.5);
  }
  for (const auto& c : cands) {
    const double dv = d - c.G;
    if (!(dv > 0.0)) continue;
    ContactPoint p;
    p.s_wheel = c.s;
    p.s_rail = c.sr;
    p.lateral = c.Y;
    p.height = c.Zr - d;
    p.rolling_radius = c.R;
    p.contact_position = c.b;
    p.angle_track = std::atan(c.Hp);
    p.angle = p.angle_track - phi;
    const double ct = std::cos(p.angle_track);
    const double spring = c.Kv * dv * std::sqrt(dv);
    p.spring_constant = c.Kv;
    p.vertical_force = spring;
    p.share = spring / total;
    p.normal_force = p.vertical_force / ct;
    p.penetration = dv * ct;
    p.lateral_force = (mirrored ? -1.0 : 1.0) * p.vertical_force * c.dGdy;
    p.curvature_wheel = -c.wd2z / std::pow(1.0 + c.wdz * c.wdz, 1.5);
    p.curvature_rail = -c.Hpp / std::pow(1.0 + c.Hp * c.Hp, 1.5);
    p.A = c.A;
    p.B = c.B;
    const HertzContact h = hertz_contact(c.A, c.B, spring / ct, E, nu);  // the spring's load
    p.a = h.a;
    p.b = h.b;
    const auto k = elements::kalker_coefficients(std::clamp(h.a / h.b, 0.05, 20.0), nu);
    p.c11 = k.c11;
    p.c22 = k.c22;
    p.c23 = k.c23;
    w.points.push_back(p);
  }
  std::sort(w.points.begin(), w.points.end(),
            [](const ContactPoint& x, const ContactPoint& y) { return x.share > y.share; });
  if (w.points.empty()) return w;
  ContactPoint& e = w.equivalent;
  e = w.points.front();
  // Weights: each point's share of the wheel's load (positive, sum 1).
  double N = 0.0, sx = 0.0, sz = 0.0, r = 0.0, b = 0.0, Y = 0.0, f1 = 0, f2 = 0, f3 = 0, P = 0,
         F = 0;
  for (const auto& p : w.points) {
    const double wt = p.share;
    N += p.normal_force;
    P += p.vertical_force;
    F += p.lateral_force;
    sx += wt * std::sin(p.angle_track);
    sz += wt * std::cos(p.angle_track);
    r += wt * p.rolling_radius;
    b += wt * p.contact_position;
    Y += wt * p.lateral;
    f1 += p.a * p.b * p.c11;
    f2 += p.a * p.b * p.c22;
    f3 += std::pow(p.a * p.b, 1.5) * p.c23;
  }
  e.normal_force = N;
  e.vertical_force = P;
  e.lateral_force = F;
  e.angle_track = std::atan2(sx, sz);
  e.angle = e.angle_track - phi;
  e.rolling_radius = r;
  e.contact_position = b;
  e.lateral = Y;
  // Height of the equivalent wheel point, so that a table reader recovers the roll from the
  // two wheels' heights, positions and radii exactly (contact_table_reader.cpp).
  e.height = -d + e.contact_position * std::sin(phi) - e.rolling_radius * std::cos(phi);
  e.c11 = f1 / (e.a * e.b);
  e.c22 = f2 / (e.a * e.b);
  e.c23 = f3 / std::pow(e.a * e.b, 1.5);
  return w;
}

std::vector<ShiftResult> WheelRailPair::sweep(const std::vector<double>& y) const {
  const std::size_t n = y.size();
  std::vector<ShiftResult> out(n);
  if (n == 0) return out;
  for (std::size_t i = 1; i < n; ++i)
    if (!(y[i] > y[i - 1])) throw Error("wheel/rail sweep: the shifts must increase.");
  std::size_t i0 = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (std::abs(y[i]) < std::abs(y[i0])) i0 = i;
  // Outwards from the first row where the free wheelset would lift a wheel, W/2 per wheel on
  // (no switching back where a steeper flange lets it balance again with the other wheel all
  // but lifted: the force would double in one row).
  out[i0] = solve(y[i0], 0.0);
  for (std::size_t i = i0 + 1; i < n; ++i) out[i] = solve(y[i], out[i - 1].roll, out[i - 1].free);
  for (std::size_t i = i0; i-- > 0;) out[i] = solve(y[i], out[i + 1].roll, out[i + 1].free);
  return out;
}

elements::ContactTable to_contact_table(const std::vector<ShiftResult>& sw,
                                        const std::string& origin) {
  if (sw.size() < 2 || !(sw.front().y <= 0.0 && sw.back().y >= 0.0))
    throw Error("wheel/rail table '" + origin + "': the shifts must span zero.");
  std::size_t hi = 1;
  while (hi + 1 < sw.size() && sw[hi].y < 0.0) ++hi;
  const double w = (0.0 - sw[hi - 1].y) / (sw[hi].y - sw[hi - 1].y);
  const double r0 = (1 - w) * sw[hi - 1].left.equivalent.rolling_radius +
                    w * sw[hi].left.equivalent.rolling_radius;
  elements::ContactTable t;
  t.origin = origin;
  t.rolling_radius = r0;
  for (const auto& s : sw) {
    if (!s.continuous) continue;
    const ContactPoint &L = s.left.equivalent, &R = s.right.equivalent;
    t.u.push_back(s.y);
    t.delta_r_left.push_back(L.rolling_radius - r0);
    t.delta_r_right.push_back(R.rolling_radius - r0);
    t.gamma_left.push_back(L.angle);
    t.gamma_right.push_back(R.angle);
    t.roll.push_back(s.roll);
    t.contact_position_left.push_back(L.contact_position);
    t.contact_position_right.push_back(R.contact_position);
    t.semi_axis_a_left.push_back(L.a);
    t.semi_axis_a_right.push_back(R.a);
    t.semi_axis_b_left.push_back(L.b);
    t.semi_axis_b_right.push_back(R.b);
    t.c11_left.push_back(L.c11);
    t.c11_right.push_back(R.c11);
    t.c22_left.push_back(L.c22);
    t.c22_right.push_back(R.c22);
    t.c23_left.push_back(L.c23);
    t.c23_right.push_back(R.c23);
    t.normal_force_left.push_back(L.normal_force);
    t.normal_force_right.push_back(R.normal_force);
  }
  return t;
}

}  // namespace vdsim::contact
