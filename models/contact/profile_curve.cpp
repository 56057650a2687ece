// Conditioning and smoothing-spline fit of one profile (contract in profile_curve.hpp).
#include "models/contact/profile_curve.hpp"

#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"

namespace vdsim::contact {
namespace {

std::string mm(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v * 1e3 << " mm";
  return os.str();
}

[[noreturn]] void fail(const ProfilePoints& p, std::size_t i, const std::string& msg) {
  const int line = i < p.line.size() ? p.line[i] : 0;
  throw InputError({{p.origin, line, 0, "", msg}});
}

}  // namespace

ProfilePoints rotated(const ProfilePoints& p, double angle) {
  ProfilePoints r = p;
  const double c = std::cos(angle), s = std::sin(angle);
  for (std::size_t i = 0; i < p.s.size(); ++i) {
    r.s[i] = p.s[i] * c + p.z[i] * s;
    r.z[i] = p.z[i] * c - p.s[i] * s;
  }
  return r;
}

ProfileCurve::ProfileCurve(const ProfilePoints& p, double smoothing_length, double max_slope,
                           double max_spacing)
    : origin_(p.origin) {
  const std::size_t n = p.s.size();
  if (p.z.size() != n) fail(p, 0, "the profile has different numbers of s and z values");
  if (n < 4) fail(p, 0, "a profile needs at least 4 points, got " + std::to_string(n));
  if (!(smoothing_length >= 0.0) || !std::isfinite(smoothing_length))
    fail(p, 0, "the smoothing length must be >= 0 m");
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(p.s[i]) || !std::isfinite(p.z[i]))
      fail(p, i, "the profile point is not a finite number (NaN or infinite)");
    if (i > 0 && !(p.s[i] > p.s[i - 1]))
      fail(p, i,
           "the lateral coordinate must increase along the profile, but " + mm(p.s[i]) +
               " follows " + mm(p.s[i - 1]) +
               " (the profile turns back on itself: self-intersecting, hooked, or listed in "
               "the wrong order)");
  }
  // Trim the steep ends: keep the longest run of segments with |slope| <= max_slope.
  std::size_t best_lo = 0, best_hi = 0, lo = 0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double slope = (p.z[i + 1] - p.z[i]) / (p.s[i + 1] - p.s[i]);
    if (std::abs(slope) > max_slope) {
      lo = i + 1;
      continue;
    }
    if (i + 1 - lo > best_hi - best_lo) best_lo = lo, best_hi = i + 1;
  }
  if (best_hi - best_lo < 3)
    fail(p, 0,
         "no part of the profile is flatter than the slope limit " + std::to_string(max_slope) +
             " (is the vertical coordinate in the right unit?)");
  for (std::size_t i = best_lo; i < best_hi; ++i) {
    if (p.s[i + 1] - p.s[i] < 1e-6)
      fail(p, i + 1,
           "two points closer than 1 um laterally (" + mm(p.s[i]) + ", " + mm(p.s[i + 1]) +
               "): a duplicate point");
    if (p.s[i + 1] - p.s[i] > max_spacing)
      fail(p, i + 1,
           "gap in the profile: " + mm(p.s[i + 1] - p.s[i]) +
               " between this point and the one "
               "before (at most " +
               mm(max_spacing) + " expected)");
  }
  s_.assign(p.s.begin() + best_lo, p.s.begin() + best_hi + 1);
  std::vector<double> z(p.z.begin() + best_lo, p.z.begin() + best_hi + 1);
  first_line_ = best_lo < p.line.size() ? p.line[best_lo] : 0;
  last_line_ = best_hi < p.line.size() ? p.line[best_hi] : 0;

  // Reinsch's smoothing spline (header). Unknowns: γ_1 … γ_{m−2} (interior second derivatives).
  const std::size_t m = s_.size();
  std::vector<double> h(m - 1);
  for (std::size_t i = 0; i + 1 < m; ++i) h[i] = s_[i + 1] - s_[i];
  std::vector<double> w(m);  // weights: the share of the span
  for (std::size_t i = 0; i < m; ++i)
    w[i] = 0.5 * ((i > 0 ? h[i - 1] : 0.0) + (i + 1 < m ? h[i] : 0.0));
  const double lambda = std::pow(smoothing_length, 4);
  const int k = static_cast<int>(m) - 2;
  // Q is m × k: column j (interior knot j+1) has 1/h_j, −1/h_j − 1/h_{j+1}, 1/h_{j+1} in rows
  // j, j+1, j+2.
  auto q = [&](std::size_t row, int col) -> double {
    const std::size_t j = static_cast<std::size_t>(col);
    if (row == j) return 1.0 / h[j];
    if (row == j + 1) return -1.0 / h[j] - 1.0 / h[j + 1];
    if (row == j + 2) return 1.0 / h[j + 1];
    return 0.0;
  };
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd rhs(k);
  for (int a = 0; a < k; ++a) {
    const std::size_t j = static_cast<std::size_t>(a);
    rhs[a] = (z[j + 2] - z[j + 1]) / h[j + 1] - (z[j + 1] - z[j]) / h[j];
    for (int b = std::max(0, a - 2); b <= std::min(k - 1, a + 2); ++b) {
      double v = 0.0;
      if (b == a) v += (h[j] + h[j + 1]) / 3.0;
      if (b == a + 1 || b == a - 1) v += h[std::max(a, b)] / 6.0;
      if (lambda > 0.0) {
        double qwq = 0.0;  // (Qᵀ W⁻¹ Q)_{ab}: rows shared by columns a and b
        for (std::size_t row = j; row <= j + 2; ++row) qwq += q(row, a) * q(row, b) / w[row];
        v += lambda * qwq;
      }
      if (v != 0.0) trip.emplace_back(a, b, v);
    }
  }
  Eigen::SparseMatrix<double> A(k, k);
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
  if (ldlt.info() != Eigen::Success) fail(p, 0, "the smoothing-spline system is singular");
  const Eigen::VectorXd gam = ldlt.solve(rhs);
  g_.assign(m, 0.0);
  for (int a = 0; a < k; ++a) g_[static_cast<std::size_t>(a) + 1] = gam[a];
  f_ = z;
  if (lambda > 0.0)
    for (std::size_t row = 0; row < m; ++row) {
      double qg = 0.0;
      for (int a = std::max(0, static_cast<int>(row) - 2);
           a <= std::min(k - 1, static_cast<int>(row)); ++a)
        qg += q(row, a) * gam[a];
      f_[row] -= lambda * qg / w[row];
    }

  // Bucket index: about 4 buckets per mean knot spacing.
  const double span = s_.back() - s_.front();
  const std::size_t nb = std::max<std::size_t>(16, 4 * m);
  db_ = span / static_cast<double>(nb);
  bucket_.resize(nb + 1);
  std::size_t i = 0;
  for (std::size_t b = 0; b <= nb; ++b) {
    const double x = s_.front() + db_ * static_cast<double>(b);
    while (i + 2 < m && s_[i + 1] <= x) ++i;
    bucket_[b] = i;
  }
}

std::size_t ProfileCurve::interval(double s) const {
  const double x = (s - s_.front()) / db_;
  std::size_t b = x <= 0.0 ? 0 : std::min(bucket_.size() - 1, static_cast<std::size_t>(x));
  std::size_t i = bucket_[b];
  while (i + 2 < s_.size() && s_[i + 1] <= s) ++i;
  return i;
}

CurvePoint ProfileCurve::at(double s) const {
  s = std::clamp(s, s_.front(), s_.back());
  const std::size_t i = interval(s);
  const double h = s_[i + 1] - s_[i];
  const double a = (s_[i + 1] - s) / h, b = 1.0 - a;
  CurvePoint c;
  c.z = a * f_[i] + b * f_[i + 1] +
        ((a * a * a - a) * g_[i] + (b * b * b - b) * g_[i + 1]) * h * h / 6.0;
  c.dz = (f_[i + 1] - f_[i]) / h - (3.0 * a * a - 1.0) / 6.0 * h * g_[i] +
         (3.0 * b * b - 1.0) / 6.0 * h * g_[i + 1];
  c.d2z = a * g_[i] + b * g_[i + 1];
  return c;
}

}  // namespace vdsim::contact
