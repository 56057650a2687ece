// Summaries of a contact sweep (sweep_summary.hpp).
#include "models/contact/sweep_summary.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace vdsim::contact {

std::vector<double> rolling_radius_difference(const std::vector<ShiftResult>& sw) {
  std::vector<double> d;
  d.reserve(sw.size());
  for (const auto& s : sw)
    d.push_back(s.left.equivalent.rolling_radius - s.right.equivalent.rolling_radius);
  return d;
}

std::vector<double> shifts(const std::vector<ShiftResult>& sw) {
  std::vector<double> y;
  y.reserve(sw.size());
  for (const auto& s : sw) y.push_back(s.y);
  return y;
}

namespace {
template <class F>
double central(const std::vector<ShiftResult>& sw, std::size_t i, F value) {
  if (sw.size() < 2) throw Error("contact sweep: a derivative needs at least 2 shifts.");
  const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 < sw.size() ? i + 1 : i;
  const std::size_t lo = a == b ? a - 1 : a;
  return (value(sw[b]) - value(sw[lo])) / (sw[b].y - sw[lo].y);
}
}  // namespace

double gravitational_stiffness(const std::vector<ShiftResult>& sw, std::size_t i) {
  return -central(sw, i, [](const ShiftResult& s) { return s.lateral_force; });
}

namespace {
// Kv of the zone of `w` nearest to the wheel coordinate s (within 3 mm: a zone moves far less
// between neighbouring rows; farther, the zone does not exist there).
double spring_constant_near(const WheelContact& w, double s) {
  double best = 3e-3, kv = 0.0;
  for (const auto& z : w.zones)
    if (std::abs(z.s_wheel - s) < best) best = std::abs(z.s_wheel - s), kv = z.spring_constant;
  return kv;
}
}  // namespace

double potential_force(const std::vector<ShiftResult>& sw, std::size_t i) {
  double stiffness_term = 0.0;
  for (int side = 0; side < 2; ++side) {
    auto wheel = [side](const ShiftResult& s) -> const WheelContact& {
      return side == 0 ? s.left : s.right;
    };
    for (const auto& p : wheel(sw[i]).points) {
      const double dv = p.penetration / std::cos(p.angle_track);
      stiffness_term += 0.4 * dv * dv * std::sqrt(dv) * central(sw, i, [&](const ShiftResult& s) {
                          return spring_constant_near(wheel(s), p.s_wheel);
                        });
    }
  }
  return -central(sw, i, [](const ShiftResult& s) { return s.potential; }) +
         sw[i].roll_moment * central(sw, i, [](const ShiftResult& s) { return s.roll; }) +
         stiffness_term;
}

std::vector<Jump> contact_jumps(const std::vector<ShiftResult>& sw, double jump) {
  std::vector<Jump> out;
  for (std::size_t i = 1; i < sw.size(); ++i) {
    const auto &a = sw[i - 1].left.points, &b = sw[i].left.points;
    for (const auto& p : b) {
      bool near = false;
      for (const auto& q : a) near = near || std::abs(p.s_wheel - q.s_wheel) <= jump;
      if (!near && !a.empty() && p.normal_force > 0.0)
        out.push_back({sw[i].y, a.front().s_wheel, p.s_wheel});
    }
  }
  return out;
}

namespace {

// The maximal runs of consecutive shifts where `holds` is true, as [first, last] intervals.
template <class Predicate>
std::vector<Interval> runs_where(const std::vector<ShiftResult>& sw, Predicate holds) {
  std::vector<Interval> out;
  bool in = false;
  for (const auto& s : sw) {
    if (holds(s)) {
      if (!in) out.push_back({s.y, s.y});
      out.back().to = s.y;
      in = true;
    } else {
      in = false;
    }
  }
  return out;
}

}  // namespace

std::vector<Interval> folds(const std::vector<ShiftResult>& sw) {
  return runs_where(sw, [](const ShiftResult& s) { return !s.continuous; });
}

std::vector<Interval> two_point_intervals(const std::vector<ShiftResult>& sw) {
  return runs_where(sw, [](const ShiftResult& s) { return s.left.two_point(); });
}

std::optional<double> flange_contact_onset(const std::vector<ShiftResult>& sw, double angle) {
  for (const auto& s : sw) {
    if (s.y < 0.0) continue;
    for (const auto& p : s.left.points)
      if (p.angle > angle) return s.y;
  }
  return std::nullopt;
}

std::size_t nearest_row(const std::vector<ShiftResult>& sw, double y) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < sw.size(); ++i)
    if (std::abs(sw[i].y - y) < std::abs(sw[best].y - y)) best = i;
  return best;
}

}  // namespace vdsim::contact
