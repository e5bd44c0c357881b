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

  // Four columns at a time (each entry of y loaded and stored once per four columns; the small
  // triangles inside a block first): every entry receives the same subtractions in the same
  // order as one column after the other, so the same bits.
  void solve(double* x) {
    double* y = work.data();
    for (std::size_t r = 0; r < m; ++r) y[r] = x[kept[r]];
    const std::size_t ne = elim.size();
    std::size_t e = 0;
    for (; e + 4 <= ne; e += 4) {
      const double b0 = x[elim[e].i], b1 = x[elim[e + 1].i], b2 = x[elim[e + 2].i],
                   b3 = x[elim[e + 3].i];
      const double* s0 = scaled.data() + e * m;
      const double* s1 = s0 + m;
      const double* s2 = s1 + m;
      const double* s3 = s2 + m;
      for (std::size_t r = 0; r < m; ++r)
        y[r] = (((y[r] - s0[r] * b0) - s1[r] * b1) - s2[r] * b2) - s3[r] * b3;
    }
    for (; e < ne; ++e) {
      const double bi = x[elim[e].i];
      const double* s = scaled.data() + e * m;
      for (std::size_t r = 0; r < m; ++r) y[r] -= s[r] * bi;
    }
    for (std::size_t k = 0; k < m; ++k)
      if (pivot[k] != k) std::swap(y[k], y[pivot[k]]);
    std::size_t k = 0;
    for (; k + 4 <= m; k += 4) {  // L y = P b, L unit lower, by columns
      const double* c0 = lu.data() + k * m;
      const double* c1 = c0 + m;
      const double* c2 = c1 + m;
      const double* c3 = c2 + m;
      y[k + 1] -= y[k] * c0[k + 1];
      y[k + 2] -= y[k] * c0[k + 2];
      y[k + 2] -= y[k + 1] * c1[k + 2];
      y[k + 3] -= y[k] * c0[k + 3];
      y[k + 3] -= y[k + 1] * c1[k + 3];
      y[k + 3] -= y[k + 2] * c2[k + 3];
      const double y0 = y[k], y1 = y[k + 1], y2 = y[k + 2], y3 = y[k + 3];
      for (std::size_t i = k + 4; i < m; ++i)
        y[i] = (((y[i] - y0 * c0[i]) - y1 * c1[i]) - y2 * c2[i]) - y3 * c3[i];
    }
    for (; k < m; ++k) {
      const double* ck = lu.data() + k * m;
      const double yk = y[k];
      for (std::size_t i = k + 1; i < m; ++i) y[i] -= yk * ck[i];
    }
    std::size_t top = m;  // U x = y, by columns from the last: columns top-1 down to top-4
    for (; top >= 4; top -= 4) {
      const std::size_t k3 = top - 1, k2 = top - 2, k1 = top - 3, k0 = top - 4;
      const double* c3 = lu.data() + k3 * m;
      const double* c2 = lu.data() + k2 * m;
      const double* c1 = lu.data() + k1 * m;
      const double* c0 = lu.data() + k0 * m;
      y[k3] /= c3[k3];
      y[k2] -= y[k3] * c3[k2];
      y[k1] -= y[k3] * c3[k1];
      y[k0] -= y[k3] * c3[k0];
      y[k2] /= c2[k2];
      y[k1] -= y[k2] * c2[k1];
      y[k0] -= y[k2] * c2[k0];
      y[k1] /= c1[k1];
      y[k0] -= y[k1] * c1[k0];
      y[k0] /= c0[k0];
      const double y3 = y[k3], y2 = y[k2], y1 = y[k1], y0 = y[k0];
      for (std::size_t i = 0; i < k0; ++i)
        y[i] = (((y[i] - y3 * c3[i]) - y2 * c2[i]) - y1 * c1[i]) - y0 * c0[i];
    }
    for (std::size_t kk = top; kk-- > 0;) {
      const double* ck = lu.data() + kk * m;
      y[kk] /= ck[kk];
      const double yk = y[kk];
      for (std::size_t i = 0; i < kk; ++i) y[i] -= yk * ck[i];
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
