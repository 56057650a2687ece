#include "io/bogie_config.hpp"

#include <memory>
#include <set>
#include <sstream>
#include <vector>

#include "io/model_fields.hpp"
#include "io/wheel_rail_config.hpp"
#include "models/elements/contact.hpp"
#include "models/rail/bogie_vehicle.hpp"

namespace vdsim::io {

namespace {

using rail::BogieVehicleParameters;

// model.suspension.lateral_stop: exactly one of {manchester: true}, {gap, stiffness}, {table}.
std::optional<rail::BodyBogieStop> read_lateral_stop(ConfigNode& st) {
  const bool has_manchester = st.has("manchester");
  const bool has_table = st.has("table");
  const bool has_gap = st.has("gap"), has_stiffness = st.has("stiffness");  // both declared
  const bool has_dead_band = has_gap || has_stiffness;
  if (int(has_manchester) + int(has_table) + int(has_dead_band) != 1) {
    st.error_at(has_table        ? "table"
                : has_manchester ? "manchester"
                                 : "gap",
                "give exactly one of: manchester: true; gap and stiffness; a table "
                "{displacement, force}");
    st.finish();
    return std::nullopt;
  }
  std::optional<rail::BodyBogieStop> out;
  if (has_manchester) {
    const auto m = st.boolean("manchester", true);
    if (m && *m)
      out = rail::BodyBogieStop::manchester();
    else if (m)
      st.error_at("manchester", "must be true (leave lateral_stop out for no stop)");
  } else if (has_table) {
    if (auto tb = st.child("table", true)) {
      const auto d = tb->quantity_list("displacement", "m", true);
      const auto f = tb->quantity_list("force", "N", true);
      tb->finish();
      if (d && f) {
        try {
          // Checked here so that a bad curve is reported at its key.
          elements::TabulatedStop check(*d, *f, "suspension.lateral_stop.table");
          rail::BodyBogieStop s;
          s.displacement = *d;
          s.force = *f;
          out = s;
        } catch (const Error& e) {
          st.error_at("table", e.what());
        }
      }
    }
  } else {
    rail::BodyBogieStop s;
    const auto gap = st.quantity("gap", "m", true);
    const auto k = st.quantity("stiffness", "N/m", true);
    if (gap && !(*gap > 0)) st.error_at("gap", "must be > 0 m");
    if (k && !(*k > 0)) st.error_at("stiffness", "must be > 0 N/m");
    if (gap && k && *gap > 0 && *k > 0) {
      s.gap = *gap;
      s.stiffness = *k;
      out = s;
    }
  }
  st.finish();
  return out;
}

}  // namespace

ModelSpec read_bogie_vehicle(ConfigNode& model_node, ConfigNode& params,
                             std::optional<double> speed) {
  BogieVehicleParameters p;
  const std::size_t before = params.context().diagnostics().size();
  const std::set<std::string> failed = read_fields(params, p, rail::bogie_vehicle_fields());
  if (const auto g = params.boolean("gravity_roll_terms", false)) p.gravity_roll_terms = *g;
  params.finish();
  report_issues(params, p.validate(), failed);

  rail::BogieNonlinearities nl;
  if (auto wr = model_node.child("wheel_rail", false))
    nl.wheel_rail = read_wheel_rail_options(
        *wr, {p.conicity, p.contact_half_distance, p.rolling_radius, p.gravitational_stiffness});
  if (auto su = model_node.child("suspension", false)) {
    if (auto st = su->child("lateral_stop", false))
      nl.body_bogie_lateral_stop = read_lateral_stop(*st);
    su->finish();
  }
  model_node.finish();
  if (params.context().diagnostics().size() != before) return {};
  return make_spec<rail::BogieVehicle>(speed, p, nl);
}

std::string describe_bogie_vehicle_parameters() {
  std::ostringstream os;
  os << describe_fields(rail::bogie_vehicle_fields());
  os << "  gravity_roll_terms (optional, default true): destabilising roll moments of the weight "
        "on the vertical springs\n"
        "  (sections) wheel_rail: see the wheel_rail options; suspension.lateral_stop: "
        "{manchester: true} | {gap, stiffness} | {table: {displacement, force}}\n";
  return os.str();
}

}  // namespace vdsim::io
