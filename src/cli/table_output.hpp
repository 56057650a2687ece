// Shared pieces of the analysis subcommands: range arguments with units, table printing, and
// writing --csv / -o files.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "analysis/table.hpp"

namespace vdsim::cli {

struct Range {
  std::vector<double> values;   // SI
  std::string unit;             // as given ("" = SI)
  double display_factor = 1.0;  // SI value / display_factor = value in `unit`
};

// "FROM:TO:STEP" or "FROM:TO" (then `default_steps` intervals), each part a number or a
// quantity; a unit on any part applies to the parts without one ("5:220:5 ft/s"). `si_unit`
// is the quantity's SI unit ("m/s", "Hz"). Throws InputError naming `option`.
Range parse_range(const std::string& text, const std::string& si_unit, const std::string& option,
                  int default_steps = 100);

// Prints a table as aligned columns (at most max_rows rows, then "… N more").
void print_table(std::FILE* out, const ResultTable& t, std::size_t max_rows = 1000);

// Checks --csv and -o before any work (io/output_files.hpp: not there unless `force`, the right
// kind of name, a writable directory, not the same file). Throws InputError.
void check_outputs(const std::string& csv, const std::string& h5, bool force);

// Writes --csv and -o outputs if requested, each under "<name>.part" renamed when complete.
void write_outputs(const std::vector<ResultTable>& tables, const std::vector<std::string>& names,
                   const std::string& csv, const std::string& h5, bool force);

}  // namespace vdsim::cli
