// Full car (bounce and pitch) on two trucks: Weinstock (1973) Appendix C, eqs. C-1 … C-6, as a
// time-domain model (../shared/models/weinstock_vertical.md).
//
// A rigid car body (mass m2, pitch inertia I2) rests on two trucks a distance L = 2a apart
// through a secondary spring k2 and damper c2 per truck; each truck (mass m1, pitch inertia I1)
// rests on its two axles, a wheel base l apart, through primary springs k1/2 (and optional
// dampers c1/2) per axle, whose lower ends follow the vertical track profile under the axle (the
// wheels are rigid and stay on the rail; App. C takes the average of the two rails). In Weinstock's
// coordinates the truck motions are v1 … v4, the truck displacements over the four axles; here
// they are each truck's bounce and pitch (the same motion: v = z_t ± (l/2) φ_t). States are
// measured from static equilibrium, so gravity drops out and the model is linear:
//
//   M q̈ + C q̇ + K q = Kr r + Cr ṙ,   q = (body.z, body.pitch, truck1.z, truck1.pitch,
//                                          truck2.z, truck2.pitch)
//
// Conventions: z up; pitch positive nose up (the leading end rises), so a point x ahead of the
// body centre moves z + x·pitch. Truck 1 is the leading truck (centre a ahead of the body
// centre), truck 2 the trailing one. Axles are numbered from the front: axle 1 and 2 under truck
// 1, axle 3 and 4 under truck 2, at offsets 0, l, L, L + l behind axle 1 (the reference point of
// the excitation layer), so a profile reaches them offset/V later.
//
// Weinstock numbers his wheel inputs the other way round: v2 = v1(x + l), v3 = v1(x + L),
// v4 = v2(x + L), i.e. wheel 4 leads; his wheel i is axle 5 − i here. Then his
// v̄ = (v1 + v2 + v3 + v4)/4 is the mean of the four axles and v_Δ = (v1 + v2 − v3 − v4)/4 is
// (rear − front)/4, his "front" truck (the one at y2 − aθ2) is truck 2 here, his θ2 is body.pitch
// and his z2 + aφ (Z+ADD/V) is the body over truck 1. Every amplitude of his program is unchanged
// (the whole wheel-base filter differs by the common phase e^{−jk(L+l)}). The decoupled
// equivalent systems C-7/C-8 (bounce) and C-9/C-10 (pitch) hold because each truck's secondary
// spring acts at its centre, so truck pitch does not couple to the body.
//
// Inputs: `axle<j>.vertical` (m, excitation channel `vertical`, the rail vertical profile), then
// `axle<j>.vertical_rate` (m/s, only the primary dampers use it).
#pragma once

#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/field.hpp"
#include "core/model.hpp"

namespace vdsim::road {

// A named point on the body floor whose vertical acceleration is an output `<name>.accel_z`.
struct FloorPoint {
  std::string name;
  double ahead_of_centre = 0.0;  // m, distance ahead of the body centre (negative: behind)
};

// Every field SI. The springs and dampers are per truck as in Weinstock's C-1 … C-10: the two
// primary springs of a truck together are k1 (k1/2 at each axle), and k2, c2 are one truck's
// secondary spring and damper (the body sits on 2 k2).
struct FullCarParameters {
  double body_mass = 0.0;                // m2, kg
  double body_pitch_inertia = 0.0;       // I2, kg m², about the body centre
  double truck_mass = 0.0;               // m1, kg, each truck
  double truck_pitch_inertia = 0.0;      // I1, kg m², each truck (decoupled from the body)
  double primary_stiffness = 0.0;        // k1, N/m, per truck (k1/2 per axle)
  double primary_damping = 0.0;          // c1, N s/m, per truck (c1/2 per axle); App. C: none
  double secondary_stiffness = 0.0;      // k2, N/m, per truck
  double secondary_damping = 0.0;        // c2, N s/m, per truck
  double truck_centre_distance = 0.0;    // L = 2a, m
  double wheel_base = 0.0;               // l, m, axle spacing within a truck (< L)
  std::vector<FloorPoint> floor_points;  // extra outputs besides the body over each truck

  std::vector<ParameterIssue> validate() const;
};

// Weinstock's dimensionless groups (App. C, after H2): ω1² = k1/m1, ω2² = k2/m2, μ = m2/m1,
// G = m2 a²/I2, β = c2/(2 m2 ω2).
struct FullCarGroups {
  double mass_ratio = 0.0;               // μ
  double truck_natural_frequency = 0.0;  // ω1, rad/s
  double body_natural_frequency = 0.0;   // ω2, rad/s
  double pitch_inertia_ratio = 0.0;      // G
  double damping_ratio = 0.0;            // β
  std::vector<ParameterIssue> validate() const;
};

// `base` with truck_mass, body_pitch_inertia, primary_stiffness, secondary_stiffness and
// secondary_damping replaced by the values the groups give for base.body_mass and
// base.truck_centre_distance (the groups fix the transfer functions; the body mass only scales
// forces). Throws InputError for invalid groups or a non-positive body mass or L.
FullCarParameters full_car_from_groups(const FullCarGroups& groups, FullCarParameters base);

// Numeric parameters by config key, SI unit and meaning (Weinstock's symbol first).
const std::vector<Field<FullCarParameters>>& full_car_fields();

class FullCar final : public Model {
 public:
  static constexpr SpeedNeed speed_need{
      SpeedRule::positive, "the track profile reaches the axles offset/V after the first"};
  enum Coordinate { body_z = 0, body_pitch, truck1_z, truck1_pitch, truck2_z, truck2_pitch, n_q };
  static constexpr int num_axles = 4;

  // Throws InputError for invalid parameters.
  FullCar(const FullCarParameters& p, double speed);
  const FullCarParameters& parameters() const { return p_; }

  // The matrices of the equations above (6 x 6; Kr, Cr 6 x 4 with columns in axle order).
  const Matrix& mass_matrix() const { return M_; }
  const Matrix& damping_matrix() const { return C_; }
  const Matrix& stiffness_matrix() const { return K_; }
  const Matrix& input_stiffness_matrix() const { return Kr_; }
  const Matrix& input_damping_matrix() const { return Cr_; }
  // Distance of axle j (0-based) behind axle 1, m: 0, l, L, L + l.
  double axle_offset(int j) const;

 protected:
  void do_derivatives(double t, ConstVecRef x, ConstVecRef u, VecRef xdot,
                      Workspace& ws) const override;
  void do_jacobian(double t, ConstVecRef x, ConstVecRef u, MatRef J, Workspace& ws) const override;
  void do_outputs(double t, ConstVecRef x, ConstVecRef u, VecRef y, Workspace& ws) const override;

 private:
  FullCarParameters p_;
  Matrix M_, C_, K_, Kr_, Cr_;
  Matrix A_, B_;          // x' = A x + B u (12 x 12, 12 x 8)
  Matrix out_x_, out_u_;  // y = out_x x + out_u u
};

}  // namespace vdsim::road
