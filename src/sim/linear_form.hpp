// The affine form x' = A x + B u + c of a linear time-invariant model, for exact_linear stepping.
//
// A, B come from analysis/linearise at the zero state and input with steps of one state scale
// (1e-3 in input units): for an affine f central differences are exact up to round-off (a
// relative ~1e-15 per entry), c = f(0, 0, 0). The model is then tested rather than trusted:
// at a few seeded random states (up to 100 state scales), inputs and times (0 … 1234.5 s),
// f(t, x, u) must equal A x + B u + c within 1e-8 of the magnitude of its terms, componentwise.
// A nonlinear law (creep saturation, friction, a |u| term) fails this at the larger amplitudes;
// a model with event functions (switching surfaces) is refused without testing.
#pragma once

#include "core/model.hpp"

namespace vdsim {

struct AffineForm {
  Matrix A, B;
  Vector c;
};

// Throws vdsim::Error saying why the model is not linear and time-invariant (the events, or the
// state derivative that departs from its affine form, where, and by how much).
AffineForm affine_form(const Model& model);

}  // namespace vdsim
