// The frequency-domain studies of `vdsim modes`, `vdsim critical-speed` and `vdsim frf` as
// library functions returning the tables the CLI prints and writes (columns and units as in its
// CSV/HDF5): the CLI and the Python module (src/python) both call these, so there is one
// implementation. Speeds and frequencies are SI values (the CLI's --speeds/--frequencies
// parsing, and its display-unit columns, stay in the CLI).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/linearise.hpp"
#include "analysis/modes.hpp"
#include "analysis/table.hpp"
#include "core/model.hpp"

namespace vdsim {

// The model linearised about rest (x = 0, u = 0, t = 0), as every linear study here uses it.
Linearisation linearise_at_rest(const Model& model);

// `vdsim modes`: modes tracked over `speeds` (m/s) and every speed where a mode's damping
// crosses zero (bisected to 1e-6 relative).
struct ModesStudy {
  ModeSweep sweep;
  std::vector<DampingCrossing> crossings;
  ResultTable modes;            // modes_table(sweep)
  ResultTable crossings_table;  // crossings_table(crossings)
};
ModesStudy modes_study(const ModelAtSpeed& make, const std::vector<double>& speeds);

// `vdsim critical-speed --linear`: the lowest speed in [speeds.front(), speeds.back()] where
// max Re s crosses zero upwards (scanning the speeds' intervals, bisected to 1e-7 relative; NaN:
// none), every damping crossing of the tracked modes, and the model's closed-form estimates
// (Model::critical_speed_estimates: for a two-axle vehicle the body-fixed wheelset estimates of
// Weinstock eq. 2-96).
struct CriticalSpeedStudy {
  double speed = 0.0;  // m/s, NaN when none in the range
  std::vector<DampingCrossing> crossings;
  CriticalSpeedEstimates estimates;  // empty for models without a closed form
  ResultTable crossings_table;
  ResultTable summary;  // one row: linear_critical_speed [+ the estimates]
};
CriticalSpeedStudy critical_speed_study(const Model& model, const ModelAtSpeed& make,
                                        const std::vector<double>& speeds);

// `vdsim frf`: the frequency response of `channels` (states/outputs) to `input`, an excitation
// channel (alignment, left …) or a model input (ws1.alignment), or "a+b" for the sum of two
// with the second shifted by `phase` rad (`phase_text` as the user gave it, for the title).
// Throws InputError for an input with more than two parts.
ResultTable frf_study(const Model& model, const std::string& input,
                      const std::vector<std::string>& channels,
                      const std::vector<double>& frequencies_hz, double phase = 0.0,
                      const std::string& phase_text = "");

}  // namespace vdsim
