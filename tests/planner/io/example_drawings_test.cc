// The example drawings of examples/ (documented in docs/object-formats.md) load at
// the size their geometry gives, computed here from the dimensions they are drawn
// with.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "planner/geometry/contour.h"
#include "planner/io/object_file.h"

namespace microdex {
namespace {

constexpr double kPi = std::numbers::pi;

Contour LoadExample(const std::string& name) {
  return Contour::Make(ReadObjectFile(std::string(MICRODEX_SOURCE_DIR) + "/examples/" + name));
}

/// The width and height of the bounding box of `contour`.
Vec2 BoxSize(const Contour& contour) {
  Vec2 low{INFINITY, INFINITY}, high{-INFINITY, -INFINITY};
  for (const Vec2& p : contour.points()) {
    low = {std::min(low.x, p.x), std::min(low.y, p.y)};
    high = {std::max(high.x, p.x), std::max(high.y, p.y)};
  }
  return high - low;
}

// The bracket: 100 x 60 um, less a quarter-disc corner cut of radius 20 um (its
// square less the quarter disc) and a half-disc notch of radius 10 um; rotated by 90
// degrees, so 60 um wide and 100 um tall.
TEST(ExampleDrawingsTest, InkscapeBracketLoadsAtItsDrawnSize) {
  const Contour bracket = LoadExample("bracket_inkscape.svg");
  EXPECT_EQ(bracket.name(), "bracket_inkscape");
  EXPECT_EQ(bracket.kind(), ContourKind::kCurve);
  const double area = 100 * 60 - (20 * 20 - kPi * 20 * 20 / 4) - kPi * 10 * 10 / 2;
  const double perimeter = 40 + kPi * 10 + 20 + kPi * 20 / 2 + 40 + 100 + 60;
  const double tolerance = kDefaultChordalToleranceUm;
  EXPECT_NEAR(bracket.area_um2(), area, perimeter * tolerance);
  EXPECT_NEAR(bracket.perimeter_um(), perimeter, 1e-3 * perimeter);
  EXPECT_NEAR(BoxSize(bracket).x, 60, 1e-6);
  EXPECT_NEAR(BoxSize(bracket).y, 100, 1e-6);
}

// The slot: a LINE/ARC chain in millimetres, 80 um between the centres of its two
// half discs of radius 20 um.
TEST(ExampleDrawingsTest, DxfSlotWithArcsLoadsAtItsDrawnSize) {
  const Contour slot = LoadExample("slot_arcs.dxf");
  EXPECT_EQ(slot.kind(), ContourKind::kCurve);
  const double area = 80 * 40 + kPi * 20 * 20, perimeter = 2 * 80 + 2 * kPi * 20;
  EXPECT_NEAR(slot.area_um2(), area, perimeter * kDefaultChordalToleranceUm);
  EXPECT_NEAR(slot.perimeter_um(), perimeter, 1e-3 * perimeter);
  EXPECT_NEAR(BoxSize(slot).x, 120, kDefaultChordalToleranceUm);
  EXPECT_NEAR(BoxSize(slot).y, 40, kDefaultChordalToleranceUm);
}

}  // namespace
}  // namespace microdex
