#include "planner/trajectory/rolling_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace microdex {
namespace {

constexpr double kRadius = 5.0;

// A 40 um square about the origin: abscissa 0 at (-20, -20), vertices at 0, 40, 80, 120.
Contour Square() {
  return Contour::Make(
      {"square", ContourKind::kPolygon, {{-20, -20}, {20, -20}, {20, 20}, {-20, 20}}});
}

// An L shape with its concave vertex at (0, 0) of the input frame (abscissa 160 from
// (-40, -40)): edges (-40,-40)->(40,-40)->(40,0)->(0,0)->(0,40)->(-40,40).
Contour LShape() {
  return Contour::Make(
      {"l", ContourKind::kPolygon, {{-40, -40}, {40, -40}, {40, 0}, {0, 0}, {0, 40}, {-40, 40}}});
}

Vec2 CentreAt(const Contour& contour, double s) {
  const Vec2 t = contour.EdgeTangent(contour.EdgeAt(s));
  return contour.PointAt(s) + kRadius * Vec2{t.y, -t.x};
}

TEST(RollingCentrePathTest, FollowsTheArcAroundAConvexVertex) {
  const Contour square = Square();
  const double s0 = 38, ds = 4;  // across the vertex (20, -20) at abscissa 40
  const std::vector<Vec2> path = RollingCentrePath(square, kRadius, s0, ds);
  EXPECT_NEAR(Norm(path.front() - CentreAt(square, s0)), 0, 1e-9);
  EXPECT_NEAR(Norm(path.back() - CentreAt(square, s0 + ds)), 0, 1e-9);
  // Two straight pieces of 2 um and a quarter circle of radius r (2-degree pieces).
  ASSERT_GE(path.size(), 2u + 45u);
  double length = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_NEAR(square.DistanceTo(path[i]), kRadius, 1e-9) << i;
    if (i > 0) length += Norm(path[i] - path[i - 1]);
  }
  const double arc = kRadius * std::acos(-1.0) / 2;
  EXPECT_NEAR(length, 4 + arc, arc * (1 - std::cos(std::acos(-1.0) / 180)));
}

TEST(RollingCentrePathTest, RunsBackwardsWhenTheStepIsNegative) {
  const Contour square = Square();
  const std::vector<Vec2> forward = RollingCentrePath(square, kRadius, 38, 4);
  const std::vector<Vec2> backward = RollingCentrePath(square, kRadius, 42, -4);
  ASSERT_EQ(forward.size(), backward.size());
  for (std::size_t i = 0; i < forward.size(); ++i) {
    EXPECT_NEAR(Norm(forward[i] - backward[backward.size() - 1 - i]), 0, 1e-9);
  }
}

// Verifies that a contact starting on a vertex (which belongs to the edge that starts
// there) and moving back first turns about that vertex.
TEST(RollingCentrePathTest, StartsFromTheSampleCentreOnAVertex) {
  const Contour square = Square();
  const std::vector<Vec2> path = RollingCentrePath(square, kRadius, 40, -1);
  EXPECT_NEAR(Norm(path.front() - Vec2{25, -20}), 0, 1e-9);
  EXPECT_NEAR(Norm(path.back() - Vec2{19, -25}), 0, 1e-9);
  for (Vec2 p : path) EXPECT_NEAR(square.DistanceTo(p), kRadius, 1e-9);
}

TEST(RollingCentrePathTest, WrapsAroundAbscissaZero) {
  const Contour square = Square();
  const std::vector<Vec2> path = RollingCentrePath(square, kRadius, 159, 2);
  EXPECT_NEAR(Norm(path.front() - CentreAt(square, 159)), 0, 1e-9);
  EXPECT_NEAR(Norm(path.back() - CentreAt(square, 1)), 0, 1e-9);
}

// Verifies that at a concave vertex the centre passes through the meeting point of
// the offset lines, (5, 5) in the input frame, and never comes closer than r to the
// contour.
TEST(RollingCentrePathTest, CutsTheOffsetLinesAtAConcaveVertex) {
  const Contour l = LShape();
  const Vec2 shift = l.centroid_input();
  const double s0 = 152, ds = 16;  // from (8, 0) to (0, 8), across the vertex at 160
  const std::vector<Vec2> path = RollingCentrePath(l, kRadius, s0, ds);
  ASSERT_EQ(path.size(), 3u);
  EXPECT_NEAR(Norm(path[0] - (Vec2{8, 5} - shift)), 0, 1e-9);
  EXPECT_NEAR(Norm(path[1] - (Vec2{5, 5} - shift)), 0, 1e-9);
  EXPECT_NEAR(Norm(path[2] - (Vec2{5, 8} - shift)), 0, 1e-9);
  for (int i = 0; i <= 100; ++i) {
    const Vec2 p = PointAtLengthFraction(path, i / 100.0);
    EXPECT_GE(l.DistanceTo(p), kRadius - 1e-9);
  }
}

TEST(PointAtLengthFractionTest, InterpolatesByLength) {
  const std::vector<Vec2> path{{0, 0}, {3, 0}, {3, 1}};
  EXPECT_NEAR(Norm(PointAtLengthFraction(path, 0.5) - Vec2{2, 0}), 0, 1e-12);
  EXPECT_NEAR(Norm(PointAtLengthFraction(path, 0.875) - Vec2{3, 0.5}), 0, 1e-12);
  EXPECT_NEAR(Norm(PointAtLengthFraction(path, 2.0) - Vec2{3, 1}), 0, 1e-12);
  EXPECT_NEAR(Norm(PointAtLengthFraction(path, -1.0) - Vec2{0, 0}), 0, 1e-12);
}

}  // namespace
}  // namespace microdex
