// Point-contact vertical tyre with lift-off (tyre.hpp). The road can push but not pull: the
// total force W + k δ + c δ̇ is clipped at zero (shared/models/chapman_semitrailer.md §6: "a tyre
// cannot pull; its total vertical force (static load + dynamic force) is clipped at zero").
#include "models/elements/tyre.hpp"

#include <cmath>
#include <sstream>

#include "core/errors.hpp"
#include "core/format.hpp"

namespace vdsim::elements {
namespace {}  // namespace

PointContactTyre::PointContactTyre(double stiffness, double damping, double static_load,
                                   bool lift_off)
    : k_(stiffness), c_(damping), W_(static_load), lift_off_(lift_off) {
  if (!(k_ > 0.0) || !std::isfinite(k_))
    throw Error("PointContactTyre: stiffness must be a positive number (N/m), got " +
                format_number(k_) + ".");
  if (!(c_ >= 0.0) || !std::isfinite(c_))
    throw Error("PointContactTyre: damping must be zero or positive (N s/m), got " +
                format_number(c_) + ".");
  if (!(W_ >= 0.0) || !std::isfinite(W_))
    throw Error("PointContactTyre: static_load must be zero or positive (N, compression), got " +
                format_number(W_) + ".");
}

double PointContactTyre::contact_function(double compression, double compression_rate) const {
  return W_ + k_ * compression + c_ * compression_rate;
}

bool PointContactTyre::in_contact(double compression, double compression_rate) const {
  return !lift_off_ || contact_function(compression, compression_rate) > 0.0;
}

double PointContactTyre::force(double compression, double compression_rate) const {
  const double f = contact_function(compression, compression_rate);
  if (!lift_off_ || std::isnan(f)) return f;
  return f > 0.0 ? f : 0.0;  // exactly +0 airborne, never −0 or negative
}

double PointContactTyre::dynamic_force(double compression, double compression_rate) const {
  // Not force() − W: in contact this is k δ + c δ̇ to the last bit (the linear model's force).
  if (in_contact(compression, compression_rate) || std::isnan(compression + compression_rate))
    return k_ * compression + c_ * compression_rate;
  return -W_;
}

PointContactTyre::Slope PointContactTyre::slope(double compression, double compression_rate) const {
  if (in_contact(compression, compression_rate)) return {k_, c_};
  return {0.0, 0.0};
}

}  // namespace vdsim::elements
