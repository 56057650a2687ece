// Periodic-orbit shooting and pseudo-arclength continuation against closed forms:
// - the Hopf normal form r' = r(μ + r² − r⁴), θ' = ω (Cartesian), with a decoupled z' = −λz:
//   cycles r² = (1 ± √(1 + 4μ))/2, a fold at μ = −1/4 (r² = 1/2), period 2π/ω, multipliers
//   {1, exp(T (2r² − 4r⁴)), exp(−λT)};
// - a piecewise-linear oscillator whose damping jumps at |x| = 1 (a vector field with a jump:
//   the saltation matrices are not the identity): the monodromy from finite differences of the
//   flow through the events against the product of the pieces' matrix exponentials and the
//   saltation matrices, and its non-trivial multiplier against exp(a T_in − b T_out).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

#include "analysis/modes.hpp"
#include "excitation/excitation.hpp"
#include "integrators/cvode_integrator.hpp"
#include "sim/simulation.hpp"
#include "studies/orbit_continuation.hpp"
#include "studies/periodic_orbit.hpp"
#include "support/compare.hpp"

namespace vdsim {
namespace {

constexpr double kOmega = 2 * std::numbers::pi;  // T = 1 s
constexpr double kLambda = 2.0;                  // z' = −λ z

// The "speed" p is the normal form's parameter shifted, μ = p − 1, so every p is positive.
class HopfNormalForm final : public Model {
 public:
  explicit HopfNormalForm(double p) : Model("hopf_normal_form", p) {
    states().add("x", "", 1.0);
    states().add("y", "", 1.0);
    states().add("z", "", 1.0);
  }

 protected:
  void do_derivatives(double, ConstVecRef s, ConstVecRef, VecRef f, Workspace&) const override {
    const double mu = speed() - 1.0, r2 = s[0] * s[0] + s[1] * s[1];
    const double g = mu + r2 - r2 * r2;
    f[0] = g * s[0] - kOmega * s[1];
    f[1] = g * s[1] + kOmega * s[0];
    f[2] = -kLambda * s[2];
  }
};

ModelAtSpeed normal_form() {
  return [](double p) { return std::make_unique<HopfNormalForm>(p); };
}

double radial_multiplier(double r2) {
  return std::exp(2 * r2 - 4 * r2 * r2);
}  // T = 1

// Accuracy of the finite-difference monodromy (central differences, h = fd_step · scale = 1e-4):
// truncation h²·|φ'''|/6 with |φ'''| = O(10) for these flows over one period (≈ 2e-8), plus the
// integration error ε of a run (rtol 1e-10, accumulated over a period: ≲ 1e-8) over the step,
// ε/h ≲ 1e-4. Multipliers of a well-conditioned M carry the same error: 3e-4. (Forward
// differences with h = 1e-5 failed this by 1.7e-3 at one point of the branch, where a perturbed
// run took a different step sequence: the reason central differences are the default.)
constexpr double kMultiplierTol = 3e-4;

TEST(PeriodicOrbit, ShootingFindsTheNormalFormCycleAndItsMultipliers) {
  const double p = 1.5, mu = 0.5;
  const double r2 = 0.5 * (1 + std::sqrt(1 + 4 * mu));
  ShootingSettings s;
  Vector guess(3);
  guess << 1.1, 0.1, 0.05;
  const PeriodicOrbit o = shoot(normal_form(), p, guess, 1.05, s, {"x", "y"});
  // The orbit itself: Newton stops at a scaled update below 1e-7, the integration error is
  // ~1e-10 relative: radius and period to 1e-7.
  EXPECT_TRUE(test::close(o.x0.head<2>().squaredNorm(), r2, 1e-7));
  EXPECT_TRUE(test::close(o.period, 2 * std::numbers::pi / kOmega, 1e-7));
  EXPECT_NEAR(o.x0[2], 0.0, 1e-7);
  // Amplitude of x over the period: the radius, less the sampling loss 1 − cos(π/256) ≈ 8e-5.
  EXPECT_TRUE(test::close(o.amplitude[0], std::sqrt(r2), 1e-4));
  ASSERT_EQ(o.multipliers.size(), 3);
  EXPECT_NEAR(std::abs(o.multipliers[o.trivial] - 1.0), 0.0, kMultiplierTol);
  std::vector<double> others;
  for (int k = 0; k < 3; ++k)
    if (k != o.trivial) {
      EXPECT_NEAR(o.multipliers[k].imag(), 0.0, kMultiplierTol);
      others.push_back(o.multipliers[k].real());
    }
  std::sort(others.begin(), others.end());
  const double expected[2] = {std::exp(-kLambda), radial_multiplier(r2)};
  EXPECT_NEAR(others[0], std::min(expected[0], expected[1]), kMultiplierTol);
  EXPECT_NEAR(others[1], std::max(expected[0], expected[1]), kMultiplierTol);
  EXPECT_TRUE(o.stable);
}

TEST(PeriodicOrbit, ContinuationFromTheHopfPointPassesTheFold) {
  const ModelAtSpeed make = normal_form();
  const double vh = linear_critical_speed(make, 0.5, 1.5, 50, 1e-9);
  ASSERT_NEAR(vh, 1.0, 1e-8);  // μ = 0
  ContinuationSettings s;
  s.channels = {"x"};
  s.speed_min = 0.5;
  s.speed_max = 1.3;
  s.hopf_amplitude = 0.1;
  s.speed_scale = 0.25;
  const OrbitBranch b = continue_from_hopf(make, vh, s);
  ASSERT_GE(b.points.size(), 8u) << b.stop_reason;
  EXPECT_EQ(b.stop_reason, "left the speed range");
  // Every point against the closed form: the small (unstable) or large (stable) cycle.
  for (const auto& o : b.points) {
    const double mu = o.parameter - 1.0, r2 = o.x0.head<2>().squaredNorm();
    // Newton leaves a residual ρ = |φ(T) − x0| < tolerance (max-norm: radially ≤ √2 ρ). A start
    // δ off the cycle radius returns to δ·m after a period (m the radial multiplier), so
    // δ = ρ / |1 − m|, and g = μ + r² − r⁴ at r* + δ is g'(r*) δ = (ln m / r*) δ (T = 1):
    // |g| ≤ √2 ρ |ln m| / (r* |1 − m|), which tends to √2 ρ / r* at the fold (m → 1).
    const double m = radial_multiplier(r2);
    const double bound = std::abs(m - 1.0) > 1e-6 ? std::abs(std::log(m)) / std::abs(1.0 - m) : 1.0;
    EXPECT_NEAR(mu + r2 - r2 * r2, 0.0,
                1.01 * std::sqrt(2.0) * s.shooting.tolerance * bound / std::sqrt(r2))
        << "at p = " << o.parameter;
    EXPECT_TRUE(test::close(o.period, 1.0, 1e-7));
    EXPECT_EQ(o.stable, r2 > 0.5) << "at p = " << o.parameter << ", r² = " << r2;
    // The radial multiplier: near the fold it is ≈ 1 and the trivial-multiplier choice is
    // by eigenvector, which the max over the non-trivial ones must not confuse.
    EXPECT_NEAR(o.max_multiplier, std::max(radial_multiplier(r2), std::exp(-kLambda)),
                kMultiplierTol)
        << "at p = " << o.parameter;
  }
  // One fold, at μ = −1/4. The secant iteration stops when the speed changes by < 1e-9
  // relative; the tangent's speed component it zeroes carries the Jacobian's error δ ≈ 1e-4,
  // which moves the zero by δ/κ in arclength and the speed by only κ(δ/κ)² ≈ 1e-8 (κ, the
  // branch's curvature in scaled units, is O(1)). 1e-6 leaves ample room.
  int folds = 0;
  for (const auto& sp : b.special) {
    if (sp.kind != "fold") continue;
    ++folds;
    EXPECT_TRUE(sp.refined);
    EXPECT_NEAR(sp.speed, 0.75, 1e-6);
    EXPECT_NEAR(sp.amplitude[0], std::sqrt(0.5), 1e-3);  // sampled over 256 points, and δs
  }
  EXPECT_EQ(folds, 1);
  EXPECT_EQ(b.special.front().kind, "hopf");
}

// x'' + c(x) x' + x = 0, c = −a inside |x| < 1 (negative damping), +b outside: a stable cycle
// crossing |x| = 1 four times per period, with a jump in f there.
constexpr double kA = 0.2, kB = 1.0;
class JumpDamper final : public Model {
 public:
  JumpDamper() : Model("jump_damper", 1.0) {
    states().add("x", "", 1.0);
    states().add("v", "", 1.0);
    events().add("kink_plus", "", 1.0);
    events().add("kink_minus", "", 1.0);
  }

 protected:
  void do_derivatives(double, ConstVecRef s, ConstVecRef, VecRef f, Workspace&) const override {
    const double c = std::abs(s[0]) < 1.0 ? -kA : kB;
    f[0] = s[1];
    f[1] = -s[0] - c * s[1];
  }
  void do_event_functions(double, ConstVecRef s, ConstVecRef, VecRef g, Workspace&) const override {
    g[0] = s[0] - 1.0;
    g[1] = s[0] + 1.0;
  }
};

TEST(PeriodicOrbit, MonodromyThroughEventsIncludesTheSaltation) {
  const ModelAtSpeed make = [](double) { return std::make_unique<JumpDamper>(); };
  ShootingSettings s;
  const PeriodicOrbit o = shoot(make, 1.0, (Vector(2) << 0.0, 1.6).finished(), 6.0, s, {"x"});
  ASSERT_EQ(o.events, 4);
  // Independent monodromy: integrate the converged orbit, note the event times, and multiply
  // exp(A_k Δt_k) of each linear piece with the saltation matrix S = I + (f⁺ − f⁻) nᵀ/(nᵀ f⁻)
  // at each crossing (n = (1, 0)): S = [[1, 0], [∓(a + b), 1]] leaving/entering |x| < 1.
  const auto m = make(1.0);
  const Excitation none(1.0);
  ModelSystem sys(*m, none);
  CvodeOptions co;
  co.rtol = 1e-12;
  co.atol_factor = 1e-12;
  co.stop_time = o.period;
  CvodeIntegrator integ(sys, co);
  Vector x = o.x0;
  integ.initialize(0.0, x);
  Matrix Ain(2, 2), Aout(2, 2);
  Ain << 0, 1, -1, kA;
  Aout << 0, 1, -1, -kB;
  Matrix P = Matrix::Identity(2, 2);
  double t = 0.0, t_in = 0.0, t_out = 0.0;
  bool inside = std::abs(x[0]) < 1.0;
  for (;;) {
    const AdvanceResult r = integ.advance(o.period, x);
    const double dt = r.t - t;
    P = ((inside ? Ain : Aout) * dt).exp() * P;
    (inside ? t_in : t_out) += dt;
    t = r.t;
    if (!r.event) break;
    Matrix S = Matrix::Identity(2, 2);
    S(1, 0) = inside ? -(kA + kB) : (kA + kB);
    P = S * P;
    inside = !inside;
  }
  ASSERT_NEAR(t, o.period, 1e-12);
  // Both are accurate to the finite-difference error (see kMultiplierTol) on entries O(1).
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      EXPECT_NEAR(o.monodromy(i, j), P(i, j), kMultiplierTol) << i << "," << j;
  // The saltation matters: without it the product is far from the flow's derivative.
  const Matrix no_saltation = (Ain * t_in).exp();  // a different matrix altogether
  EXPECT_GT((o.monodromy - no_saltation).norm(), 0.1);
  // Multipliers: 1 (the orbit's direction) and det M = exp(∫ tr A) (det S = 1).
  EXPECT_NEAR(std::abs(o.multipliers[o.trivial] - 1.0), 0.0, kMultiplierTol);
  const double mu2 = std::exp(kA * t_in - kB * t_out);
  EXPECT_NEAR(o.max_multiplier, mu2, kMultiplierTol);
  EXPECT_TRUE(o.stable);
}

}  // namespace
}  // namespace vdsim
