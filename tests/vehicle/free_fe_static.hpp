#pragma once
// The full finite-element static solve of a free (floating) wheelset, for comparison with the
// rig's reduced model: the same mesh, the same rigid (RBE2-like) ties of the journal nodes to
// the two bearing centres as the Craig–Bampton reduction (solver/fem/craig_bampton.cpp), loads
// at the nodes and at the bearing centres, and the rigid-body motion removed the way the reduced
// model's floating frame removes it.
//
// The Craig–Bampton modes are mass-orthogonal to the rigid-body modes R (the reduction drops the
// six zero eigenvalues of the reduced problem, whose eigenvectors are R), so the rig's frame is
// the mean-axes (Tisserand) frame: Rᵀ M Φ = 0. The matching full problem is inertia relief:
//   K u = f − M R a,   Rᵀ M u = 0,
// the rigid accelerations a balancing whatever resultant f has (Rᵀ f = Rᵀ M R a). With Φᵀ M R = 0
// its Ritz approximation in the modes is Φᵀ K Φ w = Φᵀ f, the rig's static modal equation.
// Solved by holding one bearing centre (a statically determinate support, no reaction under a
// balanced load), then subtracting the mass-weighted rigid part.
//
// A spinning body (body-frame angular velocity ω) also carries the centrifugal load
// −M (ω̃ω̃ (x + u)) of the floating frame's quadratic velocity terms (kernels/body/
// floating_frame.hpp: Q_f = −∫ρ Φᵀ ω̃ω̃ u); its part in u (spin softening) is iterated.
#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <array>
#include <vector>

#include "solver/fem/assembly.hpp"
#include "solver/fem/craig_bampton.hpp"
#include "solver/fem/skew.hpp"

namespace flexrail::vehicle::test {

using fem::skew;

class FreeFeStatic {
 public:
  FreeFeStatic(const fem::Mesh& mesh, const fem::AssembledSystem& sys,
               const std::array<fem::BearingInterface, 2>& bearings)
      : mesh_(mesh), sys_(sys), rigid_(fem::rigid_body_modes(mesh)) {
    const Eigen::Index n = mesh.node_count();
    // Reduced unknowns z: the three dofs of every untied node, then the 6 dofs (u, θ) of each
    // bearing centre; u = T z with the tied nodes following u_s = u_c + θ_c × (x_s − x_c).
    std::vector<int> tied(static_cast<std::size_t>(n), -1);
    for (int k = 0; k < 2; ++k)
      for (const auto s : bearings[static_cast<std::size_t>(k)].nodes)
        tied[static_cast<std::size_t>(s)] = k;
    Eigen::Index ni = 0;
    std::vector<Eigen::Triplet<double>> t;
    for (Eigen::Index a = 0; a < n; ++a)
      if (tied[static_cast<std::size_t>(a)] < 0)
        for (int i = 0; i < 3; ++i) t.emplace_back(3 * a + i, ni++, 1.0);
    master_ = ni;
    for (Eigen::Index a = 0; a < n; ++a) {
      const int k = tied[static_cast<std::size_t>(a)];
      if (k < 0) continue;
      const Eigen::Vector3d d =
          mesh.nodes.row(a).transpose() - bearings[static_cast<std::size_t>(k)].centre;
      Eigen::Matrix<double, 3, 6> r;
      r << Eigen::Matrix3d::Identity(), -skew(d);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 6; ++j)
          if (r(i, j) != 0) t.emplace_back(3 * a + i, master_ + 6 * k + j, r(i, j));
    }
    tie_.resize(3 * n, master_ + 12);
    tie_.setFromTriplets(t.begin(), t.end());
    kz_ = tie_.transpose() * sys.stiffness * tie_;
    const fem::SparseMatrix& kz = kz_;
    mz_ = tie_.transpose() * sys.mass * tie_;
    // Rigid modes in z: interior rows of R; a bearing centre moves as u = t + θ × c, θ.
    rigid_z_ = Eigen::MatrixXd::Zero(master_ + 12, 6);
    for (Eigen::Index a = 0, row = 0; a < n; ++a)
      if (tied[static_cast<std::size_t>(a)] < 0)
        rigid_z_.middleRows(row, 3) = rigid_.middleRows(3 * a, 3), row += 3;
    for (int k = 0; k < 2; ++k) {
      const Eigen::Index m = master_ + 6 * k;
      rigid_z_.block<3, 3>(m, 0).setIdentity();
      rigid_z_.block<3, 3>(m, 3) = -skew(bearings[static_cast<std::size_t>(k)].centre);
      rigid_z_.block<3, 3>(m + 3, 3).setIdentity();
    }
    rigid_mass_ = rigid_z_.transpose() * (mz_ * rigid_z_);
    // Support: the left bearing centre's six dofs held (removed from the unknowns).
    free_.clear();
    for (Eigen::Index d = 0; d < master_ + 12; ++d)
      if (d < master_ || d >= master_ + 6) free_.push_back(d);
    std::vector<Eigen::Index> index(static_cast<std::size_t>(master_ + 12), -1);
    for (std::size_t i = 0; i < free_.size(); ++i)
      index[static_cast<std::size_t>(free_[i])] = static_cast<Eigen::Index>(i);
    std::vector<Eigen::Triplet<double>> kt;
    for (int c = 0; c < kz.outerSize(); ++c)
      for (fem::SparseMatrix::InnerIterator it(kz, c); it; ++it) {
        const Eigen::Index r = index[static_cast<std::size_t>(it.row())],
                           cc = index[static_cast<std::size_t>(c)];
        if (r >= 0 && cc >= 0) kt.emplace_back(r, cc, it.value());
      }
    fem::SparseMatrix kc(static_cast<Eigen::Index>(free_.size()),
                         static_cast<Eigen::Index>(free_.size()));
    kc.setFromTriplets(kt.begin(), kt.end());
    ldlt_.compute(kc);
  }

  bool ok() const { return ldlt_.info() == Eigen::Success; }
  const Eigen::MatrixXd& rigid_modes() const { return rigid_; }

  // The deformation u (3n, mean axes) under nodal forces f (3n) and forces at the bearing
  // centres, spinning at body-frame angular velocity omega. `iterations` spin-softening passes.
  Eigen::VectorXd solve(const Eigen::VectorXd& f,
                        const std::array<Eigen::Vector3d, 2>& bearing_force,
                        const Eigen::Vector3d& omega, int iterations = 8) {
    const Eigen::Index n = mesh_.node_count();
    const Eigen::Matrix3d ww = skew(omega) * skew(omega);
    Eigen::VectorXd u = Eigen::VectorXd::Zero(3 * n);
    for (int it = 0; it < iterations; ++it) {
      Eigen::VectorXd acc(3 * n);  // ω̃ω̃ (x + u) per node
      for (Eigen::Index a = 0; a < n; ++a)
        acc.segment<3>(3 * a) = ww * (mesh_.nodes.row(a).transpose() + u.segment<3>(3 * a));
      const Eigen::VectorXd total = f - sys_.mass * acc;
      Eigen::VectorXd fz = tie_.transpose() * total;
      for (int k = 0; k < 2; ++k)
        fz.segment<3>(master_ + 6 * k) += bearing_force[static_cast<std::size_t>(k)];
      // Inertia relief: subtract the load the rigid accelerations carry.
      const Eigen::Matrix<double, 6, 1> a = rigid_mass_.ldlt().solve(rigid_z_.transpose() * fz);
      const Eigen::VectorXd balanced = fz - mz_ * (rigid_z_ * a);
      Eigen::VectorXd rhs(static_cast<Eigen::Index>(free_.size()));
      for (std::size_t i = 0; i < free_.size(); ++i)
        rhs[static_cast<Eigen::Index>(i)] = balanced[free_[i]];
      const Eigen::VectorXd v = ldlt_.solve(rhs);
      Eigen::VectorXd z = Eigen::VectorXd::Zero(master_ + 12);
      for (std::size_t i = 0; i < free_.size(); ++i) z[free_[i]] = v[static_cast<Eigen::Index>(i)];
      // Mean axes: remove the mass-weighted rigid part.
      z -= rigid_z_ * rigid_mass_.ldlt().solve(rigid_z_.transpose() * (mz_ * z));
      u = tie_ * z;
      // Equilibrium at every dof, the held ones included (their reaction must vanish under
      // the balanced load, else the support was not determinate).
      residual_ = (kz_ * z - balanced).norm() / balanced.norm();
      resultant_ = rigid_z_.transpose() * fz;
      acceleration_ = a;
    }
    return u;
  }
  // Of the last solve: the loads' resultant force and moment about the origin (centrifugal
  // included), and the rigid-body accelerations (a, ω̇) that balance it.
  const Eigen::Matrix<double, 6, 1>& resultant() const { return resultant_; }
  const Eigen::Matrix<double, 6, 1>& acceleration() const { return acceleration_; }
  // |K z − f_balanced| / |f_balanced| over every dof of the last solve.
  double residual() const { return residual_; }

 private:
  const fem::Mesh& mesh_;
  const fem::AssembledSystem& sys_;
  Eigen::MatrixXd rigid_;
  fem::SparseMatrix tie_, kz_, mz_;
  Eigen::Index master_ = 0;
  Eigen::MatrixXd rigid_z_;
  Eigen::Matrix<double, 6, 6> rigid_mass_;
  std::vector<Eigen::Index> free_;
  Eigen::SimplicialLDLT<fem::SparseMatrix> ldlt_;
  Eigen::Matrix<double, 6, 1> resultant_ = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> acceleration_ = Eigen::Matrix<double, 6, 1>::Zero();
  double residual_ = 0;
};

}  // namespace flexrail::vehicle::test
