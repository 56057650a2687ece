// Periodic orbits of the shipped POLY552 vehicles (configs/weinstock/poly552_nonlinear.yaml: JV
// creep and a flange dead band; poly552_profiled.yaml: the same on a wheel/rail contact table)
// found by shooting, checked against the time integrator the way `vdsim run` integrates them
// (simulate() with the config's model), against the linear critical speed (the branch leaves
// the equilibrium at the Hopf point) and against the time-domain bifurcation amplitude.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/modes.hpp"
#include "io/run_config.hpp"
#include "studies/hunting.hpp"
#include "studies/orbit_continuation.hpp"
#include "studies/periodic_orbit.hpp"
#include "support/compare.hpp"
#include "support/run_to_memory.hpp"

namespace vdsim {
namespace {

io::RunConfig config(const std::string& name) {
  return io::load_run_config(std::string(VDSIM_SOURCE_DIR) + "/configs/weinstock/" + name);
}

// A converged orbit from a time-run guess, 200 s from the config's disturbance: the relative
// phase of the two flanging wheelsets settles slowly (multiplier ≈ 0.998 per 0.19 s period:
// after 20 s the guess is still ~90° out and Newton finds no orbit near it; after 200 s ~10 %).
PeriodicOrbit orbit_at(const io::RunConfig& rc, double v, const Vector& x_start, int section,
                       double settle = 200.0) {
  const auto m = rc.model_at_speed(v);
  ShootingSettings s;
  const OrbitGuess g = orbit_guess_from_run(*m, x_start, settle, section, s);
  return shoot(rc.model_at_speed, v, g.x0, g.period, s, {"ws1.y", "ws2.y"});
}

// Integrates the orbit for 50 periods with simulate() (the path of `vdsim run`), sampled once a
// period; returns the largest scaled deviation from x0 over those samples.
double drift_over_50_periods(const io::RunConfig& rc, const PeriodicOrbit& o, double rtol) {
  const auto m = rc.model_at_speed(o.parameter);
  SimulationSettings st = rc.settings;
  st.t_start = 0.0;
  st.t_end = 50 * o.period;
  st.output_interval = o.period;
  st.cvode.rtol = rtol;
  st.cvode.atol_factor = rtol;
  test::MemoryRecorder rec;
  const Excitation straight(o.parameter);
  const RunSummary sum = simulate(*m, straight, o.x0, st, rec, {});
  EXPECT_EQ(sum.status, RunStatus::completed) << sum.stop_reason;
  EXPECT_EQ(rec.x.size(), 51u);
  double worst = 0.0;
  for (const auto& x : rec.x)
    for (int i = 0; i < m->num_states(); ++i)
      worst = std::max(worst, std::abs(x[i] - o.x0[i]) / m->state_layout()[i].scale);
  return worst;
}

// Drift bound: the orbit is stable (every non-trivial |μ| < 1), so integration errors do not
// grow from period to period: a perturbation in a direction with multiplier μ settles to
// e / (1 − |μ|) where e is the error committed per period. Along the orbit (μ = 1, the phase)
// they add up: 50 e. With e ≈ 10 rtol × the orbit's size in scales (≈ 10 for ws1.y in mm, 100
// for the rates in cm/s; BDF's global error per period is about 10 × its local tolerance),
// 50 × 10 × 1e-9 × 100 = 5e-5 scales; 1e-4 scales (0.1 µm) is the bound. The orbit itself is
// converged to 1e-7 scales, far below.
constexpr double kDriftRtol = 1e-9, kDriftBound = 1e-4;

TEST(HuntingOrbits, Poly552FlangingOrbitStaysOnItselfFor50Periods) {
  const io::RunConfig rc = config("poly552_nonlinear.yaml");
  const double v = 110 * 0.3048;
  const PeriodicOrbit o = orbit_at(rc, v, rc.initial_state, 0);
  EXPECT_TRUE(o.stable);
  EXPECT_TRUE(o.flange_contact);
  EXPECT_LT(drift_over_50_periods(rc, o, kDriftRtol), kDriftBound);

  // The time-domain bifurcation amplitude at the same speed (as `--mode bifurcation`: 20 s
  // settle, 4 s measure, the config's rtol 1e-6, sampled at 400 Hz). Sampling a 5 Hz cycle every
  // 2.5 ms loses at most 1 − cos(π · 5 · 2.5e-3) = 8e-4 of the peak; the slowest non-trivial
  // multiplier (≈ 0.996 per period) leaves e^(−0.02 · 20) ≈ 0.7 of the disturbance's component
  // along its mode after 20 s, but that mode (the body's) barely moves ws1.y, whose amplitude
  // is pinned by the flange: 1 % covers both.
  HuntingSettings hs;
  hs.settle = 20.0;
  hs.measure = 4.0;
  hs.simulation = rc.settings;
  hs.initial_state = rc.initial_state;
  const auto sweep = hunting_sweep(rc.model_at_speed, {v}, hs);
  ASSERT_TRUE(sweep[0].sustained);
  EXPECT_TRUE(test::close(sweep[0].amplitude[0], o.amplitude[0], 1e-2));
  EXPECT_TRUE(test::close(sweep[0].amplitude[1], o.amplitude[1], 1e-2));
}

TEST(HuntingOrbits, ProfiledPoly552OrbitStaysOnItselfFor50Periods) {
  const io::RunConfig rc = config("poly552_profiled.yaml");
  // On the stable flanging part of its branch (`--mode continuation`: stable from the fold at
  // 38 m/s to 57 m/s, the rear wheelset hunting at 8.6 mm, the leading one barely moving):
  // started from 9 mm on ws2.y, the section on ws2.y; 30 s settle (multipliers ≤ 0.94).
  Vector x = Vector::Zero(rc.model->num_states());
  x[static_cast<Eigen::Index>(rc.model->state_layout().index("ws2.y"))] = 9e-3;
  const PeriodicOrbit o =
      orbit_at(rc, 50.0, x, static_cast<int>(rc.model->state_layout().index("ws2.y")), 30.0);
  EXPECT_TRUE(o.flange_contact);
  EXPECT_TRUE(o.stable);
  EXPECT_LT(drift_over_50_periods(rc, o, kDriftRtol), kDriftBound);
}

TEST(HuntingOrbits, BranchLeavesTheEquilibriumAtTheLinearCriticalSpeed) {
  const io::RunConfig rc = config("poly552_nonlinear.yaml");
  const double vlin = linear_critical_speed(rc.model_at_speed, 25.0, 35.0, 50, 1e-9);
  ContinuationSettings s;
  s.max_points = 3;
  s.step = 0.2;
  s.step_max = 0.2;
  s.hopf_amplitude = 0.2;
  const OrbitBranch b = continue_from_hopf(rc.model_at_speed, vlin, s);
  ASSERT_EQ(b.points.size(), 3u) << b.stop_reason;
  // The first orbits (0.2 … 0.6 mm, below the 10.3 mm flange play) lie on a line through the
  // Hopf point: JV creep's u − u|u|/3 makes the speed grow linearly with the amplitude. The
  // line through the first two, extrapolated to zero amplitude, meets the linear critical
  // speed to within the quadratic term over the extrapolation: the three points' second
  // difference bounds it.
  const auto& p = b.points;
  const double a0 = p[0].amplitude[0], a1 = p[1].amplitude[0], a2 = p[2].amplitude[0];
  const double slope = (p[1].parameter - p[0].parameter) / (a1 - a0);
  const double v_at_zero = p[0].parameter - slope * a0;
  const double slope2 = (p[2].parameter - p[1].parameter) / (a2 - a1);
  const double curvature_term = std::abs(slope2 - slope) / (a2 - a0) * a0 * a1;
  // The linear critical speed carries the O(h) error of central differences on JV's u|u|/3
  // (linearise.hpp): a relative step 6e-6 on 1 mm is a normalised creepage u ≈ 6e-6, the creep
  // slope is off by u/3 = 2e-6, and the critical speed by about as much: 5e-6 of vlin.
  EXPECT_NEAR(v_at_zero, vlin, 2 * curvature_term + 5e-6 * vlin)
      << "slopes " << slope << " " << slope2;
  // The period tends to the Hopf period 2π/ω.
  EXPECT_TRUE(test::close(p[0].period, 1.0 / b.hopf_frequency, 1e-3));
  for (const auto& o : p) EXPECT_FALSE(o.flange_contact);
}

}  // namespace
}  // namespace vdsim
