#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "common/error.hpp"
#include "common/paths.hpp"
#include "solver/track/geometry.hpp"
#include "tests/common/error_message.hpp"

using namespace flexrail::track;
using ::testing::HasSubstr;

namespace {

using flexrail::test::message_of;

TrackSpec one_curve(double radius, int hand, double length) {
  TrackSpec t;
  t.sections = {{SectionType::Curve, length, {}, radius, hand, 0.0, ""}};
  return t;
}

std::string write_yaml(const std::string& name, const std::string& text) {
  const std::string path = std::string(FLEXRAIL_TEST_BINARY_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

// Acceptance: positions from integrating the heading match the closed form of a circle,
// (R sin(s/R), ±R(1 − cos(s/R))), to 1e-9 m over three radians of a 500 m radius (the quadrature
// is exact to rounding, ~1e-13 m at these coordinates).
TEST(Geometry, CircleMatchesClosedForm) {
  const double r = 500.0;
  for (int hand : {1, -1}) {
    const TrackGeometry g(one_curve(r, hand, 1500.0));
    for (double s = 0.0; s <= 1500.0; s += 37.5) {
      const auto p = g.position(s);
      EXPECT_NEAR(p.x(), r * std::sin(s / r), 1e-9);
      EXPECT_NEAR(p.y(), hand * r * (1.0 - std::cos(s / r)), 1e-9);
      EXPECT_NEAR(g.at(s).heading, hand * s / r, 1e-14);
    }
  }
}

// A clothoid leaving a straight, A² = R·L: x = u(1 − u⁴/40A⁴ + u⁸/3456A⁸),
// y = u³/6A² (1 − u⁴/56A⁴ + u⁸/7040A⁸); the omitted terms are below 2e-10 m for L = 100 m,
// R = 1000 m, so the design line must agree to 1e-9 m.
TEST(Geometry, ClothoidMatchesSeries) {
  const TrackGeometry g(curve_track({}));
  const double a2 = 1000.0 * 100.0;
  for (double u = 0.0; u <= 100.0; u += 12.5) {
    const double q = u * u * u * u / (a2 * a2);
    const double x = u * (1 - q / 40 + q * q / 3456),
                 y = u * u * u / (6 * a2) * (1 - q / 56 + q * q / 7040);
    const auto p = g.position(100.0 + u);
    EXPECT_NEAR(p.x(), 100.0 + x, 1e-9);
    EXPECT_NEAR(p.y(), y, 1e-9);
  }
}

// Acceptance: curvature and cant continuous through transitions, linear along them, and the
// line itself continuous with continuous heading at every joint.
TEST(Geometry, ContinuousThroughTransitions) {
  CurveCase c;
  c.radius = 800.0;
  c.cant = 0.12;
  c.hand = -1;
  const TrackGeometry g(curve_track(c));
  const double eps = 1e-7;
  for (double joint : {100.0, 200.0, 500.0, 600.0}) {
    const auto a = g.at(joint - eps), b = g.at(joint + eps);
    EXPECT_NEAR(a.curvature, b.curvature, 3e-12) << joint;  // κ' = 1.25e-5/m² times 2e-7 m
    EXPECT_NEAR(a.superelevation, b.superelevation, 1e-9) << joint;  // e' ≤ 1.2e-3 · 2e-7
    EXPECT_NEAR(a.heading, b.heading, 1e-9) << joint;
    EXPECT_LT((g.position(joint - eps) - g.position(joint + eps)).norm(), 3e-7);
  }
  // Halfway along the entry transition: half the curvature and half the cant; right-hand curve:
  // κ < 0, left rail raised (e > 0), roll > 0.
  const auto mid = g.at(150.0);
  EXPECT_NEAR(mid.curvature, -0.5 / 800.0, 1e-15);
  EXPECT_NEAR(mid.superelevation, 0.06, 1e-15);
  EXPECT_NEAR(mid.dcurvature, -1.0 / 800.0 / 100.0, 1e-15);
  EXPECT_NEAR(g.at(350.0).roll, std::asin(0.12 / 1.5), 1e-15);
}

// Acceptance: s → position → s within 1e-9 m, on and beside the design line.
TEST(Geometry, ProjectionRoundTrip) {
  const TrackGeometry g(read_track_yaml(flexrail::data_path("tracks/s-curve-r600.yaml")));
  double worst = 0.0;
  for (double s = 0.0; s <= g.length(); s += 7.3)
    for (double lat : {-0.75, 0.0, 0.75}) {
      const auto p = g.position(s, lat);
      const auto back = g.project(p.x(), p.y());
      worst = std::max(worst, std::abs(back.s - s));
      EXPECT_NEAR(back.lateral, lat, 1e-9);
    }
  EXPECT_LT(worst, 1e-9);
}

// The track-following frame: orthonormal rotation whose Y axis tilts by the roll; in the arc of a
// left curve the frame turns at κv about its Z (cos φ) and Y (sin φ) axes.
TEST(Geometry, TrackFrameInTheArc) {
  const TrackGeometry g(read_track_yaml(flexrail::data_path("tracks/curve-r1000-left.yaml")));
  const double v = 40.0;
  const auto f = g.frame(350.0, v, 0.0);
  EXPECT_LT((f.rotation.transpose() * f.rotation - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  const double phi = std::asin(-0.1 / 1.5);  // left curve: right rail up, frame leans left
  EXPECT_NEAR(f.rotation(2, 1), std::sin(phi), 1e-15);
  EXPECT_NEAR(f.angular_velocity.z(), v / 1000.0 * std::cos(phi), 1e-15);
  EXPECT_NEAR(f.angular_velocity.y(), v / 1000.0 * std::sin(phi), 1e-15);
  EXPECT_NEAR(f.acceleration.norm(), v * v / 1000.0, 1e-12);  // centripetal v²/R
  // Along the transition the roll rate is φ' v.
  const auto t = g.at(150.0);
  EXPECT_NEAR(g.frame(150.0, v).angular_velocity.x(), t.droll * v, 1e-15);
  // The shipped file is the built-in case.
  const TrackGeometry b(curve_track({}));
  EXPECT_NEAR((b.position(600.0) - g.position(600.0)).norm(), 0.0, 1e-12);
}

TEST(Geometry, BadInputMessages) {
  TrackSpec t = straight_track(100.0);
  t.sections.push_back({SectionType::Straight, 0.0, {}, 0, 1, 0, ""});
  EXPECT_THAT(message_of([&] { TrackGeometry{t}; }), HasSubstr("zero-length sections"));
  EXPECT_THAT(message_of([&] { TrackGeometry{one_curve(-5.0, 1, 10.0)}; }),
              HasSubstr("curve radius -5 m must be positive"));
  EXPECT_THAT(message_of([] { TrackGeometry(straight_track(10.0)).at(11.0); }),
              HasSubstr("outside the track"));
  auto overlap = write_yaml("overlap.yaml",
                            "gauge: 1.435\nsections:\n  - {type: straight, length: 100}\n"
                            "  - {type: straight, length: 50, start: 90}\n");
  EXPECT_THAT(message_of([&] { TrackGeometry{read_track_yaml(overlap)}; }),
              HasSubstr("overlap.yaml: line 4: section starts at s = 90 m but the previous "
                        "section ends at 100 m (sections overlap)"));
  auto gap = write_yaml("gap.yaml",
                        "gauge: 1.435\nsections:\n  - {type: straight, length: 100}\n"
                        "  - {type: straight, length: 50, start: 120}\n");
  EXPECT_THAT(message_of([&] { TrackGeometry{read_track_yaml(gap)}; }), HasSubstr("gap between"));
  auto zero_r = write_yaml("radius.yaml",
                           "gauge: 1.435\nsections:\n  - {type: curve, length: 100, radius: 0, "
                           "hand: left}\n");
  EXPECT_THAT(message_of([&] { TrackGeometry{read_track_yaml(zero_r)}; }),
              HasSubstr("radius.yaml: line 3: curve radius 0 m must be positive"));
  auto typo = write_yaml("typo.yaml",
                         "gauge: 1.435\nsections:\n  - {type: curve, length: 100, radus: 500, "
                         "hand: left}\n");
  EXPECT_THAT(message_of([&] { read_track_yaml(typo); }), HasSubstr("unknown key 'radus'"));
  auto no_gauge = write_yaml("nogauge.yaml", "sections:\n  - {type: straight, length: 100}\n");
  EXPECT_THAT(message_of([&] { read_track_yaml(no_gauge); }), HasSubstr("missing key 'gauge'"));
  auto lone =
      write_yaml("lone.yaml", "gauge: 1.435\nsections:\n  - {type: transition, length: 10}\n");
  EXPECT_THAT(message_of([&] { TrackGeometry{read_track_yaml(lone)}; }),
              HasSubstr("a transition needs a section before and after it"));
  auto word = write_yaml("word.yaml", "gauge: wide\nsections:\n  - {type: straight, length: 1}\n");
  EXPECT_THAT(message_of([&] { read_track_yaml(word); }),
              HasSubstr("word.yaml: line 1: key 'gauge': expected a number, got 'wide'"));
}
