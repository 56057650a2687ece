// The 17-DOF tractor–semitrailer of Chapman 1971 (models/road/tractor_semitrailer.hpp):
// - M, C, K and the road forcing against a second derivation: numerically, from Chapman's
//   21-coordinate energy functions [3] and [6] (and D by analogy), the kingpin constraints [7]
//   and the ignorable coordinate [11] — for the Figure-10 data and for random asymmetric data;
// - the printed results of the program as it ran (MR = 0), through vdsim's generic solvers:
//   undamped natural frequencies (Fig. 11), damped eigenvalues (Fig. 12), steady-state response
//   coefficients (Fig. 14), maximum amplitudes (Figs. 15, 16);
// - the direct, vdsim-modal and Chapman reduced-equation ([38], ψᵀ(2λM + C)ψ = 1) solutions
//   against each other;
// - the intended model (MR = m6 m8/(m6 + m8)) against the as-run one;
// - whole-vehicle momentum balances on the outputs, and CVODE runs over the printed sinusoids
//   against the frequency-domain amplitudes.
// Printed tables: tests/data/chapman_*.csv (provenance in tests/data/README.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/frequency_response.hpp"
#include "analysis/linearise.hpp"
#include "analysis/modes.hpp"
#include "excitation/excitation.hpp"
#include "models/road/tractor_semitrailer.hpp"
#include "sim/simulation.hpp"
#include "support/compare.hpp"
#include "support/phasor.hpp"
#include "support/run_to_memory.hpp"

namespace vdsim {
namespace {

using test::fit_phasor;

using road::TractorSemitrailer;
using road::TractorSemitrailerParameters;
using TS = TractorSemitrailer;
constexpr double ft = road::chapman_units::ft;
constexpr double pi = std::numbers::pi;
constexpr int n = TS::num_coordinates;

// The printed case (Fig. 14 header, ROADIN): V = 88 ft/s, ωL = ωR = 50 rad/s, AL = AR = 0.0835 ft.
constexpr double kSpeed = 88 * ft, kOmega = 50.0, kAmplitude = 0.0835 * ft;

TractorSemitrailerParameters as_run() {
  TractorSemitrailerParameters p;  // defaults: Figure 10
  p.variant = TractorSemitrailerParameters::Variant::as_run;
  return p;
}

TractorSemitrailerParameters without_damping(TractorSemitrailerParameters p) {
  for (const auto& f : road::tractor_semitrailer_fields())
    if (std::string(f.unit) == "N*s/m") f.member(p) = 0.0;
  return p;
}

// ---------------------------------------------------------------------------------------------
// Printed tables.

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int col(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<int>(it - header.begin());
  }
  double num(std::size_t row, const std::string& name) const {
    return std::stod(rows.at(row).at(static_cast<std::size_t>(col(name))));
  }
  const std::string& str(std::size_t row, const std::string& name) const {
    return rows.at(row).at(static_cast<std::size_t>(col(name)));
  }
};

Csv read_csv(const std::string& file) {
  std::ifstream in(std::string(VDSIM_SOURCE_DIR) + "/tests/data/" + file);
  EXPECT_TRUE(in.good()) << file;
  Csv csv;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (csv.header.empty())
      csv.header = cells;
    else
      csv.rows.push_back(cells);
  }
  return csv;
}

// ---------------------------------------------------------------------------------------------
// Second derivation of [15]: Lagrange [1]–[2] applied numerically to Chapman's energy functions
// in his 21 original coordinates, eliminated by [7] and [11].

// The 21 coordinates of the Nomenclature: x1..x9, z1, z3, z5, θ1..θ5, φ2, φ4, ξ2, ξ4.
enum C21 {
  X1,
  X2,
  X3,
  X4,
  X5,
  X6,
  X7,
  X8,
  X9,
  Z1,
  Z3,
  Z5,
  T1,
  T2,
  T3,
  T4,
  T5,
  F2,
  F4,
  S2,
  S4,
  N21
};

// q (17, DEFINE order) → the 21 coordinates, by the kingpin constraints [7] and the ignorable
// coordinate [11] (x6 = m8/(m6 + m8) σ, σ = pφ2 − aξ2 − qφ4 + dξ4; the constant of integration
// is zero, [10]). Linear, so it maps velocities the same way.
Eigen::VectorXd to21(const TractorSemitrailerParameters& P, const Eigen::VectorXd& q, double m6) {
  const double a = P.tractor_cg_lateral_offset, b = P.tractor_cg_to_kingpin,
               d = P.trailer_cg_lateral_offset, e = P.trailer_cg_to_kingpin,
               p = P.tractor_cg_to_kingpin_height, qq = P.trailer_cg_to_kingpin_height;
  const double m8 = P.trailer_total_mass;
  Eigen::VectorXd X = Eigen::VectorXd::Zero(N21);
  X[X1] = q[TS::front_axle_z];
  X[X2] = q[TS::tractor_z];
  X[X3] = q[TS::rear_axle_z];
  X[X5] = q[TS::trailer_axle_z];
  X[X7] = q[TS::tractor_y];
  X[Z1] = q[TS::front_axle_y];
  X[Z3] = q[TS::rear_axle_y];
  X[Z5] = q[TS::trailer_axle_y];
  X[T1] = q[TS::front_axle_theta];
  X[T2] = q[TS::tractor_theta];
  X[T3] = q[TS::rear_axle_theta];
  X[T4] = q[TS::trailer_theta];
  X[T5] = q[TS::trailer_axle_theta];
  X[F2] = q[TS::tractor_phi];
  X[F4] = q[TS::trailer_phi];
  X[S2] = q[TS::tractor_psi];
  X[S4] = q[TS::trailer_psi];
  const double sigma = p * X[F2] - a * X[S2] - qq * X[F4] + d * X[S4];
  X[X6] = m8 / (m6 + m8) * sigma;                                  // [11]
  X[X8] = X[X6] - p * X[F2] + a * X[S2] + qq * X[F4] - d * X[S4];  // [7]
  X[X4] = X[X2] - b * X[F2] - a * X[T2] - e * X[F4] + d * X[T4];   // [7]
  X[X9] = X[X7] + b * X[S2] + p * X[T2] + e * X[S4] - qq * X[T4];  // [7]
  return X;
}

// Kinetic energy [3] in the 21 coordinates.
double kinetic21(const TractorSemitrailerParameters& P, const Eigen::VectorXd& v, double m6) {
  const double m[10] = {0,
                        P.front_axle_mass,
                        P.tractor_mass,
                        P.rear_axle_mass,
                        P.trailer_mass,
                        P.trailer_axle_mass,
                        m6,
                        P.tractor_lateral_mass,
                        P.trailer_total_mass,
                        P.trailer_lateral_mass};
  const int xs[10] = {0, X1, X2, X3, X4, X5, X6, X7, X8, X9};
  double T = 0;
  for (int i = 1; i <= 9; ++i) T += m[i] * v[xs[i]] * v[xs[i]];
  T += P.front_axle_mass * v[Z1] * v[Z1] + P.rear_axle_mass * v[Z3] * v[Z3] +
       P.trailer_axle_mass * v[Z5] * v[Z5];
  T += P.front_axle_roll_inertia * v[T1] * v[T1] + P.tractor_roll_inertia * v[T2] * v[T2] +
       P.rear_axle_roll_inertia * v[T3] * v[T3] + P.trailer_roll_inertia * v[T4] * v[T4] +
       P.trailer_axle_roll_inertia * v[T5] * v[T5];
  T += P.tractor_pitch_inertia * v[F2] * v[F2] + P.trailer_pitch_inertia * v[F4] * v[F4] +
       P.tractor_yaw_inertia * v[S2] * v[S2] + P.trailer_yaw_inertia * v[S4] * v[S4];
  T += -2 * P.tractor_roll_yaw_product * v[T2] * v[S2] -
       2 * P.tractor_roll_pitch_product * v[T2] * v[F2] -
       2 * P.tractor_yaw_pitch_product * v[S2] * v[F2] -
       2 * P.trailer_roll_yaw_product * v[T4] * v[S4] -
       2 * P.trailer_roll_pitch_product * v[T4] * v[F4] -
       2 * P.trailer_yaw_pitch_product * v[S4] * v[F4];
  return 0.5 * T;
}

// Potential energy [6] in the 21 coordinates (x = spring constants k1..k24; the dissipation
// function is the same form in the dampers and the velocities), road r = [L, R, L(t − τ1),
// R(t − τ1), L(t − τ2), R(t − τ2)].
double potential21(const TractorSemitrailerParameters& P, const std::vector<double>& k,
                   const Eigen::VectorXd& X, const Eigen::VectorXd& r) {
  const double a = P.tractor_cg_lateral_offset, c = P.tractor_cg_to_spring_plane,
               d = P.trailer_cg_lateral_offset, f = P.trailer_cg_to_spring_plane,
               g = P.tractor_cg_to_front_axle, h = P.tractor_cg_to_rear_axle,
               rr = P.trailer_cg_to_trailer_axle, s = P.tractor_spring_spacing,
               t = P.trailer_spring_spacing, u = P.axle_spring_half_spacing,
               v = P.axle_lateral_spring_height, w = P.tyre_half_spacing,
               y = P.tyre_lateral_spring_height;
  auto sq = [](double z) { return z * z; };
  double V = 0;
  V += k[7] * sq(X[X1] - w * X[T1] - r[0]) + k[13] * sq(X[Z1] + y * X[T1]) +
       k[8] * sq(X[X1] + w * X[T1] - r[1]) + k[14] * sq(X[Z1] + y * X[T1]);
  V += k[12] * sq(X[X5] + w * X[T5] - r[5]) + k[22] * sq(X[Z5] + y * X[T5]) +
       k[5] * sq(X[X4] - rr * X[F4] - (t + 2 * d) / 2 * X[T4] - X[X5] + u * X[T5]);
  V += k[20] * sq(X[X7] + h * X[S2] + c * X[T2] - X[Z3] + v * X[T3]) +
       k[11] * sq(X[X5] - w * X[T5] - r[4]) + k[21] * sq(X[Z5] + y * X[T5]);
  V += k[9] * sq(X[X3] - w * X[T3] - r[2]) + k[17] * sq(X[Z3] + y * X[T3]) +
       k[10] * sq(X[X3] + w * X[T3] - r[3]);
  V += k[1] * sq(X[X2] + g * X[F2] - (s + 2 * a) / 2 * X[T2] - X[X1] + u * X[T1]) +
       k[15] * sq(X[X7] - g * X[S2] + c * X[T2] - X[Z1] + v * X[T1]);
  V += k[2] * sq(X[X2] + g * X[F2] + (s - 2 * a) / 2 * X[T2] - X[X1] - u * X[T1]) +
       k[16] * sq(X[X7] - g * X[S2] + c * X[T2] - X[Z1] + v * X[T1]);
  V += k[19] * sq(X[X7] + h * X[S2] + c * X[T2] - X[Z3] + v * X[T3]) +
       k[4] * sq(X[X2] - h * X[F2] + (s - 2 * a) / 2 * X[T2] - X[X3] - u * X[T3]);
  V += k[23] * sq(X[X9] + rr * X[S4] + f * X[T4] - X[Z5] + v * X[T5]) +
       k[6] * sq(X[X4] - rr * X[F4] + (t - 2 * d) / 2 * X[T4] - X[X5] - u * X[T5]);
  V += k[18] * sq(X[Z3] + y * X[T3]) +
       k[3] * sq(X[X2] - h * X[F2] - (s + 2 * a) / 2 * X[T2] - X[X3] + u * X[T3]);
  V += k[24] * sq(X[X9] + rr * X[S4] + f * X[T4] - X[Z5] + v * X[T5]);
  return 0.5 * V;
}

// Hessian of a quadratic form F by polarization: H_ii = 2F(e_i), H_ij = F(e_i + e_j) − F(e_i) −
// F(e_j). Exact for a homogeneous quadratic up to round-off.
Matrix hessian(const std::function<double(const Eigen::VectorXd&)>& F, int size) {
  Matrix H(size, size);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(size);
  std::vector<double> Fi(static_cast<std::size_t>(size));
  for (int i = 0; i < size; ++i) {
    z.setZero();
    z[i] = 1;
    Fi[static_cast<std::size_t>(i)] = F(z);
    H(i, i) = 2 * Fi[static_cast<std::size_t>(i)];
  }
  for (int i = 0; i < size; ++i)
    for (int j = i + 1; j < size; ++j) {
      z.setZero();
      z[i] = 1;
      z[j] = 1;
      H(i, j) = H(j, i) = F(z) - Fi[static_cast<std::size_t>(i)] - Fi[static_cast<std::size_t>(j)];
    }
  return H;
}

struct Derived {
  Matrix M, C, K, Kr, Cr;
  Eigen::VectorXd kr_diag, cr_diag;  // the road-road diagonal of each Hessian (tyre constants)
};

// m6 = 0 reproduces the as-run model: it makes MR = m6 m8/(m6 + m8) = 0, and m6 enters nowhere
// else ([11] then puts x6 = σ, x8 = 0).
Derived derive(const TractorSemitrailerParameters& P) {
  const double m6 =
      P.variant == TractorSemitrailerParameters::Variant::as_run ? 0.0 : P.tractor_total_mass;
  Derived D;
  D.M = hessian([&](const Eigen::VectorXd& qd) { return kinetic21(P, to21(P, qd, m6), m6); }, n);
  auto split = [&](const std::vector<double>& x, Matrix& Q, Matrix& R, Eigen::VectorXd& rr) {
    const Matrix H = hessian(
        [&](const Eigen::VectorXd& z) {
          return potential21(P, x, to21(P, z.head(n), m6), z.tail(6));
        },
        n + 6);
    Q = H.topLeftCorner(n, n);
    R = -H.topRightCorner(n, 6);  // generalised force Q = −∂V/∂q = … + (−∂²V/∂q∂r) r
    rr = H.bottomRightCorner(6, 6).diagonal();
  };
  split(P.springs(), D.K, D.Kr, D.kr_diag);
  split(P.dampers(), D.C, D.Cr, D.cr_diag);
  return D;
}

// Round-off of the two assemblies: both sum products of the same data in a different order, and
// polarization subtracts F(e_i) + F(e_j) from F(e_i + e_j); each entry's error is a few ulps of
// the diagonal Hessian entries it is formed with, |H_ii| + |H_jj| (row_diag_i + col_diag_j).
// 1e-13 of that is ≈ 450 ulps.
void expect_matrix_roundoff(const Matrix& got, const Matrix& want, const Eigen::VectorXd& row_diag,
                            const Eigen::VectorXd& col_diag, const char* what) {
  ASSERT_EQ(got.rows(), want.rows());
  ASSERT_EQ(got.cols(), want.cols());
  for (int i = 0; i < got.rows(); ++i)
    for (int j = 0; j < got.cols(); ++j) {
      const double scale = std::abs(row_diag[i]) + std::abs(col_diag[j]);
      EXPECT_LE(std::abs(got(i, j) - want(i, j)), 1e-13 * scale + 1e-300)
          << what << "(" << i + 1 << "," << j + 1 << "): model " << got(i, j) << ", energy "
          << want(i, j);
    }
}

void expect_matrices_from_energy(const TractorSemitrailerParameters& p) {
  const TractorSemitrailer model(p, kSpeed);
  const Derived d = derive(p);
  const Eigen::VectorXd m = d.M.diagonal(), c = d.C.diagonal(), k = d.K.diagonal();
  expect_matrix_roundoff(model.mass_matrix(), d.M, m, m, "M");
  expect_matrix_roundoff(model.damping_matrix(), d.C, c, c, "C");
  expect_matrix_roundoff(model.stiffness_matrix(), d.K, k, k, "K");
  expect_matrix_roundoff(model.road_stiffness_matrix(), d.Kr, k, d.kr_diag, "Kr");
  expect_matrix_roundoff(model.road_damping_matrix(), d.Cr, c, d.cr_diag, "Cr");
}

TEST(TractorSemitrailerMatrices, Figure10DataEqualsEnergyFunctions) {
  TractorSemitrailerParameters p;  // intended model, MR = m6 m8/(m6 + m8)
  expect_matrices_from_energy(p);
  expect_matrices_from_energy(as_run());
}

// Random asymmetric data: every value of Figure 10 scaled by U(0.5, 1.5), left ≠ right, the CG
// offsets a, d and every product of inertia non-zero (products up to 20 % of √(I J), so M stays
// positive definite), the zero dampers made non-zero: every term of DEFINE is exercised.
TEST(TractorSemitrailerMatrices, RandomAsymmetricDataEqualsEnergyFunctions) {
  std::mt19937 rng(1971);
  std::uniform_real_distribution<double> U(0.5, 1.5), S(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    TractorSemitrailerParameters p;
    for (const auto& f : road::tractor_semitrailer_fields()) f.member(p) *= U(rng);
    for (const auto& f : road::tractor_semitrailer_fields())
      if (std::string(f.unit) == "N*s/m" && f.member(p) == 0.0)
        f.member(p) = 0.1 * road::chapman_units::damping * U(rng);
    p.tractor_cg_lateral_offset = 0.3 * S(rng);
    p.trailer_cg_lateral_offset = 0.3 * S(rng);
    auto prod = [&](double i1, double i2) { return 0.2 * S(rng) * std::sqrt(i1 * i2); };
    p.tractor_roll_yaw_product = prod(p.tractor_roll_inertia, p.tractor_yaw_inertia);
    p.tractor_roll_pitch_product = prod(p.tractor_roll_inertia, p.tractor_pitch_inertia);
    p.tractor_yaw_pitch_product = prod(p.tractor_yaw_inertia, p.tractor_pitch_inertia);
    p.trailer_roll_yaw_product = prod(p.trailer_roll_inertia, p.trailer_yaw_inertia);
    p.trailer_roll_pitch_product = prod(p.trailer_roll_inertia, p.trailer_pitch_inertia);
    p.trailer_yaw_pitch_product = prod(p.trailer_yaw_inertia, p.trailer_pitch_inertia);
    p.variant = trial % 2 == 1 ? TractorSemitrailerParameters::Variant::as_run
                               : TractorSemitrailerParameters::Variant::intended;
    SCOPED_TRACE("trial " + std::to_string(trial));
    expect_matrices_from_energy(p);
  }
}

// The first-order form the solvers see: linearise() (analytic A, central-difference B) against
// [18] built from the energy-derived matrices.
TEST(TractorSemitrailerMatrices, LinearisationIsTheStateSpaceFormOf15) {
  const auto p = as_run();
  const TractorSemitrailer model(p, kSpeed);
  const Linearisation lin =
      linearise(model, 0.0, Vector::Zero(2 * n), Vector::Zero(model.num_inputs()));
  const Derived d = derive(p);
  const Matrix Minv = d.M.inverse();
  Matrix A = Matrix::Zero(2 * n, 2 * n), B = Matrix::Zero(2 * n, 12);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -Minv * d.K;
  A.bottomRightCorner(n, n) = -Minv * d.C;
  B.bottomLeftCorner(n, 6) = Minv * d.Kr;
  B.bottomRightCorner(n, 6) = Minv * d.Cr;
  // Two inverses of M (LLT vs LU) and central differences of a linear f: round-off relative to
  // each row's largest entry, amplified by cond(M) ≈ 1e3; 1e-9 of the row leaves a wide margin.
  // Rows that vanish by the vehicle's symmetry (yaw rows of B) hold round-off of the solve,
  // relative to the column: a floor of 1e-12 of the column's largest entry.
  for (int i = 0; i < 2 * n; ++i) {
    const double ra = A.row(i).cwiseAbs().maxCoeff(), rb = B.row(i).cwiseAbs().maxCoeff();
    for (int j = 0; j < 2 * n; ++j)
      EXPECT_LE(std::abs(lin.A(i, j) - A(i, j)), 1e-9 * ra + 1e-12 * A.col(j).cwiseAbs().maxCoeff())
          << "A " << i << "," << j;
    for (int j = 0; j < 12; ++j)
      EXPECT_LE(std::abs(lin.B(i, j) - B(i, j)), 1e-9 * rb + 1e-12 * B.col(j).cwiseAbs().maxCoeff())
          << "B " << i << "," << j;
  }
}

TEST(TractorSemitrailer, InputsSeeTheRoadUnderEachAxle) {
  const TractorSemitrailer model(TractorSemitrailerParameters{}, kSpeed);
  const auto& in = model.input_layout();
  ASSERT_EQ(in.size(), 12u);
  // ROADIN: GH1 = g + h = 11.166 ft, GBER2 = g + b + e + r = 38.92 ft behind the front axle.
  const std::map<std::string, double> offsets = {
      {"front_axle", 0.0}, {"rear_axle", 11.166 * ft}, {"trailer_axle", 38.92 * ft}};
  for (const auto& [axle, off] : offsets)
    for (const char* side : {"left", "right"})
      for (const char* rate : {"", "_rate"}) {
        const auto& ch = in[in.index(axle + ".road_" + side + rate)];
        EXPECT_TRUE(test::close(ch.offset, off, 1e-14)) << ch.name;
        EXPECT_EQ(ch.source, side);
        EXPECT_EQ(ch.order, rate[0] ? 1 : 0);
      }
  EXPECT_EQ(model.state_layout()[0].name, "front_axle.z");
  EXPECT_EQ(model.state_layout()[n - 1].name, "trailer.psi");
  EXPECT_EQ(model.state_layout()[2 * n - 1].name, "trailer.psi_dot");
}

// ---------------------------------------------------------------------------------------------
// Figures 11 and 12: the eigenvalues of the program as it ran (MR = 0).

std::vector<Mode> modes(const TractorSemitrailer& m) {
  return modes_of(linearise(m, 0.0, Vector::Zero(2 * n), Vector::Zero(m.num_inputs())).A,
                  m.state_layout());
}

// Spec §4: IEEE double arithmetic against the IBM/360 program (single-precision DEFINE)
// reproduces the printed eigenvalues to a few parts in 1e6; 1e-5 relative is the acceptance.
constexpr double kEigenRtol = 1e-5;

TEST(ChapmanAsRun, Figure11UndampedNaturalFrequencies) {
  const Csv fig = read_csv("chapman_fig11_undamped_frequencies.csv");
  ASSERT_EQ(fig.rows.size(), 17u);
  const TractorSemitrailer model(without_damping(as_run()), kSpeed);
  std::vector<double> w;
  for (const Mode& m : modes(model)) w.push_back(std::abs(m.eigenvalue));  // rad/s
  ASSERT_EQ(w.size(), 17u);
  std::sort(w.begin(), w.end());
  double worst = 0;
  for (std::size_t i = 0; i < 17; ++i) {
    const double printed = fig.num(i, "omega_rad_per_s");
    EXPECT_TRUE(test::close(w[i], printed, kEigenRtol)) << "Fig. 11 row " << i + 1;
    worst = std::max(worst, std::abs(w[i] - printed) / printed);
  }
  RecordProperty("worst_relative_deviation", std::to_string(worst));
  std::cout << "Fig. 11: largest relative deviation " << worst << "\n";
}

TEST(ChapmanAsRun, Figure12DampedEigenvalues) {
  const Csv fig = read_csv("chapman_fig12_damped_eigenvalues.csv");
  ASSERT_EQ(fig.rows.size(), 34u);
  const TractorSemitrailer model(as_run(), kSpeed);
  std::vector<std::complex<double>> ev;
  for (const Mode& m : modes(model)) ev.push_back(m.eigenvalue);  // Im >= 0, one per pair
  ASSERT_EQ(ev.size(), 17u);
  double worst_re = 0, worst_im = 0;
  for (std::size_t r = 0; r < 34; ++r) {
    const std::complex<double> printed(fig.num(r, "real_per_s"), fig.num(r, "imag_per_s"));
    // Match the conjugate member with Im >= 0 to the nearest computed eigenvalue.
    const std::complex<double> want(printed.real(), std::abs(printed.imag()));
    const auto it = std::min_element(ev.begin(), ev.end(), [&](auto x, auto y) {
      return std::abs(x - want) < std::abs(y - want);
    });
    EXPECT_TRUE(test::close(it->real(), want.real(), kEigenRtol)) << "Fig. 12 row " << r + 1;
    EXPECT_TRUE(test::close(it->imag(), want.imag(), kEigenRtol)) << "Fig. 12 row " << r + 1;
    worst_re = std::max(worst_re, std::abs(it->real() - want.real()) / std::abs(want.real()));
    worst_im = std::max(worst_im, std::abs(it->imag() - want.imag()) / std::abs(want.imag()));
  }
  std::cout << "Fig. 12: largest relative deviation, real parts " << worst_re
            << ", imaginary parts " << worst_im << "\n";
  // Every computed eigenvalue was matched by a distinct printed pair (none used twice).
  std::vector<std::complex<double>> sorted = ev;
  std::sort(sorted.begin(), sorted.end(), [](auto x, auto y) { return x.imag() < y.imag(); });
  for (std::size_t k = 0; k < 17; ++k)
    EXPECT_TRUE(test::close(sorted[k].imag(), fig.num(2 * k, "imag_per_s"), kEigenRtol));
}

// ---------------------------------------------------------------------------------------------
// Figures 14–16: the steady-state response to the printed sinusoids.

// Phasor of each state (x(t) = Re[X e^{jωt}]) for L(t) = AL sin ωt alone (side "left") or
// R(t) = AR sin(ωt − BT) alone ("right"): the channel's unit input vector (with each axle's delay
// offset/V) times the phasor of A sin(ωt − β), −jA e^{−jβ}.
Eigen::VectorXcd road_input(const Model& m, const std::string& side, double amplitude,
                            double beta = 0.0) {
  return excitation_vector(m.input_layout(), side, kOmega, m.speed()) *
         (cplx(0, -amplitude) * std::polar(1.0, -beta));
}

Linearisation lin0(const Model& m) {
  return linearise(m, 0.0, Vector::Zero(m.num_states()), Vector::Zero(m.num_inputs()));
}

// Chapman's reduced-equation method (Chapter IV, [17]–[38]), written out independently of
// vdsim's ModalSolver: eigenvectors v = [ψ; λψ] of D normalised by vᵀ[[C, M], [M, 0]]v =
// ψᵀ(2λM + C)ψ = 1 ([30]–[31]), then X = Σ ψ ψᵀ Q / (jω − λ) over all 2n modes ([38]).
Eigen::VectorXcd reduced_equation_response(const TractorSemitrailer& m, const Matrix& A,
                                           const Eigen::VectorXcd& Q, double w) {
  Eigen::EigenSolver<Matrix> es(A, true);
  const Eigen::VectorXcd lam = es.eigenvalues();
  const Eigen::MatrixXcd V = es.eigenvectors();
  const Eigen::MatrixXcd M = m.mass_matrix().cast<cplx>(), C = m.damping_matrix().cast<cplx>();
  Eigen::VectorXcd X = Eigen::VectorXcd::Zero(n);
  for (Eigen::Index k = 0; k < lam.size(); ++k) {
    Eigen::VectorXcd psi = V.col(k).head(n);
    const cplx norm = (psi.transpose() * (2.0 * lam[k] * M + C) * psi)(0, 0);
    psi /= std::sqrt(norm);
    X += psi * (psi.transpose() * Q)(0, 0) / (cplx(0, w) - lam[k]);
  }
  return X;
}

TEST(ChapmanAsRun, DirectModalAndReducedEquationSolutionsAgree) {
  const TractorSemitrailer model(as_run(), kSpeed);
  const Linearisation lin = lin0(model);
  const ModalSolver modal(lin);
  ASSERT_LT(modal.condition(), 1e6);
  for (const char* side : {"left", "right"}) {
    const Eigen::VectorXcd u = road_input(model, side, kAmplitude);
    const SteadyState d = steady_state_direct(lin, u, kOmega), q = modal.solve(u, kOmega);
    // Q of [15]: the generalised road force phasor, Kr r + Cr ṙ with ṙ = jω r.
    const Eigen::VectorXcd r = u.head(6);
    const Eigen::VectorXcd Q = model.road_stiffness_matrix().cast<cplx>() * r +
                               cplx(0, kOmega) * (model.road_damping_matrix().cast<cplx>() * r);
    const Eigen::VectorXcd ch = reduced_equation_response(model, lin.A, Q, kOmega);
    // Three exact solutions of one linear system: they differ by round-off amplified by the
    // eigenvector condition number (< 1e6 checked above, ~1e2 in practice), well inside 1e-9
    // of the largest response component.
    const double scale = d.states.head(n).cwiseAbs().maxCoeff();
    for (int i = 0; i < 2 * n; ++i)
      EXPECT_LE(std::abs(d.states[i] - q.states[i]), 1e-9 * scale * (i < n ? 1 : kOmega))
          << side << " " << model.state_layout()[i].name;
    for (int i = 0; i < n; ++i)
      EXPECT_LE(std::abs(d.states[i] - ch[i]), 1e-9 * scale)
          << side << " " << model.state_layout()[i].name << " (reduced equation)";
  }
}

TEST(ChapmanAsRun, Figure14ResponseCoefficients) {
  const Csv fig = read_csv("chapman_fig14_response.csv");
  ASSERT_EQ(fig.rows.size(), 17u);
  const TractorSemitrailer model(as_run(), kSpeed);
  const Linearisation lin = lin0(model);
  const ModalSolver modal(lin);
  const Eigen::VectorXcd uL = road_input(model, "left", kAmplitude),
                         uR = road_input(model, "right", kAmplitude);
  for (int method = 0; method < 2; ++method) {
    const SteadyState L = method ? modal.solve(uL, kOmega) : steady_state_direct(lin, uL, kOmega);
    const SteadyState R = method ? modal.solve(uR, kOmega) : steady_state_direct(lin, uR, kOmega);
    double largest = 0;
    for (std::size_t i = 0; i < 17; ++i)
      for (const char* c : {"A", "B", "C", "D"})
        largest = std::max(largest, std::abs(fig.num(i, c)));
    double worst = 0;
    for (std::size_t i = 0; i < 17; ++i) {
      const int s = static_cast<int>(model.state_layout().index(fig.str(i, "coordinate")));
      ASSERT_EQ(s, static_cast<int>(i)) << "Fig. 14 rows are in DEFINE order";
      // RIDE prints conj(X) = A + jB: x(t) = A cos ωt + B sin ωt (lengths in ft, angles rad).
      const double to_print = model.state_layout()[s].unit == "rad" ? 1.0 : 1.0 / ft;
      const double got[4] = {L.states[s].real(), -L.states[s].imag(), R.states[s].real(),
                             -R.states[s].imag()};
      const char* cols[4] = {"A", "B", "C", "D"};
      for (int c = 0; c < 4; ++c) {
        const double printed = fig.num(i, cols[c]);
        const double ours = got[c] * to_print;
        // Acceptance: 1e-4 relative per coefficient, or 1e-5 of the largest entry (0.1067 ft):
        // the printed values carry the single-precision DEFINE's errors (spec §4).
        EXPECT_TRUE(test::close(ours, printed, 1e-4, 1e-5 * largest))
            << (method ? "modal " : "direct ") << fig.str(i, "coordinate") << " " << cols[c];
        worst = std::max(worst, std::abs(ours - printed) / std::abs(printed));
      }
    }
    if (method == 0) std::cout << "Fig. 14: largest relative deviation " << worst << "\n";
  }
}

TEST(ChapmanAsRun, Figures15And16MaximumAmplitudes) {
  const Csv fig = read_csv("chapman_fig15_amplitudes.csv");
  ASSERT_EQ(fig.rows.size(), 17u);
  const TractorSemitrailer model(as_run(), kSpeed);
  const Linearisation lin = lin0(model);
  const ModalSolver modal(lin);
  const Eigen::VectorXcd u =
      road_input(model, "left", kAmplitude) + road_input(model, "right", kAmplitude);
  const SteadyState fig15 = modal.solve(u, kOmega);               // reduced-equation program
  const SteadyState fig16 = steady_state_direct(lin, u, kOmega);  // undetermined coefficients
  double largest = 0;
  for (int i = 0; i < n; ++i) largest = std::max(largest, std::abs(fig16.states[i]));
  for (std::size_t r = 0; r < 17; ++r) {
    const int s = static_cast<int>(model.state_layout().index(fig.str(r, "coordinate")));
    const double to_print = model.state_layout()[s].unit == "rad" ? 1.0 : 1.0 / ft;
    for (int method = 0; method < 2; ++method) {
      const double amp =
          std::abs((method ? fig16 : fig15).states[s]) * to_print;  // |X_L + X_R| (WEQULZ)
      const double printed = fig.num(r, method ? "fig16" : "fig15");
      if (fig.num(r, "compare") == 1) {
        // 1PD10.2: three significant digits; ours must round to the printed value.
        const double ulp = std::pow(10.0, std::floor(std::log10(printed)) - 2);
        EXPECT_LE(std::abs(amp - printed), 0.5 * ulp)
            << fig.str(r, "coordinate") << (method ? " Fig. 16" : " Fig. 15") << ": " << amp;
      } else {
        // In-phase forcing of a symmetric vehicle leaves the lateral coordinates at rest: the
        // printed 1e-14…7e-12 ft are round-off of the 1971 arithmetic (Fig. 16 prints 0.0).
        // Ours must be as negligible, below 1e-10 of the largest amplitude.
        EXPECT_LE(amp / to_print, 1e-10 * largest) << fig.str(r, "coordinate");
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The intended model (MR = m6 m8/(m6 + m8)) against the as-run one.

TEST(ChapmanIntended, MrAddsTheIgnorableCoordinateInertia) {
  const TractorSemitrailerParameters intended;
  const TractorSemitrailer a(intended, kSpeed), b(as_run(), kSpeed);
  const double MR = intended.tractor_total_mass * intended.trailer_total_mass /
                    (intended.tractor_total_mass + intended.trailer_total_mass);
  // MR in the thesis's units: 0.4558·1.837/(0.4558 + 1.837) = 0.365189 kip s²/ft (spec §4).
  EXPECT_TRUE(test::close(MR / road::chapman_units::mass, 0.365189, 2e-6));
  // [12]: M(intended) − M(as run) = MR σσᵀ, σ = ∂(pφ̇2 − aξ̇2 − qφ̇4 + dξ̇4)/∂q̇.
  Eigen::VectorXd sigma = Eigen::VectorXd::Zero(n);
  sigma[TS::tractor_phi] = intended.tractor_cg_to_kingpin_height;
  sigma[TS::tractor_psi] = -intended.tractor_cg_lateral_offset;
  sigma[TS::trailer_phi] = -intended.trailer_cg_to_kingpin_height;
  sigma[TS::trailer_psi] = intended.trailer_cg_lateral_offset;
  const Matrix dM = a.mass_matrix() - b.mass_matrix() - MR * sigma * sigma.transpose();
  EXPECT_LE(dM.cwiseAbs().maxCoeff(), 1e-12 * a.mass_matrix().cwiseAbs().maxCoeff());
  EXPECT_EQ(a.stiffness_matrix(), b.stiffness_matrix());
  EXPECT_EQ(a.damping_matrix(), b.damping_matrix());
}

// With a = d = 0 the MR term couples only the pitches, so the 11 lateral/roll/yaw frequencies
// are unchanged and the 6 vertical/pitch ones move (spec §4: by up to 2.7 %).
TEST(ChapmanIntended, OnlyTheVerticalPitchFrequenciesMove) {
  const TractorSemitrailer a(without_damping(TractorSemitrailerParameters{}), kSpeed),
      b(without_damping(as_run()), kSpeed);
  const auto ma = modes(a), mb = modes(b);
  ASSERT_EQ(ma.size(), 17u);
  ASSERT_EQ(mb.size(), 17u);
  auto vertical = [](const Mode& m) {
    // Share of the vertical/pitch coordinates in the (scaled) shape.
    double v = 0, all = 0;
    for (int i = 0; i < 2 * n; ++i) {
      const double s = std::norm(m.shape[i]);
      const int c = i % n;
      all += s;
      if (c <= TS::trailer_axle_z || c == TS::tractor_phi || c == TS::trailer_phi) v += s;
    }
    return v / all;
  };
  int moved = 0;
  double worst = 0;
  std::ostringstream table;
  for (const Mode& x : mb) {
    const bool vert = vertical(x) > 0.5;
    EXPECT_TRUE(vertical(x) > 1 - 1e-9 || vertical(x) < 1e-9) << "modes decouple";
    // The intended mode of the same family nearest in frequency.
    const Mode* best = nullptr;
    for (const Mode& y : ma)
      if ((vertical(y) > 0.5) == vert &&
          (!best || std::abs(y.frequency_hz - x.frequency_hz) <
                        std::abs(best->frequency_hz - x.frequency_hz)))
        best = &y;
    ASSERT_NE(best, nullptr);
    const double dev = best->frequency_hz / x.frequency_hz - 1;
    table << "  " << x.frequency_hz * 2 * pi << " -> " << best->frequency_hz * 2 * pi << " rad/s ("
          << dev * 100 << " %)" << (vert ? " vertical/pitch" : "") << "\n";
    if (vert) {
      ++moved;
      worst = std::max(worst, std::abs(dev));
    } else {
      EXPECT_LE(std::abs(dev), 1e-10) << "lateral mode at " << x.frequency_hz << " Hz";
    }
  }
  EXPECT_EQ(moved, 6);
  EXPECT_NEAR(worst, 0.027, 0.0005) << table.str();  // spec §4: "by up to 2.7 %"
  std::cout << "as run -> intended undamped frequencies:\n" << table.str();
}

// ---------------------------------------------------------------------------------------------
// Outputs.

// Random state and inputs, the outputs and the derivatives at them.
struct Sample {
  Vector x, u, xdot, y;
};
Sample sample(const TractorSemitrailer& m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  Sample s{Vector(2 * n), Vector(12), Vector(2 * n), Vector(m.num_outputs())};
  for (int i = 0; i < 2 * n; ++i) s.x[i] = 0.01 * U(rng);
  for (int i = 0; i < 12; ++i) s.u[i] = 0.01 * U(rng);
  Workspace ws = m.make_workspace();
  m.derivatives(0.0, s.x, s.u, s.xdot, ws);
  m.outputs(0.0, s.x, s.u, s.y, ws);
  return s;
}

// Newton for the whole vehicle: the tyre forces are the only external forces, so their sum
// equals the rate of change of momentum of all bodies, vertically (masses m1…m5, the trailer's
// vertical acceleration ẍ4 from [7]) and transversely (m1, m3, m5 laterally, m7, m9 with ẍ9).
TEST(TractorSemitrailerOutputs, TyreForcesBalanceTheMomentumOfTheVehicle) {
  TractorSemitrailerParameters p;
  p.tractor_cg_lateral_offset = 0.05;
  p.trailer_cg_lateral_offset = -0.08;
  p.rear_tyre_stiffness_right *= 1.3;
  p.trailer_suspension_damping_left *= 0.7;
  const TractorSemitrailer m(p, kSpeed);
  const Sample s = sample(m, 7);
  const auto& out = m.output_layout();
  auto y = [&](const std::string& name) { return s.y[static_cast<int>(out.index(name))]; };
  auto acc = [&](int c) { return s.xdot[n + c]; };
  double Fz = 0, Fy = 0, Fmax = 0;
  for (const char* ax : {"front_axle", "rear_axle", "trailer_axle"})
    for (const char* side : {"left", "right"}) {
      Fz += y(std::string(ax) + ".dynamic_tyre_force_" + side);
      Fy += y(std::string(ax) + ".tyre_lateral_force_" + side);
      Fmax = std::max({Fmax, std::abs(y(std::string(ax) + ".dynamic_tyre_force_" + side)),
                       std::abs(y(std::string(ax) + ".tyre_lateral_force_" + side))});
    }
  const double pz = p.front_axle_mass * acc(TS::front_axle_z) +
                    p.tractor_mass * acc(TS::tractor_z) + p.rear_axle_mass * acc(TS::rear_axle_z) +
                    p.trailer_mass * y("trailer.accel_z") +
                    p.trailer_axle_mass * acc(TS::trailer_axle_z);
  const double py =
      p.front_axle_mass * acc(TS::front_axle_y) + p.rear_axle_mass * acc(TS::rear_axle_y) +
      p.trailer_axle_mass * acc(TS::trailer_axle_y) + p.tractor_lateral_mass * acc(TS::tractor_y) +
      p.trailer_lateral_mass * y("trailer.accel_y");
  // Internal forces cancel exactly in exact arithmetic; round-off is a few ulps of the largest
  // force summed (the suspension forces are of the order of the tyre forces).
  EXPECT_TRUE(test::close(Fz, pz, 0, 1e-11 * Fmax)) << "vertical";
  EXPECT_TRUE(test::close(Fy, py, 0, 1e-11 * Fmax)) << "lateral";
}

TEST(TractorSemitrailerOutputs, DefinitionsFromCoordinates) {
  const TractorSemitrailerParameters p;
  const TractorSemitrailer m(p, kSpeed);
  const Sample s = sample(m, 11);
  const auto& out = m.output_layout();
  auto y = [&](const std::string& name) { return s.y[static_cast<int>(out.index(name))]; };
  auto q = [&](int c) { return s.x[c]; };
  auto qd = [&](int c) { return s.x[n + c]; };
  auto acc = [&](int c) { return s.xdot[n + c]; };
  const double w = p.tyre_half_spacing, u = p.axle_spring_half_spacing,
               half_s = p.tractor_spring_spacing / 2, g = p.tractor_cg_to_front_axle;
  // Front left tyre, k7 [x1 − wθ1 − L(t)] of [13]: the force is positive in compression.
  const double defl = q(TS::front_axle_z) - w * q(TS::front_axle_theta) - s.u[TS::front_left];
  const double rate = qd(TS::front_axle_z) - w * qd(TS::front_axle_theta) - s.u[6 + TS::front_left];
  EXPECT_TRUE(test::close(y("front_axle.dynamic_tyre_force_left"),
                          -(p.front_tyre_stiffness_left * defl + p.front_tyre_damping_left * rate),
                          1e-13));
  // The total adds the static load; the axle's force is the sum of its two tyres'.
  EXPECT_TRUE(test::close(
      y("front_axle.tyre_force_left"),
      m.static_loads().tyre[TS::front_left] + y("front_axle.dynamic_tyre_force_left"), 1e-13));
  EXPECT_TRUE(test::close(y("rear_axle.tyre_force"),
                          y("rear_axle.tyre_force_left") + y("rear_axle.tyre_force_right"), 1e-13));
  // Front right suspension, k2 [x2 − x1 − uθ1 + θ2 (s − 2a)/2 + gφ2] (a = 0 here).
  EXPECT_TRUE(test::close(y("front_axle.suspension_travel_right"),
                          q(TS::tractor_z) - q(TS::front_axle_z) - u * q(TS::front_axle_theta) +
                              half_s * q(TS::tractor_theta) + g * q(TS::tractor_phi),
                          1e-13));
  // Vertical accelerations at points, eq. [5]: r̄_y = r_x φ − r_z θ.
  EXPECT_TRUE(test::close(y("tractor.accel_z"), acc(TS::tractor_z), 1e-13));
  EXPECT_TRUE(test::close(
      y("cab_floor.accel_z"),
      acc(TS::tractor_z) + p.cab_floor_ahead_of_tractor_cg * acc(TS::tractor_phi), 1e-12));
  const double b = p.tractor_cg_to_kingpin, lt = p.trailer_floor_behind_kingpin;
  EXPECT_TRUE(test::close(y("trailer_floor.accel_z"),
                          acc(TS::tractor_z) - b * acc(TS::tractor_phi) - lt * acc(TS::trailer_phi),
                          1e-12));
  EXPECT_TRUE(test::close(
      y("trailer.z"),
      q(TS::tractor_z) - b * q(TS::tractor_phi) - p.trailer_cg_to_kingpin * q(TS::trailer_phi),
      1e-13));
}

// Rigid heave on a uniformly raised road stores no energy: an equilibrium with zero forces.
TEST(TractorSemitrailerOutputs, RigidHeaveOnARaisedRoadIsAnEquilibrium) {
  const TractorSemitrailer m(TractorSemitrailerParameters{}, kSpeed);
  Vector x = Vector::Zero(2 * n), u = Vector::Zero(12), xdot(2 * n), y(m.num_outputs());
  const double dz = 0.02;
  for (int c : {TS::front_axle_z, TS::tractor_z, TS::rear_axle_z, TS::trailer_axle_z}) x[c] = dz;
  u.head(6).setConstant(dz);
  Workspace ws = m.make_workspace();
  m.derivatives(0.0, x, u, xdot, ws);
  m.outputs(0.0, x, u, y, ws);
  // Forces ~ k·dz ≈ 6e4 N cancel to round-off; accelerations ≈ force/mass.
  EXPECT_LE(xdot.cwiseAbs().maxCoeff(), 1e-9);
  const auto& out = m.output_layout();
  const auto& W = m.static_loads();
  std::map<std::string, double> totals;  // the total tyre forces stay at the static loads
  for (int ax = 0; ax < 3; ++ax) {
    const std::string a = TS::axle_name(ax);
    totals[a + ".tyre_force_left"] = W.tyre[2 * ax];
    totals[a + ".tyre_force_right"] = W.tyre[2 * ax + 1];
    totals[a + ".tyre_force"] = W.axle(ax);
  }
  for (int i = 0; i < m.num_outputs(); ++i) {
    const std::string& name = out[static_cast<std::size_t>(i)].name;
    const double want = name == "trailer.z" ? dz : totals.count(name) ? totals[name] : 0.0;
    EXPECT_NEAR(y[i], want, out[static_cast<std::size_t>(i)].unit == "N" ? 1e-7 : 1e-9)
        << out[static_cast<std::size_t>(i)].name;
  }
}

TEST(TractorSemitrailer, InvalidParametersAreReportedByKey) {
  TractorSemitrailerParameters p;
  p.trailer_mass = -1;
  p.front_tyre_damping_right = -2;
  p.tractor_cg_to_rear_axle = NAN;
  const auto issues = p.validate();
  std::vector<std::string> keys;
  for (const auto& i : issues) keys.push_back(i.key);
  for (const char* k : {"trailer_mass", "front_tyre_damping_right", "tractor_cg_to_rear_axle"})
    EXPECT_NE(std::find(keys.begin(), keys.end(), k), keys.end()) << k;
  EXPECT_EQ(issues.size(), 3u);
  EXPECT_THROW(TractorSemitrailer(p, kSpeed), Error);
  EXPECT_THROW(TractorSemitrailer(TractorSemitrailerParameters{}, 0.0), Error);
  EXPECT_TRUE(TractorSemitrailerParameters{}.validate().empty());
}

// ---------------------------------------------------------------------------------------------
// Time domain against frequency domain.

// Runs the model over L = A sin(ωt), R = A sin(ωt − β) from x0 to t0 + 20 periods and compares
// every state's phasor over the last 20 periods with the frequency-domain solution.
void expect_run_matches_steady_state(const TractorSemitrailer& m, double beta, bool start_on_it,
                                     double t0) {
  const Linearisation lin = lin0(m);
  const double V = m.speed(), wavelength = 2 * pi * V / kOmega, period = 2 * pi / kOmega;
  const SteadyState fd = steady_state_direct(
      lin, road_input(m, "left", kAmplitude) + road_input(m, "right", kAmplitude, beta), kOmega);
  Excitation road(V);
  road.set("left", std::make_shared<Sinusoid>(kAmplitude, wavelength, 0.0));
  road.set("right", std::make_shared<Sinusoid>(kAmplitude, wavelength, -beta));
  Vector x0 = Vector::Zero(2 * n);
  if (start_on_it) x0 = fd.states.real();  // x(0) = Re X
  SimulationSettings s;
  t0 = std::ceil(t0 / period) * period;
  s.t_end = t0 + 20 * period;
  s.output_interval = period / 50;
  s.cvode.rtol = 1e-10;
  s.cvode.atol_factor = 1e-10;
  test::MemoryRecorder rec;
  simulate(m, road, x0, s, rec, {});
  ASSERT_EQ(rec.summary.status, RunStatus::completed) << rec.summary.stop_reason;
  const double scale = fd.states.head(n).cwiseAbs().maxCoeff();
  for (int i = 0; i < 2 * n; ++i) {
    const cplx td = fit_phasor(rec.t, rec.state(i), kOmega, t0);
    // 0.5 % of the component (the acceptance), with a floor of 1e-6 of the largest component
    // (× ω for velocities) for components the forcing barely moves.
    const double floor = 1e-6 * scale * (i < n ? 1.0 : kOmega);
    EXPECT_LE(std::abs(td - fd.states[i]), 5e-3 * std::abs(fd.states[i]) + floor)
        << m.state_layout()[i].name << ": time domain " << td << " vs frequency domain "
        << fd.states[i];
  }
}

// The printed case from rest: in-phase forcing excites only the vertical/pitch modes (the
// lateral ones stay at rest), whose slowest decays at σ ≈ −0.187 1/s (the 14.68 rad/s pair of
// Fig. 12); running to 14/|σ| ≈ 75 s leaves e^{-14} ≈ 1e-6 of the transient, far below 0.5 %.
TEST(ChapmanTimeDomain, CvodeOverThePrintedSinusoidsSettlesToFigure14) {
  const TractorSemitrailer m(as_run(), kSpeed);
  double sigma = -INFINITY;
  for (const Mode& md : modes(m))
    if (std::abs(md.shape.head(n)[TS::tractor_z]) + std::abs(md.shape.head(n)[TS::trailer_phi]) >
        1e-6)
      sigma = std::max(sigma, md.eigenvalue.real());
  ASSERT_LT(sigma, -0.1);
  expect_run_matches_steady_state(m, 0.0, false, 14.0 / -sigma);
}

// A phased road (β = π/2, Chapman's recommended study) excites the lightly damped lateral modes
// (σ ≈ −0.007 1/s: a run from rest would need hours to settle), so the run starts on the
// frequency-domain steady state and must stay on it: any error in the axle delays or the side
// phases of either solution would start a transient of the size of the error.
TEST(ChapmanTimeDomain, PhasedRoadRunStaysOnTheSteadyState) {
  expect_run_matches_steady_state(TractorSemitrailer(TractorSemitrailerParameters{}, kSpeed),
                                  pi / 2, true, 0.0);
}

}  // namespace
}  // namespace vdsim
