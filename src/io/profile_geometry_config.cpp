// Reading `geometry: {type: profiles}` and the `vdsim contact` spec (keys in the header).
#include "io/profile_geometry_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "core/units.hpp"
#include "io/wheel_rail_profile_files.hpp"
#include "models/contact/conicity.hpp"
#include "models/contact/sweep_summary.hpp"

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

ProfileGeometrySpec parse_contact_spec(const std::string& text, const std::string& name,
                                       const std::vector<std::string>& overrides) {
  ConfigContext ctx(name);
  YAML::Node root = load_yaml(text, name);
  apply_overrides(root, overrides, ctx);
  ConfigNode top(root, "", ctx);
  top.string("description", false);
  auto spec = read_profile_geometry_spec(top, {});
  top.finish();
  ctx.throw_if_any();
  return std::move(*spec);
}

ProfileGeometrySpec load_contact_spec(const std::string& path,
                                      const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({{path, 0, 0, "", "cannot open the contact spec"}});
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_contact_spec(ss.str(), path, overrides);
}

ContactStudy contact_study(const contact::WheelRailPair& pair, const std::vector<double>& shifts) {
  ContactStudy r;
  r.sweep = pair.sweep(shifts);
  const auto& sw = r.sweep;
  const std::size_t i0 = r.centre = contact::nearest_row(sw, 0.0);
  const auto& c = sw[i0];
  const auto& L = c.left.equivalent;
  const double l = r.contact_half_distance =
      0.5 * (c.left.equivalent.contact_position + c.right.equivalent.contact_position);
  r.kg = contact::gravitational_stiffness(sw, i0);
  r.kg_potential =
      i0 > 0 && i0 + 1 < sw.size()
          ? -(contact::potential_force(sw, i0 + 1) - contact::potential_force(sw, i0 - 1)) /
                (sw[i0 + 1].y - sw[i0 - 1].y)
          : NAN;
  r.k_psi = c.yaw_stiffness;
  const auto y = contact::shifts(sw);
  const auto dr = contact::rolling_radius_difference(sw);
  r.tan_gamma_e_3mm =
      3e-3 <= y.back() ? contact::equivalent_conicity_harmonic(y, dr, 3e-3) : double(NAN);

  ResultTable& t = r.shifts;
  t.title = "contact geometry against the lateral shift of the wheelset";
  t.columns = {"y",         "delta_r",     "gamma_left",    "gamma_right",
               "roll",      "rise",        "lateral_force", "potential_force",
               "potential", "points_left", "points_right"};
  t.units = {"m", "m", "rad", "rad", "rad", "m", "N", "N", "J", "1", "1"};
  for (const char* w : {"left", "right"})
    for (int k = 1; k <= 2; ++k) {
      const std::string p = std::string(w) + std::to_string(k) + "_";
      for (const auto& [name, unit] :
           std::vector<std::pair<const char*, const char*>>{{"s_wheel", "m"},
                                                            {"s_rail", "m"},
                                                            {"lateral", "m"},
                                                            {"height", "m"},
                                                            {"angle", "rad"},
                                                            {"radius", "m"},
                                                            {"position", "m"},
                                                            {"normal_force", "N"},
                                                            {"a", "m"},
                                                            {"b", "m"},
                                                            {"c11", "1"},
                                                            {"c22", "1"},
                                                            {"c23", "1"}}) {
        t.columns.push_back(p + name);
        t.units.push_back(unit);
      }
    }
  for (std::size_t i = 0; i < sw.size(); ++i) {
    const auto& s = sw[i];
    std::vector<double> row = {s.y,
                               s.left.equivalent.rolling_radius - s.right.equivalent.rolling_radius,
                               s.left.equivalent.angle,
                               s.right.equivalent.angle,
                               s.roll,
                               s.centre_height - sw[i0].centre_height,
                               s.lateral_force,
                               contact::potential_force(sw, i),
                               s.potential,
                               static_cast<double>(s.left.points.size()),
                               static_cast<double>(s.right.points.size())};
    for (const auto* w : {&s.left, &s.right})
      for (std::size_t k = 0; k < 2; ++k) {
        if (k < w->points.size()) {
          const auto& p = w->points[k];
          row.insert(row.end(),
                     {p.s_wheel, p.s_rail, p.lateral, p.height, p.angle, p.rolling_radius,
                      p.contact_position, p.normal_force, p.a, p.b, p.c11, p.c22, p.c23});
        } else {
          row.insert(row.end(), 13, NAN);
        }
      }
    t.rows.push_back(std::move(row));
  }

  ResultTable& e = r.conicity;
  e.title = "equivalent conicity (EN 15302) against the amplitude";
  e.columns = {"amplitude", "harmonic", "kinematic"};
  e.units = {"m", "1", "1"};
  const double top = std::min(y.back(), -y.front());
  for (double a = 0.25e-3; a <= top + 1e-12; a += 0.25e-3)
    e.rows.push_back({a, contact::equivalent_conicity_harmonic(y, dr, a),
                      contact::equivalent_conicity_kinematic(y, dr, a, l, L.rolling_radius)});
  return r;
}

}  // namespace vdsim::io
