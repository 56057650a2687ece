// A profile channel computed by a Python function of distance (vdsim.Callback): the user drives
// a model with their own signal without writing a file.
//
// Contract of the function: f(s) with s a 1-D float64 array of distances (m) returns z(s) as an
// array of the same length (in the channel's SI unit: m for alignment and road elevations), or
// a tuple (z, dz/ds) or (z, dz/ds, d²z/ds²). Each evaluation calls it once with the three
// distances s − h, s, s + h; where no derivatives are returned they are taken by central
// differences over h (error O(h²) for a C3 signal; round-off ε|z|/h² in the curvature).
//
// Slower than a file or a built-in profile: every evaluation at a new distance takes the GIL and
// calls Python (README "Python module" gives the measured cost). The last few distances asked
// for are cached: an input and its rate at each wheel ask for the same distance in turn, and
// the recorder asks again for the inputs at each sample (the function must be pure). A cache hit
// takes a mutex, not the GIL.
//
// The first exception the function raises is kept (python_error()) and the run fails with its
// text; run() re-raises it. Thread-safe: Python is called under the GIL, the cache is under its
// own mutex (never held while taking the GIL).
#pragma once

#include <pybind11/pybind11.h>

#include <mutex>
#include <optional>
#include <string>

#include "excitation/profile.hpp"

namespace vdsim::python {

class CallbackProfile final : public Profile {
 public:
  CallbackProfile(pybind11::function f, double step, std::string name);
  ~CallbackProfile() override;
  ProfileSample at(double s) const override;
  std::string describe() const override;

  // The exception the function raised, if any (taken: later calls return an empty one).
  std::optional<pybind11::error_already_set> take_error() const;
  long calls() const { return calls_; }

 private:
  pybind11::function f_;
  double h_;  // m, finite-difference step
  std::string name_;
  mutable std::optional<pybind11::error_already_set> error_;
  // A small ring of recent (distance, sample) pairs: one RHS evaluation asks for one distance
  // per wheel, with each input order (value, rate) in turn.
  static constexpr int kCache = 16;
  mutable double cache_s_[kCache];
  mutable ProfileSample cache_[kCache];
  mutable int cached_ = 0, next_ = 0;
  mutable std::mutex cache_mutex_;
  mutable long calls_ = 0;
};

}  // namespace vdsim::python
