// Model configuration: the `model:` section of a config → a Model.
//
//   model:
//     type: two_axle_vehicle        # see model_types()
//     parameters: { ... }           # the type's parameters, with units
//
// Models never see YAML: the readers (io/model_fields.hpp for the parameter schemas, one file
// per YAML structure beyond them) read the keys into the models' parameter structs, report
// every problem with its position (including the structs' own validate() results), and only
// then construct the model.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "io/config_node.hpp"
#include "io/model_spec.hpp"

namespace vdsim::io {

// The model registry: one line per type, read by the factory (read_model), the run config (the
// speed check), `vdsim models`, `check --verbose` and the fuzz dictionary's test.
struct ModelTypeInfo {
  std::string name;
  std::string summary;
  SpeedNeed speed;            // what the type needs of the config's speed
  bool parameters_required;   // model.parameters must be given
  ModelReader read;           // reads model.parameters and the type's sections
  std::string (*describe)();  // the parameters with units and meaning, for `vdsim models`
};
const std::vector<ModelTypeInfo>& model_types();
const ModelTypeInfo* find_model_type(const std::string& name);  // null when unknown

// Reads `model:`; `speed` is the run's speed (m/s) if it could be read and meets the type's
// need. The result is empty when any error was recorded in the context.
ModelSpec read_model(ConfigNode& model_node, std::optional<double> speed);

// Documentation of a model type's parameters (key, unit, meaning), for `vdsim models`; empty for
// an unknown type.
std::string describe_model_parameters(const std::string& type);

}  // namespace vdsim::io
