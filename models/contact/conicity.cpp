// Equivalent conicity, two methods (definitions in conicity.hpp).
#include "models/contact/conicity.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/errors.hpp"

namespace vdsim::contact {
namespace {

struct Linear {
  const std::vector<double>& y;
  const std::vector<double>& v;
  double operator()(double x) const {
    const auto it = std::upper_bound(y.begin(), y.end(), x);
    std::size_t i = static_cast<std::size_t>(it - y.begin());
    i = std::clamp<std::size_t>(i, 1, y.size() - 1);
    const double w = (x - y[i - 1]) / (y[i] - y[i - 1]);
    return (1.0 - w) * v[i - 1] + w * v[i];
  }
};

void check(const std::vector<double>& y, const std::vector<double>& dr, double amp) {
  if (y.size() < 2 || dr.size() != y.size())
    throw Error("equivalent conicity: needs at least 2 samples of y and Δr of equal length.");
  for (std::size_t i = 1; i < y.size(); ++i)
    if (!(y[i] > y[i - 1])) throw Error("equivalent conicity: y must increase.");
  if (!(amp > 0.0) || -amp < y.front() - 1e-12 || amp > y.back() + 1e-12 || !std::isfinite(amp))
    throw Error("equivalent conicity: the amplitude " + std::to_string(amp * 1e3) +
                " mm is not inside the tabulated range of y (" + std::to_string(y.front() * 1e3) +
                " … " + std::to_string(y.back() * 1e3) + " mm).");
}

}  // namespace

double equivalent_conicity_harmonic(const std::vector<double>& y, const std::vector<double>& dr,
                                    double amp) {
  check(y, dr, amp);
  const Linear f{y, dr};
  constexpr int n = 4096;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double th = 2.0 * std::numbers::pi * k / n;
    sum += f(std::clamp(amp * std::sin(th), y.front(), y.back())) * std::sin(th);
  }
  const double integral = sum * 2.0 * std::numbers::pi / n;  // ∫ Δr sin θ dθ
  return integral / (2.0 * amp * std::numbers::pi);
}

double equivalent_conicity_kinematic(const std::vector<double>& y, const std::vector<double>& dr,
                                     double amp, double l, double r0) {
  check(y, dr, amp);
  if (!(l > 0.0) || !(r0 > 0.0)) throw Error("equivalent conicity: l and r0 must be > 0 m.");
  const Linear f{y, dr};
  const double c = 1.0 / (2.0 * l * r0);
  auto clampy = [&](double v) { return std::clamp(v, y.front(), y.back()); };
  // Linear estimate of the wavelength for the step: from method 1.
  const double t1 = std::max(equivalent_conicity_harmonic(y, dr, amp), 1e-4);
  const double lambda = 2.0 * std::numbers::pi * std::sqrt(l * r0 / t1);
  const double h = lambda / 4000.0;
  double Y = amp, P = 0.0, s = 0.0;
  int zeros = 0;
  for (long step = 0; step < 400000; ++step) {
    const double k1y = P, k1p = -c * f(clampy(Y));
    const double k2y = P + 0.5 * h * k1p, k2p = -c * f(clampy(Y + 0.5 * h * k1y));
    const double k3y = P + 0.5 * h * k2p, k3p = -c * f(clampy(Y + 0.5 * h * k2y));
    const double k4y = P + h * k3p, k4p = -c * f(clampy(Y + h * k3y));
    const double Yn = Y + h / 6.0 * (k1y + 2 * k2y + 2 * k3y + k4y);
    const double Pn = P + h / 6.0 * (k1p + 2 * k2p + 2 * k3p + k4p);
    if (step > 0 && ((P < 0.0 && Pn >= 0.0) || (P > 0.0 && Pn <= 0.0))) {
      if (++zeros == 2) {
        const double period = s + h * P / (P - Pn);
        return 4.0 * std::numbers::pi * std::numbers::pi * l * r0 / (period * period);
      }
    }
    Y = Yn, P = Pn, s += h;
  }
  throw Error(
      "equivalent conicity (kinematic): no period found within 100 wavelengths at "
      "amplitude " +
      std::to_string(amp * 1e3) + " mm (is Δr restoring?).");
}

}  // namespace vdsim::contact
