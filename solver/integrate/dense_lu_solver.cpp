#include "solver/integrate/dense_lu_solver.hpp"

#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <new>
#include <utility>
#include <vector>

namespace flexrail::integrate {

namespace {

// LU with partial pivoting of a column-major n x n matrix, right-looking, every update a
// contiguous column operation (so it vectorizes) and strictly sequential: Eigen's blocked LU hands
// its trailing updates to a parallel GEMM whenever OpenMP is enabled anywhere in the program,
// which takes a second core and, on a loaded machine, spins.
//
// Kinematic rows first. A first-order form of a mechanical system has rows ẋ_i = v_p (positions
// whose rate is one velocity state): in the Newton matrix I − γJ such a row holds exactly two
// nonzeros, d at (i, i) and a at (i, p) (the difference quotient of ẋ_i is exactly zero in every
// other column). Its variable is eliminated exactly, x_i = (b_i − a x_p) / d, before the LU: the
// remaining matrix, A_KK − A_KE D⁻¹ A_Ep on the kept variables K, is the familiar
// I − γC − γ²K form of the velocity equations, about half the size (the LU an eighth of the
// work). Rows with other nonzeros (the Euler-angle rates, which depend on the angles) stay in the
// LU. The same linear system is solved; only the rounding differs.
struct Content {
  explicit Content(int size)
      : n(static_cast<std::size_t>(size)), lu(n * n), pivot(n), kept_index(n), other(n), count(n) {}
  std::size_t n, m = 0;            // size, kept variables
  std::vector<double> lu;          // of the kept variables: L (unit, below the diagonal) and U
  std::vector<std::size_t> pivot;  // row exchanged with row k at step k
  struct Eliminated {
    std::size_t i, p;  // variable and its partner (p == n: none)
    double d, a;       // x_i = (b_i − a x_p) / d
  };
  std::vector<Eliminated> elim;
  std::vector<std::size_t> kept;        // kept variables, ascending
  std::vector<std::size_t> kept_index;  // n for an eliminated variable
  std::vector<double> scaled;           // A_Ki / d_i for each eliminated i, m at a time
  std::vector<double> work;
  std::vector<std::size_t> other, count;
  sunindextype last_flag = 0;

  // Newton matrix given as a Jacobian and γ (set_newton_jacobian) for the next setup.
  const double* jacobian = nullptr;
  double gamma = 0;
  bool new_jacobian = false, pattern_known = false;

  // count[i], other[i]: the off-diagonal nonzeros of row i and the column of the last of them.
  template <class Entry>
  void find_pattern(Entry entry) {
    std::fill(count.begin(), count.end(), 0);
    std::fill(other.begin(), other.end(), n);
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t i = 0; i < n; ++i)
        if (i != j && entry(i, j) != 0.0) ++count[i], other[i] = j;
  }

  // 0, or the 1-based column of the first zero pivot. entry(i, j): the Newton matrix's (i, j).
  template <class Entry>
  std::size_t factorize(Entry entry) {
    // Rows with the diagonal and at most one other nonzero (count and other from find_pattern).
    auto candidate = [&](std::size_t i) { return count[i] <= 1 && entry(i, i) != 0.0; };
    elim.clear();
    kept.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t p = other[i];
      // Eliminated only if its partner is kept (no chains).
      if (candidate(i) && (p == n || !candidate(p)))
        elim.push_back({i, p, entry(i, i), p == n ? 0.0 : entry(i, p)});
      else
        kept.push_back(i);
    }
    m = kept.size();
    std::fill(kept_index.begin(), kept_index.end(), n);
    for (std::size_t r = 0; r < m; ++r) kept_index[kept[r]] = r;
    scaled.resize(m * elim.size());
    work.resize(m);
    // The reduced matrix on K.
    for (std::size_t c = 0; c < m; ++c) {
      double* dst = lu.data() + c * m;
      for (std::size_t r = 0; r < m; ++r) dst[r] = entry(kept[r], kept[c]);
    }
    for (std::size_t e = 0; e < elim.size(); ++e) {
      const Eliminated& el = elim[e];
      double* s = scaled.data() + e * m;
      for (std::size_t r = 0; r < m; ++r) s[r] = entry(kept[r], el.i) / el.d;
      if (el.p == n || el.a == 0.0) continue;
      double* cp = lu.data() + kept_index[el.p] * m;
      for (std::size_t r = 0; r < m; ++r) cp[r] -= s[r] * el.a;
    }
    return decompose();
  }

  // From the SUNMatrix (column-major).
  std::size_t factorize_matrix(const double* a) {
    auto entry = [a, this](std::size_t i, std::size_t j) { return a[j * n + i]; };
    find_pattern(entry);
    pattern_known = false;
    return factorize(entry);
  }

  // From J and γ: the entries SUNMatScaleAddI(−γ, J) forms, (−γ) J_ij and (−γ) J_ii + 1, read
  // where they are needed. The pattern (a property of J) is found once per Jacobian.
  std::size_t factorize_jacobian() {
    const double* jd = jacobian;
    const double c = -gamma;
    auto entry = [jd, c, this](std::size_t i, std::size_t j) {
      const double v = c * jd[j * n + i];
      return i == j ? v + 1.0 : v;
    };
    if (new_jacobian || !pattern_known) find_pattern(entry);
    pattern_known = true;
    return factorize(entry);
  }

  // LU with partial pivoting of lu (m x m), in place.
  std::size_t decompose() {
    for (std::size_t k = 0; k < m; ++k) {
      double* ck = lu.data() + k * m;
      std::size_t p = k;
      for (std::size_t i = k + 1; i < m; ++i)
        if (std::abs(ck[i]) > std::abs(ck[p])) p = i;
      pivot[k] = p;
      if (ck[p] == 0.0) return kept[k] + 1;
      if (p != k)
        for (std::size_t j = 0; j < m; ++j) std::swap(lu[j * m + k], lu[j * m + p]);
      const double inv = 1.0 / ck[k];
      for (std::size_t i = k + 1; i < m; ++i) ck[i] *= inv;
      for (std::size_t j = k + 1; j < m; ++j) {
        double* cj = lu.data() + j * m;
        const double f = cj[k];
        if (f == 0.0) continue;
        for (std::size_t i = k + 1; i < m; ++i) cj[i] -= f * ck[i];
      }
    }
    return 0;
  }

  void solve(double* x) {
    double* y = work.data();
    for (std::size_t r = 0; r < m; ++r) y[r] = x[kept[r]];
    for (std::size_t e = 0; e < elim.size(); ++e) {
      const double bi = x[elim[e].i];
      const double* s = scaled.data() + e * m;
      for (std::size_t r = 0; r < m; ++r) y[r] -= s[r] * bi;
    }
    for (std::size_t k = 0; k < m; ++k)
      if (pivot[k] != k) std::swap(y[k], y[pivot[k]]);
    for (std::size_t k = 0; k < m; ++k) {  // L y = P b, L unit lower, by columns
      const double* ck = lu.data() + k * m;
      const double yk = y[k];
      for (std::size_t i = k + 1; i < m; ++i) y[i] -= yk * ck[i];
    }
    for (std::size_t k = m; k-- > 0;) {  // U x = y, by columns
      const double* ck = lu.data() + k * m;
      y[k] /= ck[k];
      const double yk = y[k];
      for (std::size_t i = 0; i < k; ++i) y[i] -= yk * ck[i];
    }
    for (std::size_t r = 0; r < m; ++r) x[kept[r]] = y[r];
    for (const Eliminated& el : elim)
      x[el.i] = (x[el.i] - (el.p == n ? 0.0 : el.a * x[el.p])) / el.d;
  }
};

Content& content(SUNLinearSolver s) {
  return *static_cast<Content*>(s->content);
}

SUNLinearSolver_Type get_type(SUNLinearSolver) {
  return SUNLINEARSOLVER_DIRECT;
}
SUNLinearSolver_ID get_id(SUNLinearSolver) {
  return SUNLINEARSOLVER_CUSTOM;
}
int initialize(SUNLinearSolver s) {
  content(s).last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

int setup(SUNLinearSolver s, SUNMatrix a) {
  Content& c = content(s);
  // As SUNLinSol_Dense: a zero pivot is a recoverable failure (the integrator retries with a
  // smaller step), flagged with its 1-based column.
  std::size_t zero;
  if (c.jacobian) {
    zero = c.factorize_jacobian();
    c.jacobian = nullptr;  // for this setup only
  } else {
    zero = c.factorize_matrix(SM_DATA_D(a));
  }
  c.last_flag = static_cast<sunindextype>(zero);
  return zero == 0 ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
}

int solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
  Content& c = content(s);
  double* xv = N_VGetArrayPointer(x);
  const double* bv = N_VGetArrayPointer(b);
  if (xv != bv) std::memcpy(xv, bv, sizeof(double) * c.n);
  c.solve(xv);
  c.last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

sunindextype last_flag(SUNLinearSolver s) {
  return content(s).last_flag;
}

int space(SUNLinearSolver s, long* lenrw, long* leniw) {
  const auto n = static_cast<long>(content(s).n);
  *lenrw = n * n + n;
  *leniw = n;
  return SUNLS_SUCCESS;
}

int free_solver(SUNLinearSolver s) {
  if (!s) return SUNLS_SUCCESS;
  delete static_cast<Content*>(s->content);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

}  // namespace

void set_newton_jacobian(SUNLinearSolver s, const double* jacobian, double gamma,
                         bool new_jacobian) {
  Content& c = content(s);
  c.jacobian = jacobian;
  c.gamma = gamma;
  c.new_jacobian = new_jacobian;
}

SUNLinearSolver make_dense_lu_solver(int n, SUNContext ctx) {
  SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
  if (!s) throw std::bad_alloc();
  s->ops->gettype = get_type;
  s->ops->getid = get_id;
  s->ops->initialize = initialize;
  s->ops->setup = setup;
  s->ops->solve = solve;
  s->ops->lastflag = last_flag;
  s->ops->space = space;
  s->ops->free = free_solver;
  s->content = new Content(n);
  return s;
}

}  // namespace flexrail::integrate
