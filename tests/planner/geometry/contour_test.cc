#include "planner/geometry/contour.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace microdex {
namespace {

using ::testing::HasSubstr;

using Points = std::vector<std::pair<double, double>>;

Points AsPairs(const std::vector<Vec2>& points) {
  Points pairs;
  for (const Vec2& p : points) pairs.emplace_back(p.x, p.y);
  return pairs;
}

ObjectShape Polygon(std::vector<Vec2> points) {
  return {"test", ContourKind::kPolygon, std::move(points)};
}

/// The message of the invalid_argument that Contour::Make throws, lower-cased.
std::string MakeError(const ObjectShape& shape, const ContourLimits& limits = {}) {
  try {
    Contour::Make(shape, limits);
  } catch (const std::invalid_argument& e) {
    std::string message = e.what();
    std::transform(message.begin(), message.end(), message.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return message;
  }
  return "(no error)";
}

// The L-shape below: area 3, area centroid (5/6, 5/6) (the mean of its vertices is (1, 1)).
const std::vector<Vec2> kLShape = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};

TEST(ContourTest, RoundsCoordinatesToOneNanometre) {
  const Contour c = Contour::Make(Polygon({{0.0004, -0.0004}, {10.0006, 0}, {0, 10.12349}}));
  EXPECT_EQ(AsPairs(c.canonical_points()), (Points{{0, 0}, {10.001, 0}, {0, 10.123}}));
}

TEST(ContourTest, DropsConsecutiveDuplicatesIncludingThoseMadeByRounding) {
  const Contour c =
      Contour::Make(Polygon({{0, 0}, {0, 0}, {4, 0}, {4.0001, 0.0002}, {4, 3}, {4, 3}}));
  EXPECT_EQ(AsPairs(c.canonical_points()), (Points{{0, 0}, {4, 0}, {4, 3}}));
}

TEST(ContourTest, DropsTheClosingPoint) {
  const Contour c = Contour::Make(Polygon({{0, 0}, {4, 0}, {4, 3}, {0, 0}}));
  EXPECT_EQ(AsPairs(c.canonical_points()), (Points{{0, 0}, {4, 0}, {4, 3}}));
}

// Verifies MODEL.md section 1: clockwise [v0, v1, ..., v(n-1)] becomes [v0, v(n-1), ..., v1].
TEST(ContourTest, ReversesClockwiseInputKeepingTheFirstVertex) {
  const Contour c = Contour::Make(Polygon({{0, 0}, {0, 2}, {3, 2}, {3, 0}}));
  EXPECT_EQ(AsPairs(c.canonical_points()), (Points{{0, 0}, {3, 0}, {3, 2}, {0, 2}}));
}

TEST(ContourTest, KeepsCounterClockwiseInput) {
  const Contour c = Contour::Make(Polygon(kLShape));
  EXPECT_EQ(AsPairs(c.canonical_points()), AsPairs(kLShape));
}

TEST(ContourTest, PutsTheOriginAtTheAreaCentroid) {
  const Contour c = Contour::Make(Polygon(kLShape));
  EXPECT_NEAR(c.centroid_input().x, 5.0 / 6, 1e-12);
  EXPECT_NEAR(c.centroid_input().y, 5.0 / 6, 1e-12);
  ASSERT_EQ(c.points().size(), kLShape.size());
  for (size_t i = 0; i < kLShape.size(); ++i) {
    EXPECT_NEAR(c.points()[i].x, kLShape[i].x - 5.0 / 6, 1e-12);
    EXPECT_NEAR(c.points()[i].y, kLShape[i].y - 5.0 / 6, 1e-12);
  }
}

TEST(ContourTest, ComputesAreaPerimeterAndCharacteristicLength) {
  const Contour c = Contour::Make(Polygon(kLShape));
  EXPECT_NEAR(c.area_um2(), 3.0, 1e-12);
  EXPECT_NEAR(c.perimeter_um(), 8.0, 1e-12);
  // The farthest points from (5/6, 5/6) are (2, 0) and (0, 2), at sqrt(49 + 25) / 6.
  EXPECT_NEAR(c.characteristic_length_um(), std::sqrt(74.0) / 6, 1e-12);
}

TEST(ContourTest, KeepsNameAndKind) {
  const Contour c = Contour::Make({"plate", ContourKind::kCurve, kLShape});
  EXPECT_EQ(c.name(), "plate");
  EXPECT_EQ(c.kind(), ContourKind::kCurve);
}

TEST(ContourTest, AbscissaRunsCounterClockwiseFromVertexZero) {
  const Contour c = Contour::Make(Polygon({{0, 0}, {0, 2}, {3, 2}, {3, 0}}));  // clockwise
  EXPECT_EQ(c.vertex_abscissa_um(0), 0.0);
  EXPECT_NEAR(c.vertex_abscissa_um(1), 3.0, 1e-12);
  EXPECT_NEAR(c.vertex_abscissa_um(2), 5.0, 1e-12);
  EXPECT_NEAR(c.vertex_abscissa_um(3), 8.0, 1e-12);
}

// Verifies the half-open edges [v_i, v_(i+1)) and that abscissae wrap around.
TEST(ContourTest, EdgeAtUsesHalfOpenEdgesModuloThePerimeter) {
  const Contour c = Contour::Make(Polygon({{0, 0}, {200, 0}, {200, 200}, {0, 200}}));
  EXPECT_EQ(c.EdgeAt(0), 0);
  EXPECT_EQ(c.EdgeAt(199.5), 0);
  EXPECT_EQ(c.EdgeAt(200), 1);
  EXPECT_EQ(c.EdgeAt(799.5), 3);
  EXPECT_EQ(c.EdgeAt(800), 0);
  EXPECT_EQ(c.EdgeAt(-1), 3);
  EXPECT_EQ(c.EdgeAt(1001), 1);
}

TEST(ContourTest, PointAtAndEdgeTangentFollowTheEdges) {
  const Contour c = Contour::Make(Polygon({{0, 0}, {200, 0}, {200, 200}, {0, 200}}));
  // The centroid is (100, 100), so vertex 0 is (-100, -100) in the object frame.
  const Vec2 p = c.PointAt(250);
  EXPECT_NEAR(p.x, 100, 1e-12);
  EXPECT_NEAR(p.y, -50, 1e-12);
  const Vec2 q = c.PointAt(-50);
  EXPECT_NEAR(q.x, -100, 1e-12);
  EXPECT_NEAR(q.y, -50, 1e-12);
  const Vec2 expected[] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(c.EdgeTangent(i).x, expected[i].x, 1e-12) << i;
    EXPECT_NEAR(c.EdgeTangent(i).y, expected[i].y, 1e-12) << i;
  }
}

TEST(ContourTest, DistanceToIsToTheBoundary) {
  const Contour c = Contour::Make(Polygon({{-100, -100}, {100, -100}, {100, 100}, {-100, 100}}));
  EXPECT_NEAR(c.DistanceTo({0, 150}), 50, 1e-12);
  EXPECT_NEAR(c.DistanceTo({150, 150}), 50 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(c.DistanceTo({0, 0}), 100, 1e-12);
  EXPECT_NEAR(c.DistanceTo({30, 100}), 0, 1e-12);
}

TEST(ContourTest, ContainsIsStrictInterior) {
  const Contour c = Contour::Make(Polygon(kLShape));
  // Object frame: subtract the centroid (5/6, 5/6).
  const auto frame = [](double x, double y) { return Vec2{x - 5.0 / 6, y - 5.0 / 6}; };
  EXPECT_TRUE(c.Contains(frame(0.5, 0.5)));
  EXPECT_TRUE(c.Contains(frame(1.5, 0.5)));
  EXPECT_FALSE(c.Contains(frame(1.5, 1.5)));  // the missing quarter
  EXPECT_FALSE(c.Contains(frame(3, 0.5)));
}

TEST(ContourTest, EveryPolygonVertexIsACorner) {
  const Contour c = Contour::Make(Polygon(kLShape));
  EXPECT_EQ(c.CornerIndices(20), (std::vector<int>{0, 1, 2, 3, 4, 5}));
}

// A half disk (radius 50, 360 arc points, 0.5 degree turns) closed by its diameter: the
// two ends of the diameter turn by 90 degrees, every other point by at most 0.5.
TEST(ContourTest, CurveCornersAreTheSharpTurns) {
  std::vector<Vec2> points;
  for (int k = 0; k <= 360; ++k) {
    const double a = std::numbers::pi * (k / 360.0 - 0.5);
    points.push_back({50 * std::cos(a), 50 * std::sin(a)});
  }
  const Contour c = Contour::Make({"half disk", ContourKind::kCurve, points});
  EXPECT_EQ(c.CornerIndices(20), (std::vector<int>{0, 360}));
  EXPECT_EQ(c.CornerIndices(89).size(), 2u);
  EXPECT_TRUE(c.CornerIndices(91).empty());
}

TEST(ContourTest, SmoothCurveHasNoCorners) {
  std::vector<Vec2> points;
  for (int k = 0; k < 720; ++k) {
    const double a = 2 * std::numbers::pi * k / 720;
    points.push_back({50 * std::cos(a), 50 * std::sin(a)});
  }
  EXPECT_TRUE(Contour::Make({"disk", ContourKind::kCurve, points}).CornerIndices(20).empty());
}

TEST(ContourTest, RejectsFewerThanThreeDistinctPoints) {
  const std::string message = MakeError(Polygon({{0, 0}, {1, 1}, {0, 0}, {0.0001, 0}}));
  EXPECT_THAT(message, HasSubstr("3"));
  EXPECT_THAT(message, HasSubstr("point"));
}

TEST(ContourTest, RejectsNonFiniteCoordinates) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(MakeError(Polygon({{0, 0}, {1, nan}, {0, 1}})), HasSubstr("nan"));
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THAT(MakeError(Polygon({{0, 0}, {inf, 0}, {0, 1}})), HasSubstr("inf"));
}

TEST(ContourTest, RejectsSelfIntersection) {
  // A bow tie of non-zero signed area: edges (0,0)-(3,3) and (3,0)-(0,1) cross at (0.75, 0.75).
  EXPECT_THAT(MakeError(Polygon({{0, 0}, {3, 3}, {3, 0}, {0, 1}})), HasSubstr("intersect"));
}

TEST(ContourTest, RejectsZeroArea) {
  EXPECT_THAT(MakeError(Polygon({{0, 0}, {1, 0}, {2, 0}})), HasSubstr("area"));
}

TEST(ContourTest, RejectsTooManyPointsOrTooLongAPerimeter) {
  ContourLimits limits;
  limits.max_points = 5;
  EXPECT_THAT(MakeError(Polygon(kLShape), limits), HasSubstr("6"));
  limits = {};
  limits.max_perimeter_um = 700;
  EXPECT_THAT(MakeError(Polygon({{0, 0}, {200, 0}, {200, 200}, {0, 200}}), limits),
              HasSubstr("perimeter"));
}

// Regression (fuzzing, proto_model): finite but huge coordinates overflowed the
// self-intersection test's grid (a NaN cast to an integer) before the perimeter limit
// was checked; now the limit refuses them first, naming the perimeter.
TEST(ContourTest, RefusesFiniteButHugeCoordinatesByTheirPerimeter) {
  const ObjectShape huge = Polygon({{10, 2}, {20, 5}, {5, -1.68e308}, {-3.15e231, 2}});
  EXPECT_THAT(MakeError(huge), HasSubstr("perimeter is not a finite number"));
  ContourLimits unlimited;  // as the server makes contours, checking its own limits after
  unlimited.max_perimeter_um = std::numeric_limits<double>::infinity();
  EXPECT_THAT(MakeError(huge, unlimited), HasSubstr("perimeter is not a finite number"));
  EXPECT_THAT(MakeError(Polygon({{0, 0}, {1e200, 0}, {0, 1e200}})), HasSubstr("perimeter of 3.41421e+200 um"));
}

// Verifies ContourLimits::max_points counts the points after normalization, so that an
// exported outline that repeats its first point at the end still fits the limit.
TEST(ContourTest, PointLimitCountsPointsAfterNormalization) {
  ContourLimits limits;
  limits.max_points = 6;
  std::vector<Vec2> closed = kLShape;
  closed.push_back(kLShape.front());
  EXPECT_EQ(Contour::Make(Polygon(closed), limits).points().size(), 6u);
}

}  // namespace
}  // namespace microdex
