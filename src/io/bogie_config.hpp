// The `model:` section of a bogie vehicle (type bogie_vehicle, models/rail/bogie_vehicle.hpp):
//
//   model:
//     type: bogie_vehicle
//     parameters:                  # every key optional; defaults: Manchester vehicle 1
//       conicity: 0.15
//       secondary_lateral_damping: "32 kN*s/m"
//       gravity_roll_terms: true   # weight on the vertical springs in roll
//       ...                        # see describe_bogie_vehicle_parameters()
//     wheel_rail: { ... }          # optional, io/wheel_rail_config.hpp (creep law, flange, ...)
//     suspension:                  # optional
//       lateral_stop:              # body-bogie lateral bump stop, one of:
//         manchester: true         #   the benchmark's curve (25 mm clearance, then stiffening)
//       # gap: "25 mm"             #   a dead band
//       # stiffness: "1e6 N/m"
//       # table: {displacement: ["25 mm", ...], force: ["0 N", ...]}   # |d| -> |F|
#pragma once

#include <optional>
#include <string>

#include "io/config_node.hpp"
#include "io/model_spec.hpp"

namespace vdsim::io {

// Reads `params` (model.parameters) and the optional model.wheel_rail and model.suspension
// sections, reporting every problem (including BogieVehicleParameters::validate()) at its key;
// calls params.finish() and model_node.finish(). The result is empty when an error was recorded
// or the speed is unknown.
ModelSpec read_bogie_vehicle(ConfigNode& model_node, ConfigNode& params,
                             std::optional<double> speed);

// The parameters with their units, defaults and meaning, for `vdsim models bogie_vehicle`.
std::string describe_bogie_vehicle_parameters();

}  // namespace vdsim::io
