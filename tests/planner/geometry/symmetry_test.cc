#include "planner/geometry/symmetry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "planner/io/builtin_objects.h"

namespace microdex {
namespace {

constexpr double kPi = std::numbers::pi;

Contour Polygon(std::vector<Vec2> points) { return Contour::Make({"test", ContourKind::kPolygon, std::move(points)}); }

// A regular n-gon of circumradius 30 um.
Contour RegularPolygon(int n) {
  std::vector<Vec2> points;
  for (int i = 0; i < n; ++i) points.push_back(30.0 * Vec2{std::cos(2 * kPi * i / n), std::sin(2 * kPi * i / n)});
  return Polygon(points);
}

// Verifies the order against shapes whose symmetry is known by construction.
TEST(SymmetryTest, FindsTheOrderOfKnownShapes) {
  EXPECT_EQ(SymmetryOf(RegularPolygon(3)).order, 3);
  EXPECT_EQ(SymmetryOf(RegularPolygon(6)).order, 6);
  EXPECT_EQ(SymmetryOf(Polygon({{0, 0}, {40, 0}, {40, 10}, {0, 10}})).order, 2);  // a rectangle
  EXPECT_EQ(SymmetryOf(Polygon({{0, 0}, {40, 0}, {40, 10}, {10, 10}, {10, 30}, {0, 30}})).order, 1);  // an L
  EXPECT_EQ(SymmetryOf(Contour::Make(BuiltinObject("square200"))).order, 4);
  EXPECT_TRUE(SymmetryOf(Contour::Make(BuiltinObject("disk"))).continuous());
  EXPECT_EQ(SymmetryOf(Contour::Make(BuiltinObject("ellipse"))).order, 2);
  EXPECT_EQ(SymmetryOf(Contour::Make(BuiltinObject("arbitrary"))).order, 1);
}

// Verifies the reductions modulo the period: Reduce into [0, period), Nearest to a
// reference, and the disk's every rotation.
TEST(SymmetryTest, ReducesRotationsModuloThePeriod) {
  const RotationalSymmetry square{4};
  EXPECT_NEAR(square.period_rad(), kPi / 2, 1e-12);
  EXPECT_NEAR(square.Reduce(-0.1), -0.1, 1e-12);
  EXPECT_NEAR(square.Reduce(kPi + 0.2), 0.2, 1e-12);
  EXPECT_NEAR(square.Reduce(kPi / 4 + 0.1), -kPi / 4 + 0.1, 1e-12);
  EXPECT_NEAR(square.Nearest(0.2, 3.2), 0.2 + kPi, 1e-12);
  EXPECT_EQ(square.Describe(), "modulo 90 deg");
  const RotationalSymmetry disk{0};
  EXPECT_EQ(disk.Reduce(1.3), 0.0);
  EXPECT_EQ(disk.Nearest(1.3, 0.4), 0.4);
  EXPECT_EQ(RotationalSymmetry{1}.Describe(), "none");
  EXPECT_NEAR(RotationalSymmetry{1}.Reduce(-0.5), -0.5, 1e-12);
  EXPECT_NEAR(RotationalSymmetry{1}.Reduce(2 * kPi - 0.5), -0.5, 1e-12);
}

}  // namespace
}  // namespace microdex
