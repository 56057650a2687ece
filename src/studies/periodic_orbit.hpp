// Periodic orbits of a model found exactly: shooting with Newton on the monodromy matrix, and the
// orbit's Floquet multipliers (the eigenvalues of the monodromy matrix).
//
// Unknowns: the state x0 on a Poincaré section and the period T (and, in continuation, the
// parameter p = speed). Residual: φ(T, x0; p) − x0 = 0 with the section condition
// nᵀ S⁻¹ (x0 − x_ref) = 0 (a hyperplane through x_ref whose normal n is the scaled vector field
// there: the classical orthogonal phase condition). S = diag(state scales) from the model's
// layout: every equation and unknown is scaled by it (T by a reference period, p by 1 % of the
// reference speed), so norms and tolerances are in "scales" (1 mm, 1 mrad, 1 cm/s for the rail
// vehicles).
//
// The monodromy matrix M = ∂φ/∂x0 comes from forward finite differences of the whole flow,
// each column a full integration from x0 + h_j e_j (h_j = fd_step · scale_j). The flow is
// integrated by CVODE with its events (flange clearances, stop kinks), which restart the
// integrator at each kink; the crossing time depends smoothly on x0, so the difference quotient
// of the whole flow, events included, converges to the true derivative, saltation included:
// M = Π S_k Φ_k with S_k = I + (f⁺ − f⁻) nᵀ / (nᵀ f⁻) at each crossing. (vdsim's element laws
// are continuous at their kinks, f⁺ = f⁻, so there S_k = I; tests/unit/test_periodic_orbit.cpp
// checks a law with a jump in f, where S_k ≠ I, against the closed-form product.) ∂φ/∂T is
// f(φ(T)) exactly; ∂φ/∂p is a central difference over the model rebuilt at p ± dp.
// Central differences (the default): the integration error e of a run (rtol 1e-10, accumulated
// over a period, measured ≈ 3e-8 scales on POLY552) puts about e / h on M, the truncation
// h²|φ'''|/6 is about as large at h = 1e-3 scales: multipliers to about 1e-5..1e-4. Forward
// differences (n instead of 2n runs) lose an order where a perturbed run takes a different CVODE
// step sequence (measured: 1.7e-3 on the normal form at h = 1e-5), which is why they are not the
// default.
//
// The equilibrium is x = 0 (the centred state on straight, perfect track), as for modes_at.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "core/model.hpp"

namespace vdsim {

struct ShootingSettings {
  double rtol = 1e-10;              // integrator relative tolerance for every flow evaluation
  double atol_factor = 1e-10;       // atol_i = atol_factor · scale_i
  double fd_step = 1e-3;            // monodromy columns: h_j = fd_step · scale_j
  bool central_differences = true;  // 2n integrations instead of n, error O(h²)
  // ∂φ/∂p (central): dp = parameter_step · the continuation's speed unit (1 % of the speed)
  double parameter_step = 1e-2;
  // Newton stops when the scaled max-norm of the residual φ(T) − x0 is below `tolerance` and
  // that of the last update below `step_tolerance`. The update is looser: near a Hopf point
  // the speed column of the Jacobian is proportional to the (small) amplitude, so the speed
  // component of an update carries the integration noise divided by it.
  double tolerance = 1e-7;
  double step_tolerance = 1e-5;
  // From a time-run guess Newton may first creep along a slow direction (the relative phase of
  // two flanging wheelsets: multiplier ≈ 0.998) before it converges quadratically.
  int max_iterations = 30;
  long max_steps = 500000;       // per flow evaluation
  int samples_per_period = 256;  // for the amplitudes
};

// What one integration of the flow over a period saw.
struct FlowResult {
  Vector end_state;               // φ(T, x0)
  std::vector<double> amplitude;  // per channel: max |value| over [0, T] (when asked)
  int events = 0;                 // kinks crossed (non-terminal events)
  bool flange_contact = false;    // an event named "*flange*" was crossed
};

// Integrates the model (straight, perfect track) from x0 over [0, T]. `channels`: state or
// output names whose amplitudes to sample (empty: none). Throws vdsim::Error when the run
// stops at a terminal event (derailment) or fails.
FlowResult flow(const Model& model, ConstVecRef x0, double T, const ShootingSettings& s,
                const std::vector<std::string>& channels = {});

// One orbit, converged.
struct PeriodicOrbit {
  double parameter = 0.0;         // speed, m/s
  Vector x0;                      // state on the section
  double period = 0.0;            // s
  std::vector<double> amplitude;  // per channel, max |value| over the period
  bool flange_contact = false;
  int events = 0;                // kinks crossed per period
  Matrix monodromy;              // ∂φ/∂x0 at the converged point
  Eigen::VectorXcd multipliers;  // eigenvalues of the monodromy, by decreasing modulus
  int trivial = -1;              // index of the trivial multiplier (eigenvector ∥ f(x0))
  double max_multiplier = 0.0;   // max |μ| over the non-trivial multipliers
  bool stable = false;           // max_multiplier < 1
  bool marginal = false;  // max_multiplier within the continuation's band of 1: too close to call
  int iterations = 0;     // Newton iterations it took
  double residual = 0.0;  // scaled max-norm of φ(T) − x0 at the end
};

// Floquet multipliers of M; the trivial one is that whose eigenvector is most nearly parallel
// to f(x0) (scaled), which stays right near a fold where a second multiplier nears 1.
void set_floquet(PeriodicOrbit& o, ConstVecRef f0_scaled, const Vector& scales);

// Newton at a fixed speed from a guess (x0 near the orbit, T near its period). Throws
// vdsim::Error when Newton does not converge.
PeriodicOrbit shoot(const ModelAtSpeed& make, double speed, ConstVecRef x0_guess, double T_guess,
                    const ShootingSettings& s, const std::vector<std::string>& channels);

// A first guess from a time run: integrates `settle` seconds from x_start, then to two successive
// upward zero crossings of state `section_state`: x0 is the state at the first, T the time
// between them. Throws when no two crossings come within `search` seconds.
struct OrbitGuess {
  Vector x0;
  double period = 0.0;
};
OrbitGuess orbit_guess_from_run(const Model& model, ConstVecRef x_start, double settle,
                                int section_state, const ShootingSettings& s, double search = 10.0);

}  // namespace vdsim
