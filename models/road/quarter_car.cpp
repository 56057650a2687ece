#include "models/road/quarter_car.hpp"

#include <utility>

#include "core/parameter_checks.hpp"

namespace vdsim::road {

const std::vector<Field<QuarterCarParameters>>& quarter_car_fields() {
  using P = QuarterCarParameters;
  static const std::vector<Field<P>> f = {
      {"sprung_mass", "kg", VDSIM_MEMBER(P, sprung_mass), Check::positive, true, "ms, sprung mass"},
      {"unsprung_mass", "kg", VDSIM_MEMBER(P, unsprung_mass), Check::positive, true,
       "mu, unsprung mass"},
      {"suspension_stiffness", "N/m", VDSIM_MEMBER(P, suspension_stiffness), Check::positive, true,
       "ks"},
      {"suspension_damping", "N*s/m", VDSIM_MEMBER(P, suspension_damping), Check::non_negative,
       true, "cs"},
      {"tyre_stiffness", "N/m", VDSIM_MEMBER(P, tyre_stiffness), Check::positive, true, "kt"},
      {"tyre_damping", "N*s/m", VDSIM_MEMBER(P, tyre_damping), Check::non_negative, false, "ct"},
  };
  return f;
}

std::vector<ParameterIssue> QuarterCarParameters::validate() const {
  std::vector<ParameterIssue> out;
  check_fields(quarter_car_fields(), *this, out);
  if (wheel_track != "left" && wheel_track != "right")
    out.push_back({"wheel_track", "must be left or right, got '" + wheel_track + "'"});
  return out;
}

QuarterCar::QuarterCar(const QuarterCarParameters& p, double speed, std::string type_name)
    : Model(std::move(type_name), speed, speed_need), p_(p) {
  throw_if_invalid("quarter_car", p_.validate());
  // Scales: 1 mm displacements, 0.01 m/s velocities.
  states().add("body.z", "m", 1e-3, "sprung mass displacement from static equilibrium");
  states().add("wheel.z", "m", 1e-3, "unsprung mass displacement");
  states().add("body.z_dot", "m/s", 1e-2);
  states().add("wheel.z_dot", "m/s", 1e-2);
  inputs().add({"road", "m", p_.wheel_track, 0, 0.0});
  inputs().add({"road_rate", "m/s", p_.wheel_track, 1, 0.0});
  output_channels().add("body.accel_z", "m/s^2", 1e-2, "sprung mass acceleration");
  output_channels().add("suspension.travel", "m", 1e-3, "zs − zu (positive: extension)");
  output_channels().add("tyre.force_dynamic", "N", 1e1,
                        "dynamic tyre force kt(zu − zr) + ct(żu − żr)");
  declare_analytic_jacobian();
}

void QuarterCar::do_derivatives(double, ConstVecRef x, ConstVecRef u, VecRef xdot,
                                Workspace&) const {
  const double fs = p_.suspension_stiffness * (x[0] - x[1]) + p_.suspension_damping * (x[2] - x[3]);
  const double ft = p_.tyre_stiffness * (x[1] - u[0]) + p_.tyre_damping * (x[3] - u[1]);
  xdot << x[2], x[3], -fs / p_.sprung_mass, (fs - ft) / p_.unsprung_mass;
}

void QuarterCar::do_jacobian(double, ConstVecRef, ConstVecRef, MatRef J, Workspace&) const {
  const double ks = p_.suspension_stiffness, cs = p_.suspension_damping, kt = p_.tyre_stiffness,
               ct = p_.tyre_damping, ms = p_.sprung_mass, mu = p_.unsprung_mass;
  J << 0, 0, 1, 0,                           //
      0, 0, 0, 1,                            //
      -ks / ms, ks / ms, -cs / ms, cs / ms,  //
      ks / mu, -(ks + kt) / mu, cs / mu, -(cs + ct) / mu;
}

void QuarterCar::do_outputs(double, ConstVecRef x, ConstVecRef u, VecRef y, Workspace&) const {
  const double fs = p_.suspension_stiffness * (x[0] - x[1]) + p_.suspension_damping * (x[2] - x[3]);
  y << -fs / p_.sprung_mass, x[0] - x[1],
      p_.tyre_stiffness * (x[1] - u[0]) + p_.tyre_damping * (x[3] - u[1]);
}

}  // namespace vdsim::road
