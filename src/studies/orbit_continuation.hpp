// Pseudo-arclength continuation of periodic orbits in speed (AUTO-style, by shooting): the
// hunting limit-cycle branch with its stable and unstable parts, its folds (the nonlinear
// critical speed is the lowest fold of the stable branch) and its other bifurcations.
//
// - Unknowns z = (S⁻¹ x0, T/T_ref, v/v_ref) (see periodic_orbit.hpp); each step predicts along
//   the unit tangent (the null vector of the shooting Jacobian), corrects with Newton (chord
//   with the last point's Jacobian, refreshed when it converges slowly) on the shooting
//   equations plus tangentᵀ (z − z_pred) = 0, so the branch passes its folds.
// - Step control: the arclength step grows ×1.5 after an easy correction (≤ 4 iterations),
//   shrinks after a hard one, halves after a failure or a turn of the tangent of more than
//   ~25°, down to step_min.
// - Start: from the Hopf point of the linear critical speed (the critical eigenvector, of scaled
//   amplitude hopf_amplitude, is the first predictor: the branch bifurcates from the equilibrium
//   along it with the Hopf period), or from an orbit found by shooting (e.g. from a time run).
// - At every point: Floquet multipliers, stability (max non-trivial |μ| < 1). Between points,
//   test functions: the speed component of the tangent (fold), Π(μ_i − 1) (a real multiplier
//   through +1: fold, or a branch point when the tangent does not turn), Π(μ_i + 1) (period
//   doubling), the count of complex multipliers outside the unit circle (torus / Neimark–
//   Sacker), each read only where no multiplier is within multiplier_band of its switch. A
//   fold is refined by the secant method (Illinois) on the tangent's speed component along the
//   arc, each trial point corrected by Newton, and kept when the refined speed is an extremum
//   (beyond both neighbours): a sign change of a near-zero tangent component that is noise on
//   a near-vertical branch refines to a point between them and is dropped.
// - Stops: the speed leaves [speed_min, speed_max], max_points, the step falls below step_min
//   (the reason says what failed: derailment, no convergence), the orbit shrinks back onto the
//   equilibrium (another Hopf point), or an interrupt. The points computed so far are kept.
#pragma once

#include <atomic>
#include <limits>
#include <string>
#include <vector>

#include "analysis/table.hpp"
#include "studies/periodic_orbit.hpp"

namespace vdsim {

struct ContinuationSettings {
  ShootingSettings shooting;
  std::vector<std::string> channels = {"ws1.y", "ws2.y"};
  double speed_min = 0.0;  // m/s
  double speed_max = std::numeric_limits<double>::infinity();
  double step = 0.5;  // first arclength step, in scaled units (1 scale or 1 % speed)
  double step_min = 0.01;
  double step_max = 4.0;
  int max_points = 300;
  double hopf_amplitude = 0.2;  // scaled amplitude of the first orbit off the Hopf point
  double speed_scale = 0.0;     // m/s counted as one unit of arclength (0: 1 % of the start)
  int direction = -1;           // from an orbit: sign of the first speed step
  bool refine_folds = true;
  // Multipliers within this of +1, −1 or the unit circle are too close to call (their
  // finite-difference error is ~1e-4): a bifurcation is reported when the test function's sign
  // is clear again on the other side, and such points are marked marginal in the table.
  double multiplier_band = 1e-3;
  const std::atomic<bool>* interrupt = nullptr;
};

struct SpecialPoint {
  std::string kind;  // hopf, fold, branch point, period doubling, torus
  double speed = 0.0;
  double period = 0.0;
  std::vector<double> amplitude;
  std::size_t after = 0;  // index of the branch point before it
  bool refined = false;   // fold: located by the secant iteration; others: interpolated
};

struct OrbitBranch {
  std::vector<PeriodicOrbit> points;
  std::vector<SpecialPoint> special;
  std::string stop_reason;
  double hopf_speed = std::numeric_limits<double>::quiet_NaN();  // when started there
  double hopf_frequency = 0.0;                                   // Hz
};

// From the Hopf point at `hopf_speed` (the linear critical speed): the pair of eigenvalues of
// the linearisation at x = 0 with the largest real part gives the period and the direction.
OrbitBranch continue_from_hopf(const ModelAtSpeed& make, double hopf_speed,
                               const ContinuationSettings& s);

// From a converged orbit (shoot()).
OrbitBranch continue_from_orbit(const ModelAtSpeed& make, const PeriodicOrbit& start,
                                const ContinuationSettings& s);

// Tables: the branch (one row per point), its special points, and the orbits' states on the
// section (to rerun any of them with `vdsim run`).
ResultTable branch_table(const OrbitBranch& b, const std::vector<std::string>& channels,
                         const std::vector<std::string>& units);
ResultTable special_points_table(const OrbitBranch& b, const std::vector<std::string>& channels,
                                 const std::vector<std::string>& units);
ResultTable orbit_states_table(const OrbitBranch& b, const Layout& states);

}  // namespace vdsim
