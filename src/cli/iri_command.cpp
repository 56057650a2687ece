// vdsim iri PROFILE: the International Roughness Index (ASTM E1926, analysis/iri.hpp) of a
// longitudinal road profile, per segment (20 m by default, as EN 13036-5 reports it) and
// overall.
//
// Profile files:
// - headerless whitespace columns "x z" (the EN 13036-5 / ERPUG reference format: x in m, z in
//   mm unless --elevation-unit says otherwise), detected by a first data line of numbers only;
// - the project's CSV profiles (header "distance [m], left [mm], …"; a column without a unit
//   is in m, or in --elevation-unit when given);
// - HDF5 profiles (.h5, the layout of `vdsim profile generate`).
// Every channel is evaluated unless --column picks some.
//
// --dx D resamples each channel by the natural cubic spline through its samples (the
// SampledProfile of `type: file`) onto x_0 + j D, where x_0 = x_1 − (the file's median
// spacing) is the profile's origin (or --origin): a multiple of the file's spacing then picks
// original samples (D = 0.1 m on an EN 0.05 m file gives its 0.1 m subsample exactly), and the
// segments stay where the file's own would be. Interpolation, not averaging: the IRI's own
// 250 mm moving average is the only smoothing.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "analysis/iri.hpp"
#include "cli/commands.hpp"
#include "cli/table_output.hpp"
#include "core/errors.hpp"
#include "core/units.hpp"
#include "excitation/profile.hpp"
#include "io/profile_files.hpp"
#include "io/profile_reader.hpp"

namespace vdsim::cli {

namespace {

struct IriCommandOptions {
  std::string file, dx, segment = "20 m", elevation_unit, csv, dataset = "profile", origin;
  std::vector<std::string> columns;
  bool astm_init = false, force = false;
};

double length_option(const std::string& text, const std::string& option) {
  try {
    const double v = convert(text, "m");
    if (!(v > 0))
      throw InputError({{"command line", 0, 0, option,
                         "'" + text + "' must be a positive length (e.g. \"20 m\")"}});
    return v;
  } catch (const UnitError& e) {
    throw InputError({{"command line", 0, 0, option, e.what()}});
  }
}

// The profile table with every channel in metres.
io::ProfileTable read_table(const IriCommandOptions& o) {
  if (!o.elevation_unit.empty()) {
    try {
      convert("1 " + o.elevation_unit, "m");
    } catch (const UnitError& e) {
      throw InputError({{"command line", 0, 0, "--elevation-unit",
                         std::string(e.what()) + " (expected a length unit such as mm)"}});
    }
  }
  if (io::is_hdf5_path(o.file)) {
    if (!o.elevation_unit.empty())
      throw InputError({{o.file, 0, 0, "--elevation-unit",
                         "an HDF5 profile carries its units in its 'units' attribute; drop "
                         "--elevation-unit"}});
    return io::read_profile_hdf5(o.file, o.dataset);
  }
  if (io::is_headerless_columns(o.file))
    return io::read_profile_columns(o.file, {"distance", "elevation"},
                                    {"m", o.elevation_unit.empty() ? "mm" : o.elevation_unit});
  // --elevation-unit is the unit of the channel columns without one in the header (a CSV
  // column's unit is never assumed).
  std::map<std::string, std::string> units;
  if (!o.elevation_unit.empty()) units["*"] = o.elevation_unit;
  return io::read_profile_csv(o.file, "m", "m", units);
}

std::string num(double v) {
  return fmt::format("{:.6g}", v);
}

int run_iri(const IriCommandOptions& o) {
  check_outputs(o.csv, "", o.force);
  const double segment = length_option(o.segment, "--segment");
  const double new_dx = o.dx.empty() ? 0.0 : length_option(o.dx, "--dx");
  const io::ProfileTable t = read_table(o);

  std::vector<std::size_t> cols;
  for (const auto& c : o.columns) {
    const auto it = std::find(t.names.begin() + 1, t.names.end(), c);
    if (it == t.names.end()) {
      std::string msg = "no column '" + c + "'; the file's channels are:";
      for (std::size_t j = 1; j < t.names.size(); ++j) msg += " " + t.names[j];
      throw InputError({{o.file, 0, 0, "--column", msg}});
    }
    cols.push_back(static_cast<std::size_t>(it - t.names.begin()));
  }
  if (cols.empty())
    for (std::size_t j = 1; j < t.names.size(); ++j) cols.push_back(j);

  const std::vector<double>& x = t.columns[0];
  const std::size_t n_file = x.size();
  IriOptions opt;
  opt.segment_length = segment;
  opt.initialisation = o.astm_init ? IriInitialisation::astm_11m : IriInitialisation::official;
  opt.source = o.file;
  if (!o.origin.empty()) {
    try {
      opt.origin = convert(o.origin, "m");
    } catch (const UnitError& e) {
      throw InputError({{"command line", 0, 0, "--origin", e.what()}});
    }
  }

  // Resampling grid x_0 + j D over the file's extent (see the header comment).
  std::vector<double> grid;
  if (new_dx > 0) {
    std::vector<double> steps(n_file - 1);
    for (std::size_t i = 1; i < n_file; ++i) steps[i - 1] = x[i] - x[i - 1];
    std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
    const double file_dx = steps[steps.size() / 2];
    if (o.origin.empty())
      opt.origin = std::round((x.front() - file_dx) * 1e9) / 1e9 + 0.0;  // + 0.0: no "-0"
    if (opt.origin > x.front() + 1e-9 * file_dx)
      throw InputError(
          {{"command line", 0, 0, "--origin",
            "the origin " + num(opt.origin) + " m must not lie after the first sample at " +
                num(x.front()) + " m"}});
    const double eps = 1e-9 * new_dx;
    for (double j = std::ceil((x.front() - opt.origin) / new_dx - 1e-9);; j += 1.0) {
      const double s = opt.origin + j * new_dx;
      if (s > x.back() + eps) break;
      grid.push_back(std::clamp(s, x.front(), x.back()));
    }
  } else {
    opt.lines = t.lines;
  }

  std::vector<IriResult> results;
  for (std::size_t j : cols) {
    if (grid.empty()) {
      results.push_back(compute_iri(x, t.columns[j], opt));
      continue;
    }
    const SampledProfile sp(x, t.columns[j], o.file);
    std::vector<double> z(grid.size());
    for (std::size_t m = 0; m < grid.size(); ++m) z[m] = sp.at(grid[m]).value;
    results.push_back(compute_iri(grid, z, opt));
  }

  const IriResult& r0 = results.front();
  const std::vector<double>& xs = grid.empty() ? x : grid;
  fmt::print("{}: {} samples, {} … {} m, spacing {} m{}\n", o.file, n_file, num(x.front()),
             num(x.back()), num((x.back() - x.front()) / static_cast<double>(n_file - 1)),
             grid.empty() ? ""
                          : fmt::format("; resampled (natural cubic spline) to {} samples at "
                                        "{} m from the origin {} m",
                                        grid.size(), num(new_dx), num(r0.origin)));
  const double init_base =
      o.astm_init ? 11.0 : xs[static_cast<std::size_t>(r0.init_intervals)] - r0.origin;
  fmt::print(
      "IRI (ASTM E1926 Golden Car at 80 km/h): dx = {} m, slope base k = {} ({} m), "
      "11 m initialisation to sample {} divided by {} m ({}), segments of {} m from {} m\n\n",
      num(r0.dx), r0.slope_base, num(r0.slope_base * r0.dx), r0.init_intervals + 1, num(init_base),
      o.astm_init ? "ASTM E1926 literally" : "the position of the 11 m point, EN 13036-5 values",
      num(segment), num(r0.origin));

  ResultTable table;
  table.title = "IRI per segment (ASTM E1926): " + o.file;
  table.columns = {"start", "end"};
  table.units = {"m", "m"};
  fmt::print("{:>10} {:>10}", "start [m]", "end [m]");
  for (std::size_t c = 0; c < cols.size(); ++c) {
    table.columns.push_back(cols.size() == 1 ? "iri" : "iri_" + t.names[cols[c]]);
    table.units.push_back("m/km");
    fmt::print(" {:>14}", t.names[cols[c]] + " IRI");
  }
  table.columns.push_back("samples");
  table.units.push_back("");
  fmt::print(" {:>8}   (IRI in m/km)\n", "samples");
  std::size_t partial_segments = 0;
  for (std::size_t s = 0; s < r0.segments.size(); ++s) {
    const IriSegment& g = r0.segments[s];
    std::vector<double> row = {g.start, g.end};
    fmt::print("{:>10.6g} {:>10.6g}", g.start, g.end);
    for (const auto& r : results) {
      row.push_back(r.segments[s].iri);
      fmt::print(" {:>14.6f}", r.segments[s].iri);
    }
    row.push_back(static_cast<double>(g.samples));
    // A segment shorter than --segment (the profile's last, or the only one of a short
    // profile) is an IRI over less road than asked for: said on its line and in the notes.
    const bool partial = g.end - g.start < segment * (1.0 - 1e-9);
    if (partial) ++partial_segments;
    fmt::print(
        " {:>8}{}\n", g.samples,
        partial ? fmt::format("   partial: {:.6g} m of {:.6g} m", g.end - g.start, segment) : "");
    table.rows.push_back(std::move(row));
  }
  if (partial_segments > 0) {
    const std::string what =
        r0.segments.size() == 1
            ? fmt::format(
                  "the profile is shorter than one {:.6g} m segment: its IRI is for a "
                  "partial segment of {:.6g} m",
                  segment, r0.segments[0].end - r0.segments[0].start)
            : fmt::format("{} of {} segments are partial (shorter than {:.6g} m)", partial_segments,
                          r0.segments.size(), segment);
    fmt::print(stderr, "vdsim iri: warning: {}\n", what);
    table.notes.push_back("warning: " + what);
  }
  fmt::print("\n");
  for (std::size_t c = 0; c < cols.size(); ++c) {
    const IriResult& r = results[c];
    const std::string name = t.names[cols[c]];
    fmt::print(
        "overall IRI {}: {:.6f} m/km (mean of {} segment values); mean of all {} RS: "
        "{:.6f} m/km\n",
        name, r.iri, r.segments.size(), r.rs.size(), r.mean_rs);
    table.notes.push_back(fmt::format("overall IRI {} (mean of {} segments): {:.6f} m/km", name,
                                      r.segments.size(), r.iri));
    table.notes.push_back(
        fmt::format("mean of all {} RS values of {}: {:.6f} m/km", r.rs.size(), name, r.mean_rs));
  }
  table.notes.push_back(
      fmt::format("dx {} m, slope base k {}, 11 m initialisation {}{}", num(r0.dx), r0.slope_base,
                  o.astm_init ? "ASTM E1926 literal (divided by 11 m)"
                              : "official (divided by the position of the 11 m point)",
                  grid.empty() ? "" : ", resampled by natural cubic spline"));
  if (!o.csv.empty()) {
    write_outputs({table}, {"iri"}, o.csv, "", o.force);
    fmt::print("wrote {}\n", o.csv);
  }
  return 0;
}

}  // namespace

Command add_iri_command(CLI::App& app) {
  auto o = std::make_shared<IriCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "iri",
      "International Roughness Index (ASTM E1926 Golden Car at 80 km/h, with the conventions of "
      "the EN 13036-5 reference calculations) of a longitudinal profile, per segment and overall "
      "(m/km).\n"
      "Profile: two whitespace-separated columns without a header (x in m, elevation in mm: the "
      "EN 13036-5 reference format), a CSV profile with a header (\"distance [m], left [mm]\"), "
      "or an HDF5 profile (.h5).\n"
      "Example: vdsim iri road.txt --segment \"100 m\" --csv road_iri.csv");
  sub->add_option("profile", o->file, "longitudinal profile file")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--dx", o->dx,
                  "resample to this spacing first (natural cubic spline through the samples, on "
                  "the grid x0 + j*dx with x0 one file spacing before the first sample), e.g. "
                  "\"0.1 m\"");
  sub->add_option("--segment", o->segment, "segment length (default \"20 m\")");
  sub->add_option("--column", o->columns, "channel(s) to evaluate (default: all)")->delimiter(',');
  sub->add_option("--elevation-unit", o->elevation_unit,
                  "unit of the elevations: default mm for the headerless format; for a CSV, "
                  "columns without a unit in the header (else m)");
  sub->add_option("--origin", o->origin,
                  "start of the first segment, e.g. \"0 m\" (default: one spacing before the "
                  "first sample, as in the EN 13036-5 files that start at x = dx); a sample at "
                  "the origin joins the first segment");
  sub->add_option("--dataset", o->dataset, "HDF5 dataset (default profile)");
  sub->add_flag("--astm-init", o->astm_init,
                "divide the 11 m initial slope by 11 m (literal ASTM E1926) instead of by the "
                "position of the 11 m point (which reproduces the EN 13036-5 values)");
  sub->add_option("--csv", o->csv, "write the segment table (start, end, IRI, samples) as CSV");
  sub->add_flag("-f,--force", o->force, "overwrite an existing output file");
  return [o] { return run_iri(*o); };
}

}  // namespace vdsim::cli
