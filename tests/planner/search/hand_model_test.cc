#include "planner/search/hand_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "planner/geometry/contour.h"

namespace microdex {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadius = 5.0;

// A 200 um square about the origin: L_c = 100 sqrt(2), so R = L_c + r.
Contour Square() {
  return Contour::Make(
      {"square", ContourKind::kPolygon, {{-100, -100}, {100, -100}, {100, 100}, {-100, 100}}});
}

const double kScale = 100 * std::sqrt(2.0) + kRadius;

HandModel Preset(const std::string& name, Vec2 position = {}) {
  HandSpec spec;
  spec.preset = name;
  return HandModel(spec, 3, Square(), kRadius, position);
}

std::string ErrorOf(const HandSpec& spec, int fingers) {
  try {
    HandModel(spec, fingers, Square(), kRadius, {});
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

void ExpectNear(Vec2 a, Vec2 b) {
  EXPECT_NEAR(a.x, b.x, 1e-9);
  EXPECT_NEAR(a.y, b.y, 1e-9);
}

TEST(HandModelTest, DefaultHandIsUnlimitedWithHomesAroundTheObject) {
  const HandModel hand = Preset("default", {10, -20});
  EXPECT_TRUE(hand.unlimited());
  EXPECT_EQ(hand.fingers(), 3);
  EXPECT_TRUE(hand.Reaches(1, {1e6, -1e6}, 0.3));
  const double distance = 1.5 * 100 * std::sqrt(2.0) + 4 * kRadius;
  ExpectNear(hand.HomeWorld(0), {10, -20 + distance});
  ExpectNear(hand.HomeWorld(1), {10 - distance * std::sqrt(3.0) / 2, -20 - distance / 2});
  ExpectNear(hand.HomeWorld(2), {10 + distance * std::sqrt(3.0) / 2, -20 - distance / 2});
}

TEST(HandModelTest, ToWorldRotatesCounterClockwiseThenTranslates) {
  const HandModel hand = Preset("default", {10, 20});
  ExpectNear(hand.ToWorld({1, 0}, kPi / 2), {10, 21});
  ExpectNear(hand.ToWorld({0, 2}, kPi / 2), {8, 20});
  ExpectNear(hand.ToObject(hand.ToWorld({3, -4}, 1.1), 1.1), {3, -4});
}

// Verifies the triangular top finger's box: y in [-0.75 R, 2.25 R], x in [-1.5 R, 1.5 R].
TEST(HandModelTest, TriangularTopFingerReachesDownToThreeQuartersOfR) {
  const HandModel hand = Preset("triangular");
  EXPECT_FALSE(hand.unlimited());
  EXPECT_TRUE(hand.Reaches(0, {0, -0.7 * kScale}, 0));
  EXPECT_FALSE(hand.Reaches(0, {0, -0.8 * kScale}, 0));
  EXPECT_TRUE(hand.Reaches(0, {1.49 * kScale, 2.2 * kScale}, 0));
  EXPECT_FALSE(hand.Reaches(0, {1.51 * kScale, 0}, 0));
  // A quarter turn counter-clockwise takes (x, 0) to (0, x).
  EXPECT_TRUE(hand.Reaches(0, {0.8 * kScale, 0}, kPi / 2));
  EXPECT_FALSE(hand.Reaches(0, {-0.8 * kScale, 0}, kPi / 2));
}

// Verifies the lower-left finger (210 degrees): its box is centred at 0.75 R (cos 210,
// sin 210), so it ends at x = 0.75 R (1.5 - 0.866) = 0.4755 R on the right.
TEST(HandModelTest, TriangularLowerLeftFingerStopsShortOnTheRight) {
  const HandModel hand = Preset("triangular");
  const double right = 0.75 * kScale * (2 - std::sqrt(3.0) / 2);
  EXPECT_TRUE(hand.Reaches(1, {right - 0.01, 0}, 0));
  EXPECT_FALSE(hand.Reaches(1, {right + 0.01, 0}, 0));
  ExpectNear(hand.HomeWorld(1), {-1.5 * kScale * std::sqrt(3.0) / 2, -0.75 * kScale});
  EXPECT_TRUE(hand.ReachesWorld(1, hand.HomeWorld(1)));
}

TEST(HandModelTest, RectangularHasTwoLeftFingersAndOneRight) {
  const HandModel hand = Preset("rectangular", {100, 0});
  for (int f : {0, 1}) {
    EXPECT_TRUE(hand.ReachesWorld(f, {100 + 0.74 * kScale, 1.49 * kScale}));
    EXPECT_FALSE(hand.ReachesWorld(f, {100 + 0.76 * kScale, 0}));
    EXPECT_TRUE(hand.ReachesWorld(f, {100 - 2.24 * kScale, 0}));
  }
  EXPECT_TRUE(hand.ReachesWorld(2, {100 - 0.74 * kScale, 0}));
  EXPECT_FALSE(hand.ReachesWorld(2, {100 - 0.76 * kScale, 0}));
  EXPECT_FALSE(hand.ReachesWorld(2, {100, 1.51 * kScale}));
  ExpectNear(hand.HomeWorld(0), {100 - 1.5 * kScale, 0.75 * kScale});
  ExpectNear(hand.HomeWorld(1), {100 - 1.5 * kScale, -0.75 * kScale});
  ExpectNear(hand.HomeWorld(2), {100 + 1.5 * kScale, 0});
}

TEST(HandModelTest, CustomHandUsesTheGivenBases) {
  HandSpec spec;
  spec.preset = "custom";
  spec.bases = {{{0, 50}, {-10, 0}, {10, 100}}, {{0, -50}, {-10, -100}, {10, 0}}};
  const HandModel hand(spec, 2, Square(), kRadius, {});
  EXPECT_FALSE(hand.unlimited());
  EXPECT_TRUE(hand.Reaches(0, {0, 100}, 0));
  EXPECT_FALSE(hand.Reaches(0, {0, -1}, 0));
  EXPECT_TRUE(hand.Reaches(1, {0, 1}, kPi));
  ExpectNear(hand.HomeWorld(1), {0, -50});
}

TEST(HandModelTest, RejectsACustomHandWithTheWrongNumberOfBases) {
  HandSpec spec;
  spec.preset = "custom";
  spec.bases = {{{0, 50}, {-10, 0}, {10, 100}}, {{0, -50}, {-10, -100}, {10, 0}}};
  EXPECT_EQ(ErrorOf(spec, 3), "hand.bases must be one base per finger (3), got 2 bases");
  spec.bases.clear();
  EXPECT_EQ(ErrorOf(spec, 3), "hand.bases must be one base per finger (3), got 0 bases");
}

TEST(HandModelTest, RejectsAnInvertedRegionOrAHomeOutsideIt) {
  HandSpec spec;
  spec.preset = "custom";
  spec.bases = {{{0, 50}, {10, 0}, {-10, 100}}};
  EXPECT_EQ(ErrorOf(spec, 1),
            "hand.bases[0].region_min_um must be at most region_max_um [-10, 100], got [10, 0]");
  spec.bases = {{{0, 150}, {-10, 0}, {10, 100}}};
  EXPECT_EQ(ErrorOf(spec, 1), "hand.bases[0].home_um must lie in its region, got [0, 150]");
}

TEST(HandModelTest, RejectsAnUnknownPreset) {
  HandSpec spec;
  spec.preset = "hexagonal";
  EXPECT_EQ(ErrorOf(spec, 3),
            "hand.preset must be one of default, triangular, rectangular, custom, got "
            "\"hexagonal\"");
}

}  // namespace
}  // namespace microdex
