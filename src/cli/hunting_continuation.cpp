#include "cli/hunting_continuation.hpp"

#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>

#include "core/errors.hpp"
#include "core/units.hpp"
#include "studies/orbit_continuation.hpp"

namespace vdsim::cli {

void add_continuation_options(CLI::App& sub, ContinuationOptions& o) {
  sub.add_option("--start", o.start,
                 "continuation: start from the Hopf point of the linear critical speed (hopf, "
                 "default) or from a limit cycle grown by a time run at the top speed (run)")
      ->check(CLI::IsMember({"hopf", "run"}));
  sub.add_option("--step", o.step,
                 "continuation: first arclength step in scaled units (1 state scale = 1 mm, "
                 "1 mrad, 1 cm/s for rail vehicles; or one --speed-scale) (default 0.5)")
      ->check(CLI::PositiveNumber);
  sub.add_option("--max-step", o.step_max, "continuation: largest arclength step (default 4)")
      ->check(CLI::PositiveNumber);
  sub.add_option("--min-step", o.step_min,
                 "continuation: smallest arclength step before giving up (default 0.01)")
      ->check(CLI::PositiveNumber);
  sub.add_option("--speed-scale", o.speed_scale,
                 "continuation: the speed that counts as one arclength unit, e.g. \"0.5 m/s\" "
                 "(default 1 % of the start speed)");
  sub.add_option("--orbit-rtol", o.rtol,
                 "continuation: integrator rtol (and atol factor) of the shooting (default 1e-10)")
      ->check(CLI::Range(1e-14, 1e-4));
  sub.add_option("--hopf-amplitude", o.hopf_amplitude,
                 "continuation: scaled amplitude of the first orbit off the Hopf point "
                 "(default 0.2)")
      ->check(CLI::PositiveNumber);
  sub.add_option("--max-points", o.max_points, "continuation: most branch points (default 300)")
      ->check(CLI::PositiveNumber);
}

namespace {

std::vector<std::string> channel_units(const Model& m, const std::vector<std::string>& channels) {
  std::vector<std::string> units;
  for (const auto& c : channels) {
    const long i = m.state_layout().find(c);
    const long j = m.output_layout().find(c);
    units.push_back(i >= 0   ? m.state_layout()[static_cast<std::size_t>(i)].unit
                    : j >= 0 ? m.output_layout()[static_cast<std::size_t>(j)].unit
                             : "");
  }
  return units;
}

}  // namespace

int run_continuation(const io::RunConfig& rc, const Range& r, const HuntingSettings& hs,
                     double vref, const std::function<std::string(double)>& speed_text,
                     const ContinuationOptions& c, const std::string& csv, const std::string& h5,
                     bool force) {
  const Model& m = *rc.model;
  ContinuationSettings s;
  s.channels = hs.channels;
  s.speed_min = r.values.front();
  s.speed_max = r.values.back();
  s.step = c.step;
  s.step_min = c.step_min;
  s.step_max = c.step_max;
  if (!(s.step_min <= s.step && s.step <= s.step_max))
    throw Error("--min-step <= --step <= --max-step is needed, got " +
                fmt::format("{} <= {} <= {}", s.step_min, s.step, s.step_max));
  if (!c.speed_scale.empty()) {
    s.speed_scale = convert(c.speed_scale, "m/s");
    if (!(s.speed_scale > 0))
      throw Error("--speed-scale must be a positive speed, got '" + c.speed_scale + "'");
  }
  s.shooting.rtol = c.rtol;
  s.shooting.atol_factor = c.rtol;
  s.hopf_amplitude = c.hopf_amplitude;
  s.max_points = c.max_points;
  const auto t0 = std::chrono::steady_clock::now();
  OrbitBranch b;
  if (c.start == "hopf") {
    if (!std::isfinite(vref))
      throw Error("--start hopf: no linear critical speed in " + speed_text(s.speed_min) + " … " +
                  speed_text(s.speed_max) + " to start from; widen --speeds or use --start run");
    fmt::print("continuation from the Hopf point at {}\n", speed_text(vref));
    b = continue_from_hopf(rc.model_at_speed, vref, s);
  } else {
    const double top = s.speed_max;
    const auto mt = rc.model_at_speed(top);
    // The section: the first channel when it is a state (ws1.y crosses zero twice a cycle).
    const long i = mt->state_layout().find(s.channels.front());
    const int section = i >= 0 ? static_cast<int>(i) : 0;
    fmt::print("continuation from a limit cycle grown at {} ({} s from the disturbance)\n",
               speed_text(top), hs.settle);
    const OrbitGuess g =
        orbit_guess_from_run(*mt, hs.initial_state, hs.settle, section, s.shooting);
    const PeriodicOrbit o = shoot(rc.model_at_speed, top, g.x0, g.period, s.shooting, s.channels);
    s.direction = -1;
    b = continue_from_orbit(rc.model_at_speed, o, s);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto units = channel_units(m, s.channels);
  ResultTable branch = branch_table(b, s.channels, units);
  branch.notes.push_back(fmt::format("linear critical speed {} m/s", vref));
  const ResultTable special = special_points_table(b, s.channels, units);
  print_table(stdout, branch);
  print_table(stdout, special);
  double lowest_stable = INFINITY, lowest_fold = INFINITY;
  for (const auto& p : b.points)
    if (p.stable) lowest_stable = std::min(lowest_stable, p.parameter);
  for (const auto& p : b.special)
    if (p.kind == "fold") lowest_fold = std::min(lowest_fold, p.speed);
  fmt::print("{} points, {}; stop: {}\n", b.points.size(),
             b.special.size() > 1 || (b.special.size() == 1 && b.special[0].kind != "hopf")
                 ? std::to_string(b.special.size()) + " special points"
                 : "no fold or bifurcation",
             b.stop_reason);
  if (std::isfinite(lowest_fold)) fmt::print("lowest fold: {}\n", speed_text(lowest_fold));
  if (std::isfinite(lowest_stable))
    fmt::print("lowest speed with a stable limit cycle on the branch: {}\n",
               speed_text(lowest_stable));
  else
    fmt::print("no stable limit cycle on the branch in this speed range\n");
  fmt::print("{:.2f} s\n", wall);
  write_outputs({branch, special, orbit_states_table(b, m.state_layout())},
                {"continuation", "special_points", "orbits"}, csv, h5, force);
  return 0;
}

}  // namespace vdsim::cli
