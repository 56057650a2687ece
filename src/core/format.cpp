#include "core/format.hpp"

#include <sstream>

namespace vdsim {

std::string format_number(double v, int significant_digits) {
  std::ostringstream os;
  os.precision(significant_digits);
  os << v;
  return os.str();
}

}  // namespace vdsim
