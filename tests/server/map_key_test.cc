#include "server/map_key.h"

#include <gtest/gtest.h>

#include "server/sha256.h"

namespace microdex::server {
namespace {

Contour Square(double side, std::string name = "square") {
  return Contour::Make({std::move(name), ContourKind::kPolygon, {{0, 0}, {side, 0}, {side, side}, {0, side}}});
}

TEST(Sha256Test, MatchesTheFipsTestVectors) {
  // FIPS 180-2, appendix B.1 and the empty message.
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(MapKeyTest, IgnoresTheNameAndTheOrientationOfTheInput) {
  const Contour ccw = Square(50, "a");
  const Contour cw = Contour::Make({"b", ContourKind::kPolygon, {{0, 0}, {0, 50}, {50, 50}, {50, 0}}});
  EXPECT_EQ(ObjectId(ccw), ObjectId(cw));
  EXPECT_EQ(MapKey(ccw, {}, 3), MapKey(cw, {}, 3));
}

TEST(MapKeyTest, SeesGeometryBelowTheRoundingStepOnlyWhenItSurvivesRounding) {
  // Coordinates are rounded to 0.001 um on input (MODEL.md section 1).
  const Contour a = Square(50);
  const Contour b = Contour::Make({"", ContourKind::kPolygon, {{0, 0}, {50.0002, 0}, {50, 50}, {0, 50}}});
  const Contour c = Contour::Make({"", ContourKind::kPolygon, {{0, 0}, {50.002, 0}, {50, 50}, {0, 50}}});
  EXPECT_EQ(MapKey(a, {}, 3), MapKey(b, {}, 3));
  EXPECT_NE(MapKey(a, {}, 3), MapKey(c, {}, 3));
}

TEST(MapKeyTest, KindIsPartOfTheObject) {
  const Contour polygon = Square(50);
  const Contour curve = Contour::Make({"", ContourKind::kCurve, {{0, 0}, {50, 0}, {50, 50}, {0, 50}}});
  EXPECT_NE(ObjectId(polygon), ObjectId(curve));
}

TEST(MapKeyTest, ChangesWithEveryParameterThatChangesAMap) {
  const Contour square = Square(50);
  const ModelParams base;
  const std::string key = MapKey(square, base, 3);
  std::vector<std::pair<std::string, ModelParams>> changed;
  auto with = [&](const std::string& what, auto change) {
    ModelParams p = base;
    change(p);
    changed.emplace_back(what, p);
  };
  with("radius_um", [](ModelParams& p) { p.radius_um = 4; });
  with("mu", [](ModelParams& p) { p.mu = 0.31; });
  with("pull_off_uN", [](ModelParams& p) { p.pull_off_uN = 0; });
  with("adhesion", [](ModelParams& p) { p.adhesion = AdhesionMode::kWorstCase; });
  with("step_um", [](ModelParams& p) { p.step_um = 0.5; });
  with("gap_um", [](ModelParams& p) { p.gap_um = 1; });
  with("corner_deg", [](ModelParams& p) { p.corner_deg = 30; });
  with("corner_clearance_um", [](ModelParams& p) { p.corner_clearance_um = 1; });
  with("min_margin", [](ModelParams& p) { p.min_margin = 0.01; });
  with("w_ext", [](ModelParams& p) { p.w_ext.z = 0.1; });
  with("w_sub", [](ModelParams& p) { p.w_sub.x = 0.1; });
  for (const auto& [what, params] : changed) EXPECT_NE(MapKey(square, params, 3), key) << what;
  EXPECT_NE(MapKey(square, base, 2), key);
}

TEST(MapKeyTest, IgnoresWhatDoesNotChangeAMap) {
  const Contour square = Square(50);
  ModelParams other;
  other.fingers = 4;
  other.cost_add_um = 1;
  other.cost_readd_um = 2;
  other.cost_remove_um = 3;
  other.hand.preset = "triangular";
  other.object_position_um = {10, 10};
  EXPECT_EQ(MapKey(square, other, 3), MapKey(square, ModelParams{}, 3));
  ModelParams negative_zero;
  negative_zero.w_ext.x = -0.0;
  EXPECT_EQ(MapKey(square, negative_zero, 3), MapKey(square, ModelParams{}, 3));
}

}  // namespace
}  // namespace microdex::server
