#pragma once
// Static (mode-acceleration) correction of the stress outputs of a Craig–Bampton wheelset
// (docs/rig.md "Stress correction"). The reduced basis holds static constraint modes for the two
// bearing interfaces only, so the quasi-static response to the loads on the tread (and to the
// body forces) is represented by the kept fixed-interface modes alone, and stresses converge far
// slower than displacements. The exact static stress at a node minus the Galerkin one of the
// reduced basis is the residual of the fixed-interface problem:
//   σ_k = Σ_j Ψ_kj w_j + r_kᵀ f_i,   r_k = B_k (K_ii⁻¹ − Φ Ω⁻² Φᵀ) (K_ii: bearings held)
// with f_i the loads on the interior (untied) dofs, B_k the stress recovery of the node (the
// same Gauss-point extrapolation and nodal averaging as the stress modes), Φ, Ω the kept
// fixed-interface modes. Loads on the tied journal nodes go into the interface, whose static
// response the constraint modes hold exactly.
//
// Computed by reciprocity, one solve of K_ii per stress component of each needed pattern point
// (r_k = K_ii⁻¹ B_kᵀ), at section 0 only: the revolved mesh and its journal ties are cyclically
// symmetric, so the residual at section s under a load at section s' is the section-0 residual
// under the load at s' − s, in cylindrical components of both (body-force vectors turned back by
// the angle of s). Φ Ω⁻² Φᵀ needs no eigenvectors of the fixed-interface problem: the kept
// fixed-interface modes span exactly the vectors of the reduced space span(H, R) (flexible and
// rigid modes) with no interface motion, Z = [H R] N with [H_b R_b] N = 0, and since Hᵀ K H = Ω²
// and K R = 0, Φ Ω⁻² Φᵀ = Z (N_Hᵀ Ω² N_H)⁻¹ Zᵀ. Valid only for the complete Craig–Bampton basis
// (not for a truncated or free-free model).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "solver/fem/eigen_solver.hpp"
#include "solver/fem/reduced_model.hpp"

namespace flexrail::fem {

// A nodal force on a profile (tread/flange) node: wheel 0 left / 1 right, mesh section, index
// into layout.profile_pattern[wheel]; t, y, r components in that section's cylindrical frame.
struct TreadLoad {
  int wheel = 0;
  int section = 0;
  int profile_node = 0;
  double force[3] = {0, 0, 0};
};

// The loads whose quasi-static residual the correction adds, at one instant (body frame = mesh
// frame): nodal tread forces, and the body force per unit mass g − a_O − ω̇ × x − ω × (ω × x).
struct QuasiStaticLoads {
  std::vector<TreadLoad> tread;
  Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();        // g − a_O [m/s²]
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();  // ω̇ [rad/s²]
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();      // ω [rad/s]
};

class StaticCorrection {
 public:
  // Residual rows of the given layout pattern points (stress at node(0, p)). tied: the journal
  // nodes tied to each bearing centre (the Craig–Bampton interfaces of the model). Throws
  // flexrail::Error for a free-free model, an empty layout, or a basis that is not the complete
  // Craig–Bampton one (the interface motion of [H R] must have rank 12).
  static StaticCorrection compute(const ReducedModel& model,
                                  const std::array<std::vector<std::int32_t>, 2>& tied,
                                  const std::vector<int>& patterns, const Progress& progress = {});

  // The pattern point of each mesh node (a node on the axis: the pattern point it is), -1 for a
  // node outside the layout; and the distinct pattern points of a node list.
  static std::vector<int> node_patterns(const Mesh& mesh, const RevolvedLayout& layout);
  static std::vector<int> patterns_of(const ReducedModel& model,
                                      const std::vector<std::int32_t>& nodes);

  bool has_pattern(int pattern) const {
    return pattern >= 0 && pattern < static_cast<int>(slot_.size()) &&
           slot_[static_cast<std::size_t>(pattern)] >= 0;
  }
  // Adds the residual stress of pattern point `pattern` in `section` (0 for a node on the axis),
  // SC1 components SX SY SZ TXY TYZ TXZ, to sigma.
  void add(int section, int pattern, const QuasiStaticLoads& loads, double sigma[6]) const;
  // The same at a mesh node (0-based); throws if its pattern point was not computed.
  void add_at_node(std::int32_t node, const QuasiStaticLoads& loads, double sigma[6]) const;
  bool covers(std::int32_t node) const;

  int pattern_count() const { return static_cast<int>(tread_.size()); }
  std::size_t bytes() const;
  double seconds = 0;       // wall time of compute() (or of reading it from the cache)
  bool from_cache = false;  // read by cached() instead of computed

  // compute() through a cache of correction files (static_correction_cache.cpp):
  // <cache_dir>/<cache_key>.fsc, keyed by the reduced model's hash (mesh, material, layout,
  // options) and the pattern points, so a repeated rig build reads it in a fraction of a second
  // instead of factorizing K_ii again. cache_dir "" disables it; a damaged or foreign file is
  // recomputed and replaced.
  static StaticCorrection cached(const ReducedModel& model,
                                 const std::array<std::vector<std::int32_t>, 2>& tied,
                                 const std::vector<int>& patterns, const std::string& cache_dir,
                                 const Progress& progress = {});
  static std::string cache_key(const ReducedModel& model, const std::vector<int>& patterns);
  // The file itself: a checked text header (title, format, key, XXH3-128 checksum of the
  // payload) and the arrays in this machine's byte order. load() returns nullopt for a missing
  // file, another key or format, a bad checksum or a truncated payload.
  void save(const std::string& path, const std::string& key) const;
  static std::optional<StaticCorrection> load(const std::string& path, const std::string& key);

 private:
  int sections_ = 0;
  double step_ = 0;
  std::array<int, 2> profile_nodes_{0, 0};
  std::vector<int> slot_;  // layout pattern -> index into tread_/body_, or -1
  std::vector<int> node_section_, node_pattern_;  // per mesh node (axis nodes: section 0)
  // Per slot: 6 x (tread load dofs), residual stress at node(0, p) in its cylindrical
  // components (tt yy rr ty yr tr) per unit tread force; column
  // offset(w) + ((Δs N_w + q) 3 + c) for wheel w, section offset Δs = s' − s mod N, profile node q,
  // force component c (t y r of its own section).
  std::vector<Eigen::MatrixXd> tread_;
  // Per slot: 6 x 12, the same per unit body-force amplitude: specific force x y z, angular
  // acceleration x y z, ω products xx yy zz xy yz xz (body frame at section 0).
  std::vector<Eigen::Matrix<double, 6, 12>> body_;
};

}  // namespace flexrail::fem
