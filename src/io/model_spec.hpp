// What a model type's config reader produces (io/model_factory.hpp lists the readers): the model
// at the config's speed and a builder of the same parameters at any other speed.
#pragma once

#include <memory>
#include <optional>

#include "core/model.hpp"
#include "io/config_node.hpp"

namespace vdsim::io {

struct ModelSpec {
  std::unique_ptr<Model> model;  // at the config's speed
  ModelAtSpeed at_speed;         // the same parameters at any other speed
};

// A model type's reader: reads `params` (model.parameters) and the type's other sections of
// `model_node`, reporting every problem (including the structs' validate()) at its key, and
// calls finish() on both. The result is empty when an error was recorded or `speed` is unknown
// (the registry checks the speed against the type's SpeedNeed before calling it).
using ModelReader = ModelSpec (*)(ConfigNode& model_node, ConfigNode& params,
                                  std::optional<double> speed);

}  // namespace vdsim::io
