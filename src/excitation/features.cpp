#include "excitation/features.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/errors.hpp"
#include "core/format.hpp"

namespace vdsim {

namespace {

constexpr double pi = std::numbers::pi;

// Quintic smoothstep and its derivatives, clamped outside [0, 1] (the form of SmoothStep).
ProfileSample smoothstep(double tau) {
  if (tau <= 0.0) return {0.0, 0.0, 0.0};
  if (tau >= 1.0) return {1.0, 0.0, 0.0};
  const double t2 = tau * tau, t3 = t2 * tau;
  return {t3 * (10.0 - 15.0 * tau + 6.0 * t2), 30.0 * t2 * (1.0 - tau) * (1.0 - tau),
          60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau)};
}

}  // namespace

CosineBump::CosineBump(double height, double at, double length)
    : height_(height), at_(at), length_(length) {
  if (!(length > 0.0))
    throw Error("cosine bump: length must be > 0, got " + format_number(length, 6));
  if (!std::isfinite(height) || !std::isfinite(at))
    throw Error("cosine bump: height and position must be finite");
}

ProfileSample CosineBump::at(double s) const {
  const double u = (s - at_) / length_ + 0.5;
  if (u <= 0.0 || u >= 1.0) return {};
  const double k = 2.0 * pi / length_, a = 2.0 * pi * u;
  return {0.5 * height_ * (1.0 - std::cos(a)), 0.5 * height_ * k * std::sin(a),
          0.5 * height_ * k * k * std::cos(a)};
}

std::string CosineBump::describe() const {
  return "cosine bump height " + format_number(height_, 6) + " m, length " +
         format_number(length_, 6) + " m, centred at " + format_number(at_, 6) + " m";
}

Pothole::Pothole(double depth, double at, double length, double edge)
    : depth_(depth), at_(at), length_(length), edge_(edge) {
  if (!(length > 0.0)) throw Error("pothole: length must be > 0, got " + format_number(length, 6));
  if (!(edge > 0.0) || edge > 0.5 * length)
    throw Error("pothole: edge must be in (0, length/2] = (0, " + format_number(0.5 * length, 6) +
                "] m, got " + format_number(edge, 6));
  if (!std::isfinite(depth) || !std::isfinite(at))
    throw Error("pothole: depth and position must be finite");
}

ProfileSample Pothole::at(double s) const {
  // z = −d [S((s − a)/e) − S((s − b)/e)]: down over [a, a + e], up over [b, b + e].
  const double a = at_ - 0.5 * length_, b = at_ + 0.5 * length_ - edge_;
  const ProfileSample p = smoothstep((s - a) / edge_), q = smoothstep((s - b) / edge_);
  const double e = edge_;
  return {-depth_ * (p.value - q.value), -depth_ * (p.slope - q.slope) / e,
          -depth_ * (p.curvature - q.curvature) / (e * e)};
}

std::string Pothole::describe() const {
  return "pothole depth " + format_number(depth_, 6) + " m, length " + format_number(length_, 6) +
         " m (edges " + format_number(edge_, 6) + " m), centred at " + format_number(at_, 6) + " m";
}

}  // namespace vdsim
