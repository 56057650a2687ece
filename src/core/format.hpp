// The one number formatter of messages and descriptions: a double in %g style with a given
// number of significant digits (default 10: values from configs read back exactly in most
// cases, without the noise digits of 17).
#pragma once

#include <string>

namespace vdsim {

std::string format_number(double v, int significant_digits = 10);

}  // namespace vdsim
