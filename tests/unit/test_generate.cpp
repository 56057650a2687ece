// Synthetic profiles from spectra: the FFT, Parseval, variance and Welch PSD of generated
// samples against their targets (tolerances from the statistics, derived beside each test),
// seeds, left/right coherence, grid vs exact evaluation, and the band-pass.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "core/errors.hpp"
#include "excitation/fft.hpp"
#include "excitation/generate.hpp"
#include "support/compare.hpp"

namespace vdsim {
namespace {

constexpr double pi = std::numbers::pi;

RandomProfileSpec spec_of(std::shared_ptr<const Spectrum> S, double lambda_min, double lambda_max,
                          double length, double dx, GenerationMethod m,
                          unsigned long long seed = 1) {
  RandomProfileSpec s;
  s.spectrum = std::move(S);
  s.Omega_min = 2 * pi / lambda_max;
  s.Omega_max = 2 * pi / lambda_min;
  s.length = length;
  s.dx = dx;
  s.method = m;
  s.seed = seed;
  return s;
}

// The grid values of a generated profile: one transform (GridProfile) or, beyond
// kSingleTransformPoints (the 200 km cases below), made in blocks (BlockedProfile).
std::vector<double> values_of(const std::shared_ptr<const Profile>& p) {
  if (const auto* g = dynamic_cast<const GridProfile*>(p.get())) return g->values();
  if (const auto* b = dynamic_cast<const BlockedProfile*>(p.get()))
    return b->values(0, b->points() - 1);
  throw Error("not a grid profile");
}

double mean_square(const std::vector<double>& z) {
  double ms = 0;
  for (double v : z) ms += v * v;
  return ms / static_cast<double>(z.size());
}

TEST(Fft, MatchesTheDirectSumAndInverts) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  const std::size_t n = 64;
  std::vector<Complex> a(n), X;
  for (auto& v : a) v = Complex(g(rng), g(rng));
  X = a;
  fft(X);
  for (std::size_t k = 0; k < n; ++k) {
    Complex d(0, 0);
    for (std::size_t m = 0; m < n; ++m)
      d += a[m] * std::polar(1.0, -2 * pi * static_cast<double>(k * m) / static_cast<double>(n));
    // Both are sums of 64 terms of size ~1: round-off ~ 64 · 1e-16.
    EXPECT_LT(std::abs(X[k] - d), 1e-12) << k;
  }
  fft(X, true);
  for (std::size_t m = 0; m < n; ++m) EXPECT_LT(std::abs(X[m] / 64.0 - a[m]), 1e-14);
  std::vector<Complex> bad(12);
  EXPECT_THROW(fft(bad), Error);
}

// One full period of the inverse-FFT grid has no cross terms between cells (they are
// orthogonal over N samples), so its mean square is Σ A_k²/2, which the cell integrals make
// equal to the band variance ∫ S dΩ: exact up to Simpson on each cell (ΔΩ/Ω ≤ 1/16 … smooth
// spectra: < 1e-7) and the reference quadrature (1e-10).
TEST(GenerateIfft, OnePeriodHasExactlyTheBandVariance) {
  auto S = std::make_shared<Iso8608Spectrum>(Iso8608Spectrum::from_class('C'));
  RandomProfileSpec s = spec_of(S, 0.2, 100.0, 100.0, 0.05, GenerationMethod::ifft);
  const IfftGrid g0 = ifft_grid(s);
  s.length = static_cast<double>(g0.N - 1) * s.dx;  // N samples: exactly one period
  const IfftGrid g = ifft_grid(s);
  ASSERT_EQ(g.N, g0.N);
  ASSERT_EQ(g.samples, g.N);
  const auto z = values_of(generate_profile(s));
  const double target = spectrum_variance(*S, s.Omega_min, s.Omega_max);
  EXPECT_TRUE(test::close(mean_square(z), target, 1e-7));
  double mean = 0;
  for (double v : z) mean += v;
  EXPECT_LT(std::abs(mean / static_cast<double>(z.size())), 1e-12 * std::sqrt(target));  // no DC
}

// A record shorter than the period. M = (1/L)∫z² scatters about σ² through the cross terms of
// the cells; for random phases its variance is (2π/L) ∫ S(Ω)² dΩ (the Gaussian result: each
// cell pair contributes a_k² a_l² |G(Ω_k − Ω_l)|²/2 with G the record's Dirichlet kernel, and
// Σ_l |G|² over a grid of spacing ΔΩ is exactly (2π/L)/ΔΩ for the IFFT grid; log-spaced cosines
// are sparser and scatter less). Deterministic amplitudes remove the χ² part a Gaussian process
// would add, so this is an upper bound; 4 standard deviations.
TEST(GenerateSamples, VarianceWithinTheStatisticalToleranceOfTheTarget) {
  auto S = std::make_shared<Iso8608Spectrum>(Iso8608Spectrum::from_class('C'));
  for (auto m : {GenerationMethod::ifft, GenerationMethod::cosines}) {
    const RandomProfileSpec s = spec_of(S, 0.5, 100.0, 20000.0, 0.1, m, 11);
    const auto z = values_of(generate_profile(s));
    const double target = spectrum_variance(*S, s.Omega_min, s.Omega_max);
    struct Sq final : Spectrum {
      std::shared_ptr<const Spectrum> s;
      double density(double W) const override { return s->density(W) * s->density(W); }
      std::string describe() const override { return "S²"; }
    } sq;
    sq.s = S;
    const double sd =
        std::sqrt(2 * pi / s.length * spectrum_variance(sq, s.Omega_min, s.Omega_max));
    EXPECT_LT(sd / target, 0.06);  // the tolerance is meaningful (≈ 2.4 % here)
    EXPECT_TRUE(test::close(mean_square(z), target, 0.0, 4 * sd)) << to_string(m);
  }
}

// Welch estimate per wavelength octave against the target. Each bin of a Welch estimate
// with K segments (Hann, 50 % overlap) is ≈ χ²_ν/ν with ν ≈ 2K/(1 + 2·0.167²); the mean over the
// n bins of an octave has ν_oct = ν n / 1.944, the factor from the correlation of adjacent Hann
// bins (|ρ| = 2/3, so ρ² = 4/9, and 1/36 two bins apart: 1 + 2(4/9 + 1/36) = 1.944). The test
// uses ±20 % and checks that this is beyond 4σ = 4√(2/ν_oct) in every octave compared. Bins
// within the Hann main lobe (±2 bins) of a band edge are left out: there the window smears the
// spectrum's cut-off.
struct OctaveCheck {
  int compared = 0;
  double worst = 0;
};
OctaveCheck check_octaves(const std::vector<double>& z, const RandomProfileSpec& s,
                          std::size_t segment, const std::string& what) {
  const WelchEstimate e = welch(z, s.dx, segment);
  const double lam_min = 2 * pi / s.Omega_max, lam_max = 2 * pi / s.Omega_min;
  OctaveCheck out;
  for (double lo = lam_min; lo * 2 <= lam_max * (1 + 1e-12); lo *= 2) {
    const double Wlo = 2 * pi / (2 * lo), Whi = 2 * pi / lo;
    double est = 0, tgt = 0;
    int n = 0;
    for (std::size_t k = 0; k < e.Omega.size(); ++k) {
      const double W = e.Omega[k];
      if (W < Wlo || W >= Whi) continue;
      if (W < s.Omega_min + 2.5 * e.dOmega || W > s.Omega_max - 2.5 * e.dOmega) continue;
      est += e.Sxx[k];
      tgt += s.spectrum->density(W);
      ++n;
    }
    if (n < 4) continue;
    const double nu = e.dof() * n / 1.944, four_sigma = 4 * std::sqrt(2 / nu);
    EXPECT_LT(four_sigma, 0.20) << what << ": octave " << lo << " m: too few averages";
    const double ratio = est / tgt;
    EXPECT_NEAR(ratio, 1.0, 0.20) << what << ": octave " << lo << " … " << 2 * lo << " m";
    out.worst = std::max(out.worst, std::abs(ratio - 1));
    ++out.compared;
  }
  return out;
}

TEST(GenerateSamples, WelchPsdWithinTwentyPercentInEveryOctave) {
  struct Case {
    std::shared_ptr<const Spectrum> S;
    double lmin, lmax, dx;
  };
  const std::vector<Case> cases = {
      {std::make_shared<Iso8608Spectrum>(Iso8608Spectrum::from_class('D')), 0.5, 100, 0.125},
      {std::make_shared<FraSpectrum>(4, TrackChannel::alignment), 1.5, 300, 0.5},
      {std::make_shared<FraSpectrum>(5, TrackChannel::gauge), 1.5, 300, 0.5},
      {std::make_shared<GermanSpectrum>(false, TrackChannel::vertical), 0.5, 80, 0.125},
      {std::make_shared<TabulatedSpectrum>(std::vector<double>{0.05, 0.5, 5, 20},
                                           std::vector<double>{1e-4, 1e-5, 1e-8, 1e-10}, "table"),
       0.5, 100, 0.125}};
  for (const auto& c : cases) {
    // 200 km: the lowest octave (λ_max/2 … λ_max) needs segments of 16 λ_max for 16 bins in it;
    // 200 km holds ≥ 40 such segments (≥ 80 with overlap), enough for 4σ < 20 %.
    for (auto m : {GenerationMethod::ifft, GenerationMethod::cosines}) {
      if (m == GenerationMethod::cosines && c.dx < 0.5) continue;  // one cosine case suffices
      const RandomProfileSpec s = spec_of(c.S, c.lmin, c.lmax, 200000.0, c.dx, m, 5);
      const auto z = values_of(generate_profile(s));
      const std::size_t M = next_pow2(static_cast<std::size_t>(16 * c.lmax / c.dx));
      const std::string what = c.S->describe() + " (" + to_string(m) + ")";
      const OctaveCheck r = check_octaves(z, s, M, what);
      EXPECT_GE(r.compared, 5) << what;
      std::printf("  %s: %d octaves, largest |estimate/target − 1| = %.3f\n", what.c_str(),
                  r.compared, r.worst);
    }
  }
}

TEST(GenerateSamples, SameSeedIdenticalDifferentSeedsDiffer) {
  auto S = std::make_shared<FraSpectrum>(4, TrackChannel::vertical);
  for (auto m : {GenerationMethod::ifft, GenerationMethod::cosines}) {
    const auto a = values_of(generate_profile(spec_of(S, 1.5, 300, 5000, 0.25, m, 42)));
    const auto b = values_of(generate_profile(spec_of(S, 1.5, 300, 5000, 0.25, m, 42)));
    const auto c = values_of(generate_profile(spec_of(S, 1.5, 300, 5000, 0.25, m, 43)));
    EXPECT_EQ(a, b) << to_string(m);  // bit for bit
    ASSERT_EQ(a.size(), c.size());
    // Independent realisations: their correlation over 5 km is small (its standard deviation is
    // √((2π/L)∫S²)/σ², ≈ 0.09 for this band; 0.5 is > 5σ) and no sample agrees.
    double ab = 0, aa = 0, cc = 0;
    std::size_t equal = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      ab += a[i] * c[i];
      aa += a[i] * a[i];
      cc += c[i] * c[i];
      equal += a[i] == c[i];
    }
    EXPECT_LT(std::abs(ab) / std::sqrt(aa * cc), 0.5) << to_string(m);
    EXPECT_EQ(equal, 0u) << to_string(m);
  }
}

// Left/right coherence. The Welch cross spectrum averaged over an octave gives
// γ̂ = Re ΣS_LR / √(ΣS_LL ΣS_RR), whose expectation is Σγ_k S_k / ΣS_k over the same bins (the
// model's γ weighted by the spectrum). Its standard deviation is (1 − γ²)/√(2 n_d) for n_d
// independent averages (Carter, Knapp & Nuttall 1973, coherence magnitude); with n_d = ν_oct/4
// (half the χ² degrees of freedom, halved again for margin) that is (1 − γ²)/√(ν_oct/2). The
// tolerance is 4 of those plus 0.01 for the window smearing γ over ±2 bins.
TEST(GenerateRoadPair, CoherenceOfLongSamplesMatchesTheModel) {
  auto S = std::make_shared<Iso8608Spectrum>(Iso8608Spectrum::from_class('C'));
  Coherence coh;
  coh.track_width = 1.5;
  coh.a = 0.8;
  coh.omega_p = 1.2;  // γ = 1/2 at Ω = Ω_p/B^a ≈ 0.87 rad/m (λ ≈ 7 m)
  coh.w = 2.5;
  coh.p = 0.5;
  for (auto m : {GenerationMethod::ifft, GenerationMethod::cosines}) {
    const double length = m == GenerationMethod::ifft ? 200000.0 : 50000.0;
    const RandomProfileSpec s = spec_of(S, 0.5, 50, length, 0.1, m, 9);
    const ProfilePair pair = generate_road_pair(s, coh);
    const auto L = values_of(pair.left);
    const auto R = values_of(pair.right);
    const std::size_t M = next_pow2(static_cast<std::size_t>(16 * 50 / s.dx));
    const WelchEstimate e = welch(L, R, s.dx, M);
    int compared = 0;
    for (double lo = 0.5; lo * 2 <= 50 + 1e-9; lo *= 2) {
      const double Wlo = 2 * pi / (2 * lo), Whi = 2 * pi / lo;
      double sll = 0, srr = 0, slr = 0, gs = 0, ss = 0;
      int n = 0;
      for (std::size_t k = 0; k < e.Omega.size(); ++k) {
        const double W = e.Omega[k];
        if (W < Wlo || W >= Whi || W < s.Omega_min + 2.5 * e.dOmega ||
            W > s.Omega_max - 2.5 * e.dOmega)
          continue;
        sll += e.Sxx[k];
        srr += e.Syy[k];
        slr += e.Sxy[k].real();
        gs += coh(W) * S->density(W);
        ss += S->density(W);
        ++n;
      }
      if (n < 4) continue;
      const double g_hat = slr / std::sqrt(sll * srr), g_model = gs / ss;
      const double nu = e.dof() * n / 1.944;
      double sd = (1 - g_model * g_model) / std::sqrt(nu / 2);
      if (m == GenerationMethod::cosines) {
        // Fixed frequencies: averaging over segments does not renew a cell's phases, so the
        // independent averages are the n_c cells in the octave. Per cell, Re(l r*)/A² − γ has
        // variance γ(1 − γ) + (1 − γ)²/2 = (1 − γ²)/2 (the three phase differences), so
        // sd = √((1 − γ²)/(2 n_c)).
        const double n_c = s.components * std::log(2.0) / std::log(s.Omega_max / s.Omega_min);
        sd = std::max(sd, std::sqrt((1 - g_model * g_model) / (2 * n_c)));
      }
      const double tol = 4 * sd + 0.01;
      EXPECT_NEAR(g_hat, g_model, tol) << to_string(m) << ": octave " << lo << " m";
      std::printf("  %s, octave %g … %g m: coherence %.4f, model %.4f (tolerance %.3f)\n",
                  to_string(m), lo, 2 * lo, g_hat, g_model, tol);
      ++compared;
    }
    EXPECT_GE(compared, 5);
    // Each track alone has the target spectrum (S_LL = γS + (1 − γ)S = S).
    EXPECT_TRUE(test::close(mean_square(L), spectrum_variance(*S, s.Omega_min, s.Omega_max), 0.15));
  }
  // γ → 1 at long wavelengths, → 0 at short ones, 1/2 where Ω B^a = Ω_p (p = 1/2: 2^−1/2 …)
  EXPECT_NEAR(coh(1e-6), 1.0, 1e-6);
  EXPECT_NEAR(coh(1.2 / std::pow(1.5, 0.8)), std::pow(2.0, -0.5), 1e-12);
  Coherence bad = coh;
  bad.omega_p = 0;
  EXPECT_THROW(bad.validate(), Error);
}

// The grid spline against the exact cosine sum of the same seed (the cosine method samples the
// identical sum onto its grid). The natural cubic spline's interpolation error away from the
// ends is ≤ (5/384) h⁴ max|z''''| (Hall & Meyer 1976), and |z''''| ≤ Σ A_k Ω_k⁴.
TEST(GridProfile, SplineBetweenSamplesFollowsTheExactSum) {
  auto S = std::make_shared<GermanSpectrum>(true, TrackChannel::alignment);
  RandomProfileSpec s = spec_of(S, 0.5, 80, 400, 0.5 / 8, GenerationMethod::cosines, 3);
  s.components = 300;
  const auto grid = generate_profile(s);
  RandomProfileSpec exact_spec = s;
  exact_spec.dx = 0;
  const auto exact = generate_profile(exact_spec);
  const auto* cs = dynamic_cast<const CosineSumProfile*>(exact.get());
  ASSERT_NE(cs, nullptr);
  double d4 = 0;
  for (std::size_t k = 0; k < cs->frequencies().size(); ++k)
    d4 += cs->amplitudes()[k] * std::pow(cs->frequencies()[k], 4);
  const double bound = 5.0 / 384 * std::pow(s.dx, 4) * d4;
  for (double x = 50; x < 350; x += 0.37) {
    EXPECT_NEAR(grid->at(x).value, exact->at(x).value, bound) << x;
  }
  // At the knots the spline is the sampled sum. The rotation recurrence restarts every 1024
  // steps, so each cell's phasor carries ≤ ~1024 · 1e-16 relative error, and the exact sum's
  // cos(Ω x) of arguments up to ~5000 rad loses ~5e-13: summed over 300 cells with Σ A_k ≤
  // √(2K) σ ≈ 25 σ, the difference stays below 1e-11 σ.
  const auto& g = dynamic_cast<const GridProfile&>(*grid);
  for (std::size_t m = 0; m < g.values().size(); m += 97)
    EXPECT_NEAR(g.values()[m], exact->at(s.start + s.dx * static_cast<double>(m)).value,
                1e-11 * std::sqrt(spectrum_variance(*S, s.Omega_min, s.Omega_max)));
  // The exact sum's derivatives against central differences (h = 1e-4 m: truncation
  // h²/6 Σ A Ω³ ≪ 1e-6 relative).
  for (double x : {3.0, 17.5, 200.0}) {
    const double h = 1e-4;
    const auto a = exact->at(x - h), b = exact->at(x + h), c = exact->at(x);
    EXPECT_TRUE(test::close((b.value - a.value) / (2 * h), c.slope, 1e-5, 1e-12));
    EXPECT_TRUE(test::close((b.slope - a.slope) / (2 * h), c.curvature, 1e-5, 1e-10));
  }
  EXPECT_DOUBLE_EQ(grid->begin(), 0.0);
  EXPECT_NEAR(grid->end(), 400.0, 1e-9);
  EXPECT_NE(grid->describe().find("seed 3"), std::string::npos);
  EXPECT_NE(grid->describe().find("cosines"), std::string::npos);
}

TEST(GenerateSpec, RejectsCoarseGridsAndBadBands) {
  auto S = std::make_shared<FraSpectrum>(4, TrackChannel::vertical);
  try {
    generate_profile(spec_of(S, 1.5, 300, 1000, 1.0, GenerationMethod::ifft));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("need dx <= 0.75 m"), std::string::npos) << e.what();
  }
  EXPECT_THROW(generate_profile(spec_of(S, 300, 1.5, 1000, 0.25, GenerationMethod::ifft)), Error);
  RandomProfileSpec no_grid = spec_of(S, 1.5, 300, 0, 0, GenerationMethod::ifft);
  EXPECT_THROW(generate_profile(no_grid), Error);
}

// Band-pass: sines that vanish at both ends of the record (its length a whole number of their
// half-wavelengths) plus a straight line are exactly periodic under the line removal and odd
// continuation, and each sine sits on one transform cell, so the mask keeps the one inside the
// band and removes the rest (and the line) to round-off. Without a high-pass the line stays.
TEST(Bandpass, KeepsTheBandAndRemovesTheRestWithZeroPhase) {
  const double dx = 0.25;
  const std::size_t n = 4001;  // (n − 1) dx = 1000 m: 1000 half-waves of 2 m, 125 of 16, 5 of 400
  std::vector<double> z(n), keep(n), low(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i) * dx;
    const double s2 = std::sin(2 * pi * x / 2.0), s16 = std::sin(2 * pi * x / 16.0),
                 s400 = std::sin(2 * pi * x / 400.0), line = 0.3 + 1e-3 * x;
    z[i] = line + 0.5 * s2 + 2.0 * s16 + 7.0 * s400;
    keep[i] = 2.0 * s16;
    low[i] = line + 2.0 * s16 + 7.0 * s400;
  }
  // P = 8000 is not a power of two: this goes through Bluestein.
  const auto y = bandpass(z, dx, 4.0, 64.0);
  const auto lp = bandpass(z, dx, 4.0, 0.0);  // low-pass only
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_NEAR(y[i], keep[i], 1e-10) << i;
    EXPECT_NEAR(lp[i], low[i], 1e-10) << i;
  }
  EXPECT_THROW(bandpass(z, dx, 0.4, 64.0), Error);  // below 2 dx
  std::vector<double> s = {0, 1, 2, 3.5};
  EXPECT_FALSE(is_uniform(s));
}

TEST(Fft, BluesteinForAnySize) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  for (std::size_t n : {3u, 7u, 12u, 100u, 1000u}) {
    std::vector<Complex> a(n), X;
    for (auto& v : a) v = Complex(g(rng), g(rng));
    X = a;
    dft(X);
    double worst = 0;
    for (std::size_t k = 0; k < n; k += std::max<std::size_t>(1, n / 17)) {
      Complex d(0, 0);
      for (std::size_t m = 0; m < n; ++m)
        d += a[m] *
             std::polar(1.0, -2 * pi * static_cast<double>((k * m) % n) / static_cast<double>(n));
      worst = std::max(worst, std::abs(X[k] - d));
    }
    // Round-off of an n-term sum through three power-of-two FFTs: ~ √n · 1e-15 · log n.
    EXPECT_LT(worst, 1e-11 * std::sqrt(static_cast<double>(n))) << n;
    dft(X, true);
    for (std::size_t m = 0; m < n; ++m)
      EXPECT_LT(std::abs(X[m] / static_cast<double>(n) - a[m]), 1e-12) << n;
  }
}

}  // namespace
}  // namespace vdsim

namespace vdsim {
namespace {

// A profile made in blocks: its chunk splines are the natural cubic spline through all its
// points (the margins make them equal to (2 − √3)^64 ≈ 1e-37 of the values; 1e-12 of σ leaves
// room for the round-off of two different tridiagonal solves), it reads the same in any order,
// and the seed fixes it.
TEST(BlockedProfile, ChunkSplinesAreTheGlobalSplineInAnyReadingOrder) {
  auto S = std::make_shared<FraSpectrum>(4, TrackChannel::alignment);
  RandomProfileSpec s = spec_of(S, 1.5, 30, 3000.0, 0.25, GenerationMethod::ifft, 7);
  s.block_points = 1024;  // 2H = 2048 points = 512 m ≥ 16 × 30 m
  const auto p = generate_profile(s);
  const auto* b = dynamic_cast<const BlockedProfile*>(p.get());
  ASSERT_NE(b, nullptr);
  const std::vector<double> z = b->values(0, b->points() - 1);
  ASSERT_EQ(z.size(), 12001u);
  std::vector<double> x(z.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = s.start + s.dx * static_cast<double>(i);
  const SampledProfile global(x, z, "all points");
  const double sigma = std::sqrt(spectrum_variance(*S, s.Omega_min, s.Omega_max));
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 3000.0);
  std::vector<double> where(400);
  for (auto& w : where) w = u(rng);
  std::vector<ProfileSample> forward;
  for (double w : where) {
    const ProfileSample a = p->at(w), g = global.at(w);
    forward.push_back(a);
    EXPECT_NEAR(a.value, g.value, 1e-12 * sigma) << w;
    EXPECT_NEAR(a.slope, g.slope, 1e-12 * sigma / s.dx) << w;
    EXPECT_NEAR(a.curvature, g.curvature, 1e-12 * sigma / (s.dx * s.dx)) << w;
  }
  // Backwards, on a fresh profile of the same seed: the same values bit for bit.
  const auto q = generate_profile(s);
  for (std::size_t i = where.size(); i-- > 0;) {
    const ProfileSample a = q->at(where[i]);
    EXPECT_EQ(a.value, forward[i].value);
    EXPECT_EQ(a.slope, forward[i].slope);
  }
  // Another seed: another track.
  s.seed = 8;
  const auto r = generate_profile(s);
  EXPECT_NE(r->at(1234.5).value, p->at(1234.5).value);
  EXPECT_THROW(p->at(3000.1), Error);
}

// Past kSingleTransformPoints the generator switches to blocks; below it, one transform.
TEST(BlockedProfile, UsedOnlyBeyondTheSingleTransformLimit) {
  auto S = std::make_shared<FraSpectrum>(4, TrackChannel::alignment);
  const double dx = 0.25;
  const double fits = dx * static_cast<double>(kSingleTransformPoints - 1);
  EXPECT_NE(dynamic_cast<const GridProfile*>(
                generate_profile(spec_of(S, 1.5, 300, fits, dx, GenerationMethod::ifft, 1)).get()),
            nullptr);
  EXPECT_NE(
      dynamic_cast<const BlockedProfile*>(
          generate_profile(spec_of(S, 1.5, 300, fits + dx, dx, GenerationMethod::ifft, 1)).get()),
      nullptr);
}

}  // namespace
}  // namespace vdsim
