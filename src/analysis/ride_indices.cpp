#include "analysis/ride_indices.hpp"

#include <cmath>
#include <sstream>

#include "core/errors.hpp"
#include "core/format.hpp"

namespace vdsim::ride {

namespace {

// Sperling band (road_indices.md): 0.5–30 Hz.
constexpr double kSperlingLow = 0.5, kSperlingHigh = 30.0;  // Hz
// ISO 2631-1 §1: comfort and perception are evaluated over 0.5–80 Hz.
constexpr double kIsoHigh = 80.0;  // Hz
// Below 10 s a record holds fewer than 5 periods of 0.5 Hz, the lowest frequency both methods
// weigh fully; the estimate then scatters by tens of percent for random vibration.
constexpr double kShortRecord = 10.0;  // s

// Copied from named strings: GCC 12 warns falsely (-Wrestrict) on assigning some literals here.
const std::string& dimensionless() {
  static const std::string s = "1";
  return s;
}
const std::string& acceleration_unit() {
  static const std::string s = "m/s^2";
  return s;
}

}  // namespace

const char* to_string(IndexKind k) {
  switch (k) {
    case IndexKind::iso2631_wk:
      return "iso2631_wk";
    case IndexKind::iso2631_wd:
      return "iso2631_wd";
    case IndexKind::sperling_lateral:
      return "sperling_lateral";
    case IndexKind::sperling_vertical:
      return "sperling_vertical";
    case IndexKind::dlc:
      return "dlc";
  }
  return "?";
}

const std::vector<std::string>& index_names() {
  static const std::vector<std::string> names = {"iso2631_wk", "iso2631_wd", "sperling_lateral",
                                                 "sperling_vertical", "dlc"};
  return names;
}

std::optional<IndexKind> parse_index(const std::string& name) {
  for (IndexKind k : {IndexKind::iso2631_wk, IndexKind::iso2631_wd, IndexKind::sperling_lateral,
                      IndexKind::sperling_vertical, IndexKind::dlc})
    if (name == to_string(k)) return k;
  return std::nullopt;
}

const char* channel_unit(IndexKind k) {
  return k == IndexKind::dlc ? "N" : "m/s^2";
}

double weighted_rms(const std::vector<double>& a, double dt, Weighting w) {
  return std::sqrt(weighted_mean_square(a, dt, w).mean_square);
}

// ISO 2631-1:1997 C.2.3 (overlapping bands).
std::string iso2631_comfort_band(double aw) {
  struct Band {
    double lo, hi;
    const char* label;
  };
  static const Band bands[] = {
      {-1.0, 0.315, "not uncomfortable"}, {0.315, 0.63, "a little uncomfortable"},
      {0.5, 1.0, "fairly uncomfortable"}, {0.8, 1.6, "uncomfortable"},
      {1.25, 2.5, "very uncomfortable"},  {2.0, 1e300, "extremely uncomfortable"}};
  std::string out;
  for (const Band& b : bands) {
    // The first band is "less than 0.315", the last "greater than 2"; the others are closed.
    const bool in = (b.lo < 0 ? aw < b.hi : aw >= b.lo) && (b.hi > 1e299 ? aw > b.lo : aw <= b.hi);
    if (in) out += (out.empty() ? "" : " / ") + std::string(b.label);
  }
  return out;
}

double sperling_wz(const std::vector<double>& a, double dt, Weighting w) {
  // a in cm/s² (scale 100); Wz = (∫ G_a B² df)^(1/6.67) over 0.5–30 Hz.
  const double ms = weighted_mean_square(a, dt, w, kSperlingLow, kSperlingHigh, 100.0).mean_square;
  return std::pow(ms, 1.0 / 6.67);
}

// Scale as tabulated in Urban Rail Transit (2015) 1:111, Table 4 (after Sperling).
std::string sperling_scale(double wz) {
  struct Point {
    double wz;
    const char* label;
  };
  static const Point scale[] = {{1.0, "just noticeable"},
                                {2.0, "clearly noticeable"},
                                {2.5, "more pronounced but not unpleasant"},
                                {3.0, "strong, irregular, but still tolerable"},
                                {3.25, "very irregular"},
                                {3.5, "extremely irregular, unpleasant"},
                                {4.0, "extremely unpleasant, prolonged exposure harmful"}};
  std::string label = "below just noticeable";
  for (const Point& p : scale)
    if (wz >= p.wz) label = p.label;
  return label;
}

DlcResult dynamic_load_coefficient(const std::vector<double>& force,
                                   std::optional<double> static_load) {
  if (force.size() < 2) throw Error("the DLC needs at least 2 samples of the tyre force");
  double mean = 0.0;
  for (double f : force) mean += f;
  mean /= static_cast<double>(force.size());
  double var = 0.0;
  for (double f : force) var += (f - mean) * (f - mean);
  var /= static_cast<double>(force.size());  // population variance of the record
  DlcResult r;
  r.standard_deviation = std::sqrt(var);
  if (static_load) {
    if (!(*static_load > 0.0))
      throw Error("the static load must be a positive force (N), got " +
                  format_number(*static_load, 4));
    r.static_load = *static_load;
  } else {
    if (!(std::abs(mean) > r.standard_deviation))
      throw Error("the channel's mean (" + format_number(mean, 4) +
                  " N) is not larger than its standard " + "deviation (" +
                  format_number(r.standard_deviation, 4) +
                  " N): it looks like a dynamic force only; give static_load (e.g. \"40 kN\"; "
                  "vdsim ride: --static-load)");
    r.static_load = std::abs(mean);
    r.from_mean = true;
  }
  r.dlc = r.standard_deviation / r.static_load;
  return r;
}

IndexResult compute_index(const IndexSpec& spec, const std::vector<double>& t,
                          const std::vector<double>& x) {
  if (t.size() != x.size())
    throw Error("channel '" + spec.channel + "': " + std::to_string(x.size()) + " samples but " +
                std::to_string(t.size()) + " times");
  IndexResult r;
  r.spec = spec;
  std::size_t first = 0;
  if (spec.from) {
    while (first < t.size() && t[first] < *spec.from - 1e-9) ++first;
    if (first == t.size())
      throw Error(std::string(to_string(spec.kind)) + " of '" + spec.channel + "': from " +
                  format_number(*spec.from, 4) + " s is after the last sample (t = " +
                  (t.empty() ? std::string("none") : format_number(t.back(), 4)) + " s)");
  }
  std::vector<double> ts(t.begin() + static_cast<long>(first), t.end());
  std::vector<double> xs(x.begin() + static_cast<long>(first), x.end());
  if (ts.size() < 4)
    throw Error(std::string(to_string(spec.kind)) + " of '" + spec.channel + "': only " +
                std::to_string(ts.size()) + " samples after from; at least 4 are needed");
  const double dt = ts[1] - ts[0];
  if (!(dt > 0.0)) throw Error("the time axis does not increase");
  // The last sample may sit off the grid (the run's end time or a terminal event): drop it.
  if (std::abs((ts.back() - ts[ts.size() - 2]) - dt) > 1e-6 * dt) {
    r.warnings.push_back("the last sample (t = " + format_number(ts.back(), 8) +
                         " s) is off the uniform grid and was left out");
    ts.pop_back();
    xs.pop_back();
  }
  for (std::size_t i = 1; i < ts.size(); ++i)
    if (std::abs((ts[i] - ts[i - 1]) - dt) > 1e-6 * dt)
      throw Error("the samples of '" + spec.channel + "' are not uniformly spaced (at t = " +
                  format_number(ts[i], 8) + " s); ride indices need a fixed output interval");
  r.samples = ts.size();
  r.t_first = ts.front();
  r.t_last = ts.back();
  r.sample_rate = 1.0 / dt;
  const double nyquist = 0.5 / dt;
  const double duration = static_cast<double>(ts.size()) * dt;

  auto rate_warning = [&](double needed, Weighting w, const char* what) {
    if (nyquist < needed)
      r.warnings.push_back(
          "output sample rate " + format_number(r.sample_rate, 4) + " Hz: content above its " +
          "Nyquist frequency " + format_number(nyquist, 4) + " Hz is not in the record, but " +
          what + " weighs up to " + format_number(needed, 4) + " Hz (|W| = " +
          format_number(weighting_gain(w, nyquist), 3) + " at " + format_number(nyquist, 4) +
          " Hz); set simulation.output_interval <= " + format_number(0.5 / needed, 4) + " s");
  };
  auto short_warning = [&] {
    if (duration < kShortRecord)
      r.warnings.push_back("only " + format_number(duration, 4) +
                           " s of record after from: fewer than 5 " +
                           "periods of 0.5 Hz, so the value of random vibration scatters widely");
  };

  switch (spec.kind) {
    case IndexKind::iso2631_wk:
    case IndexKind::iso2631_wd: {
      const Weighting w = spec.kind == IndexKind::iso2631_wk ? Weighting::wk : Weighting::wd;
      r.symbol = "a_w";
      r.unit = acceleration_unit();
      r.value = weighted_rms(xs, dt, w);
      r.band = iso2631_comfort_band(r.value);
      rate_warning(kIsoHigh, w, "ISO 2631-1");
      short_warning();
      break;
    }
    case IndexKind::sperling_lateral:
    case IndexKind::sperling_vertical: {
      const Weighting w = spec.kind == IndexKind::sperling_lateral ? Weighting::sperling_horizontal
                                                                   : Weighting::sperling_vertical;
      r.symbol = "Wz";
      r.unit = dimensionless();
      r.value = sperling_wz(xs, dt, w);
      r.band = sperling_scale(r.value);
      rate_warning(kSperlingHigh, w, "Sperling's index");
      short_warning();
      break;
    }
    case IndexKind::dlc: {
      const DlcResult d = dynamic_load_coefficient(xs, spec.static_load);
      r.symbol = "DLC";
      r.unit = dimensionless();
      r.value = d.dlc;
      r.static_load = d.static_load;
      r.static_load_from_mean = d.from_mean;
      break;
    }
  }
  return r;
}

}  // namespace vdsim::ride
