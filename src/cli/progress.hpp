// A one-line progress bar on stderr, drawn only when stderr is a terminal, at most 10 times a
// second, and erased when done.
//
// The ETA is extrapolated from the progress made since the first update (set-up time before
// it, e.g. the first Jacobian, says nothing about the rate), and shown only after 0.5 s of
// stepping: the first updates' rates are noise.
#pragma once

#include <chrono>

namespace vdsim::cli {

class ProgressBar {
 public:
  explicit ProgressBar(bool enabled);
  ~ProgressBar();
  void update(double t, double t_start, double t_end);
  void done();

 private:
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
  bool have_reference_ = false;
  double reference_frac_ = 0.0;
  std::chrono::steady_clock::time_point reference_;

 public:
  // The ETA text for `frac` done at `now` ("" while it cannot be estimated yet); public for tests.
  double eta_seconds(double frac, std::chrono::steady_clock::time_point now);
};

bool stderr_is_terminal();

}  // namespace vdsim::cli
