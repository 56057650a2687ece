// One wheel or rail profile as a smooth curve z(s): the lateral coordinate s and the vertical
// coordinate z of a cross-section, conditioned (checked, trimmed, rotated) and fitted with a cubic
// smoothing spline (Reinsch 1967) whose second derivative — the curvature the Hertz contact
// needs — is continuous.
//
// Frame (the SIMPACK convention of the Manchester benchmark files, shared/refdata/profiles/):
// s is positive towards the FIELD side (away from the track centre: a wheel's flange and a
// rail's gauge face are at negative s), z is positive DOWNWARDS (a wheel's flange tip has
// z ≈ +28 mm below its tread; a rail's head has its top at the smallest z). A reader maps a
// file into this frame (mirroring and inversion flags) before building a ProfileCurve.
//
// Smoothing: minimise Σ w_i (z_i − f(s_i))² + L⁴ ∫ f''(s)² ds over cubic splines f with
// knots at the points and natural ends (f'' = 0 there), w_i the point's share of the lateral
// span ((h_{i−1} + h_i)/2), so the data term approximates ∫ (z − f)² ds and the fit is a
// low-pass filter of the profile with its corner at wavelengths ≈ 2πL whatever the point
// density. L = 0 interpolates (the natural cubic spline through the points). The banded system
// (R + λ Qᵀ W⁻¹ Q) γ = Qᵀ z of Reinsch (λ = L⁴; γ the knot second derivatives) is solved with
// Eigen's sparse LDLᵀ.
//
// Conditioning, in this order, every failure a vdsim::InputError naming the file and the line:
//  - fewer than 4 points, a NaN or infinite coordinate;
//  - a lateral coordinate that does not increase (the profile turns back: a self-intersecting
//    or hooked profile cannot be written z(s)), or two points closer than 1 µm laterally
//    (a duplicate);
//  - then the part of the profile steeper than `max_slope` (|dz/ds|, default 10 ≈ 84°) at its
//    ends is cut away: the vertical flange back of a wheel and the lower gauge face of a rail
//    carry no running contact, and a function z(s) cannot follow them. Contact is found only
//    where the curve is defined (begin() … end());
//  - a gap: two neighbouring points more than `max_spacing` (5 mm) apart in the kept part.
#pragma once

#include <string>
#include <vector>

namespace vdsim::contact {

// Profile points as read, SI (m), in the frame above; `line` is each point's line in `origin`
// (0 when not from a file).
struct ProfilePoints {
  std::vector<double> s, z;
  std::vector<int> line;
  std::string origin;
};

// Rotates points about the origin by `angle` θ (rad): s' = s cos θ + z sin θ,
// z' = z cos θ − s sin θ; positive θ lowers the gauge side (−s), i.e. tilts a rail head towards
// the track centre (the rail inclination 1:40 is θ = atan(1/40)). Keeps the lines.
ProfilePoints rotated(const ProfilePoints& p, double angle);

struct CurvePoint {
  double z = 0.0, dz = 0.0, d2z = 0.0;  // m, 1, 1/m
};

class ProfileCurve {
 public:
  ProfileCurve(const ProfilePoints& points, double smoothing_length, double max_slope = 10.0,
               double max_spacing = 5e-3);
  // Value and derivatives at s; s must be inside [begin(), end()] (clamped otherwise).
  CurvePoint at(double s) const;
  double begin() const { return s_.front(); }
  double end() const { return s_.back(); }
  const std::string& origin() const { return origin_; }
  // The conditioned knots and the fitted values there (for plots and tests).
  const std::vector<double>& knots() const { return s_; }
  const std::vector<double>& fitted() const { return f_; }
  // Line in the file of the first and last kept point.
  int first_line() const { return first_line_; }
  int last_line() const { return last_line_; }

 private:
  std::size_t interval(double s) const;
  std::vector<double> s_, f_, g_;  // knots, fitted values, second derivatives
  // Uniform bucket index into the knots (bucket k covers [s0 + k db, s0 + (k+1) db)): the
  // first knot interval of the bucket, so at() needs no binary search.
  std::vector<std::size_t> bucket_;
  double db_ = 0.0;
  std::string origin_;
  int first_line_ = 0, last_line_ = 0;
};

}  // namespace vdsim::contact
