// vdsim hunting CONFIG: nonlinear hunting studies with the time integrator.
#include <fmt/core.h>

#include <chrono>
#include <cmath>

#include "analysis/modes.hpp"
#include "cli/commands.hpp"
#include "cli/table_output.hpp"
#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "core/units.hpp"
#include "io/run_config.hpp"
#include "studies/hunting.hpp"

namespace vdsim::cli {

namespace {

struct Options {
  std::string config, csv, h5, mode = "bifurcation", speeds, disturbance = "5 mm", disturbed_state;
  std::vector<std::string> overrides, channels;
  double settle = 20.0, measure = 5.0, survival = 0.5, sustain = 0.99;
  bool force = false;
};

int run_hunting(const Options& o) {
  check_outputs(o.csv, o.h5, o.force);
  const io::RunConfig rc = io::load_run_config(o.config, o.overrides);
  const Range r = parse_range(o.speeds, "m/s", "--speeds", 20);
  HuntingSettings s;
  if (!o.channels.empty()) s.channels = o.channels;
  s.settle = o.settle;
  s.measure = o.measure;
  s.survival_fraction = o.survival;
  s.sustain_ratio = o.sustain;
  s.simulation = rc.settings;
  const Model& m = *rc.model;
  s.initial_state = rc.initial_state;
  // The disturbance: the config's initial state if it has one, else --disturbance on a state.
  if (s.initial_state.cwiseAbs().maxCoeff() == 0.0) {
    const std::string state =
        o.disturbed_state.empty() ? m.state_layout()[0].name : o.disturbed_state;
    const std::size_t i = m.state_layout().index(state);
    s.initial_state[static_cast<Eigen::Index>(i)] =
        convert(o.disturbance, m.state_layout()[i].unit);
  }
  const double vlin =
      linear_critical_speed(rc.model_at_speed, r.values.front(), r.values.back(), 200, 1e-6);
  // Speeds are shown in the unit --speeds was given in (m/s when none), to 6 digits.
  const std::string unit = r.unit.empty() ? "m/s" : r.unit;
  const double factor = r.unit.empty() ? 1.0 : r.display_factor;
  auto speed_text = [&](double v) {
    if (unit == "m/s") return fmt::format("{:.6g} m/s", v);
    return fmt::format("{:.6g} {} ({:.6g} m/s)", v / factor, unit, v);
  };
  // A table's speed columns in that unit.
  auto in_user_unit = [&](ResultTable& t) {
    for (std::size_t j = 0; j < t.units.size(); ++j) {
      if (t.units[j] != "m/s") continue;
      t.units[j] = unit;
      for (auto& row : t.rows)
        if (j < row.size()) row[j] /= factor;
    }
  };
  fmt::print("{}: {}; disturbance: {}\n", o.config, m.type_name(),
             "initial state from the config or --disturbance");
  if (std::isnan(vlin))
    fmt::print("linear critical speed: none in {} … {}\n", speed_text(r.values.front()),
               speed_text(r.values.back()));
  else
    fmt::print("linear critical speed (eigenvalues at the centred state): {}\n", speed_text(vlin));
  // A branch followed down from the top speed meets the linear theory where the instability
  // that reaches the top speed sets in; below it there may be a window that closes again (a body
  // mode near a characteristic speed), which says nothing about this branch.
  const double vtop =
      instability_onset_below(rc.model_at_speed, r.values.front(), r.values.back(), 200, 1e-6);
  const double vref = std::isfinite(vtop) ? vtop : vlin;
  if (std::isfinite(vtop) && std::isfinite(vlin) && std::abs(vtop - vlin) > 1e-6 * vtop)
    fmt::print(
        "  the instability at the top speed sets in at {} (a lower window closes again); the "
        "branch is compared with that\n",
        speed_text(vtop));
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<ResultTable> tables;
  std::vector<std::string> names;
  if (o.mode == "bisection") {
    const NonlinearCriticalSpeed nc =
        nonlinear_critical_speed(rc.model_at_speed, r.values.front(), r.values.back(), s, 1e-3);
    if (nc.interrupted)
      fmt::print(stderr, "vdsim hunting: interrupted; the bracket reached so far is below\n");
    fmt::print(
        "nonlinear critical speed (a limit cycle grown at {} survives down to): {}\n"
        "  (bracket {} … {}; limit-cycle amplitude at the top {:.4g}; {} runs)\n",
        speed_text(r.values.back()), speed_text(nc.speed), speed_text(nc.bracket_low),
        speed_text(nc.speed), nc.limit_cycle_amplitude, nc.runs);
    ResultTable t;
    t.title = "nonlinear critical speed (bisection)";
    t.columns = {"nonlinear_critical_speed", "bracket_low", "linear_critical_speed",
                 "limit_cycle_amplitude"};
    t.units = {"m/s", "m/s", "m/s", ""};
    t.rows = {{nc.speed, nc.bracket_low, vref, nc.limit_cycle_amplitude}};
    if (nc.interrupted)
      t.notes.push_back("interrupted by the user after " + std::to_string(nc.runs) +
                        " runs: partial result, the bracket reached so far");
    in_user_unit(t);
    tables.push_back(t);
    names.push_back("bisection");
  } else {
    std::vector<double> speeds = r.values;
    if (o.mode == "bifurcation" || o.mode == "ramp-down")
      std::reverse(speeds.begin(), speeds.end());
    HuntingSettings run = s;
    if (o.mode == "ramp-down" || o.mode == "ramp-up") run.settle = 0.0;
    const auto points = hunting_sweep(rc.model_at_speed, speeds, run);
    std::vector<std::string> units;
    for (const auto& c : run.channels) {
      const long i = m.state_layout().find(c);
      const long j = m.output_layout().find(c);
      units.push_back(i >= 0   ? m.state_layout()[static_cast<std::size_t>(i)].unit
                      : j >= 0 ? m.output_layout()[static_cast<std::size_t>(j)].unit
                               : "");
    }
    ResultTable t =
        hunting_table(points, run.channels, o.mode + " (limit-cycle amplitude vs speed)", units);
    t.notes.push_back("linear critical speed " + speed_text(vref));
    if (points.size() < speeds.size())
      t.notes.push_back(fmt::format("interrupted by the user: partial results, {} of {} speeds",
                                    points.size(), speeds.size()));
    in_user_unit(t);
    print_table(stdout, t);
    double lowest = INFINITY;
    for (const auto& p : points)
      if (p.sustained) lowest = std::min(lowest, p.speed);
    const std::string onset = classify_onset(points, vref);
    if (std::isfinite(lowest))
      fmt::print("lowest speed with a sustained limit cycle: {}; onset: {}\n", speed_text(lowest),
                 onset);
    else
      fmt::print("no sustained limit cycle at these speeds\n");
    ResultTable summary;
    summary.title = "hunting onset";
    summary.columns = {"linear_critical_speed", "lowest_sustained_speed", "subcritical"};
    summary.units = {"m/s", "m/s", ""};
    summary.rows = {{vref, lowest, onset.rfind("subcritical", 0) == 0 ? 1.0 : 0.0}};
    summary.notes.push_back(onset);
    in_user_unit(summary);
    tables = {t, summary};
    names = {o.mode, "onset"};
  }
  fmt::print("study wall time: {:.2f} s\n",
             std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  write_outputs(tables, names, o.csv, o.h5, o.force);
  if (interrupt_requested()) {
    fmt::print(stderr, "vdsim hunting: interrupted; the partial results above{} are marked so\n",
               o.csv.empty() && o.h5.empty() ? "" : " (and in the output files)");
    return 130;
  }
  return 0;
}

}  // namespace

void add_hunting_command(CLI::App& app, std::map<std::string, Command>& commands) {
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "hunting",
      "Nonlinear hunting studies with the time integrator on perfect track from a disturbance:\n"
      "  bifurcation  limit-cycle amplitude vs speed, sweeping down from the top speed, each "
      "speed\n"
      "               starting from the previous end state (continuation);\n"
      "  ramp-down / ramp-up  the same without settling (a slow speed ramp in steps);\n"
      "  bisection    the lowest speed at which a limit cycle grown at the top speed survives.\n"
      "The linear critical speed is printed beside, and the onset classified as subcritical\n"
      "(hard: cycles survive below it) or supercritical (soft).\n"
      "Example: vdsim hunting configs/manchester/vehicle1_nonlinear.yaml --speeds 40:100:5 "
      "--channels ws1.y,ws3.y");
  sub->add_option("config", o->config, "run configuration (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--mode", o->mode, "bifurcation (default), ramp-down, ramp-up, bisection")
      ->check(CLI::IsMember({"bifurcation", "ramp-down", "ramp-up", "bisection"}));
  sub->add_option("--speeds", o->speeds, "FROM:TO:STEP (bisection: FROM:TO brackets)")->required();
  sub->add_option("--channels", o->channels, "amplitude channels (default ws1.y,ws2.y)")
      ->delimiter(',');
  sub->add_option("--settle", o->settle, "s at each speed before measuring (default 20)");
  sub->add_option("--measure", o->measure, "s over which the amplitude is taken (default 5)");
  sub->add_option("--sustain-ratio", o->sustain,
                  "a cycle is sustained when the envelope of the second half of the measure "
                  "window is at least this fraction of the first half's (default 0.99)")
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--survival", o->survival,
                  "bisection: fraction of the starting amplitude that counts as surviving");
  sub->add_option("--disturbance", o->disturbance,
                  "initial disturbance when the config has none (default \"5 mm\")");
  sub->add_option("--disturbed-state", o->disturbed_state,
                  "state the disturbance applies to (default: the first)");
  sub->add_option("--set", o->overrides, "override a config value (as for run)")->take_all();
  sub->add_option("--csv", o->csv, "write the tables as CSV");
  sub->add_option("-o,--output", o->h5, "write the tables as HDF5");
  sub->add_flag("-f,--force", o->force, "overwrite existing output files");
  commands["hunting"] = [o] { return run_hunting(*o); };
}

}  // namespace vdsim::cli
