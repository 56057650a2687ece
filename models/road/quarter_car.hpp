// Linear quarter car: sprung mass on a spring and damper over an unsprung mass on a tyre
// spring (and optional tyre damping), excited by the road elevation under the tyre.
//   ms z̈s = −ks (zs − zu) − cs (żs − żu)
//   mu z̈u =  ks (zs − zu) + cs (żs − żu) − kt (zu − zr) − ct (żu − żr)
// States zs, zu are measured from static equilibrium (gravity balanced by the static spring
// deflections), so the centred rest state is an equilibrium.
// Input: the road elevation under the tyre and its rate (excitation channel `left` by default).
#pragma once

#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/field.hpp"
#include "core/model.hpp"

namespace vdsim::road {

struct QuarterCarParameters {
  double sprung_mass = 0.0;           // ms, kg
  double unsprung_mass = 0.0;         // mu, kg
  double suspension_stiffness = 0.0;  // ks, N/m
  double suspension_damping = 0.0;    // cs, N s/m
  double tyre_stiffness = 0.0;        // kt, N/m
  double tyre_damping = 0.0;          // ct, N s/m
  std::string wheel_track = "left";   // excitation channel under the tyre: left or right
  std::vector<ParameterIssue> validate() const;
};

// The schema of the numeric parameters (wheel_track is read beside them), for the config
// reader, `vdsim models` and validate().
const std::vector<Field<QuarterCarParameters>>& quarter_car_fields();

class QuarterCar final : public Model {
 public:
  static constexpr SpeedNeed speed_need{SpeedRule::finite, ""};
  // `type_name` names the model in outputs and messages ("golden_car" for the ASTM E1926 car).
  QuarterCar(const QuarterCarParameters& p, double speed, std::string type_name = "quarter_car");
  const QuarterCarParameters& parameters() const { return p_; }

 protected:
  void do_derivatives(double t, ConstVecRef x, ConstVecRef u, VecRef xdot,
                      Workspace& ws) const override;
  void do_jacobian(double t, ConstVecRef x, ConstVecRef u, MatRef J, Workspace& ws) const override;
  void do_outputs(double t, ConstVecRef x, ConstVecRef u, VecRef y, Workspace& ws) const override;

 private:
  QuarterCarParameters p_;
};

}  // namespace vdsim::road
