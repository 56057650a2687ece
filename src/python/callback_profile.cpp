#include "python/callback_profile.hpp"

#include <pybind11/numpy.h>

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace py = pybind11;

namespace vdsim::python {

CallbackProfile::CallbackProfile(py::function f, double step, std::string name)
    : f_(std::move(f)), h_(step), name_(std::move(name)) {
  if (!(h_ > 0) || !std::isfinite(h_))
    throw InputError({{"vdsim.Callback", 0, 0, "step",
                       "the finite-difference step must be a positive length (m)"}});
}

CallbackProfile::~CallbackProfile() {
  // The last references may go from a thread that released the GIL: take it to drop them.
  py::gil_scoped_acquire gil;
  f_ = py::function();
  error_.reset();
}

std::optional<py::error_already_set> CallbackProfile::take_error() const {
  py::gil_scoped_acquire gil;
  auto e = std::move(error_);
  error_.reset();
  return e;
}

ProfileSample CallbackProfile::at(double s) const {
  {
    std::lock_guard<std::mutex> lock(cache_mutex_);
    for (int i = 0; i < cached_; ++i)
      if (cache_s_[i] == s) return cache_[i];
  }
  py::gil_scoped_acquire gil;
  if (error_) throw Error(name_ + ": the Python function failed earlier");
  try {
    py::array_t<double> x(3);
    auto xv = x.mutable_unchecked<1>();
    xv(0) = s - h_;
    xv(1) = s;
    xv(2) = s + h_;
    ++calls_;
    py::object r = f_(x);
    auto values = [&](py::handle h, const char* what) {
      auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
      if (!a || a.ndim() != 1 || a.shape(0) != 3)
        throw Error(name_ + ": the function's " + what +
                    " must be an array with one value per distance (it was given 3)");
      return a;
    };
    ProfileSample p;
    if (py::isinstance<py::tuple>(r) || py::isinstance<py::list>(r)) {
      py::sequence seq = r;
      if (seq.size() < 1 || seq.size() > 3)
        throw Error(name_ + ": the function returned " + std::to_string(seq.size()) +
                    " arrays; expected z, or (z, dz/ds), or (z, dz/ds, d2z/ds2)");
      auto z = values(seq[0], "z");
      p.value = z.at(1);
      if (seq.size() >= 2) {
        p.slope = values(seq[1], "dz/ds").at(1);
      } else {
        p.slope = (z.at(2) - z.at(0)) / (2 * h_);
      }
      if (seq.size() == 3) {
        p.curvature = values(seq[2], "d2z/ds2").at(1);
      } else {
        p.curvature = (z.at(2) - 2 * z.at(1) + z.at(0)) / (h_ * h_);
      }
    } else {
      auto z = values(r, "result");
      p.value = z.at(1);
      p.slope = (z.at(2) - z.at(0)) / (2 * h_);
      p.curvature = (z.at(2) - 2 * z.at(1) + z.at(0)) / (h_ * h_);
    }
    if (!std::isfinite(p.value) || !std::isfinite(p.slope) || !std::isfinite(p.curvature))
      throw Error(name_ + ": the function gave a non-finite value at s = " + std::to_string(s) +
                  " m");
    std::lock_guard<std::mutex> lock(cache_mutex_);
    cache_s_[next_] = s;
    cache_[next_] = p;
    next_ = (next_ + 1) % kCache;
    cached_ = std::min(cached_ + 1, kCache);
    return p;
  } catch (py::error_already_set& e) {
    const std::string what = e.what();
    error_.emplace(std::move(e));
    throw Error(name_ + ": the Python function raised " + what);
  }
}

std::string CallbackProfile::describe() const {
  return name_ + " (Python callback, finite-difference step " + std::to_string(h_) + " m)";
}

}  // namespace vdsim::python
