#include "io/stop_config.hpp"

#include "core/errors.hpp"
#include "core/format.hpp"

namespace vdsim::io {

namespace {

std::optional<StopConfig> from_table(ConfigNode& st, std::vector<double> d, std::vector<double> f) {
  try {
    StopConfig s;
    // Checked here so that a bad curve is reported at its key.
    s.table = std::make_shared<elements::TabulatedStop>(d, f, st.key_path("table"));
    s.displacement = std::move(d);
    s.force = std::move(f);
    return s;
  } catch (const Error& e) {
    st.error_at("table", e.what());
    return std::nullopt;
  }
}

}  // namespace

std::optional<StopConfig> read_stop(ConfigNode& st, const std::optional<NamedStopCurve>& named) {
  std::optional<StopConfig> out;
  const bool has_named = named && st.has(named->key);
  if (has_named) {
    for (const char* k : {"table", "gap", "stiffness"})
      if (st.has(k))
        st.error_at(k, "give one of: " + named->key + ": true; gap and stiffness; a table");
    const auto m = st.boolean(named->key, true);
    if (m && *m)
      out = from_table(st, named->displacement, named->force);
    else if (m)
      st.error_at(named->key, "must be true (leave the stop out for no stop)");
  } else if (st.has("table")) {
    for (const char* k : {"gap", "stiffness"})
      if (st.has(k)) st.error_at(k, "give either a table or gap and stiffness, not both");
    if (auto tb = st.child("table", true)) {
      const auto d = tb->quantity_list("displacement", "m", true);
      const auto f = tb->quantity_list("force", "N", true);
      tb->finish();
      if (d && f) out = from_table(st, *d, *f);
    }
  } else {
    const auto gap = st.quantity("gap", "m", true);
    const auto k = st.quantity("stiffness", "N/m", true);
    if (gap && !(*gap > 0))
      st.error_at("gap", "must be a positive travel beyond the static position (m), got " +
                             format_number(*gap, 6));
    if (k && !(*k > 0))
      st.error_at("stiffness", "must be a positive stiffness (N/m), got " + format_number(*k, 6));
    if (gap && k && *gap > 0 && *k > 0) {
      StopConfig s;
      s.gap = *gap;
      s.stiffness = *k;
      out = s;
    }
  }
  st.finish();
  return out;
}

}  // namespace vdsim::io
