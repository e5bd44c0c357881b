// The floating-frame kernel against the definition it contracts: a cloud of particles whose
// inertia terms are summed particle by particle. For particles the volume integrals are exact
// sums, so the invariants of the kernel and the direct sums must agree to round-off.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "kernels/body/floating_frame.hpp"
#include "solver/body/floating_frame_model.hpp"
#include "tests/body/particle_cloud.hpp"

namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

Matrix3d skew(const Vector3d& a) {
  Matrix3d s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

using Cloud = flexrail::test_support::ParticleCloud;
using flexrail::test_support::invariants_of;

Cloud random_cloud(int n, int nm, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Cloud c;
  c.nm = nm;
  for (int p = 0; p < n; ++p) {
    c.m.push_back(1.0 + u(gen) * 0.5);
    c.x.emplace_back(u(gen), u(gen) * 2.0, u(gen));
    Eigen::Matrix<double, 3, Eigen::Dynamic> f(3, nm);
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < nm; ++k) f(i, k) = u(gen) * 0.1;
    c.phi.push_back(f);
  }
  return c;
}

// Direct sums: L_p = [I, −ũ_p, Φ_p] maps v = [Ṙ_body, ω, ẇ] to the particle's body-frame velocity;
// M = Σ m Lᵀ L and the quadratic velocity vector −Σ m Lᵀ (ω̃ω̃ u + 2 ω̃ Φ ẇ).
void direct(const Cloud& c, const VectorXd& w, const VectorXd& wd, const Vector3d& om,
            MatrixXd& mass, VectorXd& qv) {
  const int n = 6 + c.nm;
  mass = MatrixXd::Zero(n, n);
  qv = VectorXd::Zero(n);
  for (std::size_t p = 0; p < c.m.size(); ++p) {
    const Vector3d u = c.x[p] + c.phi[p] * w;
    Eigen::MatrixXd l(3, n);
    l.block<3, 3>(0, 0) = Matrix3d::Identity();
    l.block<3, 3>(0, 3) = -skew(u);
    l.block(0, 6, 3, c.nm) = c.phi[p];
    mass += c.m[p] * l.transpose() * l;
    const Vector3d acc = om.cross(om.cross(u)) + 2.0 * om.cross(c.phi[p] * wd);
    qv -= c.m[p] * l.transpose() * acc;
  }
}

template <int W>
void kernel(const flexrail::kernels::FloatingFrameModel& model, const std::vector<VectorXd>& w,
            const std::vector<VectorXd>& wd, const std::vector<Vector3d>& om,
            flexrail::kernels::FloatingFrameTerms<W>& out) {
  const int nm = model.nm;
  std::vector<double> wl(static_cast<std::size_t>(nm * W)), wdl(static_cast<std::size_t>(nm * W)),
      oml(3 * W);
  for (int l = 0; l < W; ++l) {
    for (int k = 0; k < nm; ++k) {
      wl[static_cast<std::size_t>(k * W + l)] = w[static_cast<std::size_t>(l)](k);
      wdl[static_cast<std::size_t>(k * W + l)] = wd[static_cast<std::size_t>(l)](k);
    }
    for (int i = 0; i < 3; ++i)
      oml[static_cast<std::size_t>(i * W + l)] = om[static_cast<std::size_t>(l)](i);
  }
  flexrail::kernels::floating_frame_terms<W>(model, wl.data(), wdl.data(), oml.data(), out);
}

}  // namespace

// Kernel = direct sums to 1e-12 relative (round-off of sums of ~100 terms of order 1).
TEST(FloatingFrame, MatchesParticleSums) {
  const int nm = 5;
  const Cloud c = random_cloud(40, nm, 3);
  const auto model = flexrail::body::make_floating_frame_model(invariants_of(c));
  std::mt19937 gen(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 4; ++trial) {
    VectorXd w(nm), wd(nm);
    for (int k = 0; k < nm; ++k) w(k) = u(gen), wd(k) = 10 * u(gen);
    // A fast spin about the axle (Y) plus small yaw and roll rates, as on a rolling wheelset.
    const Vector3d om(0.3 * u(gen), 70.0 + u(gen), 0.2 * u(gen));
    MatrixXd mref;
    VectorXd qref;
    direct(c, w, wd, om, mref, qref);
    flexrail::kernels::FloatingFrameTerms<1> t(nm);
    kernel<1>(model, {w}, {wd}, {om}, t);

    const double ms = mref.cwiseAbs().maxCoeff(), qs = qref.cwiseAbs().maxCoeff();
    const Vector3d su(t.su[0], t.su[1], t.su[2]);
    EXPECT_LT((-skew(su) - mref.block<3, 3>(0, 3)).cwiseAbs().maxCoeff(), 1e-12 * ms);
    EXPECT_NEAR(model.mass, mref(0, 0), 1e-12 * ms);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(t.j[i * 3 + j], mref(3 + i, 3 + j), 1e-12 * ms);
    for (int a = 0; a < 3; ++a)
      for (int k = 0; k < nm; ++k)
        EXPECT_NEAR(t.mwf[static_cast<std::size_t>(a * nm + k)], mref(3 + a, 6 + k), 1e-12 * ms);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(t.qr[i], qref(i), 1e-12 * qs);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(t.qw[i], qref(3 + i), 1e-12 * qs);
    for (int k = 0; k < nm; ++k)
      EXPECT_NEAR(t.qf[static_cast<std::size_t>(k)], qref(6 + k), 1e-12 * qs);
  }
}

// DESIGN.md principle 2: W lanes with different states equal W single-lane calls bit for bit.
TEST(FloatingFrame, LanesEqualSingleCallsBitForBit) {
  const int nm = 6;
  const Cloud c = random_cloud(25, nm, 11);
  const auto model = flexrail::body::make_floating_frame_model(invariants_of(c));
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  constexpr int W = 8;
  std::vector<VectorXd> w(W), wd(W);
  std::vector<Vector3d> om(W);
  for (int l = 0; l < W; ++l) {
    w[l] = VectorXd(nm), wd[l] = VectorXd(nm);
    for (int k = 0; k < nm; ++k) w[l](k) = u(gen), wd[l](k) = u(gen);
    om[l] = Vector3d(u(gen), 50 * u(gen), u(gen));
  }
  flexrail::kernels::FloatingFrameTerms<W> batch(nm);
  kernel<W>(model, w, wd, om, batch);
  for (int l = 0; l < W; ++l) {
    flexrail::kernels::FloatingFrameTerms<1> one(nm);
    kernel<1>(model, {w[l]}, {wd[l]}, {om[l]}, one);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(one.su[i], batch.su[i * W + l]);
      EXPECT_EQ(one.qr[i], batch.qr[i * W + l]);
      EXPECT_EQ(one.qw[i], batch.qw[i * W + l]);
    }
    for (int a = 0; a < 9; ++a) EXPECT_EQ(one.j[a], batch.j[a * W + l]);
    for (int k = 0; k < 3 * nm; ++k)
      EXPECT_EQ(one.mwf[static_cast<std::size_t>(k)],
                batch.mwf[static_cast<std::size_t>(k * W + l)]);
    for (int k = 0; k < nm; ++k)
      EXPECT_EQ(one.qf[static_cast<std::size_t>(k)], batch.qf[static_cast<std::size_t>(k * W + l)]);
  }
}

// A rigid body is the same code with no modes: J is the rigid inertia and Q_ω = −ω × J ω.
TEST(FloatingFrame, RigidBodyIsTheNoModeCase) {
  Cloud c = random_cloud(10, 0, 2);
  const auto model = flexrail::body::make_floating_frame_model(invariants_of(c));
  const Vector3d om(0.1, 60.0, -0.2);
  MatrixXd mref;
  VectorXd qref;
  direct(c, VectorXd(0), VectorXd(0), om, mref, qref);
  flexrail::kernels::FloatingFrameTerms<1> t(0);
  kernel<1>(model, {VectorXd(0)}, {VectorXd(0)}, {om}, t);
  Matrix3d j;
  for (int a = 0; a < 9; ++a) j(a / 3, a % 3) = t.j[a];
  const Vector3d gyro = -om.cross(j * om);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(t.qw[i], gyro(i), 1e-12 * gyro.norm());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(t.qw[i], qref(3 + i), 1e-12 * gyro.norm());
}

namespace {

// The kernel's matrix-vector product (four columns at a time, for each lane) against the plain
// definition out_k = Σ_q a_kq x_q summed one column after the other in ascending q: the same
// additions in the same order (no fused operations, -ffp-contract=off), so bit for bit, for
// sizes with and without a remainder of the four-column blocks and for one and several lanes.
template <int W>
void check_columns_times(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto un = static_cast<std::size_t>(n);
  std::vector<double> a(un * un), x(un * W), out(un * W), ref(un * W, 0.0);
  for (double& v : a) v = u(gen);
  for (double& v : x) v = u(gen);
  for (std::size_t q = 0; q < un; ++q)
    for (std::size_t k = 0; k < un; ++k)
      for (std::size_t l = 0; l < static_cast<std::size_t>(W); ++l)
        ref[k * W + l] += a[q * un + k] * x[q * W + l];
  flexrail::kernels::detail::columns_times<W>(a.data(), n, x.data(), out.data());
  for (std::size_t i = 0; i < ref.size(); ++i)
    ASSERT_EQ(out[i], ref[i]) << "n " << n << " at " << i;
}

}  // namespace

TEST(FloatingFrame, BlockedProductIsThePlainSumBitForBit) {
  for (int n : {1, 3, 4, 7, 12, 62}) {
    check_columns_times<1>(n, 3u + static_cast<unsigned>(n));
    check_columns_times<3>(n, 5u + static_cast<unsigned>(n));
    check_columns_times<8>(n, 7u + static_cast<unsigned>(n));
  }
}
