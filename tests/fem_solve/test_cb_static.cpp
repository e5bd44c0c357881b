// Craig–Bampton static case on the small cylinder "axle" of test_craig_bampton.cpp: vertical
// loads near the ends with both bearings clamped, solved in the reduced basis (the bearing
// reactions are the Lagrange multipliers) against the full FE solve, for a growing mode count.
// In the validation suite: four reductions take about 2 s, too long under the sanitizers.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "common/error.hpp"
#include "solver/fem/assembly.hpp"
#include "solver/fem/craig_bampton.hpp"
#include "solver/fem/invariants.hpp"
#include "solver/fem/modal_analysis.hpp"
#include "tests/fem_solve/cb_static_solve.hpp"
#include "tests/fem_solve/cylinder_on_bearings.hpp"
#include "tests/fem_solve/fe_solve_helpers.hpp"
#include "tests/fem_solve/test_meshes.hpp"

namespace flexrail::fem {
namespace {

using testing::kSteel;
using testing::reduce;
using testing::setup;

// Loads: 10 kN up (+Z) at the bottom node (section 0) of the surface at y = ±0.75.
Eigen::VectorXd wheel_loads(const Mesh& mesh, std::vector<int>& loaded) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * mesh.node_count());
  for (Eigen::Index a = 0; a < mesh.node_count(); ++a)
    if (std::abs(std::abs(mesh.nodes(a, 1)) - 0.75) < 1e-9 && std::abs(mesh.nodes(a, 0)) < 1e-12 &&
        std::abs(mesh.nodes(a, 2) + 0.1) < 1e-12) {
      f[3 * a + 2] = 1e4;
      loaded.push_back(static_cast<int>(a));
    }
  return f;
}

TEST(CraigBamptonStatic, StaticLoadInReducedBasisMatchesFullSolve) {
  const auto& s = setup();
  std::vector<int> loaded;
  const Eigen::VectorXd f = wheel_loads(s.mesh, loaded);
  ASSERT_EQ(loaded.size(), 2u);
  std::vector<bool> tied(s.mesh.node_count(), false);
  for (const auto& b : s.bearings)
    for (const auto a : b.nodes) tied[a] = true;
  const Eigen::VectorXd full = testing::solve_with_prescribed(
      s.mesh, s.sys.stiffness, [&](int a) { return tied[a]; },
      [](const Eigen::Vector3d&) { return Eigen::Vector3d::Zero(); }, f);
  // Axle centre (on the axis at y = 0) and a "sensor circle": the ring ρ = r/2 at y = 0.5.
  int centre = -1;
  std::vector<int> circle;
  for (Eigen::Index a = 0; a < s.mesh.node_count(); ++a) {
    const double rho = std::hypot(s.mesh.nodes(a, 0), s.mesh.nodes(a, 2));
    if (rho < 1e-12 && std::abs(s.mesh.nodes(a, 1)) < 1e-12) centre = static_cast<int>(a);
    if (std::abs(rho - 0.05) < 1e-9 && std::abs(s.mesh.nodes(a, 1) - 0.5) < 1e-9)
      circle.push_back(static_cast<int>(a));
  }
  ASSERT_GE(centre, 0);
  ASSERT_EQ(circle.size(), 8u);
  double previous_tread_error = 1e300;
  for (const int count : {8, 16, 32, 64}) {
    const auto cb = reduce(count);
    const Eigen::VectorXd red = testing::reduced_static(cb, s.mesh, s.bearings, f);
    const double uc = full[3 * centre + 2];
    const double centre_error = std::abs(red[3 * centre + 2] - uc) / std::abs(uc);
    const double circle_error = testing::group_error(red, full, circle),
                 tread_error = testing::group_error(red, full, loaded);
    std::printf("  %2d fixed-interface modes: axle %.3e  sensor circle %.3e  loaded nodes %.3e\n",
                count, centre_error, circle_error, tread_error);
    if (count == 64) {
      // The acceptance bound (1%) at the axle and the sensor circle.
      EXPECT_LT(centre_error, 0.01);
      EXPECT_LT(circle_error, 0.01);
    }
    // Residual flexibility of the dropped modes shrinks as modes are added.
    EXPECT_LT(tread_error, previous_tread_error);
    previous_tread_error = tread_error;
  }
}

}  // namespace
}  // namespace flexrail::fem
