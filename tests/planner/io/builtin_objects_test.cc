#include "planner/io/builtin_objects.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/geometry/contour.h"
#include "planner/geometry/sampling.h"
#include "planner/io/config_file.h"
#include "planner/io/object_file.h"

namespace microdex {
namespace {

using ::testing::ElementsAre;
using ::testing::StrEq;
using ::testing::ThrowsMessage;

struct Box {
  double width_um;
  double height_um;
};

Box BoundingBox(const std::vector<Vec2>& points) {
  const auto [min_x, max_x] =
      std::minmax_element(points.begin(), points.end(), [](Vec2 a, Vec2 b) { return a.x < b.x; });
  const auto [min_y, max_y] =
      std::minmax_element(points.begin(), points.end(), [](Vec2 a, Vec2 b) { return a.y < b.y; });
  return {max_x->x - min_x->x, max_y->y - min_y->y};
}

/// Turning angle in degrees at every vertex of a counter-clockwise contour (left > 0).
std::vector<double> TurningDeg(const std::vector<Vec2>& p) {
  const int n = static_cast<int>(p.size());
  std::vector<double> turning;
  for (int i = 0; i < n; ++i) {
    const Vec2 a = p[i] - p[(i + n - 1) % n], b = p[(i + 1) % n] - p[i];
    turning.push_back(std::atan2(Cross(a, b), Dot(a, b)) * 180 / std::numbers::pi);
  }
  return turning;
}

TEST(BuiltinObjectsTest, NamesAreTheFiveBuiltins) {
  EXPECT_THAT(BuiltinObjectNames(),
              ElementsAre("arbitrary", "polygon", "square200", "disk", "ellipse"));
}

TEST(BuiltinObjectsTest, EveryBuiltinLoadsAsAValidContourNamedAfterItself) {
  for (const std::string& name : BuiltinObjectNames()) {
    const ObjectShape shape = BuiltinObject(name);
    EXPECT_EQ(shape.name, name);
    EXPECT_NO_THROW(Contour::Make(shape)) << name;
  }
}

TEST(BuiltinObjectsTest, CoordinatesHaveAtMostThreeDecimals) {
  for (const std::string& name : BuiltinObjectNames()) {
    for (const Vec2& p : BuiltinObject(name).points_um) {
      EXPECT_NEAR(p.x * 1000, std::round(p.x * 1000), 1e-6) << name;
      EXPECT_NEAR(p.y * 1000, std::round(p.y * 1000), 1e-6) << name;
    }
  }
}

// Verifies that the compiled-in text is the committed planner/data file.
TEST(BuiltinObjectsTest, EmbeddedObjectsMatchTheDataFiles) {
  for (const std::string& name : BuiltinObjectNames()) {
    const ObjectShape file = ReadObjectFile(std::string(MICRODEX_SOURCE_DIR) +
                                            "/planner/data/" + name + ".json");
    EXPECT_EQ(file.points_um, BuiltinObject(name).points_um) << name;
  }
}

TEST(BuiltinObjectsTest, RejectsUnknownNamesListingTheKnownOnes) {
  const auto expected =
      StrEq("unknown built-in object \"cube\" (known: arbitrary polygon square200 disk ellipse)");
  EXPECT_THAT([] { BuiltinObject("cube"); }, ThrowsMessage<std::invalid_argument>(expected));
  EXPECT_THAT([] { BuiltinScenarioParams("cube"); },
              ThrowsMessage<std::invalid_argument>(expected));
  EXPECT_THAT([] { BuiltinDefaultRotationDeg("cube"); },
              ThrowsMessage<std::invalid_argument>(expected));
}

TEST(BuiltinObjectsTest, Square200IsA200UmSquare) {
  const Contour c = Contour::Make(BuiltinObject("square200"));
  EXPECT_EQ(c.kind(), ContourKind::kPolygon);
  EXPECT_EQ(c.points().size(), 4u);
  EXPECT_NEAR(c.perimeter_um(), 800, 1e-9);
  EXPECT_NEAR(c.area_um2(), 40000, 1e-6);
}

TEST(BuiltinObjectsTest, DiskIs720PointsOnARadius50Circle) {
  const ObjectShape disk = BuiltinObject("disk");
  EXPECT_EQ(disk.kind, ContourKind::kCurve);
  ASSERT_EQ(disk.points_um.size(), 720u);
  for (const Vec2& p : disk.points_um) EXPECT_NEAR(Norm(p), 50, 1e-3);
  // The inscribed 720-gon: area n r^2 sin(2 pi / n) / 2.
  EXPECT_NEAR(Contour::Make(disk).area_um2(), 360 * 2500 * std::sin(2 * std::numbers::pi / 720),
              0.1);
}

TEST(BuiltinObjectsTest, EllipseIs720PointsWithSemiAxes60And35) {
  const ObjectShape ellipse = BuiltinObject("ellipse");
  EXPECT_EQ(ellipse.kind, ContourKind::kCurve);
  ASSERT_EQ(ellipse.points_um.size(), 720u);
  for (const Vec2& p : ellipse.points_um) {
    EXPECT_NEAR(std::hypot(p.x / 60, p.y / 35), 1, 1e-4);
  }
  const Box box = BoundingBox(ellipse.points_um);
  EXPECT_NEAR(box.width_um, 120, 1e-9);
  EXPECT_NEAR(box.height_um, 70, 1e-9);
}

TEST(BuiltinObjectsTest, PolygonIsAConvexPolygonOfAbout80By90Um) {
  const Contour c = Contour::Make(BuiltinObject("polygon"));
  EXPECT_EQ(c.kind(), ContourKind::kPolygon);
  EXPECT_GE(c.points().size(), 5u);
  EXPECT_LE(c.points().size(), 7u);
  const Box box = BoundingBox(c.points());
  EXPECT_NEAR(box.width_um, 80, 5);
  EXPECT_NEAR(box.height_um, 90, 5);
  for (double turn : TurningDeg(c.points())) EXPECT_GT(turn, 0);
}

TEST(BuiltinObjectsTest, ArbitraryIsANonConvexCurveOfAbout150By100Um) {
  const Contour c = Contour::Make(BuiltinObject("arbitrary"));
  EXPECT_EQ(c.kind(), ContourKind::kCurve);
  const Box box = BoundingBox(c.points());
  EXPECT_NEAR(box.width_um, 150, 1);
  EXPECT_NEAR(box.height_um, 100, 1);
  const std::vector<double> turning = TurningDeg(c.points());
  EXPECT_LT(*std::min_element(turning.begin(), turning.end()), -20);  // a concave corner
}

// Verifies that the 20 degree corner rule is unambiguous on `arbitrary`: every point turns
// by less than 2 degrees or is one of its six real corners (bottom-left, four notch corners,
// shoulder-to-side join).
TEST(BuiltinObjectsTest, ArbitraryHasSixRealCorners) {
  const Contour c = Contour::Make(BuiltinObject("arbitrary"));
  int corners = 0;
  for (double turn : TurningDeg(c.points())) {
    EXPECT_TRUE(std::abs(turn) < 2 || std::abs(turn) > 25) << turn;
    if (std::abs(turn) > 25) ++corners;
  }
  EXPECT_EQ(corners, 6);
  EXPECT_EQ(c.CornerIndices(20).size(), 6u);
}

// Verifies that the curved parts of `arbitrary` have points at most 1 um apart: the only
// longer edges are its six straight parts (bottom edge, top edge either side of the notch,
// the notch's three sides), all axis-aligned.
TEST(BuiltinObjectsTest, ArbitraryHasFineCurvedParts) {
  const Contour c = Contour::Make(BuiltinObject("arbitrary"));
  const std::vector<Vec2>& p = c.points();
  int long_edges = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2 edge = p[(i + 1) % p.size()] - p[i];
    if (Norm(edge) <= 1) continue;
    ++long_edges;
    EXPECT_TRUE(std::abs(edge.x) < 1e-9 || std::abs(edge.y) < 1e-9) << i;
  }
  EXPECT_EQ(long_edges, 6);
}

// Fingers of radius 5 um touch most of `arbitrary` at the scenario step of 1 um.
TEST(BuiltinObjectsTest, MostOfArbitraryIsAdmissibleForTheScenarioFingers) {
  const SampledContour sampled(Contour::Make(BuiltinObject("arbitrary")),
                               BuiltinScenarioParams("arbitrary"));
  const auto admissible = std::count_if(sampled.samples().begin(), sampled.samples().end(),
                                        [](const Sample& s) { return s.admissible; });
  EXPECT_GT(static_cast<double>(admissible) / sampled.size(), 0.9);
}

// MODEL.md section 9.
TEST(BuiltinObjectsTest, ScenarioParamsFollowModelMdSection9) {
  const ModelParams arbitrary = BuiltinScenarioParams("arbitrary");
  const ModelParams polygon = BuiltinScenarioParams("polygon");
  for (const ModelParams& p : {arbitrary, polygon}) {
    EXPECT_EQ(p.fingers, 3);
    EXPECT_EQ(p.radius_um, 5.0);
    EXPECT_EQ(p.step_um, 1.0);
    EXPECT_EQ(p.cost_add_um, 150.0);
    EXPECT_EQ(p.cost_readd_um, 8.0);
    EXPECT_EQ(p.cost_remove_um, 10.0);
    EXPECT_EQ(p.w_ext, Vec3{});
    EXPECT_EQ(p.w_sub, Vec3{});
    EXPECT_NO_THROW(ValidateParams(p));
  }
  EXPECT_EQ(arbitrary.mu, 0.3);
  EXPECT_EQ(arbitrary.pull_off_uN, 0.6);
  EXPECT_EQ(arbitrary.hand.preset, "rectangular");
  EXPECT_EQ(polygon.mu, 0.26);
  EXPECT_EQ(polygon.pull_off_uN, 1.5);
  EXPECT_EQ(polygon.hand.preset, "triangular");
}

TEST(BuiltinObjectsTest, OtherBuiltinsTakeTheStructDefaults) {
  for (const char* name : {"square200", "disk", "ellipse"}) {
    EXPECT_EQ(ParamsToJson(BuiltinScenarioParams(name)), ParamsToJson(ModelParams{})) << name;
  }
}

TEST(BuiltinObjectsTest, DefaultRotationsAreTheScenarioRotations) {
  EXPECT_EQ(BuiltinDefaultRotationDeg("arbitrary"), 132.0);
  EXPECT_EQ(BuiltinDefaultRotationDeg("polygon"), 206.0);
  for (const char* name : {"square200", "disk", "ellipse"}) {
    EXPECT_EQ(BuiltinDefaultRotationDeg(name), 90.0) << name;
  }
}

}  // namespace
}  // namespace microdex
