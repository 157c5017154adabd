#include "planner/contact/polar_cone.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace microdex {
namespace {

const double kInvSqrt3 = 1.0 / std::sqrt(3.0);

PolarCone ConeOf(const std::vector<Vec3>& generators) {
  PolarCone cone;
  for (const Vec3& g : generators) cone.Cut(g);
  return cone;
}

std::vector<Vec3> Axes() {
  return {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
}

std::vector<Vec3> Octant() { return {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}; }

// Unit vertices of a regular tetrahedron centred at the origin.
std::vector<Vec3> Tetrahedron() {
  return {kInvSqrt3 * Vec3{1, 1, 1}, kInvSqrt3 * Vec3{1, -1, -1}, kInvSqrt3 * Vec3{-1, 1, -1},
          kInvSqrt3 * Vec3{-1, -1, 1}};
}

// Verifies the octahedron's inradius: its facet x + y + z = 1 is 1/sqrt(3) away.
TEST(HullMarginTest, SixUnitAxesHaveMarginOneOverSqrt3) {
  EXPECT_NEAR(HullMargin(Axes()), kInvSqrt3, 1e-12);
}

TEST(HullMarginTest, RegularTetrahedronHasMarginOneThird) {
  EXPECT_NEAR(HullMargin(Tetrahedron()), 1.0 / 3.0, 1e-12);
}

TEST(HullMarginTest, CubeVerticesHaveMarginOneOverSqrt3) {
  std::vector<Vec3> cube;
  for (double x : {-1.0, 1.0}) {
    for (double y : {-1.0, 1.0}) {
      for (double z : {-1.0, 1.0}) cube.push_back(kInvSqrt3 * Vec3{x, y, z});
    }
  }
  EXPECT_NEAR(HullMargin(cube), kInvSqrt3, 1e-12);
}

// Verifies that an outside origin gives minus its distance to the hull (here the
// distance to the facet x + y + z = 1); kernel_vs_lp_test relies on |margin| being at
// most that distance.
TEST(HullMarginTest, PointsOnOneSideGiveMinusTheDistanceToTheHull) {
  const std::vector<Vec3> one_side = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, kInvSqrt3 * Vec3{1, 1, 1}};
  EXPECT_NEAR(HullMargin(one_side), -kInvSqrt3, 1e-12);
}

TEST(HullMarginTest, OriginOnAFacetGivesZeroMargin) {
  const std::vector<Vec3> half = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  EXPECT_NEAR(HullMargin(half), 0.0, 1e-15);
}

TEST(HullMarginTest, PlanarPointsAroundTheOriginGiveZeroMargin) {
  const std::vector<Vec3> planar = {{1, 0, 0}, {-1, 1, 0}, {-1, -1, 0}};
  EXPECT_NEAR(HullMargin(planar), 0.0, 1e-15);
}

TEST(PolarConeTest, SixUnitAxesPositivelySpan) { EXPECT_TRUE(ConeOf(Axes()).IsZero()); }

TEST(PolarConeTest, RegularTetrahedronPositivelySpans) {
  EXPECT_TRUE(ConeOf(Tetrahedron()).IsZero());
}

TEST(PolarConeTest, TetrahedronWithoutOneVertexDoesNotSpan) {
  std::vector<Vec3> three = Tetrahedron();
  three.pop_back();
  EXPECT_FALSE(ConeOf(three).IsZero());
}

TEST(PolarConeTest, PointsOnOneSideDoNotSpan) {
  EXPECT_FALSE(ConeOf({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {1, -0.5, 0.2}}).IsZero());
}

// Verifies the strict reading: an origin on the boundary of the hull is not interior.
TEST(PolarConeTest, OriginOnAFacetDoesNotSpan) {
  EXPECT_FALSE(ConeOf({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}}).IsZero());
}

TEST(PolarConeTest, PlanarGeneratorsAroundTheOriginDoNotSpan) {
  EXPECT_FALSE(ConeOf({{1, 0, 0}, {-1, 1, 0}, {-1, -1, 0}, {2, 2, 0}}).IsZero());
}

TEST(PolarConeTest, ScalingAndZeroGeneratorsDoNotMatter) {
  EXPECT_TRUE(
      ConeOf({{7, 0, 0}, {}, {-0.1, 0, 0}, {0, 3, 0}, {0, -2, 0}, {0, 0, 5}, {0, 0, -9}}).IsZero());
}

TEST(PolarConeTest, CopyIsIndependentOfFurtherCuts) {
  PolarCone pair = ConeOf({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}});
  PolarCone copy = pair;
  copy.Cut({0, 0, 1});
  copy.Cut({0, 0, -1});
  EXPECT_TRUE(copy.IsZero());
  EXPECT_FALSE(pair.IsZero());
}

TEST(PolarConeTest, OctantContainsItsInteriorAndBoundary) {
  const PolarCone octant = ConeOf(Octant());
  EXPECT_TRUE(octant.ConeContains({1, 2, 3}));
  EXPECT_TRUE(octant.ConeContains({0, 0, 0}));
  EXPECT_TRUE(octant.ConeContains({4, 0, 0}));
  EXPECT_TRUE(octant.ConeContains({0, 1, 1}));
}

TEST(PolarConeTest, OctantExcludesPointsWithANegativeCoordinate) {
  const PolarCone octant = ConeOf(Octant());
  EXPECT_FALSE(octant.ConeContains({-1, 1, 1}));
  EXPECT_FALSE(octant.ConeContains({1, 1, -0.001}));
  EXPECT_FALSE(octant.ConeContains({-1, -1, -1}));
}

// Verifies the membership tolerance of MODEL.md section 5 (1e-9 per coordinate).
TEST(PolarConeTest, OctantMembershipUsesTheOneNanoTolerance) {
  const PolarCone octant = ConeOf(Octant());
  EXPECT_TRUE(octant.ConeContains({1, 1, -0.5e-9}));
  EXPECT_TRUE(octant.ConeContains({-0.5e-9, -0.5e-9, 1}));
  EXPECT_FALSE(octant.ConeContains({1, 1, -2e-9}));
}

TEST(PolarConeTest, PlanarConeContainsOnlyPointsOfItsPlane) {
  const PolarCone wedge = ConeOf({{1, 0, 0}, {1, 1, 0}});
  EXPECT_TRUE(wedge.ConeContains({3, 1, 0}));
  EXPECT_FALSE(wedge.ConeContains({3, 1, 1e-3}));
  EXPECT_FALSE(wedge.ConeContains({1, 2, 0}));
}

TEST(PolarConeTest, EmptyConeContainsOnlyTheOrigin) {
  const PolarCone empty;
  EXPECT_FALSE(empty.IsZero());
  EXPECT_TRUE(empty.ConeContains({0, 0, 0}));
  EXPECT_FALSE(empty.ConeContains({1e-3, 0, 0}));
}

TEST(PolarConeTest, SpanningConeContainsEverything) {
  const PolarCone all = ConeOf(Tetrahedron());
  EXPECT_TRUE(all.ConeContains({-5, 3, 100}));
}

TEST(ConeDistanceTest, DistanceToTheOctantDropsTheNegativeCoordinates) {
  EXPECT_NEAR(ConeDistance(Octant(), {-3, -4, 5}), 5.0, 1e-12);
  EXPECT_NEAR(ConeDistance(Octant(), {-1, -1, -1}), std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(ConeDistance(Octant(), {2, -0.5, 1}), 0.5, 1e-12);
  EXPECT_EQ(ConeDistance(Octant(), {1, 2, 3}), 0.0);
}

TEST(ConeDistanceTest, DistanceToARayIsToItsClosestPoint) {
  const std::vector<Vec3> ray = {{0, 0, 2}};
  EXPECT_NEAR(ConeDistance(ray, {3, 4, 7}), 5.0, 1e-12);
  EXPECT_NEAR(ConeDistance(ray, {3, 4, -7}), std::sqrt(9.0 + 16 + 49), 1e-12);
}

TEST(ConeDistanceTest, DistanceToAWedgeIsToItsPlaneAboveIt) {
  const std::vector<Vec3> wedge = {{1, 0, 0}, {0, 1, 0}};
  EXPECT_NEAR(ConeDistance(wedge, {1, 2, -3}), 3.0, 1e-12);
}

// Verifies the kernel against exact facet enumeration on random sets whose margin is
// not within 1e-6 of the strict tolerance.
TEST(PolarConeTest, IsZeroAgreesWithHullMarginOnRandomSets) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  int spanning = 0, not_spanning = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const int n = 3 + trial % (PolarCone::kMaxCuts - 2);
    std::vector<Vec3> unit;
    const Vec3 bias{normal(rng), normal(rng), normal(rng)};
    for (int i = 0; i < n; ++i) {
      unit.push_back(Normalized(Vec3{normal(rng), normal(rng), normal(rng)} + 0.8 * bias));
    }
    const double margin = HullMargin(unit);
    if (std::abs(margin - kStrictTolerance) < 1e-6) continue;
    const bool expected = margin > kStrictTolerance;
    ASSERT_EQ(ConeOf(unit).IsZero(), expected) << "trial " << trial << ", margin " << margin;
    (expected ? spanning : not_spanning)++;
  }
  EXPECT_GT(spanning, 2000);
  EXPECT_GT(not_spanning, 2000);
}

// Verifies IsZeroWith as the cuts it stands for: on random cones in every state
// (pending, rays, zero) and one to three more generators (some zero), it answers as
// cutting a copy does, and, away from the tolerance, as exact facet enumeration does.
TEST(PolarConeTest, IsZeroWithAnswersAsCuttingACopy) {
  std::mt19937_64 rng(13);
  std::normal_distribution<double> normal;
  int spanning = 0, not_spanning = 0, checked_by_margin = 0;
  for (int trial = 0; trial < 40000; ++trial) {
    const Vec3 bias{normal(rng), normal(rng), normal(rng)};
    auto random_unit = [&] {
      return Normalized(Vec3{normal(rng), normal(rng), normal(rng)} + 0.8 * bias);
    };
    std::vector<Vec3> all;
    PolarCone cone;
    for (int i = 0, n = trial % 7; i < n; ++i) {
      all.push_back(random_unit());
      cone.CutUnit(all.back());
    }
    std::vector<Vec3> more;
    for (int i = 0, m = 1 + trial % PolarCone::kMaxCutsWith; i < m; ++i) {
      more.push_back(trial % 11 == 0 && i == 0 ? Vec3{} : random_unit());
    }
    PolarCone copy = cone;
    for (const Vec3& g : more) copy.CutUnit(g);
    const bool zero = cone.IsZeroWith(more);
    ASSERT_EQ(zero, copy.IsZero()) << "trial " << trial;
    (zero ? spanning : not_spanning)++;
    for (const Vec3& g : more) {
      if (!(g == Vec3{})) all.push_back(g);
    }
    const double margin = HullMargin(all);
    if (std::abs(margin - kStrictTolerance) < 1e-6) continue;
    ASSERT_EQ(zero, margin > kStrictTolerance) << "trial " << trial << ", margin " << margin;
    ++checked_by_margin;
  }
  EXPECT_GT(spanning, 3000);
  EXPECT_GT(not_spanning, 3000);
  EXPECT_GT(checked_by_margin, 30000);
}

TEST(PolarConeTest, IsZeroWithRejectsMoreThanOneContact) {
  const std::vector<Vec3> four(PolarCone::kMaxCutsWith + 1, Vec3{1, 0, 0});
  EXPECT_THROW(PolarCone().IsZeroWith(four), std::length_error);
}

// Verifies ConeContains against the exact distance on random cones and points.
TEST(PolarConeTest, ConeContainsAgreesWithConeDistanceOnRandomPoints) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const int n = 1 + trial % 10;
    std::vector<Vec3> g;
    const Vec3 bias{normal(rng), normal(rng), normal(rng)};
    for (int i = 0; i < n; ++i)
      g.push_back(Vec3{normal(rng), normal(rng), normal(rng)} + 1.5 * bias);
    const Vec3 q = Vec3{normal(rng), normal(rng), normal(rng)} + bias;
    const double distance = ConeDistance(g, q);
    if (distance > 1e-12 && distance < 1e-6) continue;
    const bool expected = distance <= 1e-12;
    ASSERT_EQ(ConeOf(g).ConeContains(q), expected)
        << "trial " << trial << ", distance " << distance;
    (expected ? inside : outside)++;
  }
  EXPECT_GT(inside, 2000);
  EXPECT_GT(outside, 2000);
}

}  // namespace
}  // namespace microdex
