#pragma once
// DESIGN.md principle 2 for the whole rig: the right-hand side on W lanes, each with its own
// state, equals W single-lane calls bit for bit (every derivative and the contact forces).
#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "solver/vehicle/wheelset_rig.hpp"

namespace flexrail::vehicle::test {

// On a curve of radius 600 m with 80 mm cant and ERRI B176 high irregularities (every term of
// the rig active), at time t; lane l starts from the rig's start state, changed by perturb(l, y)
// so that every lane differs.
template <int W>
void expect_lanes_equal_single_calls(
    const RigModel& m, double t, const std::function<void(int, std::vector<double>&)>& perturb) {
  RigCaseOverrides o;
  o.radius = 600;
  o.cant = 0.08;
  o.irregularity = "erri-b176-high";
  const RigCase rc = make_rig_case(m, o);
  const RigStart st = rig_start(m, rc);
  const int n = m.state_size();
  std::vector<double> yw(static_cast<std::size_t>(n * W)), dw(yw.size());
  std::vector<std::vector<double>> y1(W);
  for (int l = 0; l < W; ++l) {
    auto& y = y1[static_cast<std::size_t>(l)];
    y = st.state;
    perturb(l, y);
    for (int i = 0; i < n; ++i)
      yw[static_cast<std::size_t>(i * W + l)] = y[static_cast<std::size_t>(i)];
  }
  RigDynamics<W> lanes(m, rc, st.frame_height);
  lanes.rhs(t, yw.data(), dw.data());
  for (int l = 0; l < W; ++l) {
    RigDynamics<1> one(m, rc, st.frame_height);
    std::vector<double> d(static_cast<std::size_t>(n));
    one.rhs(t, y1[static_cast<std::size_t>(l)].data(), d.data());
    for (int i = 0; i < n; ++i)
      EXPECT_EQ(d[static_cast<std::size_t>(i)], dw[static_cast<std::size_t>(i * W + l)])
          << "lane " << l << " value " << i;
    for (int s = 0; s < 2; ++s) EXPECT_EQ(one.forces().q[s][0], lanes.forces().q[s][l]);
  }
}

}  // namespace flexrail::vehicle::test
