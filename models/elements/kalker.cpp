// Kalker's linear creep coefficients C11, C22, C23 and the linear creep coefficients f11, f22,
// f23 built from them (shared/models/wheel_rail_elements.md §1).
//
// Source of the numbers: Kalker (1990), "Three-dimensional elastic bodies in rolling contact",
// Table E.3, as transcribed in wheel_rail_elements.md §1 (three significant digits; each cell
// holds ν = 0 / 0.25 / 0.5). Interpolation, as the spec prescribes:
//   - in g: linear between the rows g = 0.1 … 1.0 (g = a/b for a/b <= 1, g = b/a for a/b > 1;
//     the row g = 1 is the same in both tables, so a/b = 1 belongs to both and the result is
//     continuous there);
//   - in ν: 1/C quadratic through the three columns ν = 0, 0.25, 0.5 (Lagrange form). This is
//     done at the two bracketing rows first and the results are then interpolated linearly in
//     g, so that at any fixed ν the coefficient is exactly piecewise linear in g.
// At the table's nodes (g a row value, ν a column value) the tabulated cell is returned
// bit for bit: the row weights are exactly 0 or 1 there and the ν columns are taken as stored.
#include <cmath>
#include <sstream>

#include "core/errors.hpp"
#include "core/format.hpp"
#include "models/elements/creep.hpp"

namespace vdsim::elements {
namespace {

constexpr int kRows = 10;
// Row abscissae g. The same double literals as the table rows, so that g = 0.3 (say) hits the
// row with weight exactly 1.
constexpr double kG[kRows] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
constexpr double kNu[3] = {0.0, 0.25, 0.5};

// [row][coefficient C11, C22, C23][ν column 0, 0.25, 0.5]
using Table = double[kRows][3][3];

// a/b <= 1, g = a/b (Kalker 1990, Table E.3, upper half).
constexpr Table kTableAOverB = {
    {{2.51, 3.31, 4.85}, {2.51, 2.52, 2.53}, {.334, .473, .731}},  // g = 0.1
    {{2.59, 3.37, 4.81}, {2.59, 2.63, 2.66}, {.483, .603, .809}},  // 0.2
    {{2.68, 3.44, 4.80}, {2.68, 2.75, 2.81}, {.607, .715, .889}},  // 0.3
    {{2.78, 3.53, 4.82}, {2.78, 2.88, 2.98}, {.720, .823, .977}},  // 0.4
    {{2.88, 3.62, 4.83}, {2.88, 3.01, 3.14}, {.827, .929, 1.07}},  // 0.5
    {{2.98, 3.72, 4.91}, {2.98, 3.14, 3.31}, {.930, 1.03, 1.18}},  // 0.6
    {{3.09, 3.81, 4.97}, {3.09, 3.28, 3.48}, {1.03, 1.14, 1.29}},  // 0.7
    {{3.19, 3.91, 5.05}, {3.19, 3.41, 3.65}, {1.13, 1.25, 1.40}},  // 0.8
    {{3.29, 4.01, 5.12}, {3.29, 3.54, 3.82}, {1.23, 1.36, 1.51}},  // 0.9
    {{3.40, 4.12, 5.20}, {3.40, 3.67, 3.98}, {1.33, 1.47, 1.63}},  // 1.0
};

// a/b > 1, g = b/a (Kalker 1990, Table E.3, lower half).
constexpr Table kTableBOverA = {
    {{10.7, 11.7, 12.9}, {10.7, 12.8, 16.0}, {12.2, 14.6, 18.0}},  // g = 0.1
    {{6.96, 7.78, 8.82}, {6.96, 8.14, 9.79}, {5.72, 6.63, 7.89}},  // 0.2
    {{5.57, 6.34, 7.34}, {5.57, 6.40, 7.51}, {3.79, 4.32, 5.01}},  // 0.3
    {{4.84, 5.57, 6.57}, {4.84, 5.48, 6.31}, {2.88, 3.24, 3.70}},  // 0.4
    {{4.37, 5.10, 6.11}, {4.37, 4.90, 5.56}, {2.35, 2.62, 2.96}},  // 0.5
    {{4.06, 4.78, 5.80}, {4.06, 4.50, 5.04}, {2.01, 2.23, 2.50}},  // 0.6
    {{3.82, 4.54, 5.58}, {3.82, 4.21, 4.67}, {1.76, 1.95, 2.18}},  // 0.7
    {{3.65, 4.36, 5.42}, {3.65, 3.99, 4.39}, {1.58, 1.75, 1.94}},  // 0.8
    {{3.51, 4.22, 5.30}, {3.51, 3.81, 4.16}, {1.44, 1.59, 1.77}},  // 0.9
    {{3.40, 4.12, 5.20}, {3.40, 3.67, 3.98}, {1.33, 1.47, 1.63}},  // 1.0
};

// Below the first row the table is extended linearly from its first interval, but only down to
// this g: Kalker's coefficients for very elongated ellipses (b/a -> 0) grow without bound and a
// straight line soon misses them (at b/a = 0.0865 the DYTSI table of refdata/contact has
// C11 = 12.78 where this extension gives about 12.4, 3 % low). Beyond it we refuse.
constexpr double kMinG = 0.05;

// 1/C quadratic in ν through the three columns, C returned. At a column the stored value is
// returned as is (1/(1/C) need not round back to C).
double in_nu(const double (&c)[3], double nu) {
  for (int j = 0; j < 3; ++j)
    if (nu == kNu[j]) return c[j];
  double inv = 0.0;
  for (int j = 0; j < 3; ++j) {
    double l = 1.0;  // Lagrange basis polynomial L_j(ν)
    for (int k = 0; k < 3; ++k)
      if (k != j) l *= (nu - kNu[k]) / (kNu[j] - kNu[k]);
    inv += l / c[j];
  }
  return 1.0 / inv;
}

}  // namespace

KalkerCoefficients kalker_coefficients(double a_over_b, double poisson_ratio) {
  if (!(a_over_b > 0.0) || !std::isfinite(a_over_b))
    throw Error("kalker_coefficients: the semi-axis ratio a/b must be a positive number, got " +
                format_number(a_over_b) + ".");
  if (!(poisson_ratio >= 0.0 && poisson_ratio <= 0.5))
    throw Error("kalker_coefficients: the Poisson ratio nu must be in [0, 0.5], got " +
                format_number(poisson_ratio) + ".");
  const bool wide = a_over_b <= 1.0;  // a/b = 1 uses the first table; both rows g = 1 agree
  const double g = wide ? a_over_b : 1.0 / a_over_b;
  if (g < kMinG)
    throw Error("kalker_coefficients: the semi-axis ratio a/b = " + format_number(a_over_b) +
                " is outside the range of Kalker's table (0.1 <= a/b <= 10, extended to " +
                format_number(kMinG) + " <= a/b <= " + format_number(1.0 / kMinG) + ").");
  const Table& table = wide ? kTableAOverB : kTableBOverA;

  // Bracketing rows i, i+1 with kG[i] <= g <= kG[i+1]; below 0.1 the first interval is
  // extended (t < 0).
  int i = 0;
  while (i < kRows - 2 && g >= kG[i + 1]) ++i;
  const double t = (g - kG[i]) / (kG[i + 1] - kG[i]);  // exactly 0 or 1 at a row

  double out[3];
  for (int c = 0; c < 3; ++c) {
    const double lo = in_nu(table[i][c], poisson_ratio);
    const double hi = in_nu(table[i + 1][c], poisson_ratio);
    out[c] = (1.0 - t) * lo + t * hi;  // t = 1 gives 0*lo + hi = hi exactly
  }
  return {out[0], out[1], out[2]};
}

CreepCoefficients kalker_linear_coefficients(double a, double b, double shear_modulus,
                                             double poisson_ratio) {
  if (!(a > 0.0) || !std::isfinite(a))
    throw Error("kalker_linear_coefficients: the semi-axis a must be a positive length (m), got " +
                format_number(a) + ".");
  if (!(b > 0.0) || !std::isfinite(b))
    throw Error("kalker_linear_coefficients: the semi-axis b must be a positive length (m), got " +
                format_number(b) + ".");
  if (!(shear_modulus > 0.0) || !std::isfinite(shear_modulus))
    throw Error("kalker_linear_coefficients: the shear modulus G must be positive (Pa), got " +
                format_number(shear_modulus) + ".");
  const KalkerCoefficients c = kalker_coefficients(a / b, poisson_ratio);
  const double ab = a * b;  // m^2
  CreepCoefficients f;
  f.f11 = shear_modulus * ab * c.c11;                  // N
  f.f22 = shear_modulus * ab * c.c22;                  // N
  f.f23 = shear_modulus * ab * std::sqrt(ab) * c.c23;  // N*m, G (ab)^{3/2} C23
  f.f33 = 0.0;  // G (ab)^2 C33: C33 is not in the spec's table
  return f;
}

}  // namespace vdsim::elements
