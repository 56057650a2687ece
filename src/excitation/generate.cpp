#include "excitation/generate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <mutex>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>

#include "core/errors.hpp"
#include "core/format.hpp"
#include "core/interrupt.hpp"
#include "excitation/fft.hpp"

namespace vdsim {

namespace {

constexpr double pi = std::numbers::pi;

std::string num(double v) {
  return format_number(v, 6);
}

// Uniform phase in [0, 2π) from 53 random bits (specified exactly, so reproducible anywhere).
class PhaseSource {
 public:
  explicit PhaseSource(unsigned long long seed) : rng_(seed) {}
  double next() { return 2.0 * pi * static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 rng_;
};

// ∫ S dΩ over [a, b] by composite Simpson (8 intervals): the cells are narrow compared with
// the scale on which these spectra change, so this is exact to far below the statistics.
double cell_integral(const Spectrum& S, double a, double b) {
  if (!(b > a)) return 0.0;
  constexpr int n = 8;
  const double h = (b - a) / n;
  double sum = S.density(a) + S.density(b);
  for (int i = 1; i < n; ++i) sum += S.density(a + i * h) * (i % 2 ? 4.0 : 2.0);
  return sum * h / 3.0;
}

std::string band_text(const RandomProfileSpec& s) {
  return "wavelengths " + num(2 * pi / s.Omega_max) + " … " + num(2 * pi / s.Omega_min) + " m (Ω " +
         num(s.Omega_min) + " … " + num(s.Omega_max) + " rad/m)";
}

std::string grid_text(const RandomProfileSpec& s, std::size_t n) {
  return "grid " + num(s.start) + " … " + num(s.start + s.dx * static_cast<double>(n - 1)) +
         " m at dx " + num(s.dx) + " m (" + std::to_string(n) + " points, natural cubic spline)";
}

std::size_t grid_points(const RandomProfileSpec& s) {
  // + 1e-9: a length that is a whole number of steps keeps its last point despite round-off.
  return static_cast<std::size_t>(std::floor(s.length / s.dx + 1e-9)) + 1;
}

// One-sided cell amplitudes A_k (A_k²/2 = ∫ S over the cell ∩ band) for the log-spaced cosine
// cells, with the cell centres.
void cosine_cells(const RandomProfileSpec& s, std::vector<double>& Omega, std::vector<double>& A) {
  const double a = std::log(s.Omega_min), b = std::log(s.Omega_max);
  const int K = s.components;
  Omega.resize(static_cast<std::size_t>(K));
  A.resize(static_cast<std::size_t>(K));
  for (int k = 0; k < K; ++k) {
    const double lo = std::exp(a + (b - a) * k / K), hi = std::exp(a + (b - a) * (k + 1) / K);
    Omega[static_cast<std::size_t>(k)] = std::sqrt(lo * hi);
    // spectrum_variance integrates in log Ω, where these spectra are smooth.
    A[static_cast<std::size_t>(k)] = std::sqrt(2.0 * spectrum_variance(*s.spectrum, lo, hi, 16));
  }
}

// The amplitudes of the IFFT cells k_lo … k_hi: cell k spans [Ω_k − ΔΩ/2, Ω_k + ΔΩ/2].
std::vector<double> ifft_amplitudes(const RandomProfileSpec& s, const IfftGrid& g) {
  std::vector<double> A(g.k_hi - g.k_lo + 1);
  for (std::size_t k = g.k_lo; k <= g.k_hi; ++k) {
    const double W = static_cast<double>(k) * g.dOmega;
    const double a = std::max(W - 0.5 * g.dOmega, s.Omega_min);
    const double b = std::min(W + 0.5 * g.dOmega, s.Omega_max);
    A[k - g.k_lo] = std::sqrt(2.0 * cell_integral(*s.spectrum, a, b));
  }
  return A;
}

// Samples Σ_k A_k cos(Ω_k m dx + φ_k), m = 0 … n−1, by rotating e^{i(Ω_k m dx + φ_k)} one
// step at a time (one complex product per cell and sample instead of a cosine); the rotation is
// restarted from exact values every 1024 steps, so round-off cannot accumulate beyond ~1e-13.
std::vector<double> sample_cosines(const std::vector<double>& Omega, const std::vector<double>& A,
                                   const std::vector<double>& phase, double dx, std::size_t n) {
  std::vector<double> z(n, 0.0);
  constexpr std::size_t block = 1024;
  for (std::size_t k = 0; k < Omega.size(); ++k) {
    const Complex r = std::polar(1.0, Omega[k] * dx);
    for (std::size_t m0 = 0; m0 < n; m0 += block) {
      // Ctrl-C (core/interrupt.hpp): a block is ~1 µs of work, the load is free.
      if (interrupt_requested()) throw Interrupted("interrupted while generating a random profile");
      Complex c = std::polar(A[k], Omega[k] * dx * static_cast<double>(m0) + phase[k]);
      const std::size_t m1 = std::min(n, m0 + block);
      for (std::size_t m = m0; m < m1; ++m) {
        z[m] += c.real();
        c *= r;
      }
    }
  }
  return z;
}

// Inverse FFT of one or two Hermitian spectra given by their positive-frequency cells
// X_k (k = k_lo … k_hi, already the two-sided values A_k/2 e^{iφ}): the second one rides in
// the imaginary part (ifft(X + iY) = x + iy for real x, y), so a pair costs one transform.
void hermitian_ifft(const IfftGrid& g, const std::vector<Complex>& X, const std::vector<Complex>* Y,
                    std::vector<double>& x, std::vector<double>* y) {
  std::vector<Complex> a(g.N, Complex(0.0, 0.0));
  const Complex i(0.0, 1.0);
  for (std::size_t k = g.k_lo; k <= g.k_hi; ++k) {
    const Complex xk = X[k - g.k_lo], yk = Y ? (*Y)[k - g.k_lo] : Complex(0.0, 0.0);
    a[k] = xk + i * yk;                              // X_k + i Y_k
    a[g.N - k] = std::conj(xk) + i * std::conj(yk);  // X_{N−k} = conj(X_k), same for Y
  }
  throw_if_interrupted("generating a random profile");
  fft(a, true);  // Σ_k a_k e^{+2πikm/N}: no 1/N (the amplitudes are those of the cosines)
  x.resize(g.samples);
  if (y) y->resize(g.samples);
  for (std::size_t m = 0; m < g.samples; ++m) {
    x[m] = a[m].real();
    if (y) (*y)[m] = a[m].imag();
  }
}

// The left and right cells of a coherent pair (generate_road_pair): common, left and right
// phases drawn in that order, combined per cell as √γ c + √(1 − γ) e.
void pair_cells(const IfftGrid& g, const std::vector<double>& A, const Coherence& coh,
                PhaseSource& phases, std::vector<Complex>& L, std::vector<Complex>& R) {
  const std::size_t K = A.size();
  std::vector<Complex> C(K);
  L.resize(K);
  R.resize(K);
  for (std::size_t j = 0; j < K; ++j) C[j] = std::polar(0.5 * A[j], phases.next());
  for (std::size_t j = 0; j < K; ++j) L[j] = std::polar(0.5 * A[j], phases.next());
  for (std::size_t j = 0; j < K; ++j) R[j] = std::polar(0.5 * A[j], phases.next());
  for (std::size_t j = 0; j < K; ++j) {
    const double gam = coh(static_cast<double>(g.k_lo + j) * g.dOmega);
    L[j] = std::sqrt(gam) * C[j] + std::sqrt(1.0 - gam) * L[j];
    R[j] = std::sqrt(gam) * C[j] + std::sqrt(1.0 - gam) * R[j];
  }
}

// splitmix64 (Steele, Lea & Flood 2014): a fixed, well-mixed map from a block number to a seed.
std::uint64_t splitmix64(std::uint64_t x) {
  std::uint64_t z = x + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::string method_text(const RandomProfileSpec& s, const IfftGrid* g) {
  if (s.method == GenerationMethod::ifft)
    return "inverse FFT (Hermitian, N = " + std::to_string(g->N) + ", ΔΩ = " + num(g->dOmega) +
           " rad/m, cells " + std::to_string(g->k_lo) + " … " + std::to_string(g->k_hi) +
           ", period " + num(2 * pi / g->dOmega) + " m)";
  return "sum of " + std::to_string(s.components) + " random-phase cosines (log-spaced cells)" +
         (s.dx > 0 ? " sampled onto the grid" : " evaluated exactly");
}

}  // namespace

const char* to_string(GenerationMethod m) {
  return m == GenerationMethod::ifft ? "ifft" : "cosines";
}

double Coherence::operator()(double Omega) const {
  const double x = std::abs(Omega) * std::pow(track_width, a) / omega_p;
  return std::pow(1.0 + std::pow(x, w), -p);
}

void Coherence::validate() const {
  if (!(track_width > 0))
    throw Error("coherence: track_width must be > 0 m, got " + num(track_width));
  if (!(omega_p > 0)) throw Error("coherence: omega_p must be > 0, got " + num(omega_p));
  if (!(w > 0)) throw Error("coherence: w must be > 0, got " + num(w));
  if (!(p > 0)) throw Error("coherence: p must be > 0, got " + num(p));
  if (!std::isfinite(a)) throw Error("coherence: a must be finite");
}

std::string Coherence::describe() const {
  return "Ammon coherence γ(Ω) = [1 + (Ω B^a/Ω_p)^w]^−p with B = " + num(track_width) +
         " m, a = " + num(a) + ", Ω_p = " + num(omega_p) + ", w = " + num(w) + ", p = " + num(p);
}

void RandomProfileSpec::validate() const {
  if (!spectrum) throw Error("random profile: no spectrum");
  if (!(Omega_min > 0 && Omega_max > Omega_min))
    throw Error("random profile: the band needs 0 < Ω_min < Ω_max (rad/m), got " + num(Omega_min) +
                " … " + num(Omega_max));
  const bool grid = method == GenerationMethod::ifft || dx > 0;
  if (method == GenerationMethod::cosines && components < 1)
    throw Error("random profile: components must be >= 1");
  if (method == GenerationMethod::ifft && !(dx > 0))
    throw Error("random profile: the inverse FFT needs a grid spacing dx > 0");
  if (grid) {
    if (!(length > 0)) throw Error("random profile: a grid needs a length > 0");
    if (!(dx > 0)) throw Error("random profile: dx must be > 0");
    // Nyquist: the shortest wavelength needs two samples. (For the spline between samples to
    // follow it to (5/384)(2π/8)⁴ ≈ 0.5 % of its amplitude, 8 per wavelength are better: the
    // config's default.)
    if (Omega_max * dx > pi)
      throw Error("random profile: dx = " + num(dx) +
                  " m is too coarse for the shortest "
                  "wavelength " +
                  num(2 * pi / Omega_max) + " m; need dx <= " + num(pi / Omega_max) +
                  " m (two samples per wavelength), better " + num(2 * pi / Omega_max / 8) + " m");
    if (length / dx > 1e9) throw Error("random profile: more than 1e9 grid points");
    // The inverse FFT's record also spans 16 of the longest wavelengths (ifft_grid): bounded
    // here, before the size is converted to an integer (1e300 m would be undefined there).
    if (method == GenerationMethod::ifft && !(16.0 * 2.0 * pi / Omega_min / dx <= 2e8))
      throw Error("random profile: the longest wavelength " + num(2 * pi / Omega_min) +
                  " m needs an inverse FFT of more than 2e8 points at dx = " + num(dx) +
                  " m (16 wavelengths); shorten the band's longest wavelength or use "
                  "method: cosines");
  }
}

IfftGrid ifft_grid(const RandomProfileSpec& s) {
  IfftGrid g;
  g.samples = grid_points(s);
  // At least the profile (no wrap-round inside it) and 16 longest wavelengths (16 cells in
  // the lowest octave of the band, so the band edge is resolved to ~3 %).
  const double periods = 16.0 * 2.0 * pi / s.Omega_min;
  const std::size_t need = std::max(g.samples, static_cast<std::size_t>(std::ceil(periods / s.dx)));
  g.N = next_pow2(std::max<std::size_t>(need, 16));
  g.dOmega = 2.0 * pi / (static_cast<double>(g.N) * s.dx);
  // Cells whose span [Ω_k ± ΔΩ/2] meets the band; strictly below Nyquist (k < N/2), whose cell
  // would have to be real.
  g.k_lo =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::floor(s.Omega_min / g.dOmega + 0.5)));
  g.k_hi = std::min<std::size_t>(
      g.N / 2 - 1, static_cast<std::size_t>(std::floor(s.Omega_max / g.dOmega + 0.5)));
  if (g.k_hi < g.k_lo) throw Error("random profile: the band holds no FFT cell; widen it");
  return g;
}

GridProfile::GridProfile(double start, double dx, std::vector<double> values,
                         std::string description)
    : start_(start),
      dx_(dx),
      values_(std::move(values)),
      spline_(
          [&] {
            std::vector<double> s(values_.size());
            for (std::size_t m = 0; m < s.size(); ++m) s[m] = start + dx * static_cast<double>(m);
            return s;
          }(),
          values_, "the generated profile"),
      description_(std::move(description)) {}

CosineSumProfile::CosineSumProfile(std::vector<double> Omega, std::vector<double> amplitude,
                                   std::vector<double> phase, double x0, std::string description)
    : Omega_(std::move(Omega)),
      amplitude_(std::move(amplitude)),
      phase_(std::move(phase)),
      x0_(x0),
      description_(std::move(description)) {
  if (Omega_.size() != amplitude_.size() || Omega_.size() != phase_.size())
    throw Error("cosine sum: frequencies, amplitudes and phases differ in number");
}

ProfileSample CosineSumProfile::at(double s) const {
  ProfileSample z;
  const double x = s - x0_;
  for (std::size_t k = 0; k < Omega_.size(); ++k) {
    const double W = Omega_[k], arg = W * x + phase_[k], a = amplitude_[k];
    const double c = std::cos(arg), sn = std::sin(arg);
    z.value += a * c;
    z.slope -= a * W * sn;
    z.curvature -= a * W * W * c;
  }
  return z;
}

// --- BlockedProfile ------------------------------------------------------------------------------

struct BlockedProfile::Source {
  RandomProfileSpec spec;
  std::optional<Coherence> coherence;  // set for a road pair (two sides)
  std::size_t H = 0;                   // hop: a block spans 2H points, shifted by H
  std::size_t n = 0;                   // grid points of the whole profile
  IfftGrid grid;                       // of one block (N = 2H)
  std::vector<double> A;               // cell amplitudes of a block
  std::mutex mutex;
  struct Block {
    std::size_t b;
    std::vector<double> z[2];  // unwindowed realisation, per side
  };
  std::deque<Block> cache;  // the most recently made blocks

  int sides() const { return coherence ? 2 : 1; }

  const Block& block(std::size_t b) {  // mutex held by the caller
    for (const Block& k : cache)
      if (k.b == b) return k;
    PhaseSource phases(splitmix64(spec.seed ^ splitmix64(b)));
    Block k{b, {}};
    if (coherence) {
      std::vector<Complex> L, R;
      pair_cells(grid, A, *coherence, phases, L, R);
      hermitian_ifft(grid, L, &R, k.z[0], &k.z[1]);
    } else {
      std::vector<Complex> X(A.size());
      for (std::size_t j = 0; j < A.size(); ++j) X[j] = std::polar(0.5 * A[j], phases.next());
      hermitian_ifft(grid, X, nullptr, k.z[0], nullptr);
    }
    if (cache.size() >= 6) cache.pop_front();
    cache.push_back(std::move(k));
    return cache.back();
  }

  // Grid values g0 … g1 (inclusive) of one side: block c+1 (first half, weight sin θ) plus
  // block c (second half, weight cos θ), θ = π j/(2H) for the point j of chunk c.
  void values(std::size_t g0, std::size_t g1, int side, std::vector<double>& out) {
    std::lock_guard<std::mutex> lock(mutex);
    out.resize(g1 - g0 + 1);
    for (std::size_t g = g0; g <= g1;) {
      const std::size_t c = g / H;
      const std::vector<double>& next = block(c + 1).z[side];
      const std::vector<double>& here = block(c).z[side];
      const std::size_t end = std::min(g1, (c + 1) * H - 1);
      for (; g <= end; ++g) {
        const std::size_t j = g - c * H;
        const double theta = pi * static_cast<double>(j) / static_cast<double>(2 * H);
        out[g - g0] = std::sin(theta) * next[j] + std::cos(theta) * here[j + H];
      }
    }
  }
};

struct BlockedProfile::Cache {
  std::mutex mutex;
  std::deque<std::pair<std::size_t, std::unique_ptr<SampledProfile>>> chunks;
};

namespace {

constexpr std::size_t kSplineMargin = 64;  // points either side of a chunk's spline

std::shared_ptr<BlockedProfile::Source> make_source(const RandomProfileSpec& s,
                                                    const Coherence* coh) {
  auto src = std::make_shared<BlockedProfile::Source>();
  src->spec = s;
  if (coh) src->coherence = *coh;
  src->n = grid_points(s);
  // 2H: at least 16 longest wavelengths (the single transform's rule, ifft_grid) and 2^16.
  const double periods = 16.0 * 2.0 * pi / s.Omega_min / s.dx;
  std::size_t H = s.block_points;
  if (H == 0)
    H = next_pow2(std::max<std::size_t>(static_cast<std::size_t>(std::ceil(periods)),
                                        std::size_t{1} << 16)) /
        2;
  if (next_pow2(H) != H || H < 2 * kSplineMargin || static_cast<double>(2 * H) < periods)
    throw Error("random profile: blocks of " + std::to_string(H) +
                " points must be a power of two, at least " + std::to_string(2 * kSplineMargin) +
                " and span at least half of 16 longest wavelengths (" +
                std::to_string(static_cast<std::size_t>(std::ceil(periods / 2))) + " points)");
  src->H = H;
  RandomProfileSpec b = s;
  b.length = static_cast<double>(2 * H - 1) * s.dx;  // ifft_grid then gives N = 2H
  src->grid = ifft_grid(b);
  if (src->grid.N != 2 * H) throw Error("random profile: internal block size mismatch");
  src->A = ifft_amplitudes(b, src->grid);
  return src;
}

std::string blocked_text(const BlockedProfile::Source& src) {
  const RandomProfileSpec& s = src.spec;
  return "inverse FFT in blocks (Hermitian, N = " + std::to_string(src.grid.N) +
         " per block, ΔΩ = " + num(src.grid.dOmega) + " rad/m, cells " +
         std::to_string(src.grid.k_lo) + " … " + std::to_string(src.grid.k_hi) + "; blocks every " +
         std::to_string(src.H) +
         " points, cross-faded by sine windows, block seeds splitmix64), grid " + num(s.start) +
         " … " + num(s.start + s.dx * static_cast<double>(src.n - 1)) + " m at dx " + num(s.dx) +
         " m (" + std::to_string(src.n) + " points, natural cubic spline)";
}

bool use_blocks(const RandomProfileSpec& s) {
  return s.method == GenerationMethod::ifft &&
         (s.block_points > 0 || ifft_grid(s).N > kSingleTransformPoints);
}

}  // namespace

BlockedProfile::BlockedProfile(std::shared_ptr<Source> source, int side, std::string description)
    : source_(std::move(source)),
      side_(side),
      description_(std::move(description)),
      cache_(std::make_unique<Cache>()) {
  if (!source_ || side < 0 || side >= source_->sides() || source_->n < 2)
    throw Error("blocked profile: bad source or side");
}

BlockedProfile::~BlockedProfile() = default;

double BlockedProfile::begin() const {
  return source_->spec.start;
}

double BlockedProfile::end() const {
  return source_->spec.start + source_->spec.dx * static_cast<double>(source_->n - 1);
}

std::size_t BlockedProfile::points() const {
  return source_->n;
}

std::vector<double> BlockedProfile::values(std::size_t first, std::size_t last) const {
  if (first > last || last >= source_->n)
    throw Error("blocked profile: points " + std::to_string(first) + " … " + std::to_string(last) +
                " are not within 0 … " + std::to_string(source_->n - 1));
  std::vector<double> v;
  source_->values(first, last, side_, v);
  return v;
}

ProfileSample BlockedProfile::at(double s) const {
  const double x0 = source_->spec.start, dx = source_->spec.dx;
  if (!(s >= begin() && s <= end())) {
    std::ostringstream os;
    os << "the generated profile: distance " << s << " m is outside the profile (" << begin()
       << " … " << end() << " m)";
    throw Error(os.str());
  }
  const std::size_t n = source_->n, H = source_->H;
  const std::size_t i = std::min(static_cast<std::size_t>((s - x0) / dx), n - 2);
  const std::size_t c = i / H;
  std::lock_guard<std::mutex> lock(cache_->mutex);
  for (const auto& [k, spline] : cache_->chunks)
    if (k == c) return spline->at(s);
  const std::size_t g0 = c * H > kSplineMargin ? c * H - kSplineMargin : 0;
  const std::size_t g1 = std::min(n - 1, (c + 1) * H + kSplineMargin);
  std::vector<double> z, knots(g1 - g0 + 1);
  source_->values(g0, g1, side_, z);
  for (std::size_t g = g0; g <= g1; ++g) knots[g - g0] = x0 + dx * static_cast<double>(g);
  if (cache_->chunks.size() >= 4) cache_->chunks.pop_front();
  cache_->chunks.emplace_back(
      c, std::make_unique<SampledProfile>(std::move(knots), std::move(z), "the generated profile"));
  return cache_->chunks.back().second->at(s);
}

std::shared_ptr<const Profile> generate_profile(const RandomProfileSpec& s) {
  s.validate();
  const double sigma = std::sqrt(spectrum_variance(*s.spectrum, s.Omega_min, s.Omega_max, 20000));
  std::ostringstream head;
  head << "random profile of " << s.spectrum->describe() << " over " << band_text(s)
       << " (band σ = " << num(sigma) << "), seed " << s.seed << ", ";
  if (use_blocks(s)) {
    auto src = make_source(s, nullptr);
    const std::string text = head.str() + blocked_text(*src);
    return std::make_shared<BlockedProfile>(std::move(src), 0, text);
  }
  PhaseSource phases(s.seed);
  if (s.method == GenerationMethod::ifft) {
    const IfftGrid g = ifft_grid(s);
    const std::vector<double> A = ifft_amplitudes(s, g);
    std::vector<Complex> X(A.size());
    for (std::size_t j = 0; j < A.size(); ++j) X[j] = std::polar(0.5 * A[j], phases.next());
    std::vector<double> z;
    hermitian_ifft(g, X, nullptr, z, nullptr);
    return std::make_shared<GridProfile>(
        s.start, s.dx, std::move(z),
        head.str() + method_text(s, &g) + ", " + grid_text(s, g.samples));
  }
  std::vector<double> Omega, A, phase(static_cast<std::size_t>(s.components));
  cosine_cells(s, Omega, A);
  for (auto& p : phase) p = phases.next();
  if (s.dx > 0) {
    const std::size_t n = grid_points(s);
    return std::make_shared<GridProfile>(
        s.start, s.dx, sample_cosines(Omega, A, phase, s.dx, n),
        head.str() + method_text(s, nullptr) + ", " + grid_text(s, n));
  }
  return std::make_shared<CosineSumProfile>(std::move(Omega), std::move(A), std::move(phase),
                                            s.start, head.str() + method_text(s, nullptr));
}

ProfilePair generate_road_pair(const RandomProfileSpec& s, const Coherence& coh) {
  s.validate();
  coh.validate();
  const double sigma = std::sqrt(spectrum_variance(*s.spectrum, s.Omega_min, s.Omega_max, 20000));
  auto head = [&](const char* side) {
    std::ostringstream os;
    os << side << " track of a coherent road pair (common + independent components, "
       << coh.describe() << "): random profile of " << s.spectrum->describe() << " over "
       << band_text(s) << " (band σ = " << num(sigma) << "), seed " << s.seed << ", ";
    return os.str();
  };
  if (use_blocks(s)) {
    auto src = make_source(s, &coh);
    const std::string tail = blocked_text(*src);
    return {std::make_shared<BlockedProfile>(src, 0, head("left") + tail),
            std::make_shared<BlockedProfile>(src, 1, head("right") + tail)};
  }
  PhaseSource phases(s.seed);
  // Per cell: c, e_L, e_R with the same amplitude and independent phases, drawn in that order
  // (all common phases first, then left, then right) so the pair depends on the seed only.
  auto combine = [](double g, Complex c, Complex e) {
    return std::sqrt(g) * c + std::sqrt(1.0 - g) * e;
  };
  if (s.method == GenerationMethod::ifft) {
    const IfftGrid g = ifft_grid(s);
    const std::vector<double> A = ifft_amplitudes(s, g);
    std::vector<Complex> L, R;
    pair_cells(g, A, coh, phases, L, R);
    std::vector<double> zl, zr;
    hermitian_ifft(g, L, &R, zl, &zr);
    const std::string tail = method_text(s, &g) + ", " + grid_text(s, g.samples);
    return {std::make_shared<GridProfile>(s.start, s.dx, std::move(zl), head("left") + tail),
            std::make_shared<GridProfile>(s.start, s.dx, std::move(zr), head("right") + tail)};
  }
  std::vector<double> Omega, A;
  cosine_cells(s, Omega, A);
  const std::size_t K = Omega.size();
  std::vector<double> pc(K), pl(K), pr(K);
  for (auto& p : pc) p = phases.next();
  for (auto& p : pl) p = phases.next();
  for (auto& p : pr) p = phases.next();
  // Two cosines of one frequency are one cosine: a e^{iψ} = √γ A e^{iφ_c} + √(1−γ) A e^{iφ_L}.
  std::vector<double> al(K), ar(K), phl(K), phr(K);
  for (std::size_t k = 0; k < K; ++k) {
    const double gam = coh(Omega[k]);
    const Complex l = combine(gam, std::polar(A[k], pc[k]), std::polar(A[k], pl[k]));
    const Complex r = combine(gam, std::polar(A[k], pc[k]), std::polar(A[k], pr[k]));
    al[k] = std::abs(l);
    phl[k] = std::arg(l);
    ar[k] = std::abs(r);
    phr[k] = std::arg(r);
  }
  const std::string tail = method_text(s, nullptr);
  if (s.dx > 0) {
    const std::size_t n = grid_points(s);
    const std::string t = tail + ", " + grid_text(s, n);
    return {std::make_shared<GridProfile>(s.start, s.dx, sample_cosines(Omega, al, phl, s.dx, n),
                                          head("left") + t),
            std::make_shared<GridProfile>(s.start, s.dx, sample_cosines(Omega, ar, phr, s.dx, n),
                                          head("right") + t)};
  }
  std::vector<double> Omega2 = Omega;
  return {std::make_shared<CosineSumProfile>(std::move(Omega), std::move(al), std::move(phl),
                                             s.start, head("left") + tail),
          std::make_shared<CosineSumProfile>(std::move(Omega2), std::move(ar), std::move(phr),
                                             s.start, head("right") + tail)};
}

}  // namespace vdsim
