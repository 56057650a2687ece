// Frequency-domain subcommands on the linearised model of a config:
//   vdsim modes CONFIG --speeds FROM:TO:STEP
//   vdsim critical-speed CONFIG --linear --speeds FROM:TO
//   vdsim frf CONFIG --input CHANNEL --outputs a,b --frequencies FROM:TO:STEP
//   vdsim response CONFIG --sinusoid|--random ...
#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "analysis/frequency_response.hpp"
#include "analysis/modes.hpp"
#include "cli/commands.hpp"
#include "cli/table_output.hpp"
#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "core/units.hpp"
#include "io/run_config.hpp"
#include "io/spectrum_spec.hpp"
#include "studies/linear_studies.hpp"

namespace vdsim::cli {

namespace {

struct Common {
  std::string config;
  std::vector<std::string> overrides;
  std::string csv, h5;
  bool force = false;
};

void add_common(CLI::App* sub, Common& c) {
  sub->add_option("config", c.config, "configuration (YAML): model, parameters and speed")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--set", c.overrides, "override a config value (as for run)")->take_all();
  sub->add_option("--csv", c.csv, "write the results as CSV (columns documented in the README)");
  sub->add_option("-o,--output", c.h5, "write the results as HDF5 (one group per table)");
  sub->add_flag("-f,--force", c.force, "overwrite existing output files");
}

// Adds a display column "speed_<unit>" when the user gave speeds in a non-SI unit.
void add_display_speed(ResultTable& t, const Range& r) {
  if (r.unit.empty() || r.display_factor == 1.0) return;
  t.columns.insert(t.columns.begin() + 1, "speed_in_" + r.unit);
  t.units.insert(t.units.begin() + 1, r.unit);
  for (auto& row : t.rows) row.insert(row.begin() + 1, row[0] / r.display_factor);
}

std::string speed_text(double v, const Range& r) {
  if (r.unit.empty() || r.display_factor == 1.0) return fmt::format("{:.6g} m/s", v);
  return fmt::format("{:.6g} {} ({:.6g} m/s)", v / r.display_factor, r.unit, v);
}

int run_modes(const Common& c, const std::string& speeds) {
  check_outputs(c.csv, c.h5, c.force);
  const io::RunConfig rc = io::load_run_config(c.config, c.overrides);
  const Range r = parse_range(speeds, "m/s", "--speeds");
  const auto t0 = std::chrono::steady_clock::now();
  ModesStudy study = modes_study(rc.model_at_speed, r.values);
  const ModeSweep& sweep = study.sweep;
  const auto& crossings = study.crossings;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ResultTable modes = std::move(study.modes);
  ResultTable cross = std::move(study.crossings_table);
  const std::string provenance = "config " + c.config + ", model " + rc.model->type_name();
  modes.notes.push_back(provenance);
  cross.notes.push_back(provenance);
  const bool interrupted = sweep.speeds.size() < r.values.size();
  if (interrupted)
    for (ResultTable* t : {&modes, &cross})
      t->notes.push_back(fmt::format("interrupted by the user: partial results, {} of {} speeds",
                                     sweep.speeds.size(), r.values.size()));
  add_display_speed(modes, r);
  add_display_speed(cross, r);
  print_table(stdout, modes);
  fmt::print("\n");
  print_table(stdout, cross);
  fmt::print("\n{} speeds, {} modes each, {} damping crossings; {:.3f} s\n", r.values.size(),
             sweep.modes.empty() ? 0 : sweep.modes[0].size(), crossings.size(), wall);
  write_outputs({modes, cross}, {"modes", "crossings"}, c.csv, c.h5, c.force);
  if (interrupted) {
    fmt::print(stderr, "vdsim modes: interrupted; the partial results are marked so\n");
    return 130;
  }
  return 0;
}

int run_critical_speed(const Common& c, const std::string& speeds, bool linear) {
  if (!linear)
    throw InputError({{"command line", 0, 0, "--linear",
                       "critical-speed gives the linear critical speed from the eigenvalues: "
                       "add --linear; for the nonlinear critical speed run `vdsim hunting "
                       "CONFIG --mode bisection --speeds FROM:TO` (or --mode bifurcation)"}});
  check_outputs(c.csv, c.h5, c.force);
  const io::RunConfig rc = io::load_run_config(c.config, c.overrides);
  const Range r = parse_range(speeds, "m/s", "--speeds", 200);
  CriticalSpeedStudy study = critical_speed_study(*rc.model, rc.model_at_speed, r.values);
  const auto& crossings = study.crossings;
  const double vc = study.speed;
  fmt::print("{}: {} at {:.6g} … {:.6g} m/s\n", c.config, rc.model->type_name(), r.values.front(),
             r.values.back());
  if (std::isnan(vc))
    fmt::print("linear critical speed: none in the range (max Re s does not cross zero upwards)\n");
  else
    fmt::print("linear critical speed (lowest speed where max Re s crosses zero): {}\n",
               speed_text(vc, r));
  fmt::print("\nEvery damping zero crossing of a tracked mode:\n");
  for (const auto& x : crossings)
    fmt::print("  {:>28}  {:11}  {:7.4f} Hz  {}\n", speed_text(x.speed, r),
               x.destabilising ? "unstable ↑" : "stable ↑", x.frequency_hz, x.dominant);
  std::vector<ResultTable> tables;
  ResultTable cross = std::move(study.crossings_table);
  cross.notes.push_back("config " + c.config + ", model " + rc.model->type_name());
  add_display_speed(cross, r);
  tables.push_back(cross);
  const CriticalSpeedEstimates& est = study.estimates;
  if (!est.estimates.empty()) {
    fmt::print("\n{}:\n", est.title);
    for (const auto& e : est.estimates) fmt::print("  {} {}\n", e.label, speed_text(e.speed, r));
  }
  tables.push_back(study.summary);
  write_outputs(tables, {"crossings", "critical_speed"}, c.csv, c.h5, c.force);
  return 0;
}

int run_frf(const Common& c, const std::string& input, const std::vector<std::string>& outputs,
            const std::string& freqs, const std::string& wavelengths,
            const std::string& phase_text) {
  double phase = 0.0;
  try {
    if (!phase_text.empty()) phase = convert(phase_text, "rad");
  } catch (const Error& e) {
    throw InputError({{"command line", 0, 0, "--phase",
                       "'" + phase_text + "': " + e.what() + " (an angle, e.g. \"-90 deg\")"}});
  }
  check_outputs(c.csv, c.h5, c.force);
  const io::RunConfig rc = io::load_run_config(c.config, c.overrides);
  std::vector<double> f;
  if (!wavelengths.empty()) {
    const Range w = parse_range(wavelengths, "m", "--wavelengths");
    for (double l : w.values) f.push_back(std::abs(rc.speed) / l);
  } else {
    f = parse_range(freqs.empty() ? "0.1:20:0.1" : freqs, "Hz", "--frequencies").values;
  }
  ResultTable t = frf_study(*rc.model, input, outputs, f, phase, phase_text);
  t.notes.push_back("config " + c.config + ", model " + rc.model->type_name());
  print_table(stdout, t);
  write_outputs({t}, {"frf"}, c.csv, c.h5, c.force);
  return 0;
}

int run_response(const Common& c, bool sinusoid, bool random, const std::string& input,
                 const std::string& frequency, const std::string& wavelength,
                 const std::string& amplitude, const std::string& spectrum, const std::string& band,
                 std::vector<std::string> outputs, int points) {
  if (sinusoid == random)
    throw InputError({{"command line", 0, 0, "--sinusoid/--random", "choose exactly one"}});
  check_outputs(c.csv, c.h5, c.force);
  const io::RunConfig rc = io::load_run_config(c.config, c.overrides);
  const Model& m = *rc.model;
  const Linearisation lin = linearise_at_rest(m);
  if (outputs.empty()) {
    outputs = m.state_layout().names();
    for (const auto& n : m.output_layout().names()) outputs.push_back(n);
  }
  if (sinusoid) {
    double f = 0;
    try {
      if (!wavelength.empty())
        f = std::abs(rc.speed) / convert(wavelength, "m");
      else if (!frequency.empty())
        f = convert(frequency, "Hz");
      else
        throw InputError(
            {{"command line", 0, 0, "--frequency", "give --frequency or --wavelength"}});
    } catch (const UnitError& e) {
      throw InputError({{"command line", 0, 0, "--frequency/--wavelength", e.what()}});
    }
    const double a = amplitude.empty() ? 1.0 : convert(amplitude, "m");
    const double w = 2 * std::numbers::pi * f;
    const Eigen::VectorXcd u = excitation_vector(m.input_layout(), input, w, m.speed()) * a;
    const SteadyState d = steady_state_direct(lin, u, w);
    const ModalSolver modal(lin);
    const SteadyState q = modal.solve(u, w);
    ResultTable t;
    t.title = fmt::format(
        "steady-state response to {} of amplitude {:.6g} at {:.6g} Hz "
        "(wavelength {:.6g} m) at {:.6g} m/s",
        input, a, f, std::abs(m.speed()) / f, m.speed());
    t.columns = {"channel_index",   "amplitude_direct", "phase_direct",
                 "amplitude_modal", "phase_modal",      "relative_difference"};
    t.units = {"", "", "deg", "", "deg", ""};
    t.text_column = "channel";
    double worst = 0;
    for (const auto& name : outputs) {
      const ChannelRef ch = find_channel(m, name);
      const cplx xd = ch.is_state ? d.states[ch.index] : d.outputs[ch.index];
      const cplx xm = ch.is_state ? q.states[ch.index] : q.outputs[ch.index];
      const double rel = std::abs(xd - xm) / std::max(std::abs(xd), 1e-300);
      worst = std::max(worst, rel);
      t.rows.push_back({static_cast<double>(t.rows.size()), std::abs(xd),
                        std::arg(xd) * 180 / std::numbers::pi, std::abs(xm),
                        std::arg(xm) * 180 / std::numbers::pi, rel});
      t.row_text.push_back(name + " [" + ch.unit + "]");
    }
    t.notes.push_back("direct: (jωI − A) X = B u; modal: X = V (jωI − Λ)⁻¹ V⁻¹ B u");
    print_table(stdout, t);
    fmt::print("largest relative difference between the two methods: {:.3g}\n", worst);
    write_outputs({t}, {"sinusoidal_response"}, c.csv, c.h5, c.force);
    return 0;
  }
  const auto spec =
      io::parse_spectrum(spectrum.empty() ? "german-low" : spectrum, "--spectrum", input);
  const Range b = parse_range(band.empty() ? "0.5:80" : band, "m", "--band");
  const double lmin = b.values.front(), lmax = b.values.back();
  const RandomResponse rr = random_response(
      m, lin, input, [&](double W) { return spec->density(W); }, 2 * std::numbers::pi / lmax,
      2 * std::numbers::pi / lmin, outputs, points);
  ResultTable rms;
  rms.title = fmt::format("RMS response to {} ({}), wavelengths {:.6g} … {:.6g} m, at {:.6g} m/s",
                          input, spec->describe(), lmin, lmax, m.speed());
  rms.columns = {"channel_index", "rms"};
  rms.units = {"", ""};
  rms.text_column = "channel";
  for (std::size_t k = 0; k < rr.names.size(); ++k) {
    rms.rows.push_back({static_cast<double>(k), rr.rms[k]});
    rms.row_text.push_back(rr.names[k] + " [" + rr.units[k] + "]");
  }
  print_table(stdout, rms);
  ResultTable psd;
  psd.title = "output PSDs (one-sided, per rad/s)";
  psd.columns = {"omega"};
  psd.units = {"rad/s"};
  for (std::size_t k = 0; k < rr.names.size(); ++k) {
    psd.columns.push_back("psd_" + rr.names[k]);
    psd.units.push_back("(" + rr.units[k] + ")^2/(rad/s)");
  }
  for (std::size_t i = 0; i < rr.omega.size(); ++i) {
    std::vector<double> row = {rr.omega[i]};
    for (const auto& p : rr.psd) row.push_back(p[i]);
    psd.rows.push_back(row);
  }
  write_outputs({rms, psd}, {"rms", "psd"}, c.csv, c.h5, c.force);
  return 0;
}

}  // namespace

void add_analysis_commands(CLI::App& app, std::map<std::string, Command>& commands) {
  {
    auto c = std::make_shared<Common>();
    auto speeds = std::make_shared<std::string>();
    CLI::App* sub = app.add_subcommand(
        "modes",
        "Eigenvalues of the linearised model at each speed: frequency, damping ratio and dominant "
        "states of every mode, tracked across speeds, and every speed where a mode's damping "
        "crosses zero.\nExample: vdsim modes configs/weinstock/poly552_sample.yaml --speeds "
        "5:220:5 "
        "ft/s --csv modes.csv");
    add_common(sub, *c);
    sub->add_option("--speeds", *speeds, "FROM:TO:STEP, e.g. \"5:220:5 ft/s\" (plain numbers: m/s)")
        ->required();
    commands["modes"] = [c, speeds] { return run_modes(*c, *speeds); };
  }
  {
    auto c = std::make_shared<Common>();
    auto speeds = std::make_shared<std::string>();
    auto linear = std::make_shared<bool>(false);
    CLI::App* sub = app.add_subcommand(
        "critical-speed",
        "Linear hunting onset: the lowest speed where the linearised model becomes unstable, every "
        "damping zero crossing (bisected), and for the two-axle vehicle the body-fixed wheelset "
        "estimates of Weinstock eq. 2-96.\nExample: vdsim critical-speed "
        "configs/weinstock/poly552_sample.yaml --linear --speeds 5:220 ft/s");
    add_common(sub, *c);
    sub->add_flag("--linear", *linear, "from the linearised model (eigenvalues)");
    sub->add_option("--speeds", *speeds, "FROM:TO[:STEP] (default 200 steps), e.g. \"5:220 ft/s\"")
        ->required();
    commands["critical-speed"] = [c, speeds, linear] {
      return run_critical_speed(*c, *speeds, *linear);
    };
  }
  {
    auto c = std::make_shared<Common>();
    auto input = std::make_shared<std::string>("alignment");
    auto outputs = std::make_shared<std::vector<std::string>>();
    auto freqs = std::make_shared<std::string>();
    auto wl = std::make_shared<std::string>();
    CLI::App* sub = app.add_subcommand(
        "frf",
        "Frequency response from an irregularity channel (each wheelset sees it delayed by its "
        "offset / speed) or a single model input to states and outputs: magnitude and phase.\n"
        "Example: vdsim frf configs/weinstock/poly552_sample.yaml --input alignment --outputs "
        "ws1.y,body.accel_y --frequencies 0.1:10:0.1");
    add_common(sub, *c);
    sub->add_option("--input", *input,
                    "excitation channel (alignment) or a model input (ws1.alignment)");
    sub->add_option("--outputs", *outputs, "states/outputs (default: all states)")->delimiter(',');
    sub->add_option("--frequencies", *freqs, "FROM:TO:STEP in Hz (default 0.1:20:0.1)");
    sub->add_option("--wavelengths", *wl,
                    "FROM:TO:STEP of irregularity wavelengths instead, e.g. 5:100:1 ft");
    auto phase = std::make_shared<std::string>();
    sub->add_option("--phase", *phase,
                    "with --input A+B: phase of B against A (a unit angle), e.g. --input "
                    "left+right --phase \"-90 deg\" for Chapman's R = A sin(wt - 90 deg)");
    commands["frf"] = [c, input, outputs, freqs, wl, phase] {
      return run_frf(*c, *input, *outputs, *freqs, *wl, *phase);
    };
  }
  {
    auto c = std::make_shared<Common>();
    struct R {
      bool sinusoid = false, random = false;
      std::string input = "alignment", frequency, wavelength, amplitude, spectrum, band;
      std::vector<std::string> outputs;
      int points = 4000;
    };
    auto r = std::make_shared<R>();
    CLI::App* sub = app.add_subcommand(
        "response",
        "Steady-state response of the linearised model: to a sinusoidal irregularity (modal and "
        "direct solutions side by side), or to a random one given by its spectrum (output PSDs and "
        "RMS).\nExamples: vdsim response CFG --sinusoid --wavelength \"39 ft\" --amplitude \"0.1 "
        "in\"\n"
        "          vdsim response CFG --random --spectrum fra:4 --band 1.5:300 --outputs "
        "ws1.y,body.accel_y");
    add_common(sub, *c);
    sub->add_flag("--sinusoid", r->sinusoid, "sinusoidal irregularity");
    sub->add_flag("--random", r->random, "random irregularity from a spectrum");
    sub->add_option("--input", r->input, "excitation channel or model input (default alignment)");
    sub->add_option("--frequency", r->frequency, "sinusoid frequency, e.g. \"2 Hz\"");
    sub->add_option("--wavelength", r->wavelength, "sinusoid wavelength instead, e.g. \"39 ft\"");
    sub->add_option("--amplitude", r->amplitude, "sinusoid amplitude (default 1 m: per unit)");
    sub->add_option("--spectrum", r->spectrum,
                    "german-low[:CH] | german-high[:CH] | fra:CLASS[:CH] | iso8608:CLASS[:W] | "
                    "iso8608:GD_N0[:W] | table:FILE.csv (default german-low)");
    sub->add_option("--band", r->band,
                    "wavelength band FROM:TO, e.g. \"0.5:80\" (m) or \"5:1000 ft\"");
    sub->add_option("--outputs", r->outputs, "channels (default: all states and outputs)")
        ->delimiter(',');
    sub->add_option("--points", r->points, "frequency points for the PSD integral (log-spaced)")
        ->check(CLI::Range(10, 10000000));
    commands["response"] = [c, r] {
      return run_response(*c, r->sinusoid, r->random, r->input, r->frequency, r->wavelength,
                          r->amplitude, r->spectrum, r->band, r->outputs, r->points);
    };
  }
}

}  // namespace vdsim::cli
