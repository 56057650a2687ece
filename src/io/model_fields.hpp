// The one generic reader of a model's parameter schema (core/field.hpp): each model keeps its
// Field<P> table beside its parameter struct, this reads it from `model.parameters`, reports
// the struct's validate() issues at their keys and describes it for `vdsim models`.
#pragma once

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/field.hpp"
#include "core/format.hpp"
#include "io/config_node.hpp"
#include "io/model_spec.hpp"

namespace vdsim::io {

// Reads every field present (required ones must be) into `p`, except the keys in `skip`;
// returns the keys that could not be read (missing or invalid), whose members keep a
// placeholder.
template <class P>
std::set<std::string> read_fields(ConfigNode& params, P& p, const std::vector<Field<P>>& fields,
                                  const std::set<std::string>& skip = {}) {
  std::set<std::string> failed;
  for (const auto& f : fields) {
    if (skip.count(f.key)) continue;
    const bool present = params.has(f.key);
    if (const auto v = params.quantity(f.key, f.unit, f.required))
      f.member(p) = *v;
    else if (present || f.required)
      failed.insert(f.key);
  }
  return failed;
}

// Reports `issues` (from validate()) at their keys under `params`, except on keys already
// reported as unreadable.
inline void report_issues(ConfigNode& params, const std::vector<ParameterIssue>& issues,
                          const std::set<std::string>& failed) {
  for (const auto& issue : issues)
    if (!failed.count(issue.key)) params.error_at(issue.key, issue.message);
}

// "  key [unit] (optional, default D): meaning" per field, D the member of `defaults`.
template <class P>
std::string describe_fields(const std::vector<Field<P>>& fields, const P& defaults = {}) {
  std::string out;
  for (const auto& f : fields)
    out += std::string("  ") + f.key + " [" + f.unit + "]" +
           (f.required ? "" : " (optional, default " + format_number(f.get(defaults)) + ")") +
           ": " + f.meaning + "\n";
  return out;
}

// The spec of model M(p, speed, extra...) at `speed` and at any other speed; empty without a
// speed. M's constructor may throw (the caller reports it).
template <class M, class P, class... Extra>
ModelSpec make_spec(std::optional<double> speed, const P& p, const Extra&... extra) {
  if (!speed) return {};
  ModelSpec spec;
  spec.model = std::make_unique<M>(p, *speed, extra...);
  spec.at_speed = [p, extra...](double v) -> std::unique_ptr<Model> {
    return std::make_unique<M>(p, v, extra...);
  };
  return spec;
}

}  // namespace vdsim::io
