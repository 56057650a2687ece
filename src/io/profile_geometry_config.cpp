// Reading `geometry: {type: profiles}` and the `vdsim contact` spec (keys in the header).
#include "io/profile_geometry_config.hpp"

#include <cmath>
#include <filesystem>

#include "core/errors.hpp"
#include "core/units.hpp"
#include "io/wheel_rail_profile_files.hpp"

namespace vdsim::io {
namespace fs = std::filesystem;
namespace {

std::optional<contact::ProfilePoints> read_profile_key(ConfigNode& g, const std::string& key,
                                                       ProfileRole role) {
  const YAML::Node n = g.node()[key];
  std::optional<std::string> file;
  ProfileFileOptions o;
  if (n && n.IsMap()) {
    auto c = g.child(key, true);
    file = c->string("file", true);
    o.mirror_lateral = c->boolean("mirror_lateral", false).value_or(false);
    o.vertical_up = c->string("vertical", false, {"down", "up"}).value_or("down") == "up";
    c->finish();
  } else {
    file = g.string(key, true);
  }
  if (!file) return std::nullopt;
  fs::path f(*file);
  const fs::path cfg(g.context().file());
  if (f.is_relative()) f = (cfg.has_parent_path() ? cfg.parent_path() : fs::path(".")) / f;
  try {
    return read_wheel_rail_profile(f.string(), role, o);
  } catch (const InputError& e) {
    for (const auto& diag : e.diagnostics()) g.error_at(key, diag.str());
  }
  return std::nullopt;
}

// "1/40", "1:40", "none", a number (rad) or an angle quantity.
double read_inclination(ConfigNode& g) {
  const YAML::Node n = g.raw("inclination");
  if (!n) return 0.0;
  const std::string t = n.IsScalar() ? n.Scalar() : "";
  if (t == "none" || t == "0") return 0.0;
  const auto sep = t.find_first_of("/:");
  if (sep != std::string::npos) {
    try {
      const double a = std::stod(t.substr(0, sep)), b = std::stod(t.substr(sep + 1));
      if (a > 0 && b > 0) return std::atan(a / b);
    } catch (const std::exception&) {
    }
    g.error_at("inclination",
               "expected a ratio such as 1/40 or 1:20, 'none', or an angle, got '" + t + "'");
    return 0.0;
  }
  return g.quantity_or("inclination", "rad", 0.0);
}

}  // namespace

std::optional<ProfileGeometrySpec> read_profile_geometry_spec(ConfigNode& g,
                                                              const ProfileGeometryDefaults& d) {
  const std::size_t errors_before = g.context().diagnostics().size();
  ProfileGeometrySpec spec;
  auto wheel = read_profile_key(g, "wheel", ProfileRole::wheel);
  auto rail = read_profile_key(g, "rail", ProfileRole::rail);
  contact::PairSettings& s = spec.settings;
  s.inclination = read_inclination(g);
  s.gauge = g.quantity_or("gauge", "m", s.gauge);
  s.gauge_depth = g.quantity_or("gauge_depth", "m", s.gauge_depth);
  s.flange_back_distance = g.quantity_or("flange_back", "m", s.flange_back_distance);
  if (g.has("flange_back_at")) s.flange_back_at = g.quantity("flange_back_at", "m", true);
  s.rolling_radius = d.rolling_radius > 0 ? g.quantity_or("rolling_radius", "m", d.rolling_radius)
                                          : g.quantity("rolling_radius", "m", true).value_or(0.0);
  s.axle_load = d.axle_load > 0 ? g.quantity_or("axle_load", "N", d.axle_load)
                                : g.quantity("axle_load", "N", true).value_or(0.0);
  s.smoothing_length = g.quantity_or("smoothing", "m", 0.0);
  s.young_modulus = g.quantity_or("young_modulus", "Pa", s.young_modulus);
  s.poisson_ratio = g.quantity_or("poisson_ratio", "1", s.poisson_ratio);
  s.scan_step = g.quantity_or("scan_step", "m", s.scan_step);
  double max = 0.010, step = 1e-5;
  if (auto sh = g.child("shifts", false)) {
    max = sh->quantity_or("max", "m", max);
    step = sh->quantity_or("step", "m", step);
    if (!(max > 0)) sh->error_at("max", "must be > 0 m");
    if (!(step > 0) || !(max / step <= 1e5))
      sh->error_at("step", "must be > 0 m and give at most 2e5 shifts");
    sh->finish();
  }
  auto positive = [&](const char* key, double v) {
    if (!(v > 0) || !std::isfinite(v)) g.error_at(key, "must be > 0");
  };
  positive("gauge", s.gauge);
  positive("gauge_depth", s.gauge_depth);
  positive("flange_back", s.flange_back_distance);
  positive("young_modulus", s.young_modulus);
  if (!(s.poisson_ratio >= 0 && s.poisson_ratio < 0.5))
    g.error_at("poisson_ratio", "must be in [0, 0.5)");
  if (g.context().diagnostics().size() != errors_before || !wheel || !rail) return std::nullopt;
  if (!(s.rolling_radius > 0)) g.error_at("rolling_radius", "must be > 0 m");
  if (!(s.axle_load > 0)) g.error_at("axle_load", "must be > 0 N");
  if (!(s.scan_step > 0 && s.scan_step <= 1e-3)) g.error_at("scan_step", "must be in (0, 1 mm]");
  if (g.context().diagnostics().size() != errors_before) return std::nullopt;
  const long n = std::lround(max / step);
  for (long i = -n; i <= n; ++i) spec.shifts.push_back(static_cast<double>(i) * step);
  spec.wheel = std::move(*wheel);
  spec.rail = std::move(*rail);
  return spec;
}

std::shared_ptr<const elements::ContactGeometry> make_profile_geometry(
    ConfigNode& g, const ProfileGeometryDefaults& d) {
  auto spec = read_profile_geometry_spec(g, d);
  if (!spec) return nullptr;
  try {
    const contact::WheelRailPair pair(spec->wheel, spec->rail, spec->settings);
    const auto sweep = pair.sweep(spec->shifts);
    return std::make_shared<elements::TabulatedGeometry>(
        contact::to_contact_table(sweep, spec->wheel.origin + " on " + spec->rail.origin));
  } catch (const InputError& e) {
    for (const auto& diag : e.diagnostics())
      g.error_at(diag.file == spec->rail.origin ? "rail" : "wheel", diag.str());
  } catch (const Error& e) {
    g.error_at("type", e.what());
  }
  return nullptr;
}

}  // namespace vdsim::io
