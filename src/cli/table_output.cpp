#include "cli/table_output.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "core/errors.hpp"
#include "core/units.hpp"
#include "io/output_files.hpp"
#include "io/table_writer.hpp"

namespace vdsim::cli {

namespace {
std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}
// The unit text after the leading number ("5 ft/s" -> "ft/s"; "5e3" -> "").
std::string unit_part(const std::string& part) {
  char* end = nullptr;
  std::strtod(part.c_str(), &end);
  return trim(end ? std::string(end) : std::string());
}
bool has_unit(const std::string& part) {
  return !unit_part(part).empty();
}
}  // namespace

Range parse_range(const std::string& text, const std::string& si_unit, const std::string& option,
                  int default_steps) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  for (std::string p; std::getline(ss, p, ':');) parts.push_back(trim(p));
  auto bad = [&](const std::string& why) {
    throw InputError(
        {{"command line", 0, 0, option,
          "'" + text + "': " + why + " (expected FROM:TO[:STEP], e.g. 5:220:5 ft/s)"}});
  };
  if (parts.size() < 2 || parts.size() > 3) bad("needs two or three parts separated by ':'");
  Range r;
  for (const auto& p : parts)
    if (has_unit(p)) r.unit = unit_part(p);
  std::vector<double> v;
  try {
    for (const auto& p : parts)
      v.push_back(convert(has_unit(p) || r.unit.empty() ? p : p + " " + r.unit, si_unit));
    if (!r.unit.empty()) r.display_factor = convert("1 " + r.unit, si_unit);
  } catch (const UnitError& e) {
    bad(e.what());
  }
  const double from = v[0], to = v[1];
  if (!(to > from)) bad("TO must be greater than FROM");
  double step = v.size() == 3 ? v[2] : (to - from) / default_steps;
  if (!(step > 0)) bad("STEP must be > 0");
  const long n = static_cast<long>(std::floor((to - from) / step * (1 + 1e-12)));
  if (n > 10000000) bad("more than 1e7 points");
  for (long k = 0; k <= n; ++k) r.values.push_back(from + step * static_cast<double>(k));
  return r;
}

void print_table(std::FILE* out, const ResultTable& t, std::size_t max_rows) {
  if (!t.title.empty()) fmt::print(out, "{}\n", t.title);
  for (const auto& n : t.notes) fmt::print(out, "  ({})\n", n);
  std::vector<std::string> head;
  for (std::size_t j = 0; j < t.columns.size(); ++j)
    head.push_back(t.columns[j] +
                   (j < t.units.size() && !t.units[j].empty() ? " [" + t.units[j] + "]" : ""));
  std::vector<std::size_t> width;
  for (const auto& h : head) width.push_back(std::max<std::size_t>(h.size(), 13));
  for (std::size_t j = 0; j < head.size(); ++j) fmt::print(out, "{:>{}} ", head[j], width[j]);
  if (!t.text_column.empty()) fmt::print(out, " {}", t.text_column);
  fmt::print(out, "\n");
  for (std::size_t i = 0; i < t.rows.size() && i < max_rows; ++i) {
    for (std::size_t j = 0; j < t.rows[i].size(); ++j)
      fmt::print(out, "{:>{}.6g} ", t.rows[i][j], width[j]);
    if (!t.text_column.empty() && i < t.row_text.size()) fmt::print(out, " {}", t.row_text[i]);
    fmt::print(out, "\n");
  }
  if (t.rows.size() > max_rows)
    fmt::print(out, "  … {} more rows (see --csv)\n", t.rows.size() - max_rows);
}

void check_outputs(const std::string& csv, const std::string& h5, bool force) {
  if (!csv.empty()) check_output_path(csv, OutputKind::csv, force, "--csv");
  if (!h5.empty()) check_output_path(h5, OutputKind::hdf5, force, "-o");
  check_distinct_outputs(csv, "--csv", h5, "-o");
}

void write_outputs(const std::vector<ResultTable>& tables, const std::vector<std::string>& names,
                   const std::string& csv, const std::string& h5, bool force) {
  check_outputs(csv, h5, force);
  if (!csv.empty())
    write_atomically(csv, [&](const std::string& part) { write_tables_csv(part, tables); });
  if (!h5.empty())
    write_atomically(h5, [&](const std::string& part) {
      write_tables_h5(part, tables, names, /*overwrite=*/true);
    });
}

}  // namespace vdsim::cli
