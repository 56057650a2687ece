// Dead-band springs (flange contact), tabulated suspension stops and Nadal's flange-climb limit
// (shared/models/wheel_rail_elements.md §4 and §6; Weinstock §3.5).
//
// Both force laws have kinks (at ±gap, and at the table points of a stop). They are not
// smoothed: the kinks are exposed (gap()) so that a model can declare them as CVODE events and
// restart the integrator there (DESIGN.md §3). Between kinks the laws are linear, so the
// one-sided slope is exact.
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/errors.hpp"
#include "core/format.hpp"
#include "models/elements/contact.hpp"

namespace vdsim::elements {
namespace {}  // namespace

// ---- DeadBandSpring -------------------------------------------------------------------------

DeadBandSpring::DeadBandSpring(double stiffness, double gap) : k_(stiffness), gap_(gap) {
  if (!(k_ >= 0.0) || !std::isfinite(k_))
    throw Error("DeadBandSpring: stiffness must be zero or positive (N/m), got " +
                format_number(k_) + ".");
  if (!(gap_ >= 0.0) || !std::isfinite(gap_))
    throw Error("DeadBandSpring: gap must be zero or positive (m), got " + format_number(gap_) +
                ".");
}

// Cooperrider's flange spring: F = −k (d ∓ gap) outside ±gap, zero inside. Written with
// (|d| − gap)·sign(d) so it is odd to the last bit.
double DeadBandSpring::force(double d) const {
  const double a = std::abs(d);
  if (!(a > gap_)) return std::isnan(d) ? d : 0.0;
  return -std::copysign(k_ * (a - gap_), d);
}

double DeadBandSpring::slope(double d) const {
  if (std::isnan(d)) return d;
  return std::abs(d) > gap_ ? -k_ : 0.0;
}

// ---- TabulatedStop --------------------------------------------------------------------------

TabulatedStop::TabulatedStop(std::vector<double> displacement, std::vector<double> force,
                             std::string origin)
    : d_(std::move(displacement)), f_(std::move(force)), origin_(std::move(origin)) {
  const std::string who = "stop curve" + (origin_.empty() ? std::string() : " '" + origin_ + "'");
  if (d_.size() != f_.size())
    throw Error(who + ": " + std::to_string(d_.size()) + " displacements but " +
                std::to_string(f_.size()) + " forces.");
  if (d_.size() < 2)
    throw Error(who + ": needs at least 2 points, got " + std::to_string(d_.size()) + ".");
  for (std::size_t i = 0; i < d_.size(); ++i) {
    const std::string row = "point " + std::to_string(i + 1);
    if (!std::isfinite(d_[i]) || d_[i] < 0.0)
      throw Error(who + ": displacement at " + row +
                  " must be a finite |d| >= 0 (m; the curve is mirrored for d < 0), got " +
                  format_number(d_[i]) + ".");
    if (!std::isfinite(f_[i]) || f_[i] < 0.0)
      throw Error(who + ": force at " + row +
                  " must be a finite magnitude >= 0 (N; the sign is applied as restoring), got " +
                  format_number(f_[i]) + ".");
    if (i > 0 && !(d_[i] > d_[i - 1]))
      throw Error(who + ": displacements must increase, but " + row + " (" + format_number(d_[i]) +
                  " m) does not exceed point " + std::to_string(i) + " (" +
                  format_number(d_[i - 1]) + " m).");
  }
  if (d_[0] == 0.0 && f_[0] != 0.0)
    throw Error(who + ": the force at d = 0 must be 0 (an odd curve cannot jump at 0), got " +
                format_number(f_[0]) + " N.");
}

// Magnitude for |d| on segment k (0: from the origin to the first point), with its slope.
namespace {
struct Segment {
  double value, slope;
};
Segment stop_magnitude(const std::vector<double>& d, const std::vector<double>& f, double a) {
  if (a <= d[0]) {
    const double s = d[0] > 0.0 ? f[0] / d[0] : 0.0;
    return {s * a, s};
  }
  // Segment (d[k], d[k+1]] holding a; the last segment extended beyond the table.
  std::size_t k = 0;
  while (k + 2 < d.size() && a > d[k + 1]) ++k;
  const double s = (f[k + 1] - f[k]) / (d[k + 1] - d[k]);
  return {f[k] + s * (a - d[k]), s};
}
}  // namespace

double TabulatedStop::force(double d) const {
  if (std::isnan(d)) return d;
  return -std::copysign(stop_magnitude(d_, f_, std::abs(d)).value, d);
}

double TabulatedStop::slope(double d) const {
  if (std::isnan(d)) return d;
  // F(d) = −sign(d) m(|d|), so dF/dd = −m'(|d|) on both sides.
  return -stop_magnitude(d_, f_, std::abs(d)).slope;
}

double TabulatedStop::gap() const {
  // The last point of the leading run of zero forces (0 if the first force is already > 0).
  double g = 0.0;
  for (std::size_t i = 0; i < d_.size() && f_[i] == 0.0; ++i) g = d_[i];
  return g;
}

// ---- Nadal ----------------------------------------------------------------------------------

// Nadal (1908): a flange at angle β, sliding with friction μ, climbs when its lateral/vertical
// force ratio exceeds (tan β − μ)/(1 + μ tan β) = tan(β − arctan μ). Written in the second
// form, which stays finite as β → π/2 (limit 1/μ).
double nadal_limit(double flange_angle, double friction_coefficient) {
  constexpr double kHalfPi = std::numbers::pi / 2.0;
  if (!(flange_angle > 0.0 && flange_angle < kHalfPi))
    throw Error("nadal_limit: flange_angle must be in (0, pi/2) rad, got " +
                format_number(flange_angle) + ".");
  if (!(friction_coefficient >= 0.0) || !std::isfinite(friction_coefficient))
    throw Error("nadal_limit: friction_coefficient must be zero or positive, got " +
                format_number(friction_coefficient) + ".");
  return std::tan(flange_angle - std::atan(friction_coefficient));
}

}  // namespace vdsim::elements
