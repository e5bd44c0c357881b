// Running safety: known forces give known statistics; limits by their formulas; CSV errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "analysis/safety.hpp"
#include "common/error.hpp"

namespace fa = flexrail::analysis;

namespace {
// n samples at 200 Hz, 20 m/s: a 0.1 m distance step.
fa::ForceRecord steady(std::size_t n, double yl, double ql, double yr, double qr) {
  fa::ForceRecord r;
  for (std::size_t i = 0; i < n; ++i) {
    r.time.push_back(i / 200.0);
    r.distance.push_back(i * 0.1);
  }
  r.wheelsets.push_back({std::vector<double>(n, yl), std::vector<double>(n, ql),
                         std::vector<double>(n, yr), std::vector<double>(n, qr)});
  return r;
}

const fa::SafetyCheck& check(const fa::SafetyResult& r, const std::string& name) {
  for (const auto& c : r.checks)
    if (c.name == name) return c;
  throw std::runtime_error("no check " + name);
}

std::string write_file(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::path(FLEXRAIL_TEST_BINARY_DIR) / name;
  std::ofstream(p) << text;
  return p.string();
}
}  // namespace

TEST(Safety, LimitFormulas) {
  // Nadal: (tan g - mu) / (1 + mu tan g); g = 70 deg, mu = 0.36: tan = 2.7474774194546216.
  const double t = 2.7474774194546216;
  EXPECT_NEAR(fa::nadal_limit(70 * std::numbers::pi / 180, 0.36), (t - 0.36) / (1 + 0.36 * t),
              1e-14);
  EXPECT_NEAR(fa::nadal_limit(70 * std::numbers::pi / 180, 0.0), t, 1e-13);
  // Prud'homme: alpha (10 + 2 Q0 / 3) kN; Q0 = 75 kN, alpha = 0.85: 0.85 x 60 kN = 51 kN.
  EXPECT_DOUBLE_EQ(fa::sum_y_limit(0.85, 75e3), 51e3);
  EXPECT_THROW(fa::nadal_limit(0.0, 0.3), flexrail::Error);
}

TEST(Safety, SteadyForcesGiveTheirValues) {
  // Constant forces pass the filter and the 2 m mean unchanged (to rounding), so every
  // percentile is the force itself: Y/Q left 30/90, right -10/70; SumY 20 kN; Q 90 and 70 kN.
  const auto rec = steady(400, 30e3, 90e3, -10e3, 70e3);
  fa::SafetyLimits lim;
  lim.static_wheel_force = 80e3;
  const auto r = fa::assess_running_safety(rec, lim);
  const double tol = 1e-9;  // relative; filter and mean rounding are ~1e-14
  EXPECT_NEAR(check(r, "ws1.L.YQ_2m").value, 30.0 / 90.0, tol);
  EXPECT_NEAR(check(r, "ws1.R.YQ_2m").value, 10.0 / 70.0, tol);
  EXPECT_NEAR(check(r, "ws1.SumY_2m").value, 20e3, 20e3 * tol);
  EXPECT_NEAR(check(r, "ws1.SumY_2m").limit, 10e3 + 2 * 80e3 / 3, 1e-6);
  EXPECT_NEAR(check(r, "ws1.L.Q").value, 90e3, 90e3 * tol);
  EXPECT_DOUBLE_EQ(check(r, "ws1.L.Q").limit, 170e3);  // 90 kN + Q0, under the 200 kN cap
  EXPECT_NEAR(check(r, "ws1.R.Qqst").value, 70e3, 70e3 * tol);
  EXPECT_NEAR(check(r, "ws1.L.Yqst").value, 30e3, 30e3 * tol);
  const auto& yq = check(r, "ws1.L.YQ_2m");
  EXPECT_NEAR(yq.margin, 0.8 - 30.0 / 90.0, tol);
  EXPECT_NEAR(yq.utilisation, (30.0 / 90.0) / 0.8, tol);
  EXPECT_FALSE(r.static_wheel_force_estimated);
  // Without Q0 the estimate is the mean of (QL + QR) / 2 = 80 kN, and it says so.
  const auto est = fa::assess_running_safety(rec);
  EXPECT_NEAR(est.static_wheel_force, 80e3, 1e-6);
  EXPECT_TRUE(est.static_wheel_force_estimated);
  EXPECT_EQ(est.metrics().count("ws1.L.YQ_2m.margin"), 1u);
}

TEST(Safety, PeakIsCaughtByThe99_85Percentile) {
  // A 1 s bump of Y on the left wheel (filtered, 2 m averaged) dominates F2 of Y/Q; F1 stays
  // at the base value. The bump is long (20 m) so F2 is its plateau 60/90.
  auto rec = steady(4000, 10e3, 90e3, 0.0, 90e3);
  for (std::size_t i = 2000; i < 2200; ++i) rec.wheelsets[0].y_left[i] = 60e3;
  const auto r = fa::assess_running_safety(rec);
  const auto& c = check(r, "ws1.L.YQ_2m");
  EXPECT_NEAR(c.f2, 60.0 / 90.0, 1e-3);
  EXPECT_NEAR(c.f1, 10.0 / 90.0, 1e-3);
}

TEST(Safety, BadInput) {
  auto rec = steady(400, 30e3, 90e3, -10e3, 70e3);
  // The right wheel lifts (Q < 0 for 0.5 s): the filtered Q goes negative inside that stretch.
  for (std::size_t i = 150; i < 250; ++i) rec.wheelsets[0].q_right[i] = -1e3;
  try {
    fa::assess_running_safety(rec);
    FAIL();
  } catch (const flexrail::Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("running safety: wheel ws1.R has Q = -", 0), 0u) << msg;
    EXPECT_NE(msg.find("Y/Q is undefined for an unloaded wheel"), std::string::npos) << msg;
  }
  // A missing sample breaks the uniform time step the filter needs.
  auto gap = steady(400, 30e3, 90e3, -10e3, 70e3);
  gap.time.erase(gap.time.begin() + 200);
  gap.time.push_back(2.0);
  try {
    fa::assess_running_safety(gap);
    FAIL();
  } catch (const flexrail::Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("running safety: time step must be uniform", 0), 0u)
        << e.what();
  }
  // 1.5 m of track is shorter than the 2 m window.
  try {
    fa::assess_running_safety(steady(16, 1, 1, 1, 1));
    FAIL();
  } catch (const flexrail::Error& e) {
    EXPECT_STREQ(e.what(), "sliding mean: window 2 m is longer than the series (1.5 m)");
  }
  const auto bad =
      write_file("forces_bad.csv", "t,s,Y1L,Q1L,Y1R,Q1R\n0,0,1,2,3,4\n0.1,1,1,nan,3,4\n");
  try {
    fa::read_force_csv(bad);
    FAIL();
  } catch (const flexrail::Error& e) {
    EXPECT_EQ(std::string(e.what()), bad + ": line 3: column 'Q1L': value 'nan' is not finite");
  }
  const auto missing = write_file("forces_missing.csv", "t,s,Y1L,Q1L,Y1R\n0,0,1,2,3\n");
  try {
    fa::read_force_csv(missing);
    FAIL();
  } catch (const flexrail::Error& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": missing column 'Q1R' (columns are: t, s, Y1L, Q1L, Y1R)");
  }
}
