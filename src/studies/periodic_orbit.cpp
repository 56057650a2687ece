#include "studies/periodic_orbit.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/errors.hpp"
#include "excitation/excitation.hpp"
#include "integrators/cvode_integrator.hpp"
#include "sim/simulation.hpp"
#include "studies/hunting.hpp"
#include "studies/orbit_internal.hpp"

namespace vdsim {

namespace {

CvodeOptions cvode_options(const ShootingSettings& s, double t_end) {
  CvodeOptions o;
  o.method = CvodeOptions::Method::bdf;
  o.rtol = s.rtol;
  o.atol_factor = s.atol_factor;
  o.max_steps = s.max_steps;
  // A hard stop at T: the model is never evaluated past it, and the step sequence does not
  // depend on where the amplitudes are sampled.
  o.stop_time = t_end;
  return o;
}

// The model's system plus one extra event function x[i] (a Poincaré section), for the first
// guess from a time run.
class SectionSystem final : public OdeSystem {
 public:
  SectionSystem(ModelSystem& inner, int n_events, int state)
      : inner_(inner), n_(n_events), state_(state) {}
  int size() const override { return inner_.size(); }
  void rhs(double t, ConstVecRef x, VecRef xdot) override { inner_.rhs(t, x, xdot); }
  bool has_jacobian() const override { return inner_.has_jacobian(); }
  void jacobian(double t, ConstVecRef x, MatRef J) override { inner_.jacobian(t, x, J); }
  int num_events() const override { return n_ + 1; }
  void events(double t, ConstVecRef x, VecRef g) override {
    if (n_ > 0) inner_.events(t, x, g.head(n_));
    g[n_] = x[state_];
  }
  std::string state_name(int i) const override { return inner_.state_name(i); }
  double state_scale(int i) const override { return inner_.state_scale(i); }

 private:
  ModelSystem& inner_;
  int n_, state_;
};

}  // namespace

FlowResult flow(const Model& model, ConstVecRef x0, double T, const ShootingSettings& s,
                const std::vector<std::string>& channels) {
  if (!(T > 0) || !std::isfinite(T))
    throw Error("periodic orbit: the period must be > 0 s, got " + std::to_string(T));
  const Excitation straight(model.speed());
  ModelSystem system(model, straight);
  CvodeIntegrator integ(system, cvode_options(s, T));
  const auto refs = resolve_channels(model, channels, "periodic orbit");
  FlowResult out;
  out.amplitude.assign(refs.size(), 0.0);
  Vector x = x0, y(model.num_outputs());
  auto sample = [&](double t) {
    if (refs.empty()) return;
    if (model.num_outputs() > 0) system.outputs(t, x, y);
    for (std::size_t k = 0; k < refs.size(); ++k) {
      const double v = std::abs(refs[k].state ? x[refs[k].index] : y[refs[k].index]);
      out.amplitude[k] = std::max(out.amplitude[k], v);
    }
  };
  integ.initialize(0.0, x);
  sample(0.0);
  const int n = refs.empty() ? 1 : std::max(1, s.samples_per_period);
  for (int k = 1; k <= n; ++k) {
    const double t_out = k == n ? T : T * k / n;
    for (;;) {
      const AdvanceResult r = integ.advance(t_out, x);
      if (!r.event) break;
      for (int e : r.events) {
        const Channel& c = model.event_layout()[static_cast<std::size_t>(e)];
        if (c.terminal)
          throw Error("periodic orbit: the flow stopped at t = " + std::to_string(r.t) + " s by " +
                      c.name + (c.description.empty() ? "" : ": " + c.description));
        ++out.events;
        if (c.name.find("flange") != std::string::npos) out.flange_contact = true;
      }
      sample(r.t);
    }
    sample(t_out);
  }
  out.end_state = x;
  return out;
}

void set_floquet(PeriodicOrbit& o, ConstVecRef f0s, const Vector& scales) {
  const Eigen::Index n = o.monodromy.rows();
  // Scaled monodromy S⁻¹ M S: the same eigenvalues, eigenvectors comparable with f0s.
  const Matrix Ms = scales.cwiseInverse().asDiagonal() * o.monodromy * scales.asDiagonal();
  Eigen::EigenSolver<Matrix> es(Ms, true);
  Eigen::VectorXcd mu = es.eigenvalues();
  const Eigen::MatrixXcd V = es.eigenvectors();
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](Eigen::Index a, Eigen::Index b) { return std::abs(mu[a]) > std::abs(mu[b]); });
  o.multipliers.resize(n);
  double best = -1.0;
  const double fn = f0s.norm();
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Index i = order[static_cast<std::size_t>(k)];
    o.multipliers[k] = mu[i];
    const double align =
        fn > 0 ? std::abs(V.col(i).dot(f0s.cast<std::complex<double>>())) / (V.col(i).norm() * fn)
               : -std::abs(mu[i] - 1.0);
    // Alignment first, closeness to 1 as the tie-break (a pair at a fold is both near 1).
    const double score = align - 1e-3 * std::abs(mu[i] - 1.0);
    if (score > best) {
      best = score;
      o.trivial = static_cast<int>(k);
    }
  }
  o.max_multiplier = 0.0;
  for (Eigen::Index k = 0; k < n; ++k)
    if (k != o.trivial) o.max_multiplier = std::max(o.max_multiplier, std::abs(o.multipliers[k]));
  o.stable = o.max_multiplier < 1.0;
}

// ---- ShootingSystem -------------------------------------------------------------------------

namespace detail {

ShootingSystem::ShootingSystem(ModelAtSpeed make, double T_ref, double p_ref,
                               const ShootingSettings& s, std::vector<std::string> channels,
                               double p_scale)
    : make_(std::move(make)), s_(s), channels_(std::move(channels)) {
  const auto m = make_(p_ref);
  n_ = m->num_states();
  scales_.resize(n_);
  for (int i = 0; i < n_; ++i) scales_[i] = m->state_layout()[static_cast<std::size_t>(i)].scale;
  T_ref_ = T_ref;
  p_ref_ = p_scale > 0 ? p_scale : 0.01 * std::max(std::abs(p_ref), 1e-3);
}

Vector ShootingSystem::scaled(ConstVecRef x0, double T, double p) const {
  Vector z(n_ + 2);
  z.head(n_) = x0.cwiseQuotient(scales_);
  z[n_] = T / T_ref_;
  z[n_ + 1] = p / p_ref_;
  return z;
}

Vector ShootingSystem::state(const Vector& z) const {
  return z.head(n_).cwiseProduct(scales_);
}

std::unique_ptr<Model> ShootingSystem::model(double p) const {
  return make_(p);
}

Vector ShootingSystem::field_scaled(const Vector& z) const {
  const auto m = make_(parameter(z));
  Workspace ws = m->make_workspace();
  Vector f(n_), u = Vector::Zero(m->num_inputs());
  m->derivatives(0.0, state(z), u, f, ws);
  return f.cwiseQuotient(scales_);
}

Section ShootingSystem::section_through(const Vector& z) const {
  Section sec;
  sec.x_ref = z.head(n_);
  Vector f = field_scaled(z);
  const double norm = f.norm();
  if (!(norm > 0))
    throw Error("periodic orbit: the vector field vanishes at the section point (an equilibrium)");
  sec.normal = f / norm;
  return sec;
}

Vector ShootingSystem::residual(const Vector& z, const Section& sec, FlowResult* base) const {
  const auto m = make_(parameter(z));
  FlowResult fr = flow(*m, state(z), period(z), s_, base ? channels_ : std::vector<std::string>{});
  Vector r(n_ + 1);
  r.head(n_) = fr.end_state.cwiseQuotient(scales_) - z.head(n_);
  r[n_] = sec.normal.dot(z.head(n_) - sec.x_ref);
  if (base) *base = std::move(fr);
  return r;
}

Vector ShootingSystem::jacobian(const Vector& z, const Section& sec, Matrix& H, Matrix& M,
                                FlowResult& base) const {
  const double p = parameter(z), T = period(z);
  const auto m = make_(p);
  const Vector x0 = state(z);
  base = flow(*m, x0, T, s_, channels_);
  const Vector& xT = base.end_state;
  M.resize(n_, n_);
  for (int j = 0; j < n_; ++j) {
    Vector xp = x0;
    const double h = s_.fd_step * scales_[j];
    xp[j] += h;
    if (s_.central_differences) {
      Vector xm = x0;
      xm[j] -= h;
      M.col(j) = (flow(*m, xp, T, s_).end_state - flow(*m, xm, T, s_).end_state) / (2 * h);
    } else {
      M.col(j) = (flow(*m, xp, T, s_).end_state - xT) / h;
    }
  }
  Vector fT(n_), u = Vector::Zero(m->num_inputs());
  Workspace ws = m->make_workspace();
  m->derivatives(T, xT, u, fT, ws);
  // Central, on a step of 1 % of the speed unit: the p column is small near a Hopf point
  // (∝ the amplitude), so a tiny step would leave it to integration noise.
  const double dp = s_.parameter_step * p_ref_;
  const auto mp = make_(p + dp), mm = make_(p - dp);
  const Vector dphi_dp =
      (flow(*mp, x0, T, s_).end_state - flow(*mm, x0, T, s_).end_state) / (2 * dp);

  H.setZero(n_ + 1, n_ + 2);
  const Vector inv = scales_.cwiseInverse();
  H.topLeftCorner(n_, n_) =
      inv.asDiagonal() * (M - Matrix::Identity(n_, n_)) * scales_.asDiagonal();
  H.block(0, n_, n_, 1) = inv.cwiseProduct(fT) * T_ref_;
  H.block(0, n_ + 1, n_, 1) = inv.cwiseProduct(dphi_dp) * p_ref_;
  H.block(n_, 0, 1, n_) = sec.normal.transpose();
  Vector r(n_ + 1);
  r.head(n_) = xT.cwiseQuotient(scales_) - z.head(n_);
  r[n_] = sec.normal.dot(z.head(n_) - sec.x_ref);
  return r;
}

Vector ShootingSystem::tangent(const Matrix& H, const Vector& previous) const {
  Matrix A(n_ + 2, n_ + 2);
  A.topRows(n_ + 1) = H;
  A.row(n_ + 1) = previous.transpose();
  Vector e = Vector::Zero(n_ + 2);
  e[n_ + 1] = 1.0;
  Vector t = A.colPivHouseholderQr().solve(e);
  t.normalize();
  if (t.dot(previous) < 0) t = -t;
  return t;
}

Correction ShootingSystem::correct(Vector z, const Section& sec, const Vector& c, double c0,
                                   const Matrix* chord) const {
  Correction out;
  Matrix H, M;
  FlowResult base;
  Vector r;
  try {
    if (chord) {
      H = *chord;
      H.block(n_, 0, 1, n_) = sec.normal.transpose();
      H.block(n_, n_, 1, 2).setZero();
      r = residual(z, sec);
    } else {
      r = jacobian(z, sec, H, M, base);
    }
    double last = INFINITY;
    for (int it = 1; it <= s_.max_iterations; ++it) {
      Matrix A(n_ + 2, n_ + 2);
      A.topRows(n_ + 1) = H;
      A.row(n_ + 1) = c.transpose();
      auto full_norm = [&](const Vector& rr, const Vector& zz) {
        return std::max(rr.lpNorm<Eigen::Infinity>(), std::abs(c.dot(zz) - c0));
      };
      Vector F(n_ + 2);
      F.head(n_ + 1) = r;
      F[n_ + 1] = c.dot(z) - c0;
      Vector dz = A.partialPivLu().solve(-F);
      if (!dz.allFinite()) break;
      // A period that would turn negative, or a jump of hundreds of scales: not converging.
      if (dz.lpNorm<Eigen::Infinity>() > 1e3 || z[n_] + dz[n_] <= 0.05 * z[n_]) break;
      // Backtracking: halve the update (up to 6 times) while the residual grows or the trial
      // flow fails (a full step along a weakly damped mode can throw a wheelset off the rail).
      const double f0 = full_norm(r, z);
      auto trial = [&](const Vector& zt, Vector& rt) {
        try {
          rt = residual(zt, sec);
          return full_norm(rt, zt);
        } catch (const Error&) {
          return double(INFINITY);
        }
      };
      Vector zt = z + dz, rt;
      double ft = trial(zt, rt);
      for (int h = 0; h < 6 && (ft > f0 || !std::isfinite(ft)) && f0 > s_.tolerance; ++h) {
        dz *= 0.5;
        zt = z + dz;
        ft = trial(zt, rt);
      }
      if (!std::isfinite(ft)) rt = residual(zt, sec);  // throws: the reason
      const double step = dz.lpNorm<Eigen::Infinity>();
      z = zt;
      r = rt;
      out.iterations = it;
      if (step < s_.step_tolerance && r.lpNorm<Eigen::Infinity>() < s_.tolerance) {
        out.converged = true;
        break;
      }
      // Chord (an earlier Jacobian) converging slowly: take a fresh Jacobian here.
      if (step > 0.3 * last) r = jacobian(z, sec, H, M, base);
      last = step;
    }
    if (!out.converged) {
      out.reason = "Newton did not converge in " + std::to_string(s_.max_iterations) +
                   " iterations (last residual " + std::to_string(r.lpNorm<Eigen::Infinity>()) +
                   " scales)";
      return out;
    }
    // The Jacobian at the converged point: monodromy, multipliers, tangent, next chord.
    out.residual = jacobian(z, sec, out.H, out.M, out.base);
  } catch (const Error& e) {
    out.converged = false;
    out.reason = e.what();
    return out;
  }
  out.z = z;
  return out;
}

PeriodicOrbit ShootingSystem::orbit(const Correction& c) const {
  PeriodicOrbit o;
  o.parameter = parameter(c.z);
  o.x0 = state(c.z);
  o.period = period(c.z);
  o.amplitude = c.base.amplitude;
  o.flange_contact = c.base.flange_contact;
  o.events = c.base.events;
  o.monodromy = c.M;
  o.iterations = c.iterations;
  o.residual = c.residual.head(n_).lpNorm<Eigen::Infinity>();
  set_floquet(o, field_scaled(c.z), scales_);
  return o;
}

}  // namespace detail

PeriodicOrbit shoot(const ModelAtSpeed& make, double speed, ConstVecRef x0_guess, double T_guess,
                    const ShootingSettings& s, const std::vector<std::string>& channels) {
  detail::ShootingSystem sys(make, T_guess, speed, s, channels);
  const Vector z0 = sys.scaled(x0_guess, T_guess, speed);
  const detail::Section sec = sys.section_through(z0);
  // The last row fixes the speed: c = e_p.
  Vector c = Vector::Zero(z0.size());
  c[z0.size() - 1] = 1.0;
  const detail::Correction corr = sys.correct(z0, sec, c, z0[z0.size() - 1], nullptr);
  if (!corr.converged)
    throw Error("periodic orbit at " + std::to_string(speed) + " m/s: " + corr.reason);
  return sys.orbit(corr);
}

OrbitGuess orbit_guess_from_run(const Model& model, ConstVecRef x_start, double settle,
                                int section_state, const ShootingSettings& s, double search) {
  if (section_state < 0 || section_state >= model.num_states())
    throw Error("periodic orbit: no state " + std::to_string(section_state) + " for the section");
  ShootingSettings loose = s;
  loose.rtol = std::max(s.rtol, 1e-8);  // a first guess: Newton tightens it
  loose.atol_factor = std::max(s.atol_factor, 1e-8);
  Vector x = settle > 0 ? flow(model, x_start, settle, loose).end_state : Vector(x_start);
  const Excitation straight(model.speed());
  ModelSystem inner(model, straight);
  SectionSystem system(inner, model.num_events(), section_state);
  CvodeIntegrator integ(system, cvode_options(loose, search));
  integ.initialize(0.0, x);
  std::vector<double> times;
  OrbitGuess g;
  for (;;) {
    const AdvanceResult r = integ.advance(search, x);
    if (!r.event) break;
    bool crossed = false;
    for (std::size_t i = 0; i < r.events.size(); ++i) {
      if (r.events[i] == model.num_events()) {
        if (r.directions[i] > 0) crossed = true;
        continue;
      }
      if (model.event_layout()[static_cast<std::size_t>(r.events[i])].terminal)
        throw Error(
            "periodic orbit: the time run for the first guess stopped at a terminal "
            "event (" +
            model.event_layout()[static_cast<std::size_t>(r.events[i])].name + ")");
    }
    if (!crossed) continue;
    times.push_back(r.t);
    if (times.size() == 1) g.x0 = x;
    if (times.size() == 2) {
      g.period = times[1] - times[0];
      return g;
    }
  }
  throw Error("periodic orbit: no two upward crossings of " +
              model.state_layout()[static_cast<std::size_t>(section_state)].name + " = 0 within " +
              std::to_string(search) + " s after settling: no cycle to start from");
}

}  // namespace vdsim
