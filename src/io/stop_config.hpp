// The one reader of a bump stop, for every vehicle that has one (the two-axle vehicle's and the
// bogie's lateral stops, the half car's bump and rebound stops):
//
//   {gap: "25 mm", stiffness: "1e6 N/m"}                       a dead band
//   (elements::DeadBandSpring) {table: {displacement: ["25 mm", ...], force: ["0 N", ...]}}   a
//   curve (elements::TabulatedStop) {manchester: true}                                          a
//   named curve, where one is offered
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/config_node.hpp"
#include "models/elements/contact.hpp"

namespace vdsim::io {

struct StopConfig {
  double gap = 0.0;                                      // m (dead band)
  double stiffness = 0.0;                                // N/m (dead band)
  std::vector<double> displacement, force;               // the table, when given (m, N)
  std::shared_ptr<const elements::TabulatedStop> table;  // built from it (checked)
};

// A named curve the vehicle offers (key: true selects it).
struct NamedStopCurve {
  std::string key;
  std::vector<double> displacement, force;
};

// Reads the stop at `st`, reporting every problem at its key (gap and stiffness must be > 0; a
// table and a dead band are not given together; a bad table at `table` with the element's
// reason), and calls st.finish(). Empty when it could not be read.
std::optional<StopConfig> read_stop(ConfigNode& st,
                                    const std::optional<NamedStopCurve>& named = std::nullopt);

}  // namespace vdsim::io
