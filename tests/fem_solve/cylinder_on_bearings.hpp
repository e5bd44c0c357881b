#pragma once
// The Craig–Bampton tests' common case: a steel cylinder (D 0.2 m, L 2 m; 2 x 16 x 8 revolved
// elements) with a journal interface 0.2 m wide at each end (bearing centres y = ±0.9 m),
// assembled once per test binary.
#include <array>

#include "solver/fem/assembly.hpp"
#include "solver/fem/craig_bampton.hpp"
#include "tests/fem_solve/test_meshes.hpp"

namespace flexrail::fem::testing {

inline const Material kSteel{2.1e11, 0.3, 7850};

struct CylinderOnBearings {
  Mesh mesh = cylinder_mesh(0.1, 2.0, 2, 16, 8);
  AssembledSystem sys = assemble(mesh, kSteel);
  std::array<BearingInterface, 2> bearings{journal_interface(mesh, 0.9, 0.2),
                                           journal_interface(mesh, -0.9, 0.2)};
};

inline const CylinderOnBearings& setup() {
  static const CylinderOnBearings s;
  return s;
}

// Its Craig–Bampton reduction with `count` fixed-interface modes.
inline CraigBamptonResult reduce(int count) {
  ModeRequest r;
  r.count = count;
  return craig_bampton(setup().mesh, setup().sys, setup().bearings, r);
}

}  // namespace flexrail::fem::testing
