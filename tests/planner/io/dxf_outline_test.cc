// The DXF reader against outlines computed independently: the analytic area and
// perimeter of a stadium (a rectangle with half discs at its ends) written as a
// polyline with bulges, as POLYLINE/VERTEX, and as a chain of LINE and ARC entities.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/geometry/contour.h"
#include "planner/io/drawing_outline.h"

namespace microdex::internal {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;

/// A DXF text of group code, value pairs.
std::string Dxf(const std::vector<std::string>& pairs) {
  std::string text;
  for (const std::string& line : pairs) text += line + "\r\n";
  return text;
}

/// A file with a header that sets $INSUNITS to `units` and an ENTITIES section.
std::string DxfFile(const std::string& units, const std::vector<std::string>& entities) {
  std::vector<std::string> pairs = {"0", "SECTION", "2", "HEADER", "9", "$INSUNITS", "70", units,
                                    "0", "ENDSEC",  "0", "SECTION", "2", "ENTITIES"};
  pairs.insert(pairs.end(), entities.begin(), entities.end());
  for (const char* s : {"0", "ENDSEC", "0", "EOF"}) pairs.push_back(s);
  return Dxf(pairs);
}

DrawingOutline Read(const std::string& dxf, const std::string& layer = "") {
  return ReadDxfOutline(dxf, {}, layer);
}

std::string ReadError(const std::string& dxf, const std::string& layer = "") {
  try {
    Read(dxf, layer);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

/// Checks `outline` against the stadium of a 60 x 40 um rectangle with half discs of
/// radius 20 um on its short sides.
void ExpectStadium(const DrawingOutline& outline) {
  EXPECT_TRUE(outline.curved);
  const Contour contour = Contour::Make({"part", ContourKind::kCurve, outline.points_um});
  const double area = 60 * 40 + kPi * 20 * 20, perimeter = 2 * 60 + 2 * kPi * 20;
  EXPECT_LE(contour.area_um2(), area + 1e-6);
  EXPECT_GE(contour.area_um2(), area - perimeter * kDefaultChordalToleranceUm);
  EXPECT_NEAR(contour.perimeter_um(), perimeter, 1e-3 * perimeter);
}

// Verifies bulges (1: a half turn counter-clockwise) and $INSUNITS 4 (millimetres).
TEST(DxfOutlineTest, LwpolylineWithBulgesInMillimetres) {
  ExpectStadium(Read(DxfFile("4", {"0", "LWPOLYLINE", "8", "CUT", "90", "4", "70", "1",
                                   "10", "0", "20", "0", "10", "0.06", "20", "0", "42", "1",
                                   "10", "0.06", "20", "0.04", "10", "0", "20", "0.04", "42", "1"})));
}

TEST(DxfOutlineTest, PolylineWithVertexBulges) {
  ExpectStadium(Read(DxfFile("13", {"0", "POLYLINE", "66", "1", "70", "1",
                                    "0", "VERTEX", "10", "0", "20", "0",
                                    "0", "VERTEX", "10", "60", "20", "0", "42", "1",
                                    "0", "VERTEX", "10", "60", "20", "40",
                                    "0", "VERTEX", "10", "0", "20", "40", "42", "1",
                                    "0", "SEQEND"})));
}

// Verifies the chain: entities out of order, a line drawn backwards, ends that meet
// within a rounding error, in inches (1 in = 25400 um, so the drawing is tiny).
TEST(DxfOutlineTest, ChainsLinesAndArcsEndToEnd) {
  const double in = 25400;
  const auto n = [&](double um) {
    char text[40];
    std::snprintf(text, sizeof(text), "%.17g", um / in);
    return std::string(text);
  };
  ExpectStadium(Read(DxfFile(
      "1", {"0", "ARC", "10", n(60), "20", n(20), "40", n(20), "50", "-90", "51", "90",
            "0", "LINE", "10", n(0), "20", n(0), "11", n(60), "21", n(0),
            "0", "ARC", "10", n(0), "20", n(20), "40", n(20), "50", "90", "51", "270",
            "0", "LINE", "10", n(0), "20", n(40), "11", n(60), "21", n(40)})));
}

TEST(DxfOutlineTest, CircleAndEllipseGiveTheirAreas) {
  const auto area_of = [](const std::vector<std::string>& entity) {
    return Contour::Make({"part", ContourKind::kCurve, Read(DxfFile("0", entity)).points_um})
        .area_um2();
  };
  EXPECT_NEAR(area_of({"0", "CIRCLE", "10", "5", "20", "5", "40", "30"}), kPi * 900, 0.01 * 190);
  EXPECT_NEAR(area_of({"0", "ELLIPSE", "10", "0", "20", "0", "11", "0", "21", "30", "40", "0.5"}),
              kPi * 30 * 15, 0.01 * 150);
}

// Verifies the object coordinate system of a mirrored arc (extrusion 0 0 -1): x is
// negated, so the arc from 0 to 90 degrees about (10, 0) runs through (-10 - r, 0).
TEST(DxfOutlineTest, MirroredExtrusionNegatesX) {
  const DrawingOutline outline = Read(DxfFile(
      "0", {"0", "ARC", "10", "10", "20", "0", "40", "5", "50", "0", "51", "180", "230", "-1",
            "0", "LINE", "10", "-15", "20", "0", "11", "-5", "21", "0"}));
  EXPECT_NEAR(outline.points_um.front().x, -15, 1e-9);
  double top = 0;
  for (const Vec2& p : outline.points_um) top = std::max(top, p.y);
  EXPECT_NEAR(top, 5, kDefaultChordalToleranceUm);
}

TEST(DxfOutlineTest, BlocksAreNotDrawn) {
  const std::string dxf = Dxf({"0", "SECTION", "2", "BLOCKS", "0", "CIRCLE", "40", "100", "0",
                               "ENDSEC", "0", "SECTION", "2", "ENTITIES", "0", "CIRCLE", "40",
                               "2", "0", "ENDSEC", "0", "EOF"});
  const Contour contour = Contour::Make({"part", ContourKind::kCurve, Read(dxf).points_um});
  EXPECT_NEAR(contour.area_um2(), kPi * 4, 0.1);
}

TEST(DxfOutlineTest, SeveralLoopsNeedALayer) {
  const std::string dxf = DxfFile("0", {"0", "CIRCLE", "8", "A", "40", "2", "0", "CIRCLE", "8",
                                        "B", "10", "50", "40", "3"});
  EXPECT_THAT(ReadError(dxf), HasSubstr("dxf has 2 closed outlines, an object is one: CIRCLE on "
                                        "line 16 (layer A) (4 x 4 um); CIRCLE on line 22 (layer "
                                        "B) (5.99 x 5.995 um). Pick one by layer: FILE.dxf#LAYER."));
  EXPECT_NEAR(Contour::Make({"p", ContourKind::kCurve, Read(dxf, "B").points_um}).area_um2(),
              kPi * 9, kDefaultChordalToleranceUm * 2 * kPi * 3);
  EXPECT_THAT(ReadError(dxf, "C"), HasSubstr("dxf has no entity on layer \"C\""));
}

TEST(DxfOutlineTest, AGapNamesTheOpenChain) {
  EXPECT_THAT(ReadError(DxfFile("0", {"0", "LINE", "10", "0", "20", "0", "11", "10", "21", "0",
                                      "0", "LINE", "10", "10", "20", "0", "11", "10", "21", "10",
                                      "0", "LINE", "10", "10", "20", "10", "11", "0", "21", "0.5",
                                      "0", "SPLINE"})),
              HasSubstr("dxf has no closed outline that encloses an area; open: chain of 3 "
                        "entities from LINE on line 16 (layer 0) from (0, 0) to "
                        "(0, 0.5) um; ignored: 1 SPLINE"));
}

TEST(DxfOutlineTest, BadValuesAreNamed) {
  EXPECT_THAT(ReadError(DxfFile("99", {})), HasSubstr("dxf $INSUNITS 99 on line 8 is not a unit code"));
  EXPECT_THAT(ReadError(DxfFile("0", {"0", "CIRCLE", "40", "-1"})),
              HasSubstr("dxf CIRCLE on line 16 (layer 0) has radius (group 40) -1"));
  EXPECT_THAT(ReadError(DxfFile("0", {"0", "CIRCLE", "40", "1", "10", "1e999"})),
              HasSubstr("dxf group 10 value \"1e999\" on line 20 is not a finite number"));
  EXPECT_THAT(ReadError(DxfFile("0", {"0", "CIRCLE", "40", "1", "210", "1"})),
              HasSubstr("only drawings in the XY plane are supported"));
  EXPECT_THAT(ReadError(DxfFile("0", {"0", "POLYLINE", "70", "64"})),
              HasSubstr("is a polygon mesh or polyface mesh, not an outline"));
}

}  // namespace
}  // namespace microdex::internal
