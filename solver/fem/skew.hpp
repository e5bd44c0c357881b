#pragma once
// The cross-product matrix: skew(d) x = d × x. Rigid-body modes (−skew(d) for a rotation about a
// point at offset d), the floating-frame inertia couplings and the body-force loads all need it.
#include <Eigen/Core>

namespace flexrail::fem {

inline Eigen::Matrix3d skew(const Eigen::Vector3d& d) {
  Eigen::Matrix3d s;
  s << 0, -d.z(), d.y(), d.z(), 0, -d.x(), -d.y(), d.x(), 0;
  return s;
}

}  // namespace flexrail::fem
