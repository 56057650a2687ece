// vdsim contact SPEC.yaml: the contact geometry of a wheel/rail profile pair
// (io/profile_geometry_config.hpp for the spec, models/contact/ for the computation): prints the
// centred values, the equivalent conicity by two methods, where the contact jumps and where
// flange (two-point) contact starts, and Δr / contact angles / roll at a few shifts; writes the
// full per-shift table (--csv), the conditioned profiles placed in the track (--profiles-csv,
// for tools/plot_contact.py) and the DYTSI-format table the models read (-o).
#include <fmt/core.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli/commands.hpp"
#include "core/errors.hpp"
#include "io/profile_geometry_config.hpp"
#include "io/wheel_rail_profile_files.hpp"
#include "models/contact/conicity.hpp"
#include "models/contact/sweep_summary.hpp"

namespace vdsim::cli {
namespace {

struct ContactOptions {
  std::string spec, csv, profiles_csv, conicity_csv, table;
  std::vector<std::string> overrides;
  bool force = false;
};

void refuse_existing(const std::string& path, bool force, const std::string& option) {
  if (!path.empty() && !force && std::filesystem::exists(path))
    throw InputError(
        {{"command line", 0, 0, option, "'" + path + "' exists; pass --force to overwrite it"}});
}

// The --csv file: the study's per-shift table, "name [unit]" headers, the digits each column
// carries (empty cells where a wheel has fewer than two points).
void write_csv(const std::string& path, const ResultTable& t) {
  std::ofstream f(path);
  if (!f) throw InputError({{path, 0, 0, "--csv", "cannot write the file"}});
  for (std::size_t j = 0; j < t.columns.size(); ++j)
    f << (j ? "," : "") << t.columns[j] << " [" << t.units[j] << "]";
  f << "\n";
  auto digits = [](std::size_t j) {
    if (j < 11) return j == 8 ? 12 : 9;   // the potential's differences are small
    const std::size_t k = (j - 11) % 13;  // a contact point's column: ellipse 6, Kalker 5
    return k < 8 ? 9 : k < 10 ? 6 : 5;
  };
  for (const auto& row : t.rows) {
    for (std::size_t j = 0; j < row.size(); ++j) {
      if (j) f << ",";
      if (!std::isnan(row[j])) f << fmt::format("{:.{}g}", row[j], digits(j));
    }
    f << "\n";
  }
}

// The conditioned curves as used: wheel in its wheelset frame (b, radius) and left rail in the
// track frame (Y, height).
void write_profiles(const std::string& path, const contact::WheelRailPair& pair) {
  std::ofstream f(path);
  if (!f) throw InputError({{path, 0, 0, "--profiles-csv", "cannot write the file"}});
  f << "curve,lateral [m],vertical [m]\n";
  const double r0 = pair.settings().rolling_radius;
  for (double s = pair.wheel().begin(); s <= pair.wheel().end(); s += 2e-4)
    f << fmt::format("wheel,{:.9g},{:.9g}\n", pair.wheel_position(s), -(r0 + pair.wheel().at(s).z));
  for (double s = pair.rail().begin(); s <= pair.rail().end(); s += 2e-4)
    f << fmt::format("rail,{:.9g},{:.9g}\n", pair.rail_lateral(s),
                     pair.rail_top_z() - pair.rail().at(s).z);
}

int run_contact(const ContactOptions& o) {
  refuse_existing(o.csv, o.force, "--csv");
  refuse_existing(o.profiles_csv, o.force, "--profiles-csv");
  refuse_existing(o.conicity_csv, o.force, "--conicity-csv");
  refuse_existing(o.table, o.force, "-o");
  const io::ProfileGeometrySpec spec = io::load_contact_spec(o.spec, o.overrides);
  const contact::WheelRailPair pair(spec.wheel, spec.rail, spec.settings);
  const io::ContactStudy study = io::contact_study(pair, spec.shifts);
  const auto& sw = study.sweep;
  const auto& c = sw[study.centre];
  const auto& L = c.left.equivalent;
  const double l = study.contact_half_distance;
  fmt::print("wheel {} on rail {}\n", spec.wheel.origin, spec.rail.origin);
  fmt::print(
      "rail inclination {:.5f} rad, gauge {:.1f} mm at {:.1f} mm below the top, "
      "flange-back {:.1f} mm, axle load {:.0f} N\n",
      spec.settings.inclination, spec.settings.gauge * 1e3, spec.settings.gauge_depth * 1e3,
      spec.settings.flange_back_distance * 1e3, spec.settings.axle_load);
  fmt::print("{} shifts from {:.2f} to {:.2f} mm\n\n", sw.size(), sw.front().y * 1e3,
             sw.back().y * 1e3);
  fmt::print("centred (y = 0):\n");
  fmt::print("  rolling radius        {:.3f} mm (contact at {:.2f} mm on the wheel profile)\n",
             L.rolling_radius * 1e3, L.s_wheel * 1e3);
  fmt::print("  contact angle         {:.5f} rad\n", L.angle);
  fmt::print("  contact half distance {:.2f} mm\n", l * 1e3);
  fmt::print("  normal load           {:.0f} N, semi-axes a = {:.3f} mm, b = {:.3f} mm\n",
             L.normal_force, L.a * 1e3, L.b * 1e3);
  fmt::print("  Kalker C11 C22 C23    {:.3f} {:.3f} {:.3f}\n", L.c11, L.c22, L.c23);
  fmt::print("  gravitational stiffness kg = {:.4g} N/m (normals), {:.4g} N/m (potential)\n",
             study.kg, study.kg_potential);
  fmt::print(
      "  gravitational yaw stiffness k_psi = {:.4g} N m/rad (from the potential, at fixed y)\n",
      study.k_psi);
  const auto y = contact::shifts(sw);
  const auto dr = contact::rolling_radius_difference(sw);
  fmt::print("\nequivalent conicity (EN 15302):\n  amplitude [mm]  harmonic  kinematic\n");
  for (int a = 1; a <= 10; ++a) {
    const double amp = a * 1e-3;
    if (amp > y.back() || -amp < y.front()) break;
    fmt::print("  {:14d}  {:8.4f}  {:9.4f}\n", a, contact::equivalent_conicity_harmonic(y, dr, amp),
               contact::equivalent_conicity_kinematic(y, dr, amp, l, L.rolling_radius));
  }
  if (3e-3 <= y.back()) fmt::print("  tan(gamma_e) at 3 mm = {:.4f}\n", study.tan_gamma_e_3mm);
  fmt::print("\ncontact of the left wheel for y >= 0:\n");
  const auto onset = contact::flange_contact_onset(sw);
  fmt::print("  flange contact (angle > 0.3 rad) starts at y = {}\n",
             onset ? fmt::format("{:.2f} mm", *onset * 1e3) : std::string("(not in the range)"));
  for (const auto& iv : contact::two_point_intervals(sw))
    if (iv.to >= 0.0)
      fmt::print("  two-point contact from {:.2f} to {:.2f} mm\n", iv.from * 1e3, iv.to * 1e3);
  for (const auto& j : contact::contact_jumps(sw))
    if (j.y >= 0.0)
      fmt::print(
          "  new contact zone at {:.2f} mm: at {:.2f} mm on the wheel (heaviest was at "
          "{:.2f} mm)\n",
          j.y * 1e3, j.to * 1e3, j.from * 1e3);
  for (std::size_t i = 1; i < sw.size(); ++i) {
    const auto &a = sw[i - 1], &b = sw[i];
    if (b.y < 0.0 || !a.continuous || !b.continuous || a.left.points.empty() ||
        b.left.points.empty())
      continue;
    if (std::abs(a.left.points.front().s_wheel - b.left.points.front().s_wheel) > 1e-3)
      fmt::print(
          "  the heaviest contact jumps at {:.2f} mm: from {:.2f} to {:.2f} mm on the wheel\n",
          b.y * 1e3, a.left.points.front().s_wheel * 1e3, b.left.points.front().s_wheel * 1e3);
  }
  for (const auto& f : contact::folds(sw))
    if (f.to >= 0.0)
      fmt::print(
          "  no continuous two-wheel contact from {:.2f} to {:.2f} mm (a fold of the rigid "
          "kinematics: the contact jumps; left out of the table)\n",
          f.from * 1e3, f.to * 1e3);
  fmt::print("\n  y [mm]  delta_r [mm]  gamma_L [rad]  gamma_R [rad]  roll [mrad]  points L/R\n");
  for (double at : {-6.0, -4.0, -2.0, 0.0, 2.0, 4.0, 6.0, 8.0}) {
    if (at * 1e-3 < y.front() - 1e-12 || at * 1e-3 > y.back() + 1e-12) continue;
    const auto& s = sw[contact::nearest_row(sw, at * 1e-3)];
    fmt::print("  {:6.2f}  {:12.4f}  {:13.5f}  {:13.5f}  {:11.4f}  {}/{}\n", s.y * 1e3,
               (s.left.equivalent.rolling_radius - s.right.equivalent.rolling_radius) * 1e3,
               s.left.equivalent.angle, s.right.equivalent.angle, s.roll * 1e3,
               s.left.points.size(), s.right.points.size());
  }
  if (!o.csv.empty()) write_csv(o.csv, study.shifts);
  if (!o.profiles_csv.empty()) write_profiles(o.profiles_csv, pair);
  if (!o.conicity_csv.empty()) {
    std::ofstream f(o.conicity_csv);
    if (!f) throw InputError({{o.conicity_csv, 0, 0, "--conicity-csv", "cannot write the file"}});
    f << "amplitude [m],harmonic [1],kinematic [1]\n";
    for (const auto& r : study.conicity.rows)
      f << fmt::format("{:.6g},{:.6g},{:.6g}\n", r[0], r[1], r[2]);
  }
  if (!o.table.empty())
    io::write_dytsi_contact_table(o.table, sw,
                                  "vdsim contact " + o.spec + ": " + spec.wheel.origin + " on " +
                                      spec.rail.origin + " (left wheel; SI units)");
  return 0;
}

}  // namespace

Command add_contact_command(CLI::App& app) {
  auto o = std::make_shared<ContactOptions>();
  auto* sub = app.add_subcommand(
      "contact",
      "Contact geometry of a wheel/rail profile pair: centred values, equivalent conicity,\n"
      "jumps and flange contact, and the contact table the rail models read.\n"
      "The spec holds the keys of `geometry: {type: profiles}` (README, 'Contact geometry from\n"
      "profiles'). Example:\n"
      "  vdsim contact configs/contact/manchester_s1002_uic60.yaml -o s1002_uic60.dat");
  sub->add_option("spec", o->spec, "contact spec (YAML)")->required()->check(CLI::ExistingFile);
  sub->add_option("--csv", o->csv,
                  "write the per-shift table (equivalent contact and up to two points per "
                  "wheel) as CSV");
  sub->add_option("--profiles-csv", o->profiles_csv,
                  "write the conditioned wheel and rail curves as placed (for plot_contact.py)");
  sub->add_option("--conicity-csv", o->conicity_csv,
                  "write tan(gamma_e) against the amplitude (0.25 mm steps), both methods");
  sub->add_option("-o,--output", o->table,
                  "write the DYTSI-format table that `geometry: {type: table}` reads");
  sub->add_option("--set", o->overrides, "override a spec value, key=value (repeatable)");
  sub->add_flag("-f,--force", o->force, "overwrite existing output files");
  return [o] { return run_contact(*o); };
}

}  // namespace vdsim::cli
