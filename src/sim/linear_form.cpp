#include "sim/linear_form.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "analysis/linearise.hpp"
#include "core/errors.hpp"

namespace vdsim {

AffineForm affine_form(const Model& model) {
  const int n = model.num_states(), m = model.num_inputs();
  const std::string who = "the " + model.type_name() + " model";
  if (model.num_events() > 0) {
    std::string names;
    for (int i = 0; i < std::min(model.num_events(), 3); ++i)
      names += (i ? ", " : "") + model.event_layout()[i].name;
    if (model.num_events() > 3) names += ", ...";
    throw Error(who + " is not linear: it has " + std::to_string(model.num_events()) +
                " switching surface(s) (" + names + ")");
  }
  for (int j = 0; j < m; ++j)
    if (model.input_layout()[j].order > 1)
      throw Error(who + "'s input " + model.input_layout()[j].name +
                  " is a second time derivative of its profile; the exact hold needs its "
                  "rate, the third derivative, which profiles do not give");

  LinearisationOptions lo;
  lo.allow_non_equilibrium = true;  // c = f(0, 0) need not vanish (e.g. static loads)
  lo.step_factor = 1.0;             // steps of one scale: exact for an affine f
  const Vector x0 = Vector::Zero(n), u0 = Vector::Zero(m);
  const Linearisation lin = linearise(model, 0.0, x0, u0, lo);
  AffineForm form{lin.A, lin.B, Vector(n)};
  Workspace ws = model.make_workspace();
  model.derivatives(0.0, x0, u0, form.c, ws);

  // Seeded, so the verdict is the same on every run.
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  Vector x(n), u(m), f(n);
  for (const double t : {0.0, 3.7, 1234.5}) {
    for (const double amp : {1.0, 100.0}) {
      for (int i = 0; i < n; ++i) x[i] = amp * model.state_layout()[i].scale * r(rng);
      for (int j = 0; j < m; ++j) u[j] = amp * 1e-3 * r(rng);
      model.derivatives(t, x, u, f, ws);
      const Vector affine = form.A * x + form.B * u + form.c;
      const Vector size =
          (form.A.cwiseAbs() * x.cwiseAbs() + form.B.cwiseAbs() * u.cwiseAbs() + form.c.cwiseAbs())
              .cwiseMax(f.cwiseAbs());
      for (int i = 0; i < n; ++i) {
        const double dev = std::abs(f[i] - affine[i]);
        if (dev > 1e-8 * size[i] && dev > 0.0) {
          std::ostringstream os;
          os.precision(4);
          os << who << " is not linear and time-invariant: the derivative of "
             << model.state_layout()[i].name << " departs from its linear form by " << dev / size[i]
             << " of its size at t = " << t << " s (states at " << amp << " x their scales)";
          throw Error(os.str());
        }
      }
    }
  }
  return form;
}

}  // namespace vdsim
