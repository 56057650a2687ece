// Modes of a linearised model, modes versus speed with tracking, and linear critical speeds.
//
// For each eigenvalue s of A (one of each complex-conjugate pair, Im s >= 0): frequency |s|/2π
// in Hz, damping ratio −Re s/|s| (negative: unstable), and the mode shape by state name. A
// sweep over speeds tracks each mode from one speed to the next by shape similarity (MAC) and
// eigenvalue proximity, so a root locus is a set of continuous curves, and every speed at which
// a tracked mode's damping crosses zero is bisected.
#pragma once

#include <complex>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "analysis/linearise.hpp"
#include "analysis/table.hpp"
#include "core/model.hpp"

namespace vdsim {

struct Mode {
  std::complex<double> eigenvalue;  // 1/s
  double frequency_hz = 0.0;        // |s| / 2π
  double damping_ratio = 0.0;       // −Re s / |s| (1 for a real negative root, −1 positive)
  Eigen::VectorXcd shape;           // eigenvector scaled by 1/state scale, unit norm
  // States ranked by their share of the shape (velocities merged into their coordinate:
  // "ws1.y_dot" counts for "ws1.y"); shares sum to 1.
  std::vector<std::pair<std::string, double>> dominant;
  std::string dominant_text(std::size_t max = 3, double min_share = 0.1) const;
};

// Modes of A, sorted by frequency. state_names/scales from the model's layout.
std::vector<Mode> modes_of(const Matrix& A, const Layout& states);

// Modes of the model linearised about x = 0, u = 0 at `speed`.
std::vector<Mode> modes_at(const ModelAtSpeed& make, double speed);

struct ModeSweep {
  std::vector<double> speeds;  // m/s
  // modes[k][m]: tracked mode m at speeds[k] (same m = same physical mode across speeds).
  std::vector<std::vector<Mode>> modes;
};

// Stops at an interrupt (core/interrupt.hpp): `speeds` then holds the speeds done so far.
ModeSweep sweep_modes(const ModelAtSpeed& make, const std::vector<double>& speeds);

struct DampingCrossing {
  int mode = -1;              // tracked mode index in the sweep
  double speed = 0.0;         // m/s where the damping ratio is zero (bisected)
  double frequency_hz = 0.0;  // of that mode at that speed
  bool destabilising = true;  // damping goes from positive to negative with increasing speed
  std::string dominant;       // dominant states at the crossing
};

// Every zero crossing of a tracked mode's damping between adjacent sweep speeds, bisected until
// the bracket is below rel_tol × speed.
std::vector<DampingCrossing> damping_crossings(const ModelAtSpeed& make, const ModeSweep& sweep,
                                               double rel_tol = 1e-6);

// The lowest speed in [from, to] at which max Re(s) crosses zero upwards (the linear critical
// speed), scanning `steps` intervals and bisecting to rel_tol; NaN when the model is stable
// (or unstable) throughout.
double linear_critical_speed(const ModelAtSpeed& make, double from, double to, int steps = 200,
                             double rel_tol = 1e-6);

// The onset of the instability that reaches `to`: the lowest speed v in [from, to] such that the
// model is unstable (max Re(s) >= 0) on all of [v, to], found by scanning down from `to` in
// `steps` intervals and bisecting to rel_tol. NaN when the model is stable at `to`; `from` when
// it is unstable throughout. A hunting branch followed down from `to` meets the linear theory
// here; it differs from linear_critical_speed when a lower window of instability (a body mode
// near a characteristic speed) closes again below `to`.
double instability_onset_below(const ModelAtSpeed& make, double from, double to, int steps = 200,
                               double rel_tol = 1e-6);

ResultTable modes_table(const ModeSweep& sweep);
ResultTable crossings_table(const std::vector<DampingCrossing>& crossings);

}  // namespace vdsim
