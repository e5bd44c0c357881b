#include "solver/fem/static_correction.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/CholmodSupport>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "common/error.hpp"
#include "solver/fem/assembly.hpp"
#include "solver/fem/craig_bampton.hpp"
#include "solver/fem/element.hpp"
#include "solver/fem/skew.hpp"

namespace flexrail::fem {
namespace {

// Columns e_t, e_y, e_r of the cylindrical frame at mesh angle a, in SC1 (wheel_surface.hpp).
Eigen::Matrix3d cylindrical_axes(double a) {
  Eigen::Matrix3d r;
  r << -std::cos(a), 0, -std::sin(a), 0, 1, 0, std::sin(a), 0, -std::cos(a);
  return r;
}

Eigen::Matrix3d rotation_y(double a) {  // section 0 -> the section at angle a
  Eigen::Matrix3d r;
  r << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return r;
}

// ω × (ω × x) = Σ_m q_m A_m x with q = (ωx², ωy², ωz², ωxωy, ωyωz, ωxωz).
std::array<Eigen::Matrix3d, 6> centrifugal_matrices() {
  std::array<Eigen::Matrix3d, 6> a;
  for (int i = 0; i < 3; ++i) {
    a[static_cast<std::size_t>(i)] = -Eigen::Matrix3d::Identity();
    a[static_cast<std::size_t>(i)](i, i) += 1;
  }
  const int pairs[3][2] = {{0, 1}, {1, 2}, {0, 2}};
  for (int m = 0; m < 3; ++m) {
    Eigen::Matrix3d e = Eigen::Matrix3d::Zero();
    e(pairs[m][0], pairs[m][1]) = e(pairs[m][1], pairs[m][0]) = 1;
    a[static_cast<std::size_t>(3 + m)] = e;
  }
  return a;
}

// SC1 stress components at mesh angle 0 to cylindrical ones (tt yy rr ty yr tr): e_t = −e_x,
// e_r = −e_z.
const Eigen::Matrix<double, 6, 1> kCylSign =
    (Eigen::Matrix<double, 6, 1>() << 1, 1, 1, -1, -1, 1).finished();

}  // namespace

std::vector<int> StaticCorrection::node_patterns(const Mesh& mesh, const RevolvedLayout& lay) {
  std::vector<int> out(static_cast<std::size_t>(mesh.node_count()), -1);
  for (int s = 0; s < lay.section_count; ++s)
    for (int p = 0; p < lay.pattern_size(); ++p) {
      const auto node = static_cast<std::size_t>(lay.node(s, p));
      if (node < out.size() && out[node] < 0) out[node] = p;
    }
  return out;
}

std::vector<int> StaticCorrection::patterns_of(const ReducedModel& model,
                                               const std::vector<std::int32_t>& nodes) {
  const std::vector<int> np = node_patterns(model.mesh, model.layout);
  std::vector<char> seen(static_cast<std::size_t>(model.layout.pattern_size()), 0);
  std::vector<int> out;
  for (const auto a : nodes) {
    if (a < 0 || a >= model.mesh.node_count()) continue;
    const int p = np[static_cast<std::size_t>(a)];
    if (p >= 0 && !seen[static_cast<std::size_t>(p)])
      seen[static_cast<std::size_t>(p)] = 1, out.push_back(p);
  }
  return out;
}

bool StaticCorrection::covers(std::int32_t node) const {
  return node >= 0 && static_cast<std::size_t>(node) < node_pattern_.size() &&
         has_pattern(node_pattern_[static_cast<std::size_t>(node)]);
}

void StaticCorrection::add_at_node(std::int32_t node, const QuasiStaticLoads& loads,
                                   double sigma[6]) const {
  if (!covers(node)) fail("stress correction: node {} not covered", node + 1);
  const auto a = static_cast<std::size_t>(node);
  add(node_section_[a], node_pattern_[a], loads, sigma);
}

StaticCorrection StaticCorrection::compute(
    const ReducedModel& model, const std::array<std::vector<std::int32_t>, 2>& tied_sets,
    const std::vector<int>& patterns, const Progress& progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  if (model.free_free)
    fail("stress correction: the model holds free-free modes; it needs a Craig–Bampton model");
  const RevolvedLayout& lay = model.layout;
  if (lay.section_count == 0)
    fail("stress correction: the reduced model has no revolved-mesh layout");
  const Mesh& mesh = model.mesh;
  const Eigen::Index n = mesh.node_count(), ndof = 3 * n;
  const int nm = model.mode_count();
  const auto unm = static_cast<Eigen::Index>(nm);
  if (model.shapes.rows() != ndof || model.stress.rows() != 6 * n ||
      model.interface_shapes.cols() != unm)
    fail(
        "stress correction: the reduced model's shapes, stress modes or interface rows do not fit "
        "its mesh");

  StaticCorrection out;
  out.sections_ = lay.section_count;
  out.step_ = lay.step;
  for (int w = 0; w < 2; ++w)
    out.profile_nodes_[static_cast<std::size_t>(w)] =
        static_cast<int>(lay.profile_pattern[static_cast<std::size_t>(w)].size());
  out.slot_.assign(static_cast<std::size_t>(lay.pattern_size()), -1);
  out.node_pattern_ = node_patterns(mesh, lay);
  out.node_section_.assign(static_cast<std::size_t>(n), 0);
  for (int s = lay.section_count - 1; s >= 0; --s)
    for (int p = 0; p < lay.pattern_size(); ++p)
      if (lay.pattern_rho[static_cast<std::size_t>(p)] > 0)
        out.node_section_[static_cast<std::size_t>(lay.node(s, p))] = s;
  std::vector<int> pats;
  for (const int p : patterns) {
    if (p < 0 || p >= lay.pattern_size())
      fail("stress correction: pattern point {} outside 0..{}", p, lay.pattern_size() - 1);
    if (out.slot_[static_cast<std::size_t>(p)] < 0) {
      out.slot_[static_cast<std::size_t>(p)] = static_cast<int>(pats.size());
      pats.push_back(p);
    }
  }
  const auto npat = static_cast<Eigen::Index>(pats.size());
  if (npat == 0) return out;

  // The fixed-interface flexibility of the kept modes from the reduced basis alone:
  // W = N_H (N_Hᵀ Ω² N_H)⁻¹ Nᵀ, N the null space of the interface motion of [H R].
  Eigen::MatrixXd ib(12, unm + 6);
  ib.leftCols(unm) = model.interface_shapes;
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d c = model.interface_positions[static_cast<std::size_t>(k)];
    ib.block<3, 3>(6 * k, unm).setIdentity();
    ib.block<3, 3>(6 * k, unm + 3) = -skew(c);
    ib.block<3, 3>(6 * k + 3, unm).setZero();
    ib.block<3, 3>(6 * k + 3, unm + 3).setIdentity();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(ib, Eigen::ComputeFullV);
  const Eigen::VectorXd& sv = svd.singularValues();
  if (sv.size() < 12 || !(sv(11) > 1e-8 * sv(0)))
    fail(
        "stress correction: the interface motion of the reduced basis has rank below 12: not a "
        "complete Craig–Bampton basis (truncated modes?)");
  const Eigen::Index nz = unm + 6 - 12;
  Eigen::MatrixXd wmat = Eigen::MatrixXd::Zero(unm, unm + 6);
  if (nz > 0) {
    const Eigen::MatrixXd nn = svd.matrixV().rightCols(nz);
    const Eigen::MatrixXd nh = nn.topRows(unm);
    const Eigen::VectorXd om = model.omega();
    const Eigen::MatrixXd kz = nh.transpose() * om.cwiseAbs2().asDiagonal() * nh;
    wmat = nh * kz.ldlt().solve(nn.transpose());
  }

  // K_ii: the stiffness with the journal nodes held (the Craig–Bampton fixed-interface problem).
  if (progress) progress("stress correction: assembling K");
  const AssembledSystem sys = assemble(mesh, model.material);
  std::vector<int> tied(static_cast<std::size_t>(n), -1);
  for (int k = 0; k < 2; ++k)
    for (const auto s : tied_sets[static_cast<std::size_t>(k)]) {
      if (s < 0 || s >= n) fail("stress correction: tied node {} out of range", s + 1);
      tied[static_cast<std::size_t>(s)] = k;
    }
  std::vector<Eigen::Triplet<double>> pt;
  Eigen::Index ni = 0;
  for (Eigen::Index a = 0; a < n; ++a)
    if (tied[static_cast<std::size_t>(a)] < 0)
      for (int i = 0; i < 3; ++i) pt.emplace_back(3 * a + i, ni++, 1.0);
  SparseMatrix p(ndof, ni);
  p.setFromTriplets(pt.begin(), pt.end());
  const SparseMatrix kii = p.transpose() * sys.stiffness * p;
  if (progress) progress(fmt::format("stress correction: factorizing K_ii ({} dofs)", ni));
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> llt(kii);
  if (llt.info() != Eigen::Success)
    fail("stress correction: K_ii is not positive definite (are the journals tied?)");

  // Body-force load cases M (1 ⊗ b(x)): specific force e_i, angular acceleration −e_i × x, the
  // centrifugal −A_m x; and their generalized forces on the basis [H R].
  const auto am = centrifugal_matrices();
  Eigen::MatrixXd field = Eigen::MatrixXd::Zero(ndof, 12);
  for (Eigen::Index a = 0; a < n; ++a) {
    const Eigen::Vector3d x = mesh.nodes.row(a).transpose();
    for (int i = 0; i < 3; ++i) {
      field(3 * a + i, i) = 1;
      field.block<3, 1>(3 * a, 3 + i) = -Eigen::Vector3d::Unit(i).cross(x);
    }
    for (int m = 0; m < 6; ++m)
      field.block<3, 1>(3 * a, 6 + m) = -(am[static_cast<std::size_t>(m)] * x);
  }
  const Eigen::MatrixXd body_load = sys.mass * field;
  field.resize(0, 0);
  const Eigen::MatrixXd rigid = rigid_body_modes(mesh);
  Eigen::MatrixXd basis_load(unm + 6, 12);
  basis_load.topRows(unm) = model.shapes.transpose() * body_load;
  basis_load.bottomRows(6) = rigid.transpose() * body_load;

  // Stress recovery rows B (as stress_modes: element Gauss-point stresses extrapolated to the
  // node, averaged over the elements around it), transposed: one load case per component.
  std::vector<int> count(static_cast<std::size_t>(n), 0);
  for (const auto id : mesh.connectivity) ++count[static_cast<std::size_t>(id)];
  const auto d = elasticity_matrix(model.material);
  int tread_dofs = 0;
  for (int w = 0; w < 2; ++w) tread_dofs += 3 * out.sections_ * out.profile_nodes_[w];
  if (progress)
    progress(fmt::format("stress correction: {} solves (6 stress components x {} points)", 6 * npat,
                         npat));
  // Batches of pattern points bound the memory of the right-hand sides (6 per point, 3n each).
  constexpr Eigen::Index kBatch = 16;
  std::vector<int> node_slot(static_cast<std::size_t>(n), -1);
  for (Eigen::Index k0 = 0; k0 < npat; k0 += kBatch) {
    const Eigen::Index nb = std::min(kBatch, npat - k0);
    for (Eigen::Index k = 0; k < nb; ++k)
      node_slot[static_cast<std::size_t>(lay.node(0, pats[static_cast<std::size_t>(k0 + k)]))] =
          static_cast<int>(k);
    Eigen::MatrixXd bt = Eigen::MatrixXd::Zero(ndof, 6 * nb);
    for (std::int64_t e = 0; e < mesh.element_count(); ++e) {
      const int npe = nodes_per_element(mesh.types[static_cast<std::size_t>(e)]);
      const std::int32_t* ids = &mesh.connectivity[static_cast<std::size_t>(mesh.offsets[e])];
      for (int la = 0; la < npe; ++la) {
        const int k = node_slot[static_cast<std::size_t>(ids[la])];
        if (k < 0) continue;
        const ElementStressMap sm =
            element_stress_map(mesh.types[static_cast<std::size_t>(e)], element_coords(mesh, e), d);
        const double inv = 1.0 / count[static_cast<std::size_t>(ids[la])];
        for (int b = 0; b < npe; ++b)
          for (int i = 0; i < 3; ++i)
            for (int c = 0; c < 6; ++c)
              bt(3 * ids[b] + i, 6 * k + c) += inv * sm(6 * la + c, 3 * b + i);
      }
    }
    for (Eigen::Index k = 0; k < nb; ++k)
      node_slot[static_cast<std::size_t>(lay.node(0, pats[static_cast<std::size_t>(k0 + k)]))] = -1;
    // K_ii⁻¹ Bᵀ in the full space (zero at the tied nodes).
    const Eigen::MatrixXd u = p * Eigen::MatrixXd(llt.solve(Eigen::MatrixXd(p.transpose() * bt)));
    bt.resize(0, 0);
    // Per pattern point: residual = K_ii⁻¹ Bᵀ − (B Z Kz⁻¹ Zᵀ)ᵀ at the tread dofs and for the
    // body loads, in cylindrical stress components at section 0.
    for (Eigen::Index k = 0; k < nb; ++k) {
      const auto a = lay.node(0, pats[static_cast<std::size_t>(k0 + k)]);
      const Eigen::MatrixXd g =
          model.stress.middleRows(6 * Eigen::Index{a}, 6) * wmat;  // 6 x (nm + 6)
      const auto uk = u.middleCols(6 * k, 6);
      Eigen::MatrixXd tr(6, tread_dofs);
      int col = 0;
      Eigen::MatrixXd bj(3, unm + 6);
      for (int w = 0; w < 2; ++w) {
        const auto& pattern = lay.profile_pattern[static_cast<std::size_t>(w)];
        for (int s = 0; s < out.sections_; ++s) {
          const Eigen::Matrix3d e = cylindrical_axes(s * lay.step);
          for (std::size_t q = 0; q < pattern.size(); ++q) {
            const Eigen::Index j = lay.node(s, pattern[q]);
            bj.leftCols(unm) = model.shapes.middleRows(3 * j, 3);
            bj.rightCols(6) = rigid.middleRows(3 * j, 3);
            const Eigen::MatrixXd res = uk.middleRows(3 * j, 3) - bj * g.transpose();  // 3 x 6
            for (int c = 0; c < 3; ++c)
              tr.col(col++) = kCylSign.cwiseProduct(res.transpose() * e.col(c));
          }
        }
      }
      out.tread_.push_back(std::move(tr));
      const Eigen::MatrixXd body = uk.transpose() * body_load - g * basis_load;
      out.body_.emplace_back(kCylSign.asDiagonal() * body);
    }
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (progress)
    progress(fmt::format("stress correction: {} points, {:.1f} MB, {:.2f} s", npat,
                         static_cast<double>(out.bytes()) / 1e6, out.seconds));
  return out;
}

std::size_t StaticCorrection::bytes() const {
  std::size_t b = 0;
  for (const auto& t : tread_) b += sizeof(double) * static_cast<std::size_t>(t.size());
  return b + sizeof(Eigen::Matrix<double, 6, 12>) * body_.size();
}

void StaticCorrection::add(int section, int pattern, const QuasiStaticLoads& loads,
                           double sigma[6]) const {
  if (!has_pattern(pattern)) fail("stress correction: pattern point {} not computed", pattern);
  const auto k = static_cast<std::size_t>(slot_[static_cast<std::size_t>(pattern)]);
  const Eigen::MatrixXd& tr = tread_[k];
  Eigen::Matrix<double, 6, 1> acc = Eigen::Matrix<double, 6, 1>::Zero();
  const int ns = sections_;
  const Eigen::Index offset1 = 3 * Eigen::Index{ns} * profile_nodes_[0];
  for (const TreadLoad& t : loads.tread) {
    const int np = profile_nodes_[static_cast<std::size_t>(t.wheel)];
    int ds = (t.section - section) % ns;
    if (ds < 0) ds += ns;
    const Eigen::Index col =
        (t.wheel == 0 ? 0 : offset1) + 3 * (Eigen::Index{ds} * np + t.profile_node);
    acc += tr.col(col) * t.force[0] + tr.col(col + 1) * t.force[1] + tr.col(col + 2) * t.force[2];
  }
  // Body forces, turned back to section 0.
  const double angle = section * step_;
  const Eigen::Matrix3d rt = rotation_y(angle).transpose();
  const Eigen::Vector3d b = rt * loads.specific_force, wd = rt * loads.angular_acceleration,
                        w = rt * loads.angular_velocity;
  double amp[12];  // element-wise (GCC 12 warns on Eigen's packet comma initializer here)
  for (int i = 0; i < 3; ++i) amp[i] = b(i), amp[3 + i] = wd(i);
  amp[6] = w.x() * w.x(), amp[7] = w.y() * w.y(), amp[8] = w.z() * w.z();
  amp[9] = w.x() * w.y(), amp[10] = w.y() * w.z(), amp[11] = w.x() * w.z();
  for (int j = 0; j < 12; ++j) acc += body_[k].col(j) * amp[j];
  // Cylindrical components at the section back to SC1.
  Eigen::Matrix3d t;
  t << acc(0), acc(3), acc(5), acc(3), acc(1), acc(4), acc(5), acc(4), acc(2);
  const Eigen::Matrix3d c = cylindrical_axes(angle);
  const Eigen::Matrix3d x = c * t * c.transpose();
  sigma[0] += x(0, 0), sigma[1] += x(1, 1), sigma[2] += x(2, 2);
  sigma[3] += x(0, 1), sigma[4] += x(1, 2), sigma[5] += x(0, 2);
}

}  // namespace flexrail::fem
