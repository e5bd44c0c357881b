// The rig's dense LU linear solver (solver/integrate/dense_lu_solver) with its elimination of
// kinematic rows (a diagonal and at most one other nonzero), against Eigen's LU of the whole
// matrix; and the Newton matrix handed over as J and γ (set_newton_jacobian, the path of CVODE's
// linear-system function) against the same matrix formed by SUNDIALS' own SUNMatScaleAddI.
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "solver/integrate/dense_lu_solver.hpp"

namespace {

// Solves A x = b through the SUNLinearSolver interface; returns the setup flag.
int solve_with(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  const auto n = static_cast<int>(a.rows());
  SUNContext ctx = nullptr;
  SUNContext_Create(nullptr, &ctx);
  SUNMatrix m = SUNDenseMatrix(n, n, ctx);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) SM_ELEMENT_D(m, i, j) = a(i, j);
  N_Vector bv = N_VNew_Serial(n, ctx), xv = N_VNew_Serial(n, ctx);
  for (int i = 0; i < n; ++i) NV_Ith_S(bv, i) = b(i);
  SUNLinearSolver ls = flexrail::integrate::make_dense_lu_solver(n, ctx);
  SUNLinSolInitialize(ls);
  const int flag = SUNLinSolSetup(ls, m);
  if (flag == 0) {
    SUNLinSolSolve(ls, m, xv, bv, 0.0);
    x.resize(n);
    for (int i = 0; i < n; ++i) x(i) = NV_Ith_S(xv, i);
  }
  SUNLinSolFree(ls);
  N_VDestroy(bv);
  N_VDestroy(xv);
  SUNMatDestroy(m);
  SUNContext_Free(&ctx);
  return flag;
}

// A Newton matrix I − γJ of a first-order mechanical system: positions 0..np−1 with ẋ_i = v_i
// (velocity np + i), one position row with the diagonal only, a chain (row 1's partner is row 2,
// itself kinematic), and dense velocity rows.
Eigen::MatrixXd newton_matrix(int np, int nv, double gamma, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = np + nv;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < np; ++i) {
    a(i, i) = 1.0;
    a(i, np + i) = -gamma * (1.0 + 0.1 * u(rng));
  }
  a(0, np) = 0.0;      // diagonal only
  a(1, np + 1) = 0.0;  // row 1: partner 2, a kinematic row itself (kept)
  a(1, 2) = -gamma;
  for (int i = np; i < n; ++i) {
    for (int j = 0; j < n; ++j) a(i, j) = gamma * 1e3 * u(rng);  // stiffness-like, large
    a(i, i) += 1.0 + 10.0 * gamma * 1e3;
  }
  return a;
}

TEST(DenseLuSolver, KinematicEliminationSolvesTheWholeSystem) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double gamma : {1e-5, 1e-3, 0.1}) {
    const Eigen::MatrixXd a = newton_matrix(30, 33, gamma, rng);
    Eigen::VectorXd b(a.rows());
    for (Eigen::Index i = 0; i < b.size(); ++i) b(i) = u(rng);
    Eigen::VectorXd x;
    ASSERT_EQ(solve_with(a, b, x), 0);
    const Eigen::VectorXd ref = a.fullPivLu().solve(b);
    // Both are backward stable; with a condition number of the order of 1e2 here the solutions
    // agree to well under 1e-12 of their size (1e-16 rounding times n and the condition).
    EXPECT_LT((x - ref).norm(), 1e-12 * ref.norm()) << "gamma " << gamma;
    EXPECT_LT((a * x - b).norm(), 1e-12 * b.norm()) << "gamma " << gamma;
  }
}

TEST(DenseLuSolver, DenseMatrixWithoutKinematicRows) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd a(25, 25);
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j) a(i, j) = u(rng);
  a.diagonal().array() += 5.0;
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(25, -1.0, 2.0), x;
  ASSERT_EQ(solve_with(a, b, x), 0);
  EXPECT_LT((a * x - b).norm(), 1e-12 * b.norm());
}

TEST(DenseLuSolver, SingularReducedMatrixIsAFailure) {
  // Kinematic rows eliminated, the remaining velocity block singular (two equal rows): the setup
  // reports a zero pivot (a recoverable failure for CVODE), as SUNLinSol_Dense does.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(4, 4);
  a(0, 0) = 1, a(0, 2) = -0.1;
  a(1, 1) = 1, a(1, 3) = -0.1;
  a(2, 2) = 1, a(2, 3) = 1, a(2, 0) = 0.5;
  a(3, 2) = 1, a(3, 3) = 1, a(3, 0) = 0.5;
  Eigen::VectorXd b = Eigen::VectorXd::Ones(4), x;
  EXPECT_GT(solve_with(a, b, x), 0);
}

// J and γ handed over directly give the same factorization as SUNMatScaleAddI(−γ, J) handed over
// as a matrix, bit for bit: the solver reads the very entries (−γ) J_ij and (−γ) J_ii + 1 that
// SUNDIALS forms (one multiplication, one addition, no fused operations: -ffp-contract=off), so
// the LU and the solutions must be identical, not merely close. Also with J kept for a second γ
// (the pattern of kinematic rows reused) and after a new J of another pattern.
TEST(DenseLuSolver, JacobianAndGammaGiveTheMatrixPathBitForBit) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int np = 20, nv = 23, n = np + nv;
  auto jacobian = [&](bool with_chain) {
    // A first-order mechanical Jacobian: ẋ_i = v_i (one 1 per position row), dense velocity rows.
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < np; ++i) j(i, np + i) = 1.0;
    j(0, np) = 0.0;  // a row without any nonzero
    if (with_chain) j(1, 2) = 1.0, j(1, np + 1) = 0.0;
    for (int i = np; i < n; ++i)
      for (int c = 0; c < n; ++c) j(i, c) = 1e4 * u(rng);
    return j;
  };
  SUNContext ctx = nullptr;
  SUNContext_Create(nullptr, &ctx);
  SUNMatrix m = SUNDenseMatrix(n, n, ctx), unused = SUNDenseMatrix(n, n, ctx);
  N_Vector bv = N_VNew_Serial(n, ctx), x1 = N_VNew_Serial(n, ctx), x2 = N_VNew_Serial(n, ctx);
  for (int i = 0; i < n; ++i) NV_Ith_S(bv, i) = u(rng);
  // The matrix handed with J and γ is never read: NaN everywhere would show if it were.
  for (int c = 0; c < n; ++c)
    for (int i = 0; i < n; ++i) SM_ELEMENT_D(unused, i, c) = std::nan("");
  SUNLinearSolver by_matrix = flexrail::integrate::make_dense_lu_solver(n, ctx);
  SUNLinearSolver by_jacobian = flexrail::integrate::make_dense_lu_solver(n, ctx);
  SUNLinSolInitialize(by_matrix);
  SUNLinSolInitialize(by_jacobian);
  Eigen::MatrixXd j = jacobian(false);
  struct Case {
    double gamma;
    bool new_jacobian, chain;
  };
  for (const Case& k : {Case{1e-5, true, false}, Case{3e-4, false, false}, Case{2e-5, true, true},
                        Case{7e-6, false, true}}) {
    if (k.new_jacobian) j = jacobian(k.chain);
    for (int c = 0; c < n; ++c)
      for (int i = 0; i < n; ++i) SM_ELEMENT_D(m, i, c) = j(i, c);
    ASSERT_EQ(SUNMatScaleAddI(-k.gamma, m), 0);
    ASSERT_EQ(SUNLinSolSetup(by_matrix, m), 0);
    ASSERT_EQ(SUNLinSolSolve(by_matrix, m, x1, bv, 0.0), 0);
    flexrail::integrate::set_newton_jacobian(by_jacobian, j.data(), k.gamma, k.new_jacobian);
    ASSERT_EQ(SUNLinSolSetup(by_jacobian, unused), 0);
    ASSERT_EQ(SUNLinSolSolve(by_jacobian, unused, x2, bv, 0.0), 0);
    for (int i = 0; i < n; ++i)
      ASSERT_EQ(NV_Ith_S(x1, i), NV_Ith_S(x2, i)) << "gamma " << k.gamma << " row " << i;
    // And the solution is one: the residual of the matrix SUNDIALS formed. A backward stable LU
    // (partial pivoting, n = 43) leaves a residual of a few n ε ‖A‖ ‖x‖; 1e-12 leaves a margin.
    double r2 = 0, a2 = 0, x2n = 0;
    for (int i = 0; i < n; ++i) {
      double ax = 0;
      for (int c = 0; c < n; ++c)
        ax += SM_ELEMENT_D(m, i, c) * NV_Ith_S(x1, c),
            a2 += SM_ELEMENT_D(m, i, c) * SM_ELEMENT_D(m, i, c);
      r2 += (ax - NV_Ith_S(bv, i)) * (ax - NV_Ith_S(bv, i));
      x2n += NV_Ith_S(x1, i) * NV_Ith_S(x1, i);
    }
    EXPECT_LT(std::sqrt(r2), 1e-12 * std::sqrt(a2 * x2n)) << "gamma " << k.gamma;
  }
  SUNLinSolFree(by_matrix);
  SUNLinSolFree(by_jacobian);
  N_VDestroy(bv);
  N_VDestroy(x1);
  N_VDestroy(x2);
  SUNMatDestroy(m);
  SUNMatDestroy(unused);
  SUNContext_Free(&ctx);
}

}  // namespace
