#include "io/program_config.hpp"

#include <fstream>
#include <sstream>

#include "analysis/weinstock_full_car.hpp"
#include "analysis/weinstock_half_car.hpp"
#include "io/config_node.hpp"
#include "io/text_file.hpp"

namespace vdsim::io {

namespace {

std::string read_text(const std::string& path) {
  return read_text_file(path, "config file");
}

// The printed issue keys of a struct's validate() at their config positions.
void report(ConfigNode& n, const std::vector<ParameterIssue>& issues) {
  for (const auto& i : issues) {
    const auto br = i.key.find('[');
    n.error_at(br == std::string::npos ? i.key : i.key.substr(0, br), i.key + ": " + i.message);
  }
}

std::vector<ResultTable> run_full_car(ConfigNode& params, bool as_run,
                                      const std::vector<double>& f) {
  FullCarProgramParameters p;
  auto q = [&](const char* key, const char* unit, double& field) {
    if (auto v = params.quantity(key, unit, false)) field = *v;
  };
  q("speed", "m/s", p.speed);
  q("truck_centre_distance", "m", p.truck_centre_distance);
  q("wheel_base", "m", p.wheel_base);
  q("mass_ratio", "1", p.mass_ratio);
  q("truck_natural_frequency", "rad/s", p.truck_natural_frequency);
  q("body_natural_frequency", "rad/s", p.body_natural_frequency);
  q("pitch_inertia_ratio", "1", p.pitch_inertia_ratio);
  if (auto b = params.quantity_list("damping_ratios", "1", false)) p.damping_ratios = *b;
  params.finish();
  const std::size_t before = params.context().diagnostics().size();
  report(params, p.validate());
  if (params.context().diagnostics().size() != before || !params.context().ok()) return {};
  return full_car_program_response(p, as_run, f);
}

std::vector<ResultTable> run_half_car(ConfigNode& params, bool as_run,
                                      const std::vector<double>& f) {
  HalfCarTrackParameters p;
  auto q = [&](const char* key, const char* unit, double& field) {
    if (auto v = params.quantity(key, unit, false)) field = *v;
  };
  q("foundation_modulus", "N/m^2", p.foundation_modulus);
  q("foundation_damping_ratio", "1", p.foundation_damping_ratio);
  q("rail_weight_per_length", "N/m", p.rail_weight_per_length);
  q("gravity", "m/s^2", p.gravity);
  q("rail_youngs_modulus", "N/m^2", p.rail_youngs_modulus);
  q("rail_second_moment", "m^4", p.rail_second_moment);
  q("body_mass", "kg", p.body_mass);
  q("truck_mass", "kg", p.truck_mass);
  q("wheel_mass", "kg", p.wheel_mass);
  q("secondary_stiffness", "N/m", p.secondary_stiffness);
  q("secondary_damping_ratio", "1", p.secondary_damping_ratio);
  q("primary_stiffness", "N/m", p.primary_stiffness);
  q("wheelbase", "m", p.wheelbase);
  q("speed", "m/s", p.speed);
  params.finish();
  const std::size_t before = params.context().diagnostics().size();
  report(params, p.validate());
  if (params.context().diagnostics().size() != before || !params.context().ok()) return {};
  return {half_car_track_response(p, as_run, f)};
}

}  // namespace

bool is_program_config(const std::string& path) {
  try {
    const YAML::Node root = YAML::Load(read_text(path));
    return root.IsMap() && static_cast<bool>(root["program"]);
  } catch (...) {
    return false;
  }
}

ProgramRun run_program_config(const std::string& path, const std::vector<std::string>& overrides) {
  ProgramRun run;
  run.text = read_text(path);
  ConfigContext ctx(path);
  YAML::Node root = load_yaml(run.text, path);
  apply_overrides(root, overrides, ctx);
  ConfigNode top(root, "", ctx);
  top.string("description", false);
  const auto program =
      top.string("program", true, {"weinstock_full_car", "weinstock_half_car_track"});
  run.variant = top.string("variant", false, {"intended", "as_run"}).value_or("intended");
  const auto freqs = top.quantity_list("frequencies_hz", "Hz", true);
  auto params = top.child("parameters", false);
  if (!params) params.emplace(YAML::Node(YAML::NodeType::Map), "parameters", ctx);
  if (freqs)
    for (std::size_t i = 0; i < freqs->size(); ++i)
      if (!((*freqs)[i] > 0)) top.error_at("frequencies_hz", "every frequency must be > 0 Hz");
  top.finish();
  if (program && freqs) {
    const bool as_run = run.variant == "as_run";
    run.program = *program;
    try {
      if (*program == "weinstock_full_car") {
        run.tables = run_full_car(*params, as_run, *freqs);
        for (std::size_t k = 0; k < run.tables.size(); ++k)
          run.table_names.push_back("beta_" + std::to_string(k));
      } else {
        run.tables = run_half_car(*params, as_run, *freqs);
        run.table_names = {"half_car"};
      }
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics()) top.error_at("parameters", d.str());
    }
  }
  ctx.throw_if_any();
  return run;
}

}  // namespace vdsim::io
