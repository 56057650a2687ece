#include "analysis/iri.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/errors.hpp"
#include "core/format.hpp"

namespace vdsim {

namespace {

// INT(v) of ASTM E1926 for a v that should be a whole number or a half (0.25/dx + 0.5 for
// dx = 0.1 is 3 in exact arithmetic). A spacing computed from positions carries a relative
// round-off of ~1e-15; 1e-9 absorbs it while no practical spacing is that close to a half.
int guarded_int(double v) {
  return static_cast<int>(std::floor(v + 1e-9));
}

}  // namespace

Eigen::Matrix4d GoldenCar::A() const {
  // ASTM E1926 (road_indices.md §IRI): z = [zs, żs, zu, żu].
  Eigen::Matrix4d a;
  a << 0, 1, 0, 0,     //
      -k2, -c, k2, c,  //
      0, 0, 0, 1,      //
      k2 / mu, c / mu, -(k1 + k2) / mu, -c / mu;
  return a;
}

Eigen::Vector4d GoldenCar::B() const {
  return {0.0, 0.0, 0.0, k1 / mu};
}

IriFilter iri_filter(double dx, const GoldenCar& car) {
  if (!(dx > 0) || !std::isfinite(dx))
    throw Error("IRI filter: the sample spacing must be a positive length (m), got " +
                format_number(dx, 6));
  if (!(car.speed > 0) || !std::isfinite(car.speed))
    throw Error("IRI filter: the Golden Car speed must be positive (m/s), got " +
                format_number(car.speed, 6));
  const Eigen::Matrix4d A = car.A();
  IriFilter f;
  // Exact discretisation with the input held over each interval (ASTM E1926):
  // ST = e^{A Δt}, PR = A⁻¹ (ST − I) B, Δt = dx / v.
  f.ST = (A * (dx / car.speed)).exp();
  f.PR = A.partialPivLu().solve((f.ST - Eigen::Matrix4d::Identity()) * car.B());
  return f;
}

int iri_slope_base(double dx) {
  return std::max(1, guarded_int(0.25 / dx + 0.5));
}

int iri_initialisation_intervals(double dx) {
  return guarded_int(11.0 / dx + 0.5);
}

IriResult compute_iri(const std::vector<double>& x, const std::vector<double>& z,
                      const IriOptions& o) {
  std::vector<Diagnostic> issues;
  auto line_of = [&](std::size_t i) { return i < o.lines.size() ? o.lines[i] : 0; };
  auto fail = [&](std::size_t i, const std::string& msg) {
    issues.push_back({o.source, line_of(i), 0, "", msg});
  };
  auto throw_now = [&] {
    if (!issues.empty()) throw InputError(issues);
  };
  if (!(o.segment_length > 0) || !std::isfinite(o.segment_length))
    issues.push_back({o.source, 0, 0, "segment",
                      "the segment length must be a positive length (m), got " +
                          format_number(o.segment_length, 6)});
  if (!(o.car.speed > 0) || !std::isfinite(o.car.speed))
    issues.push_back(
        {o.source, 0, 0, "speed",
         "the Golden Car speed must be positive (m/s), got " + format_number(o.car.speed, 6)});
  if (x.size() != z.size())
    issues.push_back({o.source, 0, 0, "",
                      "the profile has " + std::to_string(x.size()) + " positions but " +
                          std::to_string(z.size()) + " elevations"});
  else if (x.size() < 2)
    issues.push_back(
        {o.source, 0, 0, "",
         "the IRI needs a profile of at least 2 samples, got " + std::to_string(x.size())});
  throw_now();
  const std::size_t N = x.size();
  for (std::size_t i = 0; i < N && issues.size() < 10; ++i) {
    if (!std::isfinite(x[i]))
      fail(i, "sample " + std::to_string(i + 1) + ": position is not finite");
    if (!std::isfinite(z[i]))
      fail(i, "sample " + std::to_string(i + 1) + " (x = " + format_number(x[i], 6) +
                  " m): elevation is not finite");
  }
  throw_now();

  // Uniform spacing: every step within the tolerance of the mean spacing.
  const double dx = (x[N - 1] - x[0]) / static_cast<double>(N - 1);
  if (!(dx > 0)) {
    fail(N - 1, "the distance must increase along the profile (first sample at x = " +
                    format_number(x[0], 6) + " m, last at " + format_number(x[N - 1], 6) + " m)");
    throw_now();
  }
  std::size_t bad_steps = 0, first_bad = 0;
  for (std::size_t i = 1; i < N; ++i)
    if (std::abs(x[i] - x[i - 1] - dx) > o.spacing_tolerance * dx && bad_steps++ == 0)
      first_bad = i;
  if (bad_steps > 0) {
    const std::size_t i = first_bad;
    fail(i, "the spacing is not uniform: the step from x = " + format_number(x[i - 1], 6) +
                " m to " + format_number(x[i], 6) + " m (sample " + std::to_string(i + 1) +
                ") is " + format_number(x[i] - x[i - 1], 6) + " m, the mean spacing is " +
                format_number(dx, 6) + " m (tolerance " +
                format_number(100 * o.spacing_tolerance, 6) + " %" +
                (bad_steps > 1 ? "; " + std::to_string(bad_steps) + " steps are off" : "") +
                "); the IRI needs uniformly spaced samples: resample the profile onto a uniform "
                "grid first (vdsim iri --dx)");
  }
  throw_now();

  IriResult r;
  r.dx = dx;
  r.slope_base = iri_slope_base(dx);
  r.init_intervals = iri_initialisation_intervals(dx);
  const std::size_t k = static_cast<std::size_t>(r.slope_base);
  const std::size_t n = static_cast<std::size_t>(r.init_intervals);
  // The 11 m initialisation needs Y_{1+n}; at least one slope needs Y_{1+k}.
  const std::size_t needed = std::max(n, k) + 1;
  if (N < needed) {
    fail(N - 1, "the profile is too short for the IRI: " + format_number(x[N - 1] - x[0], 6) +
                    " m (" + std::to_string(N) + " samples at " + format_number(dx, 6) +
                    " m); the ASTM E1926 11 m initialisation needs at least " +
                    format_number(static_cast<double>(std::max(n, k)) * dx, 6) + " m (" +
                    std::to_string(needed) + " samples at this spacing)");
    throw_now();
  }
  if (!(o.segment_length >= dx)) {
    issues.push_back({o.source, 0, 0, "segment",
                      "the segment length (" + format_number(o.segment_length, 6) +
                          " m) must not be shorter than the sample spacing (" +
                          format_number(dx, 6) + " m)"});
    throw_now();
  }
  // Rounded to nanometres (+ 0.0 turns −0 into 0), so that x_1 − dx of a file starting at
  // x = dx prints as 0.
  r.origin = std::isnan(o.origin) ? std::round((x[0] - dx) * 1e9) / 1e9 + 0.0 : o.origin;
  if (!(r.origin <= x[0] + 1e-9 * dx) || !std::isfinite(r.origin)) {
    issues.push_back({o.source, 0, 0, "origin",
                      "the profile origin (start of the first segment) must not lie after the "
                      "first sample at x = " +
                          format_number(x[0], 6) + " m, got " + format_number(r.origin, 6) + " m"});
    throw_now();
  }

  const IriFilter f = iri_filter(dx, o.car);
  // ASTM E1926: initial slope over the first 11 m; road_indices.md / refdata README
  // convention 3 for the divisor.
  const double base = o.initialisation == IriInitialisation::official ? x[n] - r.origin : 11.0;
  r.initial_slope = (z[n] - z[0]) / base;
  Eigen::Vector4d state(r.initial_slope, 0.0, r.initial_slope, 0.0);

  const double L = o.segment_length;
  const std::size_t count = N - k;
  r.rs.resize(count);
  r.rs_position.resize(count);
  std::vector<double> sum;
  std::vector<std::size_t> samples;
  const double kdx = static_cast<double>(k) * dx;
  double first_segment = 0.0;  // index j of the first sample's segment
  for (std::size_t i = 0; i < count; ++i) {
    const double s = (z[i + k] - z[i]) / kdx;  // slope of the 250 mm moving average
    state = f.ST * state + f.PR * s;
    const double rs = 1000.0 * std::abs(state[2] - state[0]);  // m/km
    r.rs[i] = rs;
    r.rs_position[i] = x[i];
    // Segment (x_0 + jL, x_0 + (j+1)L] of the ideal grid position x_1 + i dx, so position
    // jitter within the tolerance cannot move a sample across a boundary.
    const double u = (x[0] + static_cast<double>(i) * dx - r.origin) / L;
    const double jj = std::max(0.0, std::ceil(u - 1e-9) - 1.0);
    if (i == 0) first_segment = jj;
    const auto j = static_cast<std::size_t>(jj - first_segment);
    if (j >= sum.size()) {
      sum.resize(j + 1, 0.0);
      samples.resize(j + 1, 0);
    }
    sum[j] += rs;
    ++samples[j];
  }
  double total = 0.0, segment_sum = 0.0;
  for (double v : r.rs) total += v;
  for (std::size_t j = 0; j < sum.size(); ++j) {
    if (samples[j] == 0) continue;
    IriSegment seg;
    seg.start = r.origin + (first_segment + static_cast<double>(j)) * L;
    seg.end = std::min(seg.start + L, x[N - 1]);
    seg.samples = samples[j];
    seg.iri = sum[j] / static_cast<double>(samples[j]);
    segment_sum += seg.iri;
    r.segments.push_back(seg);
  }
  r.mean_rs = total / static_cast<double>(count);
  r.iri = segment_sum / static_cast<double>(r.segments.size());
  return r;
}

}  // namespace vdsim
