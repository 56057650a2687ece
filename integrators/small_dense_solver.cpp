#include "integrators/small_dense_solver.hpp"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>
#include <new>

namespace vdsim {

namespace {

struct Content {
  explicit Content(int n) : n(n), lu(n) {}
  int n;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  sunindextype last_flag = 0;
};

Content* content(SUNLinearSolver S) {
  return static_cast<Content*>(S->content);
}

SUNLinearSolver_Type get_type(SUNLinearSolver) {
  return SUNLINEARSOLVER_DIRECT;
}

SUNLinearSolver_ID get_id(SUNLinearSolver) {
  return SUNLINEARSOLVER_CUSTOM;
}

int initialize(SUNLinearSolver S) {
  content(S)->last_flag = 0;
  return SUNLS_SUCCESS;
}

int setup(SUNLinearSolver S, SUNMatrix A) {
  Content& c = *content(S);
  if (SM_ROWS_D(A) != c.n || SM_COLUMNS_D(A) != c.n) return c.last_flag = SUNLS_ILL_INPUT;
  c.lu.compute(Eigen::Map<const Eigen::MatrixXd>(SM_DATA_D(A), c.n, c.n));
  // A zero pivot (singular iteration matrix): recoverable, as SUNLinSol_Dense reports it.
  const auto& d = c.lu.matrixLU().diagonal();
  for (int i = 0; i < c.n; ++i)
    if (d[i] == 0.0) return static_cast<int>(c.last_flag = SUNLS_LUFACT_FAIL);
  c.last_flag = 0;
  return SUNLS_SUCCESS;
}

int solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
  Content& c = *content(S);
  Eigen::Map<Eigen::VectorXd> xv(N_VGetArrayPointer(x), c.n);
  const Eigen::Map<const Eigen::VectorXd> bv(N_VGetArrayPointer(b), c.n);
  xv = c.lu.solve(bv);
  c.last_flag = 0;
  return SUNLS_SUCCESS;
}

sunindextype last_flag(SUNLinearSolver S) {
  return content(S)->last_flag;
}

int free_solver(SUNLinearSolver S) {
  if (!S) return SUNLS_SUCCESS;
  delete content(S);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver make_small_dense_solver(int n, SUNContext ctx) {
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  if (!S) return nullptr;
  S->content = new (std::nothrow) Content(n);
  if (!S->content) {
    SUNLinSolFreeEmpty(S);
    return nullptr;
  }
  S->ops->gettype = get_type;
  S->ops->getid = get_id;
  S->ops->initialize = initialize;
  S->ops->setup = setup;
  S->ops->solve = solve;
  S->ops->lastflag = last_flag;
  S->ops->free = free_solver;
  return S;
}

}  // namespace vdsim
