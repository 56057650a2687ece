#include "studies/orbit_continuation.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <optional>

#include "analysis/linearise.hpp"
#include "core/errors.hpp"
#include "studies/orbit_internal.hpp"

namespace vdsim {

namespace {

using detail::Correction;
using detail::Section;
using detail::ShootingSystem;

struct Node {
  Vector z, tangent;
  Matrix H;
  Section section;  // through this point: the next correction's phase condition
  PeriodicOrbit orbit;
};

// Test functions over the non-trivial multipliers.
double psi(const PeriodicOrbit& o, double shift) {  // Π (μ_i + shift), real for real M
  std::complex<double> p = 1.0;
  for (Eigen::Index k = 0; k < o.multipliers.size(); ++k)
    if (k != o.trivial) p *= o.multipliers[k] + shift;
  return p.real();
}
bool is_complex(std::complex<double> m) {
  return std::abs(m.imag()) > 1e-6 * std::abs(m);
}

// The sign of each test function, taken only where it is clear: no non-trivial multiplier within
// `band` of the point where it would change (+1, −1, the unit circle). Multipliers carry the
// finite-difference error (~1e-4), and on a branch that is nearly neutral (a near-vertical one
// off a Hopf point, a multiplier ≈ 1 for long stretches) the raw signs flicker; a change is
// reported when the clear sign changes.
struct Signs {
  std::optional<bool> lp, pd;  // Π(μ − 1) > 0, Π(μ + 1) > 0
  std::optional<int> ns;       // complex multipliers outside the unit circle
};
Signs signs(const PeriodicOrbit& o, double band) {
  double d_lp = INFINITY, d_pd = INFINITY, d_ns = INFINITY;
  int outside = 0;
  for (Eigen::Index k = 0; k < o.multipliers.size(); ++k) {
    if (k == o.trivial) continue;
    const auto m = o.multipliers[k];
    d_lp = std::min(d_lp, std::abs(m - 1.0));
    d_pd = std::min(d_pd, std::abs(m + 1.0));
    if (is_complex(m)) {
      d_ns = std::min(d_ns, std::abs(std::abs(m) - 1.0));
      if (std::abs(m) > 1.0) ++outside;
    }
  }
  Signs s;
  if (d_lp > band) s.lp = psi(o, -1.0) > 0;
  if (d_pd > band) s.pd = psi(o, 1.0) > 0;
  if (d_ns > band) s.ns = outside;
  return s;
}

class Continuation {
 public:
  Continuation(const ShootingSystem& sys, const ContinuationSettings& s, OrbitBranch& out)
      : sys_(sys), s_(s), out_(out), ip_(sys.states() + 1) {}

  // Builds the node of a converged correction whose predecessor's tangent was `previous`.
  Node node(const Correction& c, const Vector& previous) const {
    Node n;
    n.z = c.z;
    n.H = c.H;
    n.tangent = sys_.tangent(c.H, previous);
    n.section = sys_.section_through(c.z);
    n.orbit = sys_.orbit(c);
    n.orbit.marginal = std::abs(n.orbit.max_multiplier - 1.0) < s_.multiplier_band;
    return n;
  }

  Correction from(const Node& a, double ds) const {
    const Vector zp = a.z + ds * a.tangent;
    return sys_.correct(zp, a.section, a.tangent, a.tangent.dot(zp), &a.H);
  }

  void run(Node cur) {
    double ds = s_.step;
    last_ = signs(cur.orbit, s_.multiplier_band);
    out_.points.push_back(cur.orbit);
    for (;;) {
      if (s_.interrupt && s_.interrupt->load()) {
        out_.stop_reason = "interrupted";
        return;
      }
      if (static_cast<int>(out_.points.size()) >= s_.max_points) {
        out_.stop_reason = "reached max_points (" + std::to_string(s_.max_points) + ")";
        return;
      }
      const Correction c = from(cur, ds);
      if (!c.converged) {
        ds *= 0.5;
        if (ds < s_.step_min) {
          out_.stop_reason = "the step fell below its minimum: " + c.reason;
          return;
        }
        continue;
      }
      Node next = node(c, cur.tangent);
      // Too sharp a turn for the step: retry shorter (keeps the predictor on the branch).
      if (next.tangent.dot(cur.tangent) < 0.9 && ds > 2 * s_.step_min) {
        ds *= 0.5;
        continue;
      }
      detect(cur, next, ds);
      out_.points.push_back(next.orbit);
      // The chord iteration (last point's Jacobian) takes ~4 iterations on a smooth branch.
      if (c.iterations <= 4)
        ds = std::min(1.5 * ds, s_.step_max);
      else if (c.iterations >= 7)
        ds = std::max(0.6 * ds, s_.step_min);
      const double v = next.orbit.parameter;
      if (v < s_.speed_min || v > s_.speed_max) {
        out_.stop_reason = "left the speed range";
        return;
      }
      if (next.z.head(sys_.states()).lpNorm<Eigen::Infinity>() < 0.5 * s_.hopf_amplitude) {
        out_.stop_reason = "the orbit shrank onto the equilibrium (a Hopf point)";
        return;
      }
      cur = std::move(next);
    }
  }

 private:
  void detect(const Node& a, const Node& b, double ds) {
    const double ta = a.tangent[ip_], tb = b.tangent[ip_];
    if ((ta > 0) != (tb > 0)) {
      const SpecialPoint f = refine_fold(a, b, ds);
      // A real fold is an extremum of the speed: beyond both neighbours. A sign change of a
      // tangent component that is only noise (a near-vertical branch) refines to a point
      // between them.
      const double va = a.orbit.parameter, vb = b.orbit.parameter, tol = 1e-9 * std::abs(va);
      const bool extremum = f.speed > std::max(va, vb) + tol || f.speed < std::min(va, vb) - tol;
      if (!f.refined || extremum) {
        out_.special.push_back(f);
        fold_since_lp_ = true;
      }
    }
    const Signs sb = signs(b.orbit, s_.multiplier_band);
    if (sb.lp) {
      if (last_.lp && *last_.lp != *sb.lp && !fold_since_lp_)
        out_.special.push_back(
            interpolated("branch point", a, b, psi(a.orbit, -1.0), psi(b.orbit, -1.0)));
      last_.lp = sb.lp;
      fold_since_lp_ = false;
    }
    if (sb.pd) {
      if (last_.pd && *last_.pd != *sb.pd)
        out_.special.push_back(
            interpolated("period doubling", a, b, psi(a.orbit, 1.0), psi(b.orbit, 1.0)));
      last_.pd = sb.pd;
    }
    if (sb.ns) {
      if (last_.ns && *last_.ns != *sb.ns)
        out_.special.push_back(interpolated("torus", a, b, a.orbit.max_multiplier - 1.0,
                                            b.orbit.max_multiplier - 1.0));
      last_.ns = sb.ns;
    }
  }

  SpecialPoint interpolated(const std::string& kind, const Node& a, const Node& b, double ga,
                            double gb) const {
    const double w = ga != gb ? std::clamp(ga / (ga - gb), 0.0, 1.0) : 0.5;
    SpecialPoint p;
    p.kind = kind;
    p.speed = (1 - w) * a.orbit.parameter + w * b.orbit.parameter;
    p.period = (1 - w) * a.orbit.period + w * b.orbit.period;
    for (std::size_t k = 0; k < a.orbit.amplitude.size(); ++k)
      p.amplitude.push_back((1 - w) * a.orbit.amplitude[k] + w * b.orbit.amplitude[k]);
    p.after = out_.points.size() - 1;
    return p;
  }

  // Secant (Illinois) on g(s) = the tangent's speed component at arclength s from a.
  SpecialPoint refine_fold(const Node& a, const Node& b, double ds) const {
    SpecialPoint p = interpolated("fold", a, b, a.tangent[ip_], b.tangent[ip_]);
    if (!s_.refine_folds) return p;
    double s0 = 0.0, g0 = a.tangent[ip_], s1 = ds, g1 = b.tangent[ip_];
    double v_last = b.orbit.parameter;
    int side = 0;
    for (int it = 0; it < 12; ++it) {
      const double s = (s0 * g1 - s1 * g0) / (g1 - g0);
      const Correction c = from(a, s);
      if (!c.converged) return p;
      const double g = sys_.tangent(c.H, a.tangent)[ip_];
      const double v = sys_.parameter(c.z);
      const PeriodicOrbit o = sys_.orbit(c);
      p.speed = v;
      p.period = o.period;
      p.amplitude = o.amplitude;
      // Near the fold v(s) ≈ v_f − κ (s − s_f)², so speed converges twice as fast as s.
      if (std::abs(v - v_last) < 1e-9 * std::abs(v) || std::abs(g) < 1e-9) {
        p.refined = true;
        return p;
      }
      v_last = v;
      if ((g > 0) == (g1 > 0)) {
        s1 = s;
        g1 = g;
        if (side == -1) g0 *= 0.5;
        side = -1;
      } else {
        s0 = s;
        g0 = g;
        if (side == 1) g1 *= 0.5;
        side = 1;
      }
      if (std::abs(s1 - s0) < 1e-6 * ds) {
        p.refined = true;
        return p;
      }
    }
    return p;
  }

  const ShootingSystem& sys_;
  const ContinuationSettings& s_;
  OrbitBranch& out_;
  Eigen::Index ip_;  // index of the speed in z
  Signs last_;       // the last clear signs of the test functions
  bool fold_since_lp_ = false;
};

void check(const ContinuationSettings& s) {
  if (s.channels.empty()) throw Error("continuation: no channels to measure");
  if (!(s.step > 0) || !(s.step_min > 0) || !(s.step_max >= s.step) || !(s.step >= s.step_min))
    throw Error("continuation: need 0 < step_min <= step <= step_max");
  if (!(s.hopf_amplitude > 0)) throw Error("continuation: hopf_amplitude must be > 0");
}

}  // namespace

OrbitBranch continue_from_hopf(const ModelAtSpeed& make, double vh, const ContinuationSettings& s) {
  check(s);
  if (!std::isfinite(vh)) throw Error("continuation: no Hopf point (no linear critical speed)");
  const auto m = make(vh);
  const int n = m->num_states();
  const Vector x_eq = Vector::Zero(n), u0 = Vector::Zero(m->num_inputs());
  LinearisationOptions lo;
  const Linearisation lin = linearise(*m, 0.0, x_eq, u0, lo);
  Eigen::EigenSolver<Matrix> es(lin.A, true);
  Eigen::Index best = -1;
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i)
    if (es.eigenvalues()[i].imag() > 0 &&
        (best < 0 || es.eigenvalues()[i].real() > es.eigenvalues()[best].real()))
      best = i;
  if (best < 0) throw Error("continuation: no oscillatory mode at the Hopf speed");
  const double omega = es.eigenvalues()[best].imag();
  const double T = 2 * std::numbers::pi / omega;
  OrbitBranch out;
  out.hopf_speed = vh;
  out.hopf_frequency = omega / (2 * std::numbers::pi);
  SpecialPoint hp;
  hp.kind = "hopf";
  hp.speed = vh;
  hp.period = T;
  hp.amplitude.assign(s.channels.size(), 0.0);
  hp.refined = true;  // bisected on the eigenvalues
  out.special.push_back(hp);

  ShootingSystem sys(make, T, vh, s.shooting, s.channels, s.speed_scale);
  // The eigenvector, scaled, with its phase turned so that its real part is largest: the
  // linear orbit is ε (a cos ωt − b sin ωt), crossing the section at a with velocity −ω b.
  Eigen::VectorXcd q = sys.scales().cwiseInverse().cast<std::complex<double>>().asDiagonal() *
                       es.eigenvectors().col(best);
  const std::complex<double> qq = q.transpose() * q;
  q *= std::exp(std::complex<double>(0, -0.5 * std::arg(qq)));
  Vector a = q.real(), b = q.imag();
  const double an = a.norm();
  a /= an;
  b /= an;
  Vector z0 = sys.scaled(x_eq, T, vh), t0 = Vector::Zero(n + 2);
  t0.head(n) = a;
  std::string why;
  for (double eps = s.hopf_amplitude; eps >= s.hopf_amplitude / 16; eps *= 0.5) {
    const Vector zp = z0 + eps * t0;
    Section sec;
    sec.x_ref = zp.head(n);
    sec.normal = b.normalized();
    const Correction c = sys.correct(zp, sec, t0, t0.dot(zp), nullptr);
    if (!c.converged) {
      why = c.reason;
      continue;
    }
    ContinuationSettings s2 = s;
    s2.hopf_amplitude = eps;
    Continuation cont2(sys, s2, out);
    cont2.run(cont2.node(c, t0));
    return out;
  }
  out.stop_reason = "no orbit found off the Hopf point: " + why;
  return out;
}

OrbitBranch continue_from_orbit(const ModelAtSpeed& make, const PeriodicOrbit& start,
                                const ContinuationSettings& s) {
  check(s);
  ShootingSystem sys(make, start.period, start.parameter, s.shooting, s.channels, s.speed_scale);
  const Vector z = sys.scaled(start.x0, start.period, start.parameter);
  const Section sec = sys.section_through(z);
  // The converged orbit again, with its Jacobian in this scaling; the first tangent along the
  // requested speed direction.
  Vector e = Vector::Zero(z.size());
  e[z.size() - 1] = 1.0;
  const Correction c = sys.correct(z, sec, e, z[z.size() - 1], nullptr);
  OrbitBranch out;
  if (!c.converged) {
    out.stop_reason = "the start orbit did not converge: " + c.reason;
    return out;
  }
  Continuation cont(sys, s, out);
  cont.run(cont.node(c, (s.direction < 0 ? -1.0 : 1.0) * e));
  return out;
}

ResultTable branch_table(const OrbitBranch& b, const std::vector<std::string>& channels,
                         const std::vector<std::string>& units) {
  ResultTable t;
  t.title = "periodic-orbit branch (shooting + pseudo-arclength continuation)";
  t.columns = {"speed", "period", "frequency"};
  t.units = {"m/s", "s", "Hz"};
  for (std::size_t k = 0; k < channels.size(); ++k) {
    t.columns.push_back("amplitude_" + channels[k]);
    t.units.push_back(k < units.size() ? units[k] : "");
  }
  for (const char* c : {"max_multiplier", "stable", "flange_contact", "events_per_period",
                        "newton_iterations", "residual"}) {
    t.columns.push_back(c);
    t.units.push_back("");
  }
  t.text_column = "stability";
  for (const auto& p : b.points) {
    std::vector<double> row = {p.parameter, p.period, 1.0 / p.period};
    row.insert(row.end(), p.amplitude.begin(), p.amplitude.end());
    row.insert(row.end(),
               {p.max_multiplier, p.stable ? 1.0 : 0.0, p.flange_contact ? 1.0 : 0.0,
                static_cast<double>(p.events), static_cast<double>(p.iterations), p.residual});
    t.rows.push_back(row);
    t.row_text.push_back(p.marginal ? (p.stable ? "stable (marginal)" : "unstable (marginal)")
                         : p.stable ? "stable"
                                    : "unstable");
  }
  t.notes.push_back("stop: " + b.stop_reason);
  return t;
}

ResultTable special_points_table(const OrbitBranch& b, const std::vector<std::string>& channels,
                                 const std::vector<std::string>& units) {
  ResultTable t;
  t.title = "special points of the branch (hopf, fold, branch point, period doubling, torus)";
  t.columns = {"speed", "period"};
  t.units = {"m/s", "s"};
  for (std::size_t k = 0; k < channels.size(); ++k) {
    t.columns.push_back("amplitude_" + channels[k]);
    t.units.push_back(k < units.size() ? units[k] : "");
  }
  t.columns.push_back("refined");
  t.units.push_back("");
  t.text_column = "kind";
  for (const auto& p : b.special) {
    std::vector<double> row = {p.speed, p.period};
    row.insert(row.end(), p.amplitude.begin(), p.amplitude.end());
    row.push_back(p.refined ? 1.0 : 0.0);
    t.rows.push_back(row);
    t.row_text.push_back(p.kind);
  }
  return t;
}

ResultTable orbit_states_table(const OrbitBranch& b, const Layout& states) {
  ResultTable t;
  t.title = "orbit states on the section (initial states of each periodic orbit)";
  t.columns = {"speed", "period"};
  t.units = {"m/s", "s"};
  for (const auto& c : states.channels()) {
    t.columns.push_back(c.name);
    t.units.push_back(c.unit);
  }
  for (const auto& p : b.points) {
    std::vector<double> row = {p.parameter, p.period};
    row.insert(row.end(), p.x0.data(), p.x0.data() + p.x0.size());
    t.rows.push_back(row);
  }
  return t;
}

}  // namespace vdsim
