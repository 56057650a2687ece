// vdsim run CONFIG [-o out.h5] [--set key=value ...]
#include <fmt/core.h>

#include <csignal>
#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "cli/ride_output.hpp"
#include "core/errors.hpp"
#include "core/version.hpp"
#include "io/csv_recorder.hpp"
#include "io/hdf5_recorder.hpp"
#include "io/run_config.hpp"
#include "sim/simulation.hpp"

namespace vdsim::cli {

namespace {

std::atomic<bool> g_interrupt{false};
extern "C" void on_signal(int) {
  g_interrupt.store(true);
}

struct RunOptions {
  std::string config;
  std::string output;
  std::vector<std::string> overrides;
  std::string csv;
  std::vector<std::string> channels;
  bool force = false;
  bool quiet = false;
  bool no_progress = false;
};

int run(const RunOptions& o) {
  io::RunConfig rc = io::load_run_config(o.config, o.overrides);
  const std::string out = o.output.empty() ? rc.output.file : o.output;
  std::string csv = o.csv.empty() ? rc.output.csv_file : o.csv;
  std::vector<std::string> channels = o.channels.empty() ? rc.output.csv_channels : o.channels;
  if (!out.empty()) {
    const auto dir = std::filesystem::path(out).parent_path();
    if (!dir.empty()) std::filesystem::create_directories(dir);
  }

  Hdf5Recorder h5(out, {.overwrite = o.force, .deflate = rc.output.deflate});
  std::unique_ptr<CsvRecorder> csv_rec;
  RecorderFanout recorders;
  recorders.add(h5);
  if (!csv.empty()) {
    csv_rec =
        std::make_unique<CsvRecorder>(csv, channels, CsvRecorderOptions{.overwrite = o.force});
    recorders.add(*csv_rec);
  }
  // Ride indices need every sample of their channels: a recorder that keeps just those.
  std::unique_ptr<RideRecorder> ride_rec;
  if (!rc.ride_indices.empty()) {
    ride_rec = std::make_unique<RideRecorder>(rc.ride_indices);
    recorders.add(*ride_rec);
  }

  const RunDescription d = io::run_description(rc);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  ProgressBar bar(!o.no_progress && !o.quiet && stderr_is_terminal());
  const RunSummary s =
      simulate(*rc.model, *rc.excitation, rc.initial_state, rc.settings, recorders, d, &g_interrupt,
               [&](double t, double a, double b) { bar.update(t, a, b); });
  bar.done();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  const double simulated = s.t_reached - s.t_start;
  if (!o.quiet || s.status != RunStatus::completed) {
    std::FILE* f = s.status == RunStatus::completed ? stdout : stderr;
    fmt::print(f, "vdsim run: {} ({} at {:.6g} m/s)\n", to_string(s.status), rc.model->type_name(),
               rc.speed);
    if (s.status != RunStatus::completed) fmt::print(f, "  reason: {}\n", s.stop_reason);
    fmt::print(f, "  simulated    {:.6g} s of {:.6g} s ({} samples, {} events)\n", simulated,
               s.t_end - s.t_start, s.samples, s.events);
    fmt::print(f, "  wall time    {:.3f} s, real-time factor {:.1f}\n", s.wall_time,
               s.wall_time > 0 ? simulated / s.wall_time : 0.0);
    const auto& st = s.statistics;
    fmt::print(
        f,
        "  solver       {}: {} steps, {} RHS evaluations, {} Jacobians, {} error-test failures\n",
        s.integrator, st.steps, st.rhs_evaluations, st.jacobian_evaluations,
        st.error_test_failures);
    fmt::print(f, "  output       {}{}\n", out, csv.empty() ? "" : " and " + csv);
  }
  if (ride_rec) {
    // Computed from what was recorded, whatever the status; stored in the (closed) run file.
    const auto results = ride_rec->compute();
    if (!o.quiet || s.status != RunStatus::completed)
      print_ride_indices(s.status == RunStatus::completed ? stdout : stderr, stderr, results);
    try {
      write_ride_indices(out, to_stored(results));
    } catch (const Error& e) {
      fmt::print(stderr, "vdsim: warning: the ride indices could not be stored in {}: {}\n", out,
                 e.what());
    }
  }
  if (s.status == RunStatus::interrupted) return 130;
  if (s.status == RunStatus::stopped) return 3;
  return s.status == RunStatus::completed ? 0 : 1;
}

}  // namespace

int report_error(const std::exception& e) {
  if (const auto* ie = dynamic_cast<const InputError*>(&e)) {
    std::cerr << "vdsim: error: " << ie->what() << "\n";
    return 2;
  }
  std::cerr << "vdsim: error: " << e.what() << "\n";
  return 1;
}

Command add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand(
      "run",
      "Simulate a config in the time domain (CVODE) and write an HDF5 run file.\n"
      "Example: vdsim run configs/weinstock/poly552_damped.yaml -o poly552.h5 --set speed=\"80 "
      "ft/s\"");
  sub->add_option("config", o->config, "run configuration (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("-o,--output", o->output,
                  "HDF5 run file (default: output.file in the config, else <config name>.h5)");
  sub->add_option("--set", o->overrides,
                  "override a config value, e.g. --set speed=\"80 ft/s\" --set "
                  "model.parameters.lateral_damping=\"141.4 lbf*s/ft\"")
      ->take_all();
  sub->add_option("--csv", o->csv, "also write chosen channels to this CSV file");
  sub->add_option("--channels", o->channels, "channels for --csv (default: all states and outputs)")
      ->delimiter(',');
  sub->add_flag("-f,--force", o->force, "overwrite existing output files");
  sub->add_flag("-q,--quiet", o->quiet, "print nothing unless the run fails");
  sub->add_flag("--no-progress", o->no_progress,
                "no progress bar (it is off anyway when stderr is not a terminal)");
  return [o] { return run(*o); };
}

}  // namespace vdsim::cli
