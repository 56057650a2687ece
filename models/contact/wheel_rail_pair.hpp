// Rigid-profile contact geometry of a wheelset on a track, from one wheel and one rail profile
// (mirrored for the right-hand side), with quasi-elastic (Hertzian) load sharing so that
// two-point contact — tread and flange, or two tread zones — is detected and carried through
// continuously instead of as a jump.
//
// Placement (PairSettings). Track frame: Y lateral, positive to the LEFT; Z up; Z = 0 at the top
// of the rails. The rail profile (frame of profile_curve.hpp: s to the field side, z down) is
// first rotated by the inclination (towards the track centre), then its top (smallest z) and its
// gauge point — the gauge-side point `gauge_depth` below the top, on the polyline of the
// points — are found; the left rail is placed with its gauge point at Y = gauge/2 and its top
// at Z = 0, the right rail is its mirror image. The wheel profile's s and z are the lateral
// position from its flange back face and the radius increment: a wheel point at s lies
// b(s) = flange_back_distance/2 + (s − s_back) from the wheelset centre, at radius
// r(s) = rolling_radius + z(s), where s_back is `flange_back_at` (the profile coordinate of the
// back face; default the profile's innermost point).
//
// Kinematics. The wheelset (centre at lateral y, height z0, roll φ positive when the left wheel
// rises) carries the left wheel point (b, −r) of its own frame to
//   Y = y + b cos φ + r sin φ,   Z = z0 + b sin φ − r cos φ,
// and the right wheel point (−b, −r) likewise; so the right wheel at (y, φ) is the left wheel
// of the mirror image at (−y, −φ), which is how it is computed. The vertical gap of a wheel
// point above the rail below it is g = Z − H(Y), H the rail height. For a given φ the gaps of
// all points shift together with z0, so per wheel the candidate contacts are the local minima
// of g(s) over the wheel (found on a scan of step `scan_step`, then refined by Newton on
// dg/ds = 0 with the spline's curvature); minima separated by a bump lower than 1 µm count as
// one.
//
// Elastic contact (quasi-elastic). Each candidate j is a Hertz spring,
// vertical load P_j = Kv_j δv_j^{3/2} for a vertical penetration δv_j = −g_j (Kv from the normal
// Hertz stiffness of hertz.hpp with the curvatures at the point, times cos^{5/2} γt: the normal
// approach is δv cos γt and the vertical share of the normal load N cos γt). A candidate's spring
// is faded in over its first 10 µm of topographic prominence, so a contact zone that is born
// or dies (fold of g(s)) inside a penetrated region takes or gives its load continuously.
// Two-point contact is two candidates of one wheel with δv > 0.
//
// Equilibrium. The wheelset, held at lateral shift y and free in height and roll, loaded by the
// axle load W at its centre (no roll moment from the axle boxes), takes the minimum over
// (z0, φ) of the total potential
//   Π(y, z0, φ) = W z0 + Σ_j (2/5) Kv_j δv_j^{5/2},   δv_j = −z0 − G_j(y, φ)   (G = g − z0),
// i.e. ∂Π/∂z0 = W − Σ P_j = 0 (vertical balance) and ∂Π/∂φ = −Σ P_j ∂G_j/∂φ = 0 (roll
// balance), solved as d = −z0 from Σ P = W at each φ, then a root in φ of the roll moment
// (continued from the previous shift). Each point carries its spring's load (no load split
// rule); the wheels' loads follow from the roll balance (P_L − P_R ≈ W y/l on a cone: the
// contact points stay while the centre moves — half of Weinstock's Kg = 2αW/l).
// Where a flange contact is steeper than about atan(b/r) ≈ 58° its normal passes below the
// centre and the free wheelset would lift the other wheel (climb): there (ShiftResult::free
// false) each wheel is pressed into its rail by W/2 (the usual assumption of contact tables:
// the axle boxes carry the roll moment M that is left), both at the same centre height,
// d_L(φ) = d_R(φ), a root in φ; a sweep keeps to it from there outwards (on S1002/UIC60 the
// free wheelset balances again from 7.9 mm with the other wheel all but lifted, at twice the
// force).
//
// The gravitational force, two derivations. The lateral force the rails exert on the wheelset,
//   F(y) = Σ P_j ∂G_j/∂y = −Σ_L P_j tan γt_j + (mirrored right),
// the lateral components of the contact normals; and the potential energy of the wheelset held
// at y along this constrained motion,
//   Π*(y) = W z0 + Σ_j (2/5) Kv_j δv_j^{5/2}   (axle load and Hertz springs, δv_j = −z0 − G_j),
// whose derivative is (chain rule; ∂Π/∂z0 = W − Σ P = 0, ∂G_j/∂s = 0 at each gap minimum)
//   dΠ*/dy = −F + M φ'(y) + Σ_j (2/5) δv_j^{5/2} dKv_j/dy,   M = ∂Π/∂φ
// — M the roll moment the axle boxes apply (zero for the free wheelset, and so in tread and
// shallow flange contact), whose work along the roll is the second term; the third is the
// springs' energy change at frozen approach when the curvature at the moving contact point
// (or a zone's fade-in weight) changes Kv. sweep_summary.hpp's potential_force adds both back.
// The identity holds in one- and two-point rows alike; the earlier version took the potential
// without the springs' energy and split each wheel's load by contact stiffness, and the two
// derivations differed by up to 60 % in kg where the pair is two-point (S1002/UIC60 centred).
// F is continuous through two-point contact.
//
// Gravitational yaw stiffness (the wheelset yawed by ψ about the vertical at fixed y, from the
// potential; ψ enters only here, not in the search). The yawed left wheel's profile point
// (b, r) sweeps the circle X = −b sin ψ + r sin θ cos ψ, Y = y + b cos ψ + r sin θ sin ψ,
// Z = z0 − r cos θ (roll neglected in this term: O(φ) ≲ 1e-3 relative in tread contact; exact
// at y = 0). The rail is a prism along X, so the gap g = Z − H(Y) is least at tan θ = H' sin ψ,
// θ ≈ H' ψ, where (H'' terms are O(ψ⁴))
//   g = g0 + r θ²/2 + H' b ψ²/2 − H' r θ ψ = g0 + (ψ²/2)(b tan γt − r tan² γt).
// g is even in ψ (the reflection X → −X), so at ψ = 0 the first derivatives of Π vanish and
// the ψ-row of its Hessian decouples from z0 and φ: the stiffness of the reduced potential is
//   k_ψ = d²Π*/dψ² = −Σ_j P_j ∂²G_j/∂ψ² = Σ_j P_j (r_j tan² γt_j − b_j tan γt_j)
// (both wheels: the mirror image maps ψ to −ψ). Second derivation, the yaw moment of the contact
// normals: they lie in the Y–Z plane (prismatic rail), act at X_j ≈ (r tan γt − b) ψ with the
// lateral components −P tan γt, so M_z = Σ X_j F_Y = −k_ψ ψ: the same. For coned wheels on
// knife edges (P = W/2, tan γt = α, b = l) k_ψ = −W α (l − α r): negative (destabilising), the
// known −W l α, as each wheel's contact moves inward (b cos ψ) onto the smaller radius and the
// wheelset sinks.
//
// Folds. Where the contact has to jump between zones with no continuous two-wheel solution (the
// S1002 flange root → flange face), the roll moment changes sign without a root; such rows are
// marked (ShiftResult::continuous) and left out of the models' table.
//
// Per contact point: principal curvatures (rolling direction: the wheel's cos γ / r, the rail
// straight; across: the two profile curvatures), Hertz a, b under the point's normal load, and
// Kalker's C11, C22, C23 (elements::kalker_coefficients; a/b clamped to the table's
// 0.05 … 20 — the conformal flange-root contacts fall outside, and Hertz is poor there anyway).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "models/contact/profile_curve.hpp"
#include "models/elements/contact.hpp"

namespace vdsim::contact {

struct PairSettings {
  double inclination = 0.0;              // rad, rail cant applied to the rail profile (0: none,
                                         // or built into the file)
  double gauge = 1.435;                  // m, between the gauge points
  double gauge_depth = 0.014;            // m below the rail top
  double flange_back_distance = 1.360;   // m, between the wheels' flange back faces
  std::optional<double> flange_back_at;  // m, wheel-profile s of the back face
  double rolling_radius = 0.460;         // m, wheel radius where the wheel profile has z = 0
  double smoothing_length = 0.0;         // m, profile_curve.hpp (0: interpolate)
  double axle_load = 0.0;                // N, static load carried by the wheelset (> 0)
  double young_modulus = 2.1e11;         // Pa (wheel and rail steel)
  double poisson_ratio = 0.28;
  double scan_step = 1e-4;  // m, wheel sampling of the contact search
  double max_slope = 10.0;  // profile_curve.hpp: steeper ends are cut away
};

struct ContactPoint {
  double s_wheel = 0.0, s_rail = 0.0;      // profile coordinates (m)
  double lateral = 0.0, height = 0.0;      // Y, Z in the track frame (m; mirrored frame: see
                                           // WheelContact)
  double rolling_radius = 0.0;             // m
  double contact_position = 0.0;           // b: distance from the wheelset centre, wheelset frame
  double angle = 0.0;                      // contact angle, wheelset frame (rad, + towards the
                                           // track centre)
  double angle_track = 0.0;                // the same in the track frame
  double penetration = 0.0;                // normal approach δn, m
  double normal_force = 0.0;               // N
  double share = 0.0;                      // of the wheel's load
  double spring_constant = 0.0;            // Kv, N/m^{3/2}: vertical P = Kv δv^{3/2}
  double vertical_force = 0.0;             // P, N
  double lateral_force = 0.0;              // on the wheelset, + to the left, N
  double curvature_wheel = 0.0;            // across the rolling direction, 1/m (+: convex)
  double curvature_rail = 0.0;             // 1/m (+: convex)
  double A = 0.0, B = 0.0;                 // Hertz curvature sums (1/m)
  double a = 0.0, b = 0.0;                 // Hertz semi-axes (m; a along the rolling direction)
  double c11 = 0.0, c22 = 0.0, c23 = 0.0;  // Kalker
};

// One wheel: its loaded contact points (largest share first) and the equivalent single contact
// the models' tables carry: rolling radius, position and angle direction weighted by the
// points' shares (the angle of the resultant normal where all loads are positive); a and b of the
// heaviest point with C11, C22 (C23) scaled so that G a b C (G (ab)^{3/2} C23) is the sum over the
// points (linear creep coefficients add for patches that see the same creepage).
// A contact zone of a wheel (a local minimum of its gap, loaded or not): wheel coordinate and
// vertical spring constant Kv (N/m^{3/2}, with its fade-in weight).
struct ContactZone {
  double s_wheel = 0.0, spring_constant = 0.0;
};

struct WheelContact {
  std::vector<ContactPoint> points;
  std::vector<ContactZone> zones;  // all candidates of the search (points: the loaded ones)
  ContactPoint equivalent;
  bool two_point() const { return points.size() >= 2; }
};

struct ShiftResult {
  double y = 0.0;              // m
  double roll = 0.0;           // rad
  double centre_height = 0;    // z0, m above the rail top
  double approach = 0.0;       // load-weighted mean vertical elastic approach, m
  double spring_energy = 0.0;  // Σ (2/5) Kv δv^{5/2} of the loaded springs, J
  double potential = 0.0;      // Π* = W z0 + spring_energy, J
  double roll_moment = 0.0;    // M = ∂Π/∂φ, applied by the axle boxes (+ as φ), N m
  bool free = true;            // the free wheelset's equilibrium (else W/2 per wheel)
  double yaw_stiffness = 0.0;  // gravitational yaw stiffness k_ψ = d²Π*/dψ² at ψ = 0, N m/rad
  double lateral_force = 0;    // Σ of the contact normals' lateral components, N (+ left)
  // False at a fold of the rigid kinematics: no continuous two-wheel contact exists here (the
  // contact jumps); the values are those at the jump, and the models' table leaves the row out.
  bool continuous = true;
  WheelContact left, right;  // right: values of the right wheel (Y, s as for a left wheel of
                             // the mirror image: lateral = −Y)
};

class WheelRailPair {
 public:
  WheelRailPair(const ProfilePoints& wheel, const ProfilePoints& rail, const PairSettings& s);

  // Equilibrium at lateral shift y (m). `roll_guess` starts the roll search (continuation).
  // Throws vdsim::Error (naming the wheel file) when the wheel does not reach the rail.
  // `free_allowed` false: W/2 per wheel without trying the free wheelset.
  ShiftResult solve(double y, double roll_guess = 0.0, bool free_allowed = true) const;
  // solve() over sorted shifts, continued outwards from the one nearest 0; from the first row
  // (outwards) that is not free on, W/2 per wheel.
  std::vector<ShiftResult> sweep(const std::vector<double>& y) const;

  const PairSettings& settings() const { return set_; }
  const ProfileCurve& wheel() const { return wheel_; }
  const ProfileCurve& rail() const { return rail_; }
  // Rail profile (rotated) coordinates of its top and gauge point; the wheel's back face.
  double rail_top_s() const { return top_s_; }
  double rail_top_z() const { return top_z_; }
  double gauge_point_s() const { return gauge_s_; }
  double flange_back_s() const { return back_s_; }
  // The wheel point s in the wheelset frame: distance from the centre, radius.
  double wheel_position(double s) const { return b0_ + s; }
  // Left rail: track lateral Y of rail-profile coordinate s_r, and height H at track Y.
  double rail_lateral(double s_rail) const { return s_rail - gauge_s_ + 0.5 * set_.gauge; }
  double shear_modulus() const;

 private:
  struct Candidate;
  void candidates(double y, double phi, std::vector<Candidate>& out) const;
  WheelContact finish(const std::vector<Candidate>& c, double d, double phi, bool mirrored) const;

  PairSettings set_;
  ProfileCurve wheel_, rail_;
  double top_s_ = 0, top_z_ = 0, gauge_s_ = 0, back_s_ = 0, b0_ = 0;
  std::vector<double> scan_R_;  // wheel radius at the scan points
  double scan_ds_ = 0;
};

// The models' table (elements::ContactTable, TabulatedGeometry) from a sweep: Δr about the
// rolling radius at y = 0, contact angles, roll, contact positions, the patches; rows at a fold
// (not continuous) are left out, so the table interpolates across the jump.
elements::ContactTable to_contact_table(const std::vector<ShiftResult>& sweep,
                                        const std::string& origin);

}  // namespace vdsim::contact
