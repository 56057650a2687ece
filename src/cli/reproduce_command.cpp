// vdsim reproduce CONFIG: run a seed frequency-domain program (Weinstock App. B, App. C) as
// intended or as the original ran, and print its tables.
#include <fmt/core.h>

#include "cli/commands.hpp"
#include "cli/table_output.hpp"
#include "io/program_config.hpp"

namespace vdsim::cli {

void add_reproduce_command(CLI::App& app, std::map<std::string, Command>& commands) {
  struct Options {
    std::string config, csv, h5;
    std::vector<std::string> overrides;
    bool force = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "reproduce",
      "Run one of the seed reports' frequency-domain programs from a config (program: "
      "weinstock_full_car or weinstock_half_car_track) and print its tables. variant: intended "
      "(default) or as_run (the original program's coding defects reproduced, giving the "
      "printed numbers).\nExample: vdsim reproduce configs/weinstock/app_c_full_car.yaml --set "
      "variant=intended --csv app_c.csv");
  sub->add_option("config", o->config, "program configuration (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--set", o->overrides, "override a config value, e.g. --set variant=as_run")
      ->take_all();
  sub->add_option("--csv", o->csv, "write every table to one CSV file");
  sub->add_option("-o,--output", o->h5, "write every table to an HDF5 file (a group per table)");
  sub->add_flag("-f,--force", o->force, "overwrite existing output files");
  commands["reproduce"] = [o] {
    check_outputs(o->csv, o->h5, o->force);
    const io::ProgramRun run = io::run_program_config(o->config, o->overrides);
    fmt::print("{}: {} ({})\n\n", o->config, run.program,
               run.variant == "as_run" ? "as the original program ran" : "intended model");
    for (const auto& t : run.tables) {
      print_table(stdout, t);
      fmt::print("\n");
    }
    write_outputs(run.tables, run.table_names, o->csv, o->h5, o->force);
    return 0;
  };
}

}  // namespace vdsim::cli
