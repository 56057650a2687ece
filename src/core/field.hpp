// The parameter schema of a model: one Field per numeric member of its parameter struct, with
// the config key, the SI unit, whether the key is required, the check validate() applies and
// the meaning shown by `vdsim models`. Each model keeps its table beside its struct (models/);
// the config layer reads any table with one generic reader (io/model_fields.hpp), so a key and
// its unit are written once.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/errors.hpp"
#include "core/parameter_checks.hpp"

namespace vdsim {

enum class Check {
  none,
  finite,        // any finite value
  non_negative,  // >= 0
  positive,      // > 0
};

template <class P>
struct Field {
  const char* key;
  const char* unit;       // SI unit the config value is converted to; "1": dimensionless
  double& (*member)(P&);  // the member it sets (VDSIM_MEMBER below)
  Check check;            // applied by check_fields()
  bool required;          // false: optional, the struct's default (or 0) stands
  const char* meaning;    // symbol first, then what it is

  double get(const P& p) const { return member(const_cast<P&>(p)); }  // read only
};

// The accessor of member `m` of struct P, e.g. VDSIM_MEMBER(P, geometry.conicity).
#define VDSIM_MEMBER(P, m) (+[](P& p) -> double& { return p.m; })

// Appends an issue (keyed by the field's key) for every field of `p` that fails its check.
template <class P>
void check_fields(const std::vector<Field<P>>& fields, const P& p,
                  std::vector<ParameterIssue>& out) {
  for (const auto& f : fields) {
    const double v = f.get(p);
    const char* unit = std::string_view(f.unit) == "1" ? "dimensionless" : f.unit;
    switch (f.check) {
      case Check::none:
        break;
      case Check::finite:
        require_finite(out, f.key, v, unit);
        break;
      case Check::non_negative:
        require_non_negative(out, f.key, v, unit);
        break;
      case Check::positive:
        require_positive(out, f.key, v, unit);
        break;
    }
  }
}

}  // namespace vdsim
