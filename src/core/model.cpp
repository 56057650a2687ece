#include "core/model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/errors.hpp"

namespace vdsim {

std::string speed_problem(const SpeedNeed& need, double speed) {
  std::ostringstream os;
  os.precision(10);
  if (!std::isfinite(speed))
    os << "must be finite, got " << speed;
  else if (need.rule == SpeedRule::positive && !(speed > 0.0))
    os << "must be positive (" << need.why << "), got " << speed << " m/s";
  return os.str();
}

Model::Model(std::string type_name, double speed, const SpeedNeed& need)
    : Model(std::move(type_name), speed) {
  const std::string problem = speed_problem(need, speed);
  if (!problem.empty()) throw Error(type_name_ + ": speed " + problem);
}

Workspace::Workspace(const Model& model)
    : f0(model.num_states()),
      f1(model.num_states()),
      x1(model.num_states()),
      u1(model.num_inputs()),
      scratch(model.scratch_size(), 0.0) {}

void Model::check_sizes(const char* what, ConstVecRef x, ConstVecRef u) const {
  if (x.size() != num_states() || u.size() != num_inputs()) {
    std::ostringstream os;
    os << type_name_ << "::" << what << ": expected " << num_states() << " states and "
       << num_inputs() << " inputs, got " << x.size() << " and " << u.size();
    throw Error(os.str());
  }
}

void Model::derivatives(double t, ConstVecRef x, ConstVecRef u, VecRef xdot, Workspace& ws) const {
  check_sizes("derivatives", x, u);
  if (xdot.size() != num_states()) throw Error(type_name_ + "::derivatives: xdot has wrong size");
  do_derivatives(t, x, u, xdot, ws);
  for (int i = 0; i < xdot.size(); ++i) {
    if (!std::isfinite(xdot[i])) {
      std::ostringstream os;
      os << type_name_ << ": derivative of state '" << states_[i].name
         << "' is not finite at t = " << t << " s";
      throw RecoverableError(os.str());
    }
  }
}

void Model::jacobian(double t, ConstVecRef x, ConstVecRef u, MatRef J, Workspace& ws) const {
  check_sizes("jacobian", x, u);
  if (J.rows() != num_states() || J.cols() != num_states())
    throw Error(type_name_ + "::jacobian: J has wrong size");
  if (analytic_jacobian_)
    do_jacobian(t, x, u, J, ws);
  else
    finite_difference_jacobian(t, x, u, J, ws);
}

void Model::finite_difference_jacobian(double t, ConstVecRef x, ConstVecRef u, MatRef J,
                                       Workspace& ws) const {
  check_sizes("finite_difference_jacobian", x, u);
  // Central differences: truncation O(h^2 f''') and round-off O(eps f / h) balance at
  // h ~ eps^(1/3) * (typical size of x_i); the layout scale gives that size when x_i is ~0.
  const double cbrt_eps = std::cbrt(std::numeric_limits<double>::epsilon());
  ws.x1 = x;
  for (int j = 0; j < num_states(); ++j) {
    const double h = cbrt_eps * std::max(std::abs(x[j]), states_[j].scale);
    ws.x1[j] = x[j] + h;
    const double hp = ws.x1[j] - x[j];  // the step actually taken (exact in floating point)
    derivatives(t, ws.x1, u, ws.f1, ws);
    ws.x1[j] = x[j] - h;
    const double hm = x[j] - ws.x1[j];
    derivatives(t, ws.x1, u, ws.f0, ws);
    J.col(j) = (ws.f1 - ws.f0) / (hp + hm);
    ws.x1[j] = x[j];
  }
}

void Model::do_jacobian(double, ConstVecRef, ConstVecRef, MatRef, Workspace&) const {
  throw Error(type_name_ + " declared an analytic Jacobian but does not implement it");
}

void Model::outputs(double t, ConstVecRef x, ConstVecRef u, VecRef y, Workspace& ws) const {
  check_sizes("outputs", x, u);
  if (y.size() != num_outputs()) throw Error(type_name_ + "::outputs: y has wrong size");
  do_outputs(t, x, u, y, ws);
}

void Model::do_outputs(double, ConstVecRef, ConstVecRef, VecRef, Workspace&) const {}

void Model::event_functions(double t, ConstVecRef x, ConstVecRef u, VecRef g, Workspace& ws) const {
  check_sizes("event_functions", x, u);
  if (g.size() != num_events()) throw Error(type_name_ + "::event_functions: g has wrong size");
  do_event_functions(t, x, u, g, ws);
}

void Model::do_event_functions(double, ConstVecRef, ConstVecRef, VecRef, Workspace&) const {}

}  // namespace vdsim
