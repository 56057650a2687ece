// vdsim ride RUN.h5 [--index I --channel C[,C...]] [--from T] [--static-load F]
//
// Ride indices (analysis/ride_indices.hpp) of channels of a run file, computed from its
// samples; without --index, the /ride_indices table `vdsim run` stored for the config's
// ride_indices: section. Also the recorder and printing `vdsim run` uses (ride_output.hpp).
#include <fmt/core.h>

#include <cmath>
#include <limits>

#include "cli/commands.hpp"
#include "cli/ride_output.hpp"
#include "core/errors.hpp"
#include "core/units.hpp"
#include "io/run_file.hpp"

namespace vdsim::cli {

// --- RideRecorder ----------------------------------------------------------------------------

void RideRecorder::begin(const RunDescription& run) {
  columns_.assign(specs_.size(), Column{});
  t_.clear();
  const std::vector<Channel>* groups[] = {&run.states, &run.outputs, &run.inputs};
  for (std::size_t i = 0; i < specs_.size(); ++i)
    for (int g = 0; g < 3 && columns_[i].group < 0; ++g)
      for (std::size_t k = 0; k < groups[g]->size(); ++k)
        if ((*groups[g])[k].name == specs_[i].channel) {
          columns_[i].group = g;
          columns_[i].index = static_cast<long>(k);
          break;
        }
}

void RideRecorder::sample(double t, ConstVecRef x, ConstVecRef y, ConstVecRef u) {
  t_.push_back(t);
  for (Column& c : columns_) {
    if (c.group < 0) continue;
    c.values.push_back(c.group == 0 ? x[c.index] : c.group == 1 ? y[c.index] : u[c.index]);
  }
}

std::vector<ride::IndexResult> RideRecorder::compute() const {
  std::vector<ride::IndexResult> out;
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const Column& c = i < columns_.size() ? columns_[i] : Column{};
    try {
      if (c.group < 0) throw Error("the run has no channel '" + specs_[i].channel + "'");
      out.push_back(ride::compute_index(specs_[i], t_, c.values));
    } catch (const Error& e) {
      ride::IndexResult r;
      r.spec = specs_[i];
      r.value = std::numeric_limits<double>::quiet_NaN();
      r.warnings.push_back(std::string("not computed: ") + e.what());
      out.push_back(r);
    }
  }
  return out;
}

// --- printing ----------------------------------------------------------------------------------

void print_ride_indices(std::FILE* out, std::FILE* warn,
                        const std::vector<ride::IndexResult>& results) {
  if (results.empty()) return;
  fmt::print(out, "  ride indices (from the recorded samples)\n");
  std::size_t wi = 0, wc = 0;
  for (const auto& r : results) {
    wi = std::max(wi, std::string(ride::to_string(r.spec.kind)).size());
    wc = std::max(wc, r.spec.channel.size());
  }
  for (const auto& r : results) {
    const std::string name = ride::to_string(r.spec.kind);
    if (std::isnan(r.value)) {
      fmt::print(out, "    {:<{}}  {:<{}}  not computed\n", name, wi, r.spec.channel, wc);
    } else {
      std::string value = fmt::format("{} = {:.4g}", r.symbol, r.value);
      if (r.unit != "1") value += " " + r.unit;
      std::string detail;
      if (r.spec.kind == ride::IndexKind::dlc)
        detail = fmt::format("static load {:.6g} N{}", r.static_load,
                             r.static_load_from_mean ? " (the record's mean)" : "");
      else
        detail = r.band;
      fmt::print(out, "    {:<{}}  {:<{}}  {:<22}  {}  (t {:.6g} to {:.6g} s, {:.6g} Hz)\n", name,
                 wi, r.spec.channel, wc, value, detail, r.t_first, r.t_last, r.sample_rate);
    }
    for (const auto& w : r.warnings)
      fmt::print(warn, "vdsim: warning: {} of {}: {}\n", name, r.spec.channel, w);
  }
}

std::vector<StoredRideIndex> to_stored(const std::vector<ride::IndexResult>& results) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<StoredRideIndex> rows;
  for (const auto& r : results) {
    StoredRideIndex s;
    s.index = ride::to_string(r.spec.kind);
    s.channel = r.spec.channel;
    s.symbol = r.symbol;
    s.unit = r.unit;
    s.band = r.band;
    for (const auto& w : r.warnings) s.warnings += (s.warnings.empty() ? "" : "; ") + w;
    s.value = r.value;
    s.from = r.spec.from.value_or(nan);
    s.t_first = r.t_first;
    s.t_last = r.t_last;
    s.sample_rate = r.sample_rate;
    s.static_load = r.spec.kind == ride::IndexKind::dlc ? r.static_load : nan;
    rows.push_back(s);
  }
  return rows;
}

// --- vdsim ride --------------------------------------------------------------------------------

namespace {

struct RideOptions {
  std::string file, index, from, static_load;
  std::vector<std::string> channels;
};

double quantity_option(const std::string& text, const char* unit, const char* option,
                       const char* example) {
  try {
    return convert(text, unit);
  } catch (const UnitError& e) {
    throw InputError({{"command line", 0, 0, option,
                       std::string(e.what()) + " (expected e.g. " + example + ")"}});
  }
}

int run_ride(const RideOptions& o) {
  if (o.index.empty() != o.channels.empty())
    throw InputError({{"command line", 0, 0, o.index.empty() ? "--index" : "--channel",
                       "--index and --channel go together (e.g. --index iso2631_wk --channel "
                       "body.accel_z)"}});
  // Not a run file (or a damaged one): the argument is at fault, exit 2.
  auto reading = [&](auto&& read) {
    try {
      return read();
    } catch (const InputError&) {
      throw;
    } catch (const Error& e) {
      throw InputError(
          {{o.file, 0, 0, "",
            std::string(e.what()) + "; `vdsim ride` reads a run file that `vdsim run` wrote"}});
    }
  };
  if (o.index.empty()) {
    const auto rows = reading([&] { return read_ride_indices(o.file); });
    if (rows.empty()) {
      fmt::print(
          "{} has no stored ride indices (the run's config had no ride_indices:); "
          "compute some with --index and --channel\n",
          o.file);
      return 0;
    }
    fmt::print("ride indices stored in {}\n", o.file);
    for (const auto& r : rows) {
      if (std::isnan(r.value))
        fmt::print("    {:<18} {:<28} not computed\n", r.index, r.channel);
      else
        fmt::print("    {:<18} {:<28} {} = {:.4g}{}  {}\n", r.index, r.channel, r.symbol, r.value,
                   r.unit == "1" ? "" : " " + r.unit, r.band);
      if (!r.warnings.empty()) fmt::print("      warning: {}\n", r.warnings);
    }
    return 0;
  }
  const auto kind = ride::parse_index(o.index);
  if (!kind) {
    std::string msg = "unknown index '" + o.index + "'; the indices are:";
    for (const auto& n : ride::index_names()) msg += " " + n;
    throw InputError({{"command line", 0, 0, "--index", msg}});
  }
  ride::IndexSpec spec;
  spec.kind = *kind;
  if (!o.from.empty()) spec.from = quantity_option(o.from, "s", "--from", "\"2 s\"");
  if (!o.static_load.empty()) {
    if (*kind != ride::IndexKind::dlc)
      throw InputError(
          {{"command line", 0, 0, "--static-load", "only the dlc index takes a static load"}});
    spec.static_load = quantity_option(o.static_load, "N", "--static-load", "\"60 kN\"");
  }
  const RunFile rf = reading([&] { return read_run_file(o.file); });
  const std::vector<double> t(rf.time.data(), rf.time.data() + rf.time.size());
  std::vector<ride::IndexResult> results;
  for (const auto& ch : o.channels) {
    spec.channel = ch;
    if (!rf.has_column(ch)) {
      try {
        rf.column(ch);  // its message names the closest channel and lists them all
      } catch (const Error& e) {
        throw InputError({{"command line", 0, 0, "--channel", e.what()}});
      }
    }
    const Eigen::VectorXd col = rf.column(ch);
    const std::string want = ride::channel_unit(*kind);
    if (rf.unit(ch) != want)
      throw InputError({{"command line", 0, 0, "--channel",
                         "'" + ch + "' is in " + rf.unit(ch) + ", but " + o.index +
                             " needs a channel in " + want}});
    try {
      results.push_back(
          ride::compute_index(spec, t, std::vector<double>(col.data(), col.data() + col.size())));
    } catch (const Error& e) {
      // What the samples cannot give (a dynamic force without --static-load, --from after
      // the end) is a problem with the command line's request.
      throw InputError({{"command line", 0, 0, "--index " + o.index, e.what()}});
    }
  }
  fmt::print("{} ({}, status {})\n", o.file,
             rf.meta_text.count("model_type") ? rf.meta_text.at("model_type") : "?",
             rf.meta_text.count("status") ? rf.meta_text.at("status") : "?");
  print_ride_indices(stdout, stderr, results);
  return 0;
}

}  // namespace

Command add_ride_command(CLI::App& app) {
  auto o = std::make_shared<RideOptions>();
  CLI::App* sub = app.add_subcommand(
      "ride",
      "Ride indices of a run file's channels: ISO 2631-1 weighted RMS a_w (Wk vertical, Wd\n"
      "horizontal) with its comfort band, Sperling's Wz (rail, lateral or vertical), the dynamic\n"
      "load coefficient DLC. Without --index, the indices the run stored (ride_indices:).\n"
      "Example: vdsim ride run.h5 --index iso2631_wd --channel body.floor_centre_accel_y "
      "--from \"2 s\"");
  sub->add_option("run_file", o->file, "HDF5 run file written by vdsim run")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--index", o->index,
                  "iso2631_wk | iso2631_wd | sperling_lateral | sperling_vertical | dlc");
  sub->add_option("--channel", o->channels,
                  "channel(s), comma-separated: accelerations in m/s^2, a tyre force in N (dlc)")
      ->delimiter(',');
  sub->add_option("--from", o->from,
                  "leave out samples before this simulation time (settling), e.g. \"2 s\"");
  sub->add_option("--static-load", o->static_load,
                  "dlc: the static tyre load, e.g. \"60 kN\" (default: the channel's mean)");
  return [o] { return run_ride(*o); };
}

}  // namespace vdsim::cli
