#include "planner/maps/polar_polygon.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "planner/contact/polar_cone.h"

namespace microdex {
namespace {

using internal::PolarPolygon;
using internal::Verdict;

Vec3 RandomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  return Normalized({normal(rng), normal(rng), normal(rng)});
}

std::vector<Vec3> RandomUnits(int count, std::mt19937_64& rng) {
  std::vector<Vec3> units;
  for (int i = 0; i < count; ++i) units.push_back(RandomUnit(rng));
  return units;
}

// Verifies the filter against the exact kernel: where it is certain, PolarCone cut by
// the edges decides the same.
TEST(PolarPolygonTest, CertainContainmentAgreesWithPolarCone) {
  std::mt19937_64 rng(9);
  int certain = 0, contained = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const std::vector<Vec3> edges = RandomUnits(4, rng);
    const auto polygon = PolarPolygon::Make(edges);
    if (!polygon) continue;
    const Vec3 q = 2.0 * RandomUnit(rng);
    const Verdict verdict = polygon->Contains(q);
    if (verdict == Verdict::kUnsure) continue;
    PolarCone cone;
    for (const Vec3& g : edges) cone.Cut(g);
    ASSERT_EQ(verdict == Verdict::kIn, cone.ConeContains(q)) << "trial " << trial;
    ++certain;
    contained += verdict == Verdict::kIn;
  }
  EXPECT_GT(certain, 5000);
  EXPECT_GT(contained, certain / 20);
}

// The octant's polar is the opposite octant: three rays, each edge on one axis plane.
TEST(PolarPolygonTest, OctantPolarIsTheOppositeOctant) {
  const std::vector<Vec3> octant = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const auto polygon = PolarPolygon::Make(octant);
  ASSERT_TRUE(polygon);
  EXPECT_EQ(polygon->Contains({1, 2, 3}), Verdict::kIn);
  EXPECT_EQ(polygon->Contains({1, -2, 3}), Verdict::kOut);
}

// A point on the boundary of the cone: the filter must leave it to PolarCone.
TEST(PolarPolygonTest, BoundaryCasesAreUnsure) {
  const std::vector<Vec3> octant = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const auto polygon = PolarPolygon::Make(octant);
  ASSERT_TRUE(polygon);
  EXPECT_EQ(polygon->Contains({1, 0, 3}), Verdict::kUnsure);
}

TEST(PolarPolygonTest, SpanningGeneratorsHaveNoPolygon) {
  const std::vector<Vec3> spanning = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, Normalized({-1, -1, -1})};
  EXPECT_FALSE(PolarPolygon::Make(spanning));
}

}  // namespace
}  // namespace microdex
