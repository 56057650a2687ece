#include "cli/progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace vdsim::cli {

bool stderr_is_terminal() {
  return isatty(STDERR_FILENO) == 1;
}

ProgressBar::ProgressBar(bool enabled)
    : enabled_(enabled), start_(std::chrono::steady_clock::now()), last_(start_) {}

ProgressBar::~ProgressBar() {
  done();
}

void ProgressBar::update(double t, double t_start, double t_end) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  const double frac = t_end > t_start ? (t - t_start) / (t_end - t_start) : 1.0;
  const int width = 40, filled = static_cast<int>(frac * width + 0.5);
  const double eta = eta_seconds(frac, now);
  char eta_text[32] = "eta …     ";
  if (eta >= 0) std::snprintf(eta_text, sizeof eta_text, "eta %.1f s", eta);
  std::fprintf(stderr, "\r[%s%s] %5.1f%%  t = %.3f s  %s ", std::string(filled, '#').c_str(),
               std::string(width - filled, ' ').c_str(), 100.0 * frac, t, eta_text);
  std::fflush(stderr);
  drawn_ = true;
}

double ProgressBar::eta_seconds(double frac, std::chrono::steady_clock::time_point now) {
  if (!have_reference_) {
    have_reference_ = true;
    reference_ = now;
    reference_frac_ = frac;
    return -1.0;
  }
  const double wall = std::chrono::duration<double>(now - reference_).count();
  const double done = frac - reference_frac_;
  if (wall < 0.5 || !(done > 0.0)) return -1.0;
  return wall * (1.0 - frac) / done;
}

void ProgressBar::done() {
  if (enabled_ && drawn_) {
    std::fprintf(stderr, "\r%80s\r", "");
    std::fflush(stderr);
  }
  drawn_ = false;
}

}  // namespace vdsim::cli
