// Internal to src/studies: the shooting equations in scaled variables, shared by the
// fixed-speed shooting (periodic_orbit.cpp) and the continuation (orbit_continuation.cpp).
//
// Unknowns z = (S⁻¹ x0, T / T_ref, p / p_ref) (n + 2). Equations H(z) = 0 (n + 1):
//   S⁻¹ (φ(T, x0; p) − x0) = 0,   normalᵀ (z_x − x_ref) = 0   (scaled Poincaré section),
// closed by one more row cᵀ z = c0: c = e_p for a fixed speed, c = the tangent for
// pseudo-arclength continuation.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "studies/periodic_orbit.hpp"

namespace vdsim::detail {

struct Section {
  Vector x_ref;   // scaled point on the hyperplane
  Vector normal;  // unit, scaled
};

struct Correction {
  bool converged = false;
  std::string reason;  // why not
  int iterations = 0;
  Vector z;         // converged unknowns
  Matrix H;         // (n+1)×(n+2) scaled Jacobian at z
  Matrix M;         // monodromy at z (unscaled)
  Vector residual;  // H's residual at z
  FlowResult base;  // the flow from z (amplitudes, events)
};

class ShootingSystem {
 public:
  // p_scale: the speed that counts as one scaled unit (0: 1 % of p_ref).
  ShootingSystem(ModelAtSpeed make, double T_ref, double p_ref, const ShootingSettings& s,
                 std::vector<std::string> channels, double p_scale = 0.0);

  int states() const { return n_; }
  const Vector& scales() const { return scales_; }
  Vector scaled(ConstVecRef x0, double T, double p) const;
  Vector state(const Vector& z) const;
  double period(const Vector& z) const { return z[n_] * T_ref_; }
  double parameter(const Vector& z) const { return z[n_ + 1] * p_ref_; }
  double parameter_scale() const { return p_ref_; }
  std::unique_ptr<Model> model(double p) const;

  Vector field_scaled(const Vector& z) const;  // S⁻¹ f(x0) at z's speed
  Section section_through(const Vector& z) const;

  Vector residual(const Vector& z, const Section& sec, FlowResult* base = nullptr) const;
  // Residual and Jacobian (monodromy by finite differences of the flow: n + 2 integrations).
  Vector jacobian(const Vector& z, const Section& sec, Matrix& H, Matrix& M,
                  FlowResult& base) const;
  // Unit null vector of H oriented along `previous`.
  Vector tangent(const Matrix& H, const Vector& previous) const;
  // Newton (chord with `chord` when given, refreshed when it converges slowly) on
  // [H(z); cᵀz − c0] = 0; on success also the Jacobian at the converged point.
  Correction correct(Vector z, const Section& sec, const Vector& c, double c0,
                     const Matrix* chord) const;
  PeriodicOrbit orbit(const Correction& c) const;

 private:
  ModelAtSpeed make_;
  ShootingSettings s_;
  std::vector<std::string> channels_;
  int n_ = 0;
  Vector scales_;
  double T_ref_ = 1.0, p_ref_ = 1.0;
};

}  // namespace vdsim::detail
