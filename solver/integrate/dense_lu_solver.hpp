#pragma once
// A SUNDIALS dense direct linear solver whose LU factorization and triangular solves run over
// contiguous columns (vectorized) instead of SUNDIALS' own row-strided loops, which were two
// fifths of the wheelset rig's run time with its 136 x 136 Newton matrix (docs/PERFORMANCE.md).
// Same interface and the same mathematics as SUNLinSol_Dense (LU with partial pivoting of the
// dense matrix CVODE hands over); only the floating-point operation order differs. One thread.
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_nvector.h>

namespace flexrail::integrate {

// For SUNDenseMatrix A of size n x n; freed by SUNLinSolFree.
SUNLinearSolver make_dense_lu_solver(int n, SUNContext ctx);

// The Newton matrix of the next setup as a Jacobian J (column-major n x n, left unchanged by the
// caller until that setup) and γ: the setup then reads the entries it needs, (−γ) J_ij and
// (−γ) J_ii + 1 as SUNMatScaleAddI forms them, from J and ignores the SUNMatrix it is handed, so
// that a CVODE linear-system function (CVodeSetLinSysFn) need not copy the saved Jacobian into
// that matrix nor form I − γJ there (two passes over n² entries per factorization). The same
// factorization, bit for bit. new_jacobian: J changed since the previous call (the kinematic
// rows' pattern, a property of J, is found again; otherwise it is reused). For that setup only.
void set_newton_jacobian(SUNLinearSolver s, const double* jacobian, double gamma,
                         bool new_jacobian);

}  // namespace flexrail::integrate
