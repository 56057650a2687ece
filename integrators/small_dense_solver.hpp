// A SUNDIALS direct linear solver for small dense systems: Eigen's partial-pivoting LU on the
// SUNDIALS dense matrix (column-major, as Eigen), factorised in setup and reused by every
// Newton iteration's solve, with no allocation after construction.
//
// CVODE's own dense solver (SUNLinSol_Dense) factorises and solves with plain column loops;
// for the 14–34 states of the vehicles here its triangular solves were ~11 % of a step
// (denseGETRS, callgrind of the nonlinear two-axle vehicle). Eigen's blocked, vectorised
// kernels do the same LU with partial pivoting. A zero pivot gives SUNLS_LUFACT_FAIL (positive:
// CVODE retries with a smaller step), as SUNLinSol_Dense does.
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace vdsim {

// A new solver for n × n systems (nullptr when out of memory). Free with SUNLinSolFree.
SUNLinearSolver make_small_dense_solver(int n, SUNContext ctx);

}  // namespace vdsim
