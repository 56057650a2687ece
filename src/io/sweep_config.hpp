// A sweep file → the cases of a study and how to run them (`vdsim sweep SWEEP.yaml`).
//
//   base: ../weinstock/poly552_nonlinear.yaml   run config every case starts from (required;
//                                               relative to the sweep file's folder)
//   set: {simulation.duration: "5 s"}           optional: overrides applied to every case
//   study: run | modes | critical_speed | hunting     or a mapping {type: …, options}:
//     run:            per-case HDF5 run file (unless output.runs: false) and `summary:` metrics
//     modes:          eigenvalues at the case's speed → per-case tables file; metrics
//                     min_damping_ratio, least_damped_frequency_hz, max_real_part (1/s)
//     critical_speed: {type: critical_speed, from: "20 m/s", to: "120 m/s", steps: 200,
//                      rel_tol: 1e-7} → metric linear_critical_speed (m/s; NaN: none in range)
//     hunting:        {type: hunting, method: bisection | bifurcation, from: …, to: …,
//                      count: 9 (bifurcation), channels: [ws1.y, ws2.y], settle: "20 s",
//                      measure: "5 s", survival: 0.5, disturbance: "5 mm" (on the first state,
//                      when the base config has no initial_state)}
//                     → metrics nonlinear_critical_speed, linear_critical_speed (bisection) or
//                       lowest_sustained_speed, linear_critical_speed (bifurcation)
//   mode: grid | list                           default grid
//   axes:                                       grid: every combination (first axis slowest)
//     - {key: speed, values: ["20 m/s", "25 m/s"]}
//     - {key: speed, from: "20 m/s", to: "45 m/s", count: 6}   equally spaced, unit of `from`
//     - {key: model.parameters.lateral_damping, values: ["100 lbf*s/ft", "141.4 lbf*s/ft"]}
//     - {key: track.alignment.seed, values: [1, 2, 3]}
//     - {key: model.wheel_rail.creep.law, values: [linear, johnson_vermeulen]}
//   cases:                                      list: each a mapping key path → value, with an
//     - {name: soft, model.parameters.k: …}     optional `name` used in the case's name
//   summary: ["max_abs(ws1.y)", "rms(body.accel_y)"]   run study: STAT(channel), STAT one of
//                                               max_abs, max, min, rms, mean, final
//   summary_from: "5 s"                         metrics over t >= this (default: all samples)
//   output: {folder: poly552_speeds, runs: true}   folder relative to the current directory;
//                                               runs: false = metrics only, no run files
//   threads: 2                                  default 1 (the CLI's -j wins)
//
// Values are YAML: a mapping value (e.g. a whole track.alignment) is passed to the case as flow
// YAML and read by the run config's own strict parser.
//
// Every case is built once up front (case_run_config on each), so a misspelt key or a bad value
// in any case fails before a single case runs, with the sweep file's line of the offending value.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "io/run_config.hpp"
#include "studies/sweep.hpp"

namespace vdsim::io {

struct SweepStudy {
  enum class Type { run, modes, critical_speed, hunting };
  Type type = Type::run;
  // critical_speed and hunting: the speed range (m/s).
  double from = 0.0, to = 0.0;
  int steps = 200;        // critical_speed: scan intervals before bisection
  double rel_tol = 1e-7;  // critical_speed: bisection tolerance (relative to the speed)
  // hunting
  std::string method = "bisection";  // bisection | bifurcation
  int count = 9;                     // bifurcation: speeds from `to` down to `from`
  std::vector<std::string> channels = {"ws1.y", "ws2.y"};
  double settle = 20.0;  // s
  double measure = 5.0;  // s
  double survival = 0.5;
  std::string disturbance = "5 mm";
  std::string describe() const;  // every option, for the case fingerprint
};
const char* to_string(SweepStudy::Type t);

struct SweepConfig {
  std::string file;       // as given
  std::string text;       // verbatim
  std::string base_file;  // resolved path
  std::string base_text;  // verbatim
  // "path hash" lines of the files the base config refers to (profile CSV/HDF5 files, contact
  // tables: any value that names an existing file beside it, outside output:), so a changed
  // profile makes every case stale. Case overrides naming files are added per case.
  std::string referenced_files;
  SweepStudy study;
  std::vector<std::string> common_overrides;  // the file's `set:`, then the command line's --set
  std::vector<sweep::Case> cases;
  std::vector<std::string> keys;  // every key a case sets, in first-seen order (index columns)
  std::vector<sweep::Metric> summary;
  std::vector<std::string> summary_units;  // filled by build_cases (from the model's layouts)
  double summary_from = -1e300;            // s
  std::string folder;
  bool write_runs = true;
  int threads = 1;
  // Columns of every case's metrics vector: "speed" (m/s) first, then the study's metrics.
  std::vector<std::string> metric_names() const;
  std::vector<std::string> metric_units() const;
  // Identifies what a case computes: base text, the content of the files it refers to, study,
  // summary, all overrides.
  std::string fingerprint(const sweep::Case& c) const;

  // Where each case value came from in the sweep file, for messages: (case, key) → line/column.
  struct Where {
    int line = 0, column = 0;
  };
  std::map<std::pair<int, std::string>, Where> origins;
};

// Throws InputError listing every problem (file:line:column, key, value, expectation).
// `overrides` (--set) are added to every case after the file's own `set:`.
SweepConfig load_sweep_config(const std::string& path,
                              const std::vector<std::string>& overrides = {});
SweepConfig parse_sweep_config(const std::string& text, const std::string& name,
                               const std::vector<std::string>& overrides = {});

// The run config of one case: base + common overrides + the case's settings. Problems are
// rethrown as one InputError whose messages start with the case name; a problem with a value the
// case sets points at that value's line in the sweep file.
RunConfig case_run_config(const SweepConfig& sc, const sweep::Case& c);

// Builds every case (so every problem surfaces before any case runs) and checks the study's
// channels and summary metrics against each case's model. Throws one InputError with the
// problems of all cases (at most 50 listed). The configs are returned by case position; the
// summary metrics' units are filled in.
std::vector<RunConfig> build_cases(SweepConfig& sc);

}  // namespace vdsim::io
