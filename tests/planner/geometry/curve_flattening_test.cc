#include "planner/geometry/curve_flattening.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace microdex {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

/// The distance from `q` to the polyline `points`.
double DistanceToPolyline(Vec2 q, const std::vector<Vec2>& points) {
  double best = INFINITY;
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    const Vec2 a = points[i], ab = points[i + 1] - a;
    const double t = std::clamp(Dot(q - a, ab) / std::max(Dot(ab, ab), 1e-300), 0.0, 1.0);
    best = std::min(best, Norm(q - (a + t * ab)));
  }
  return best;
}

Vec2 Cubic(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, double t) {
  const double u = 1 - t;
  return u * u * u * p0 + 3 * u * u * t * p1 + 3 * u * t * t * p2 + t * t * t * p3;
}

// Verifies the chordal bound over random cubics: every point of the curve (sampled
// at 2001 parameters) lies within the tolerance of the polyline.
TEST(CurveFlatteningTest, CubicBezierStaysWithinTolerance) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-100, 100);
  const auto point = [&] { return Vec2{coordinate(random), coordinate(random)}; };
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2 p0 = point(), p1 = point(), p2 = point(), p3 = point();
    const double tolerance = trial % 2 ? 0.01 : 0.5;
    std::vector<Vec2> polyline = {p0};
    AppendCubicBezier(p0, p1, p2, p3, tolerance, polyline);
    EXPECT_EQ(polyline.back(), p3);
    for (int i = 0; i <= 2000; ++i) {
      ASSERT_LE(DistanceToPolyline(Cubic(p0, p1, p2, p3, i / 2000.0), polyline), tolerance * 1.000001);
    }
  }
}

TEST(CurveFlatteningTest, QuadraticBezierStaysWithinTolerance) {
  const Vec2 p0{0, 0}, p1{50, 100}, p2{100, 0};
  std::vector<Vec2> polyline = {p0};
  AppendQuadraticBezier(p0, p1, p2, 0.01, polyline);
  for (int i = 0; i <= 2000; ++i) {
    const double t = i / 2000.0, u = 1 - t;
    const Vec2 q = u * u * p0 + 2 * u * t * p1 + t * t * p2;
    ASSERT_LE(DistanceToPolyline(q, polyline), 0.01 * 1.000001);
  }
}

// Verifies the arc against the circle itself: every vertex on it, every chord's
// midpoint within the tolerance of it, and no more chords than the bound needs.
TEST(CurveFlatteningTest, CircleChordsStayWithinToleranceAndAreFew) {
  const double radius = 50, tolerance = 0.01;
  std::vector<Vec2> polyline = {{radius, 0}};
  AppendEllipticalArc({0, 0}, radius, radius, 0, 0, 2 * std::numbers::pi, tolerance, polyline);
  for (size_t i = 0; i + 1 < polyline.size(); ++i) {
    EXPECT_NEAR(Norm(polyline[i + 1]), radius, 1e-9);
    const double sagitta = radius - Norm(0.5 * (polyline[i] + polyline[i + 1]));
    EXPECT_LE(sagitta, tolerance * 1.000001);
  }
  // pi / acos(1 - tolerance / radius) = 157.08: the fewest chords that meet the bound.
  EXPECT_EQ(polyline.size() - 1, 158u);
}

TEST(CurveFlatteningTest, RefusesTooManyChords) {
  std::vector<Vec2> polyline;
  EXPECT_THAT([&] { AppendEllipticalArc({0, 0}, 1e12, 1e12, 0, 0, 6, 1e-3, polyline); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("more than 100000")));
  EXPECT_THAT([&] { AppendCubicBezier({0, 0}, {NAN, 0}, {1, 1}, {2, 0}, 1e-3, polyline); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("chords")));
}

}  // namespace
}  // namespace microdex
