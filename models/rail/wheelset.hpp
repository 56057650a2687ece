// Single-wheelset lateral models of Weinstock §2.2 and §2.6 (linear, conical wheels, linear
// creep, rigid track with a lateral alignment irregularity δ̄ of the track centreline).
//
// States, inputs and outputs are named with the prefix "ws.".
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/errors.hpp"
#include "core/field.hpp"
#include "core/model.hpp"
#include "models/rail/wheel_rail.hpp"

namespace vdsim::rail {

// Geometry shared by the wheelset models.
struct ConicalWheelsetGeometry {
  double rolling_radius = 0.0;         // r0, m
  double contact_half_distance = 0.0;  // l, m: half the distance between the contact points
  double conicity = 0.0;               // α, effective conicity (rad, dimensionless)
};

// Kinematic wheelset (§2.2): pure rolling, no mass.
//   ẏ = V ψ,   ψ̇ = −V α (y − δ̄) / (r0 l)          (Weinstock 2-16, 2-18)
// Kinematic wavelength λ_k = 2π √(r0 l / α) (2-12).
struct KinematicWheelsetParameters {
  ConicalWheelsetGeometry geometry;
  std::vector<ParameterIssue> validate() const;
};

// The schema of the parameters, for the config reader, `vdsim models` and validate().
const std::vector<Field<KinematicWheelsetParameters>>& kinematic_wheelset_fields();

class KinematicWheelset final : public Model {
 public:
  static constexpr SpeedNeed speed_need{SpeedRule::finite, ""};
  KinematicWheelset(const KinematicWheelsetParameters& p, double speed);
  const KinematicWheelsetParameters& parameters() const { return p_; }
  double kinematic_wavelength() const;  // m

 protected:
  void do_derivatives(double t, ConstVecRef x, ConstVecRef u, VecRef xdot,
                      Workspace& ws) const override;
  void do_jacobian(double t, ConstVecRef x, ConstVecRef u, MatRef J, Workspace& ws) const override;
  void do_outputs(double t, ConstVecRef x, ConstVecRef u, VecRef y, Workspace& ws) const override;

 private:
  KinematicWheelsetParameters p_;
};

// Wheelset with mass and yaw inertia, optionally on lateral and yaw springs to a body moving at
// constant speed (spring-suspended wheelset, §2.6). With zero stiffnesses it is the isolated
// wheelset of 2-38/2-39:
//   m ÿ + 2fL(ẏ/V − ψ) + k_y y = 0                                          (2-92)
//   C ψ̈ + 2fT l(α y/r0 + l ψ̇/V) + k_ψ ψ = 2fT α l δ̄ / r0                   (2-93)
// An optional gravitational stiffness kg adds −kg (y − δ̄) to the lateral equation (3-8); the
// seed's 2-38/2-92 leave it out (kg = 0).
//
// Nonlinear version (WheelRailOptions): the creep law, contact geometry, flange and derailment
// criterion of WheelRail replace the creep and kg terms (the conical default uses kg, or 2αW/l
// when kg = 0, so it needs the axle load); flange kinks are events, leaving the rail is terminal.
// Linearised at the centred state it equals the linear wheelset with that kg.
struct WheelsetParameters {
  ConicalWheelsetGeometry geometry;
  double mass = 0.0;                            // m, kg
  double yaw_inertia = 0.0;                     // C, kg m²
  double lateral_creep_coefficient = 0.0;       // fL (f22) per wheel, N
  double longitudinal_creep_coefficient = 0.0;  // fT (f11) per wheel, N
  double lateral_stiffness = 0.0;               // k_y, N/m (0: isolated wheelset)
  double yaw_stiffness = 0.0;                   // k_ψ, N m/rad (0: isolated wheelset)
  double gravitational_stiffness = 0.0;         // kg, N/m (0: none in the linear model)
  std::vector<ParameterIssue> validate() const;
};

// The schema of the config keys: the geometry, mass, inertia and creep coefficients, and with
// `suspended` the two springs to the body (gravitational_stiffness is set by the nonlinear
// options, not read). validate() checks every member.
std::vector<Field<WheelsetParameters>> wheelset_fields(bool suspended);

class Wheelset final : public Model {
 public:
  static constexpr SpeedNeed speed_need{SpeedRule::positive, "creepages divide by it"};
  Wheelset(const WheelsetParameters& p, double speed, const WheelRailOptions& nonlinear = {});
  const WheelsetParameters& parameters() const { return p_; }

 protected:
  void do_derivatives(double t, ConstVecRef x, ConstVecRef u, VecRef xdot,
                      Workspace& ws) const override;
  void do_outputs(double t, ConstVecRef x, ConstVecRef u, VecRef y, Workspace& ws) const override;
  void do_event_functions(double t, ConstVecRef x, ConstVecRef u, VecRef g,
                          Workspace& ws) const override;

 private:
  struct Forces {
    double creepage_y, creep_force_y, creep_moment_z, y_ddot, psi_ddot;
  };
  Forces forces(ConstVecRef x, ConstVecRef u, WheelsetLoads* loads = nullptr) const;
  WheelsetParameters p_;
  std::optional<WheelRail> wheel_rail_;  // set for the nonlinear version
};

}  // namespace vdsim::rail
