// vdsim hunting --mode continuation: the limit-cycle branch by periodic-orbit shooting and
// pseudo-arclength continuation in speed (src/studies/orbit_continuation.hpp).
#pragma once

#include <functional>
#include <string>

#include "cli/table_output.hpp"
#include "io/run_config.hpp"
#include "studies/hunting.hpp"

namespace CLI {
class App;
}

namespace vdsim::cli {

struct ContinuationOptions {
  std::string start = "hopf";  // hopf | run
  double step = 0.5, step_min = 0.01, step_max = 4.0;
  std::string speed_scale;  // a speed ("0.5 m/s"); empty: 1 % of the start speed
  double rtol = 1e-10;
  double hopf_amplitude = 0.2;
  int max_points = 300;
};

// Adds the continuation options to the hunting subcommand.
void add_continuation_options(CLI::App& sub, ContinuationOptions& o);

// Runs the continuation over the speeds of `r` (its ends bound the branch). `vref`: the
// speed at which the instability reaching the top speed sets in (the Hopf point); `hs` gives the
// channels, the disturbance and the settling time of a --start run.
int run_continuation(const io::RunConfig& rc, const Range& r, const HuntingSettings& hs,
                     double vref, const std::function<std::string(double)>& speed_text,
                     const ContinuationOptions& c, const std::string& csv, const std::string& h5,
                     bool force);

}  // namespace vdsim::cli
