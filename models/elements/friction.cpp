// Regularised Coulomb friction for rubbing surfaces and snubbers
// (shared/models/wheel_rail_elements.md §6; Weinstock §3.5).
//
// Coulomb's law F = −F0 sign(v) is replaced by F = −F0 tanh(v / v0): smooth (so CVODE needs no
// event at v = 0), odd, with slope −F0/v0 at rest and |F| > F0 tanh 3 = 0.99505 F0 for
// |v| > 3 v0. The price is a creep velocity under a sustained force below F0: v = −v0 atanh(F/F0),
// so v0 should be small against the velocities of interest (and large enough that the slope
// F0/v0 does not make the system stiffer than the integrator can afford).
#include <cmath>
#include <sstream>

#include "core/errors.hpp"
#include "core/format.hpp"
#include "models/elements/contact.hpp"

namespace vdsim::elements {
namespace {}  // namespace

RegularisedFriction::RegularisedFriction(double force, double velocity_width)
    : F0_(force), v0_(velocity_width) {
  if (!(F0_ >= 0.0) || !std::isfinite(F0_))
    throw Error(
        "RegularisedFriction: force (the Coulomb level F0) must be zero or positive (N), "
        "got " +
        format_number(F0_) + ".");
  if (!(v0_ > 0.0) || !std::isfinite(v0_))
    throw Error("RegularisedFriction: velocity_width (v0) must be a positive number (m/s), got " +
                format_number(v0_) + ".");
}

double RegularisedFriction::force(double v) const {
  return -F0_ * std::tanh(v / v0_);
}

// d/dv[−F0 tanh(v/v0)] = −(F0/v0) sech²(v/v0); sech² = 1/cosh² avoids the cancellation of
// 1 − tanh² for large |v| (cosh overflows to inf and the slope to −0, which is right).
double RegularisedFriction::slope(double v) const {
  const double c = std::cosh(v / v0_);
  return -(F0_ / v0_) / (c * c);
}

}  // namespace vdsim::elements
