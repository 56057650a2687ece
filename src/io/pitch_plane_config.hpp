// The `model:` sections of the pitch-plane vehicles: the full car on two trucks (type full_car,
// models/road/full_car.hpp; Weinstock App. C) and the road half car (type half_car,
// models/road/half_car.hpp).
//
//   model:
//     type: full_car
//     parameters:
//       body_mass: "40 t"
//       truck_centre_distance: "60.5 ft"
//       wheel_base: "6.833 ft"
//       truck_pitch_inertia: "12000 kg*m^2"
//       ...                                # see describe_full_car_parameters()
//       floor_points: [{name: seat_12, ahead_of_centre: "6 m"}]
//     weinstock_groups:                    # optional, instead of truck_mass, body_pitch_inertia,
//       mass_ratio: 4.15642                #   primary_stiffness, secondary_stiffness and
//       truck_natural_frequency: "29.31442 rad/s"   # secondary_damping
//       body_natural_frequency: "8.58324 rad/s"
//       pitch_inertia_ratio: 2.25
//       damping_ratio: 0.3
//
//   model:
//     type: half_car
//     parameters: { body_mass: "600 kg", ..., wheel_track: left,
//                   points: [{name: driver_seat, ahead_of_cg: "0.3 m"}] }
//     stops:                               # optional, per axle, each stop optional
//       front:
//         bump: {gap: "6 cm", stiffness: "200 kN/m"}
//         rebound: {table: {displacement: ["0 m", "0.08 m", "0.1 m"], force: [0, 0, "5 kN"]}}
//       rear: {...}
//     tyre_lift_off: true                  # optional, default false
#pragma once

#include <optional>
#include <string>

#include "io/config_node.hpp"
#include "io/model_spec.hpp"

namespace vdsim::io {

// Each reads `params` (model.parameters) and the type's other sections, reporting every problem
// (including the structs' validate()) at its key; calls params.finish() and model_node.finish().
// The result is empty when an error was recorded or the speed is unknown or not positive.
ModelSpec read_full_car(ConfigNode& model_node, ConfigNode& params, std::optional<double> speed);
ModelSpec read_half_car(ConfigNode& model_node, ConfigNode& params, std::optional<double> speed);

// The keys with their units and meaning, for `vdsim models full_car|half_car`.
std::string describe_full_car_parameters();
std::string describe_half_car_parameters();

}  // namespace vdsim::io
