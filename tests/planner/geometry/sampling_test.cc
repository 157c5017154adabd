#include "planner/geometry/sampling.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/contact/params.h"

namespace microdex {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

Contour Polygon(std::vector<Vec2> points) {
  return Contour::Make({"test", ContourKind::kPolygon, std::move(points)});
}

// A 200 um square centred on the origin, so that object and input frames agree.
const std::vector<Vec2> kSquare = {{-100, -100}, {100, -100}, {100, 100}, {-100, 100}};
// An L-shape with a concave corner at (50, 50); vertex abscissae 0, 100, 150, 200, 250,
// 300; perimeter 400.
const std::vector<Vec2> kLShape = {{0, 0}, {100, 0}, {100, 50}, {50, 50}, {50, 100}, {0, 100}};

ModelParams Step(double step_um, double clearance_um = 0) {
  ModelParams params;
  params.step_um = step_um;
  params.corner_clearance_um = clearance_um;
  return params;
}

std::vector<int> Where(const SampledContour& sampled, bool Sample::*flag, bool value) {
  std::vector<int> indices;
  for (int j = 0; j < sampled.size(); ++j) {
    if (sampled.sample(j).*flag == value) indices.push_back(j);
  }
  return indices;
}

std::vector<int> Range(int first, int last) {
  std::vector<int> r;
  for (int j = first; j <= last; ++j) r.push_back(j);
  return r;
}

// MODEL.md section 2: S = round(L / d0), d = L / S.
TEST(SampledContourTest, CountIsTheRoundedRatioAndStepDividesThePerimeter) {
  const struct {
    double requested_um;
    int count;
  } cases[] = {{1, 800}, {0.3, 2667}, {0.75, 1067}, {7, 114}};
  for (const auto& c : cases) {
    const SampledContour sampled(Polygon(kSquare), Step(c.requested_um));
    EXPECT_EQ(sampled.size(), c.count) << c.requested_um;
    EXPECT_DOUBLE_EQ(sampled.step_um(), 800.0 / c.count) << c.requested_um;
  }
}

TEST(SampledContourTest, HasAtLeastThreeSamples) {
  const SampledContour sampled(Polygon({{0, 0}, {3, 0}, {0, 4}}), Step(100));
  EXPECT_EQ(sampled.size(), 3);
  EXPECT_DOUBLE_EQ(sampled.step_um(), 4.0);
}

TEST(SampledContourTest, SamplesSitAtRegularAbscissae) {
  const SampledContour sampled(Polygon(kSquare), Step(0.75));
  for (int j = 0; j < sampled.size(); j += 97) {
    const Sample& s = sampled.sample(j);
    const double expected_s = j * 800.0 / 1067;
    EXPECT_NEAR(s.s_um, expected_s, 1e-9) << j;
    EXPECT_NEAR(s.point_um.x, sampled.contour().PointAt(expected_s).x, 1e-9) << j;
    EXPECT_NEAR(s.point_um.y, sampled.contour().PointAt(expected_s).y, 1e-9) << j;
  }
}

// Verifies the half-open edges: a sample on a vertex belongs to the edge starting there.
TEST(SampledContourTest, SampleOnAVertexTakesTheFollowingEdge) {
  ModelParams params = Step(1);
  params.radius_um = 5;
  const SampledContour sampled(Polygon(kSquare), params);
  const Sample& s = sampled.sample(200);  // vertex 1, (100, -100)
  EXPECT_EQ(s.edge, 1);
  EXPECT_NEAR(s.point_um.x, 100, 1e-12);
  EXPECT_NEAR(s.point_um.y, -100, 1e-12);
  EXPECT_NEAR(s.tangent.x, 0, 1e-12);
  EXPECT_NEAR(s.tangent.y, 1, 1e-12);
  EXPECT_NEAR(s.normal.x, 1, 1e-12);
  EXPECT_NEAR(s.normal.y, 0, 1e-12);
  EXPECT_NEAR(s.centre_um.x, 105, 1e-12);
  EXPECT_NEAR(s.centre_um.y, -100, 1e-12);
  EXPECT_EQ(sampled.sample(199).edge, 0);
}

// MODEL.md section 3: c_j = p_j + r n_j with the outward normal n_j = (t_y, -t_x).
TEST(SampledContourTest, NormalsPointOutwardAndCentresSitOneRadiusOut) {
  ModelParams params = Step(1);
  params.radius_um = 2;
  const SampledContour sampled(Polygon(kLShape), params);
  for (const Sample& s : sampled.samples()) {
    EXPECT_NEAR(s.normal.x, s.tangent.y, 1e-12);
    EXPECT_NEAR(s.normal.y, -s.tangent.x, 1e-12);
    EXPECT_NEAR(Norm(s.tangent), 1, 1e-12);
    EXPECT_NEAR(s.centre_um.x, s.point_um.x + 2 * s.normal.x, 1e-12);
    EXPECT_NEAR(s.centre_um.y, s.point_um.y + 2 * s.normal.y, 1e-12);
    EXPECT_FALSE(sampled.contour().Contains(s.point_um + 0.01 * s.normal)) << s.s_um;
  }
  EXPECT_EQ(sampled.radius_um(), 2.0);
}

TEST(SampledContourTest, VertexSamplesAreTheNearestToEachCorner) {
  const SampledContour sampled(Polygon(kSquare), Step(0.75));
  // d = 800 / 1067: the corners at 200, 400, 600 sit at 266.75 d, 533.5 d and 800.25 d, so
  // their samples are 267, 533 or 534 (an inexact tie; the tie test covers exact ones), 800.
  const std::vector<int> vertex = Where(sampled, &Sample::vertex, true);
  ASSERT_EQ(vertex.size(), 4u);
  EXPECT_EQ(vertex[0], 0);
  EXPECT_EQ(vertex[1], 267);
  EXPECT_THAT(vertex[2], AllOf(::testing::Ge(533), ::testing::Le(534)));
  EXPECT_EQ(vertex[3], 800);
}

// A 100.5 x 99.5 rectangle: perimeter 400, d = 1 exactly, corners at 0, 100.5, 200, 300.5.
TEST(SampledContourTest, CornerMidwayBetweenSamplesMarksTheLowerIndex) {
  const SampledContour sampled(Polygon({{0, 0}, {100.5, 0}, {100.5, 99.5}, {0, 99.5}}), Step(1));
  ASSERT_EQ(sampled.size(), 400);
  EXPECT_EQ(Where(sampled, &Sample::vertex, true), (std::vector<int>{0, 100, 200, 300}));
}

TEST(SampledContourTest, ClearanceMarksEverySampleWithinItAlongTheContour) {
  const SampledContour sampled(Polygon(kSquare), Step(1, 2.5));
  std::vector<int> expected = Range(0, 2);
  for (int corner : {200, 400, 600}) {
    for (int j : Range(corner - 2, corner + 2)) expected.push_back(j);
  }
  expected.push_back(798);  // the clearance wraps around vertex 0
  expected.push_back(799);
  EXPECT_EQ(Where(sampled, &Sample::vertex, true), expected);
}

TEST(SampledContourTest, SmoothCurveHasNoVertexSamples) {
  std::vector<Vec2> points;
  for (int k = 0; k < 720; ++k) {
    const double a = 2 * std::numbers::pi * k / 720;
    points.push_back({50 * std::cos(a), 50 * std::sin(a)});
  }
  const SampledContour sampled(Contour::Make({"disk", ContourKind::kCurve, points}), Step(1));
  EXPECT_TRUE(Where(sampled, &Sample::vertex, true).empty());
  EXPECT_EQ(Where(sampled, &Sample::admissible, true).size(), static_cast<size_t>(sampled.size()));
}

// On a convex polygon a finger centre one radius out from an edge point is exactly one
// radius from the polygon, so only vertex samples are inadmissible.
TEST(SampledContourTest, OnASquareOnlyVertexSamplesAreInadmissible) {
  const SampledContour sampled(Polygon(kSquare), Step(1, 2.5));
  EXPECT_EQ(Where(sampled, &Sample::admissible, false), Where(sampled, &Sample::vertex, true));
  EXPECT_TRUE(sampled.sample(100).admissible);  // mid-edge
  EXPECT_TRUE(sampled.sample(3).admissible);    // just beyond the clearance
  EXPECT_FALSE(sampled.sample(2).admissible);
}

// Near the concave corner (50, 50) of the L-shape, a finger on one edge at distance a from
// the corner has its centre at distance a from the other edge: inadmissible when a < r = 5.
TEST(SampledContourTest, FingerThatWouldTouchTwiceNearAConcaveCornerIsInadmissible) {
  const SampledContour sampled(Polygon(kLShape), Step(1));
  ASSERT_EQ(sampled.size(), 400);
  EXPECT_EQ(Where(sampled, &Sample::vertex, true), (std::vector<int>{0, 100, 150, 200, 250, 300}));
  std::vector<int> expected = {0, 100, 150};
  for (int j : Range(196, 204)) expected.push_back(j);
  expected.push_back(250);
  expected.push_back(300);
  EXPECT_EQ(Where(sampled, &Sample::admissible, false), expected);
}

// A 100 x 50 block with an 8 um wide, 20 um deep notch in its top edge: a finger (r = 5)
// inside the notch always comes within 8 - 5 = 3 um of the opposite wall or of the bottom.
TEST(SampledContourTest, NotchNarrowerThanAFingerIsInadmissible) {
  const SampledContour sampled(
      Polygon({{0, 0}, {100, 0}, {100, 50}, {54, 50}, {54, 30}, {46, 30}, {46, 50}, {0, 50}}),
      Step(1));
  // Abscissae: notch wall (54, 50)-(54, 30) from 196 to 216, bottom to 224, wall to 244.
  ASSERT_EQ(sampled.size(), 340);
  for (int j = 196; j <= 244; ++j) EXPECT_FALSE(sampled.sample(j).admissible) << j;
  EXPECT_TRUE(sampled.sample(194).admissible);
  EXPECT_TRUE(sampled.sample(246).admissible);
}

TEST(SampledContourTest, RejectsAStepGivingTooManySamples) {
  EXPECT_THAT([] { SampledContour(Polygon(kSquare), Step(0.01)); },
              ThrowsMessage<std::invalid_argument>(AllOf(HasSubstr("0.01"), HasSubstr("80000"))));
  ContourLimits limits;
  limits.max_samples = 100;
  EXPECT_THAT([&] { SampledContour(Polygon(kSquare), Step(1), limits); },
              ThrowsMessage<std::invalid_argument>(
                  AllOf(HasSubstr("step"), HasSubstr("800"), HasSubstr("100"))));
}

TEST(SampledContourTest, WrapTakesIndicesModuloTheCount) {
  const SampledContour sampled(Polygon(kSquare), Step(1));
  EXPECT_EQ(sampled.Wrap(-1), 799);
  EXPECT_EQ(sampled.Wrap(800), 0);
  EXPECT_EQ(sampled.Wrap(-801), 799);
}

}  // namespace
}  // namespace microdex
