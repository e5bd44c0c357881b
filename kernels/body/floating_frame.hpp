#pragma once
// Floating-frame-of-reference inertia terms of a flexible body over W lanes (DESIGN.md
// "Motion", manual 28.3.1): mass matrix and quadratic velocity vector from the inertia
// invariants, including the gyroscopic and centrifugal terms of a fast spin.
//
// A point of the body sits at r = R + A u, u = x + Φ w (x undeformed, Φ the mode shapes, w the
// modal coordinates). With body-frame angular velocity ω and the generalized velocities
// v = [Ṙ, ω, ẇ] the virtual work of the inertia forces ∫ρ δrᵀ r̈ dV gives (Shabana, Dynamics of
// Multibody Systems, 3rd ed., §5.4, written here in body-frame components):
//
//   translation (body components, the caller rotates by A):
//     m a_R + (−S̃_u) ω̇ + S_t ẅ = F − [ω̃ω̃ S_u + 2 ω̃ S_t ẇ]
//   rotation:
//     S̃_u a_R + J(w) ω̇ + M_ωf(w) ẅ = T − [ω̃ J ω + 2 ∫ρ ũ ω̃ Φẇ]
//   elastic:
//     S_tᵀ a_R + M_ωfᵀ ω̇ + ẅ + D ẇ + K w = Q_f − [∫ρ Φᵀ ω̃ω̃ u + 2 ∫ρ Φᵀ ω̃ Φ ẇ]
//
// with a_R = Aᵀ R̈, S_u = ∫ρ u = c0 + S_t w, J(w) = ∫ρ ũᵀũ, M_ωf(w) = ∫ρ ũ Φ. This kernel
// evaluates, per lane, S_u, J, M_ωf and the three bracketed quadratic velocity terms (the
// values subtracted on the right: returned with their minus sign as Q_R, Q_ω, Q_f).
// Every integral is a contraction of the invariants in FloatingFrameModel; nothing is assumed
// about mean axes, so the code is exact for any basis (for Craig–Bampton modes with the rigid
// modes removed S_t ≈ 0, which we do not rely on). A rigid body is the case nm = 0.
#include <cstddef>
#include <vector>

#include "common/lanes.hpp"

namespace flexrail::kernels {

// Immutable invariants (built once from the reduced model, shared by every lane and thread).
struct FloatingFrameModel {
  int nm = 0;                // flexible modes
  double mass = 0;           // m
  double c0[3] = {0, 0, 0};  // ∫ρ x
  double xx0[3][3] = {};     // ∫ρ x xᵀ
  std::vector<double> st;    // S_t, row-major 3 x nm: st[i*nm + k] = ∫ρ Φ_ik
  std::vector<double> pos;   // pos[(i*3 + j)*nm + k] = ∫ρ x_i Φ_jk
  std::vector<double> mm;    // mm[((i*3 + j)*nm + k)*nm + l] = ∫ρ Φ_ik Φ_jl
  // Derived from mm by finish_floating_frame_model (below), laid out for the kernel: each block
  // by columns, so that its products with w run over contiguous memory for any lane count:
  // mm_cols[((i*3 + j)*nm + l)*nm + k] = mm[((i*3 + j)*nm + k)*nm + l];
  std::vector<double> mm_cols;
  // The gyroscopic blocks G_m = Σ_{i≠j} −ε_ijm ∫ρ Φ_iᵀ Φ_j (so that ∫ρ Φᵀ ω̃ Φ = Σ_m ω_m G_m), by
  // columns: gyro_cols[(m*nm + l)*nm + k] = (G_m)_kl.
  std::vector<double> gyro_cols;
};

namespace detail {
inline constexpr int eps(int a, int b, int c) {  // Levi-Civita symbol
  return (a == b || b == c || a == c) ? 0 : (((b - a + 3) % 3 == 1) ? 1 : -1);
}
}  // namespace detail

// Fills the derived arrays of a model whose nm and mm are set.
inline void finish_floating_frame_model(FloatingFrameModel& model) {
  const std::size_t n = static_cast<std::size_t>(model.nm);
  model.mm_cols.assign(9 * n * n, 0.0);
  model.gyro_cols.assign(3 * n * n, 0.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const std::size_t ij = static_cast<std::size_t>(i * 3 + j);
      const int m3 = 3 - i - j;
      const double sgn = i == j ? 0.0 : -detail::eps(i, j, m3);
      for (std::size_t k = 0; k < n; ++k)
        for (std::size_t l = 0; l < n; ++l) {
          const double v = model.mm[(ij * n + k) * n + l];
          model.mm_cols[(ij * n + l) * n + k] = v;
          if (i != j) model.gyro_cols[(static_cast<std::size_t>(m3) * n + l) * n + k] += sgn * v;
        }
    }
}

// Caller-owned per-lane scratch and results, sized once for a model (no allocation per call).
// Layout: a quantity q with index a on lane l at q[a*W + l].
template <int W>
struct FloatingFrameTerms {
  explicit FloatingFrameTerms(int nm)
      : mwf(static_cast<std::size_t>(3 * nm * W)),
        qf(static_cast<std::size_t>(nm * W)),
        v(static_cast<std::size_t>(9 * nm * W)),
        gwd(static_cast<std::size_t>(3 * nm * W)) {}
  double su[3 * W];         // S_u = ∫ρ u
  double j[9 * W];          // J(w) row-major 3x3
  std::vector<double> mwf;  // M_ωf row-major 3 x nm: mwf[(a*nm + k)*W + l]
  double qr[3 * W];         // −(ω̃ω̃ S_u + 2 ω̃ S_t ẇ)
  double qw[3 * W];         // −(ω̃ J ω + 2 ∫ρ ũ ω̃ Φẇ)
  std::vector<double> qf;   // −(∫ρ Φᵀ ω̃ω̃ u + 2 ∫ρ Φᵀ ω̃ Φ ẇ)
  // scratch
  std::vector<double> v;    // v[((i*3 + j)*nm + k)*W + l] = ∫ρ Φ_ik (Φw)_j
  std::vector<double> gwd;  // ∫ρ Φᵀ ω̃ Φ ẇ (first nm x W; G_m ẇ for m = 0, 1, 2 before)
};

namespace detail {
// out[k*W + l] = Σ_q a[q*n + k] x[q*W + l] for a matrix stored by columns (n x n), summed over q
// in ascending order for every lane. Four columns at a time: each output is loaded and stored
// once per four columns instead of once per column (the same sums in the same order).
template <int W>
inline void columns_times(const double* a, int n, const double* x, double* out) {
  const std::size_t un = static_cast<std::size_t>(n), len = un * static_cast<std::size_t>(W);
  constexpr std::size_t uw = static_cast<std::size_t>(W);
#pragma omp simd
  for (std::size_t i = 0; i < len; ++i) out[i] = 0.0;
  std::size_t q = 0;
  for (; q + 4 <= un; q += 4) {
    const double* c0 = a + q * un;
    const double* c1 = c0 + un;
    const double* c2 = c1 + un;
    const double* c3 = c2 + un;
    const double* x0 = x + q * uw;
    if constexpr (W == 1) {
      const double s0 = x0[0], s1 = x0[1], s2 = x0[2], s3 = x0[3];
#pragma omp simd
      for (std::size_t k = 0; k < un; ++k)
        out[k] = (((out[k] + c0[k] * s0) + c1[k] * s1) + c2[k] * s2) + c3[k] * s3;
    } else {
      const double* x1 = x0 + uw;
      const double* x2 = x1 + uw;
      const double* x3 = x2 + uw;
      for (std::size_t k = 0; k < un; ++k) {
        const double a0 = c0[k], a1 = c1[k], a2 = c2[k], a3 = c3[k];
        double* o = out + k * uw;
#pragma omp simd
        for (std::size_t l = 0; l < uw; ++l)
          o[l] = (((o[l] + a0 * x0[l]) + a1 * x1[l]) + a2 * x2[l]) + a3 * x3[l];
      }
    }
  }
  for (; q < un; ++q) {
    const double* col = a + q * un;
    const double* xq = x + q * uw;
    if constexpr (W == 1) {
      const double s = xq[0];
#pragma omp simd
      for (std::size_t k = 0; k < un; ++k) out[k] += col[k] * s;
    } else {
      for (std::size_t k = 0; k < un; ++k) {
        const double c = col[k];
#pragma omp simd
        for (std::size_t l = 0; l < uw; ++l) out[k * uw + l] += c * xq[l];
      }
    }
  }
}
}  // namespace detail

// w, wd: nm x W modal coordinates and velocities; omega: 3 x W body-frame angular velocity.
template <int W>
void floating_frame_terms(const FloatingFrameModel& model, const double* w, const double* wd,
                          const double* omega, FloatingFrameTerms<W>& out) {
  const int nm = model.nm;
  const std::size_t unm = static_cast<std::size_t>(nm);

  // V_ij = (∫ρ Φ_i Φ_jᵀ) w, with ∫ρ Φᵀ ω̃ Φ ẇ the only O(nm²) work: nine (and three) matrix–
  // vector products, accumulated a column at a time (contiguous in k and the lanes, so they
  // vectorize for one lane as for many; every lane sums over q in the same order).
  for (int ij = 0; ij < 9; ++ij)
    detail::columns_times<W>(model.mm_cols.data() + static_cast<std::size_t>(ij) * unm * unm, nm, w,
                             out.v.data() + static_cast<std::size_t>(ij) * unm * W);
  auto V = [&](int i, int j, int k, int l) -> double {
    return out.v[((static_cast<std::size_t>(i * 3 + j)) * unm + static_cast<std::size_t>(k)) * W +
                 static_cast<std::size_t>(l)];
  };
  auto P = [&](int i, int j, int k) -> double {
    return model.pos[static_cast<std::size_t>(i * 3 + j) * unm + static_cast<std::size_t>(k)];
  };

  // S_u = c0 + S_t w and U = ∫ρ u uᵀ = xx0 + X + Xᵀ + Y, with X_ij = ∫ρ x_i (Φw)_j and
  // Y_ij = ∫ρ (Φw)_i (Φw)_j = Σ_k w_k V_ij,k.
  double uu[9][W];
  for (int i = 0; i < 3; ++i) {
#pragma omp simd
    for (int l = 0; l < W; ++l) out.su[i * W + l] = model.c0[i];
    for (int k = 0; k < nm; ++k) {
      const double s = model.st[static_cast<std::size_t>(i) * unm + static_cast<std::size_t>(k)];
#pragma omp simd
      for (int l = 0; l < W; ++l) out.su[i * W + l] += s * w[k * W + l];
    }
  }
  // X_ij = Σ_k P(i,j,k) w_k, Y_ij = Σ_k w_k V(i,j,k) and C_ji = Σ_k ẇ_k (P(j,i,k) + V(i,j,k))
  // (used below) in one sweep over the modes: 27 independent sums (each in ascending k, as a
  // sum of its own), so that one lane is not bound by the latency of one addition after another.
  double xs[9][W] = {}, ys[9][W] = {}, c[9][W] = {};
  for (int k = 0; k < nm; ++k) {
    const double* wk = w + k * W;
    const double* wdk = wd + k * W;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const int ij = i * 3 + j, ji = j * 3 + i;
        const double p = P(i, j, k), pt = P(j, i, k);
        const double* v =
            out.v.data() + (static_cast<std::size_t>(ij) * unm + static_cast<std::size_t>(k)) * W;
#pragma omp simd
        for (int l = 0; l < W; ++l) {
          xs[ij][l] += p * wk[l];
          ys[ij][l] += wk[l] * v[l];
          c[ji][l] += wdk[l] * (pt + v[l]);
        }
      }
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int ij = i * 3 + j, ji = j * 3 + i;
#pragma omp simd
      for (int l = 0; l < W; ++l) uu[ij][l] = model.xx0[i][j] + xs[ij][l] + xs[ji][l] + ys[ij][l];
    }
  // J = tr(U) I − U.
  for (int l = 0; l < W; ++l) {
    const double tr = uu[0][l] + uu[4][l] + uu[8][l];
    for (int a = 0; a < 9; ++a) out.j[a * W + l] = ((a % 4 == 0) ? tr : 0.0) - uu[a][l];
  }

  // M_ωf(:,k) = ∫ρ u × Φ_k: (u × Φ_k)_a = ε_abc u_b Φ_ck, ∫ρ u_b Φ_ck = P(b,c,k) + V(c,b,k).
  for (int a = 0; a < 3; ++a)
    for (int k = 0; k < nm; ++k) {
      double* dst =
          out.mwf.data() + (static_cast<std::size_t>(a) * unm + static_cast<std::size_t>(k)) * W;
#pragma omp simd
      for (int l = 0; l < W; ++l) dst[l] = 0.0;
      for (int b = 0; b < 3; ++b)
        for (int d = 0; d < 3; ++d) {
          const int e = detail::eps(a, b, d);
          if (e == 0) continue;
          const double p = P(b, d, k);
#pragma omp simd
          for (int l = 0; l < W; ++l) dst[l] += e * (p + V(d, b, k, l));
        }
    }

  // C_ba = ∫ρ u_b (Φẇ)_a = Σ_k ẇ_k (P(b,a,k) + V(a,b,k)): summed above, c[b*3 + a].
  // gwd = Σ_ij ω̃_ij ∫ρ Φ_iᵀ Φ_j ẇ = Σ_m ω_m G_m ẇ, ω̃_ij = −ε_ijm ω_m.
  for (int m3 = 0; m3 < 3; ++m3)
    detail::columns_times<W>(model.gyro_cols.data() + static_cast<std::size_t>(m3) * unm * unm, nm,
                             wd, out.gwd.data() + static_cast<std::size_t>(m3) * unm * W);
  for (int k = 0; k < nm; ++k) {
    double* g = out.gwd.data() + static_cast<std::size_t>(k) * W;
    const double* g1 = g + unm * W;
    const double* g2 = g + 2 * unm * W;
#pragma omp simd
    for (int l = 0; l < W; ++l)
      g[l] = omega[l] * g[l] + omega[W + l] * g1[l] + omega[2 * W + l] * g2[l];
  }

  for (int l = 0; l < W; ++l) {
    const double om[3] = {omega[l], omega[W + l], omega[2 * W + l]};
    // B = ω̃ω̃ = ω ωᵀ − |ω|² I.
    const double om2 = om[0] * om[0] + om[1] * om[1] + om[2] * om[2];
    double bm[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) bm[i][j] = om[i] * om[j] - (i == j ? om2 : 0.0);
    // S_t ẇ.
    double stwd[3] = {0, 0, 0};
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < nm; ++k)
        stwd[i] += model.st[static_cast<std::size_t>(i) * unm + static_cast<std::size_t>(k)] *
                   wd[k * W + l];
    const double su[3] = {out.su[l], out.su[W + l], out.su[2 * W + l]};
    // Q_R = −(ω̃ω̃ S_u + 2 ω × S_t ẇ).
    const double cross[3] = {om[1] * stwd[2] - om[2] * stwd[1], om[2] * stwd[0] - om[0] * stwd[2],
                             om[0] * stwd[1] - om[1] * stwd[0]};
    for (int i = 0; i < 3; ++i)
      out.qr[i * W + l] =
          -(bm[i][0] * su[0] + bm[i][1] * su[1] + bm[i][2] * su[2] + 2.0 * cross[i]);
    // Q_ω = −(ω × J ω + 2 (ω tr C − Cᵀ ω)), (Cᵀω)_a = Σ_b C_ba ω_b.
    double jw[3];
    for (int i = 0; i < 3; ++i)
      jw[i] = out.j[(i * 3) * W + l] * om[0] + out.j[(i * 3 + 1) * W + l] * om[1] +
              out.j[(i * 3 + 2) * W + l] * om[2];
    const double gyro[3] = {om[1] * jw[2] - om[2] * jw[1], om[2] * jw[0] - om[0] * jw[2],
                            om[0] * jw[1] - om[1] * jw[0]};
    const double trc = c[0][l] + c[4][l] + c[8][l];
    for (int a = 0; a < 3; ++a) {
      const double ctw =
          c[0 * 3 + a][l] * om[0] + c[1 * 3 + a][l] * om[1] + c[2 * 3 + a][l] * om[2];
      out.qw[a * W + l] = -(gyro[a] + 2.0 * (om[a] * trc - ctw));
    }
    // Q_f,k = −(Σ_ij B_ij ∫ρ Φ_ik u_j + 2 gwd_k), ∫ρ Φ_ik u_j = P(j,i,k) + V(i,j,k).
    for (int k = 0; k < nm; ++k) {
      double s = 0.0;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) s += bm[i][j] * (P(j, i, k) + V(i, j, k, l));
      out.qf[static_cast<std::size_t>(k) * W + l] =
          -(s + 2.0 * out.gwd[static_cast<std::size_t>(k) * W + l]);
    }
  }
}

}  // namespace flexrail::kernels
