// Small helpers for parameter structs' validate(): each check appends a ParameterIssue naming
// the field and what was expected, so every problem is reported in one go.
#pragma once

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.hpp"

namespace vdsim {

inline void require_positive(std::vector<ParameterIssue>& out, const std::string& key, double v,
                             const char* unit) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    std::ostringstream os;
    os << "must be a positive number (" << unit << "), got " << v;
    out.push_back({key, os.str()});
  }
}

inline void require_non_negative(std::vector<ParameterIssue>& out, const std::string& key, double v,
                                 const char* unit) {
  if (!(v >= 0.0) || !std::isfinite(v)) {
    std::ostringstream os;
    os << "must be zero or positive (" << unit << "), got " << v;
    out.push_back({key, os.str()});
  }
}

inline void require_finite(std::vector<ParameterIssue>& out, const std::string& key, double v,
                           const char* unit) {
  if (!std::isfinite(v))
    out.push_back({key, std::string("must be a finite number (") + unit + ")"});
}

// Throws InputError listing the issues (keys relative to the struct) when there are any; for
// factories called without the config layer, which reports issues with file positions itself.
void throw_if_invalid(const std::string& what, const std::vector<ParameterIssue>& issues);

}  // namespace vdsim
