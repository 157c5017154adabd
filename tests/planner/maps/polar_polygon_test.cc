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
// the pair then the third decides the same.
TEST(PolarPolygonTest, CertainStrictVerdictsAgreeWithPolarCone) {
  std::mt19937_64 rng(8);
  PolarPolygon::Scratch scratch;
  int certain = 0, uncertain = 0, spanning = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const std::vector<Vec3> pair = RandomUnits(trial % 2 == 0 ? 4 : 5, rng);
    const auto polygon = PolarPolygon::Make(pair);
    if (!polygon) continue;
    const std::vector<Vec3> third = RandomUnits(2 + trial % 2, rng);
    const Verdict verdict = polygon->StrictWith(third, scratch);
    if (verdict == Verdict::kUnsure) {
      ++uncertain;
      continue;
    }
    PolarCone cone;
    for (const Vec3& g : pair) cone.Cut(g);
    for (const Vec3& g : third) cone.Cut(g);
    ASSERT_EQ(verdict == Verdict::kIn, cone.IsZero()) << "trial " << trial;
    ++certain;
    spanning += cone.IsZero();
  }
  EXPECT_GT(certain, 50 * uncertain);
  EXPECT_GT(spanning, certain / 20);
  EXPECT_LT(spanning, certain - certain / 20);
}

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
  PolarPolygon::Scratch scratch;
  const std::vector<Vec3> opposite = {Normalized({-1, -1, -1})};
  EXPECT_EQ(polygon->StrictWith(opposite, scratch), Verdict::kIn);
  const std::vector<Vec3> same_side = {Normalized({1, 1, 1})};
  EXPECT_EQ(polygon->StrictWith(same_side, scratch), Verdict::kOut);
}

// A generator on the boundary of spanning: the filter must leave it to PolarCone.
TEST(PolarPolygonTest, BoundaryCasesAreUnsure) {
  const std::vector<Vec3> octant = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const auto polygon = PolarPolygon::Make(octant);
  ASSERT_TRUE(polygon);
  PolarPolygon::Scratch scratch;
  const std::vector<Vec3> on_face = {Normalized({-1, -1, 0})};  // origin on a hull facet
  EXPECT_EQ(polygon->StrictWith(on_face, scratch), Verdict::kUnsure);
  EXPECT_EQ(polygon->Contains({1, 0, 3}), Verdict::kUnsure);
}

TEST(PolarPolygonTest, SpanningGeneratorsHaveNoPolygon) {
  const std::vector<Vec3> spanning = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, Normalized({-1, -1, -1})};
  EXPECT_FALSE(PolarPolygon::Make(spanning));
}

}  // namespace
}  // namespace microdex
