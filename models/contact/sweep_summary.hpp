// What a rail engineer reads off a contact sweep (WheelRailPair::sweep): the rolling-radius
// difference as a function, the gravitational stiffness, where the contact jumps and where
// flange (two-point) contact starts.
#pragma once

#include <optional>
#include <vector>

#include "models/contact/wheel_rail_pair.hpp"

namespace vdsim::contact {

// Δr(y) = r_L − r_R of the equivalent contacts (m), one per shift.
std::vector<double> rolling_radius_difference(const std::vector<ShiftResult>& sweep);
std::vector<double> shifts(const std::vector<ShiftResult>& sweep);

// Gravitational stiffness kg = −dF/dy at row i (N/m), F the lateral force of the contact
// normals, by the central difference of the neighbouring rows (one-sided at the ends).
double gravitational_stiffness(const std::vector<ShiftResult>& sweep, std::size_t i);

// The same force from the potential energy (wheel_rail_pair.hpp): F = −dΠ*/dy + M dφ/dy +
// Σ_j (2/5) δv_j^{5/2} dKv_j/dy at row i (N), the derivatives by central differences of the
// neighbouring rows (one-sided at the ends); Kv_j of a loaded point of row i in a neighbour row
// is that of the neighbour's zone nearest along the wheel (within 3 mm, else 0: not yet born).
double potential_force(const std::vector<ShiftResult>& sweep, std::size_t i);

// Where a new contact zone appears on the LEFT wheel: a loaded point farther than `jump` (m)
// along the wheel profile from every point of the previous row. `y` is the first row with
// it; `from` the heaviest point's wheel coordinate before, `to` the new point's (m).
struct Jump {
  double y = 0.0, from = 0.0, to = 0.0;
};
std::vector<Jump> contact_jumps(const std::vector<ShiftResult>& sweep, double jump = 1e-3);

// Intervals of shift [from, to] (m) in which the LEFT wheel has two or more loaded contact
// points; and the first shift y >= 0 at which the left wheel carries load on its flange, a
// contact with angle above `flange_angle` (rad; 0.3 as in the DYTSI README).
struct Interval {
  double from = 0.0, to = 0.0;
};
std::vector<Interval> two_point_intervals(const std::vector<ShiftResult>& sweep);
// Intervals of rows at a fold of the rigid kinematics (ShiftResult::continuous false).
std::vector<Interval> folds(const std::vector<ShiftResult>& sweep);
std::optional<double> flange_contact_onset(const std::vector<ShiftResult>& sweep,
                                           double flange_angle = 0.3);

// Row nearest to y.
std::size_t nearest_row(const std::vector<ShiftResult>& sweep, double y);

}  // namespace vdsim::contact
