// The SVG reader against outlines computed independently: analytic areas and
// perimeters of circles, arcs and Bezier curves, vertices of transformed polygons
// worked out by hand, and hostile documents whose hidden shapes must not be read.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "planner/geometry/contour.h"
#include "planner/io/drawing_outline.h"

namespace microdex::internal {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kPi = std::numbers::pi;

DrawingOutline Read(const std::string& svg, const std::string& selector = "",
                    ObjectReadOptions options = {}) {
  return ReadSvgOutline(svg, options, selector);
}

std::string ReadError(const std::string& svg, const std::string& selector = "") {
  try {
    Read(svg, selector);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

Contour AsContour(const DrawingOutline& outline) {
  return Contour::Make({"part", outline.curved ? ContourKind::kCurve : ContourKind::kPolygon,
                        outline.points_um});
}

/// Points as (x, y) pairs rounded to 1e-9, which gtest prints readably.
std::vector<std::pair<double, double>> Rounded(const std::vector<Vec2>& points) {
  std::vector<std::pair<double, double>> out;
  for (const Vec2& p : points) {
    out.emplace_back(std::round(p.x * 1e9) / 1e9 + 0.0, std::round(p.y * 1e9) / 1e9 + 0.0);
  }
  return out;
}

// Verifies the Inkscape case: a document in millimetres (viewBox in mm), a layer
// group with a translation, an inner group with a scale, and a path of lines and
// elliptical arcs (a stadium: a 80 x 80 um square with two half discs of radius 40 um)
// against its analytic area and perimeter.
TEST(SvgOutlineTest, ReadsAnInkscapeStyleStadiumInMillimetres) {
  const DrawingOutline outline = Read(R"svg(<?xml version="1.0" encoding="UTF-8"?>
<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape"
     xmlns:sodipodi="http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd"
     width="210mm" height="297mm" viewBox="0 0 210 297">
  <sodipodi:namedview id="base" inkscape:document-units="mm"/>
  <g inkscape:label="Layer 1" inkscape:groupmode="layer" id="layer1" transform="translate(12.5,-3)">
    <g transform="scale(2)">
      <path id="stadium" style="fill:none;stroke:#000000;stroke-width:0.0002"
            d="m 0,0 h 0.04 a 0.02,0.02 0 0 1 0,0.04 H 0 A 0.02 0.02 0 0 1 0,0 z"/>
    </g>
  </g>
</svg>)svg");
  EXPECT_TRUE(outline.curved);
  const Contour contour = AsContour(outline);
  const double area = 80 * 80 + kPi * 40 * 40, perimeter = 2 * 80 + 2 * kPi * 40;
  const double tolerance = kDefaultChordalToleranceUm;
  // Chords lie inside the arcs, at most `tolerance` from them.
  EXPECT_LE(contour.area_um2(), area);
  EXPECT_GE(contour.area_um2(), area - perimeter * tolerance);
  EXPECT_NEAR(contour.perimeter_um(), perimeter, 1e-3 * perimeter);
  // The layer's translation of 12.5 mm applies after the scale: x spans
  // 12500 - 40 to 12500 + 80 + 40 um.
  double low = INFINITY, high = -INFINITY;
  for (const Vec2& p : outline.points_um) {
    low = std::min(low, p.x);
    high = std::max(high, p.x);
  }
  EXPECT_NEAR(low, 12460, tolerance);
  EXPECT_NEAR(high, 12620, tolerance);
}

// Verifies cubic and quadratic Bezier curves, absolute and relative, with S and T
// reflecting the previous control point, against the analytic area of a parabolic
// segment: the region between a quadratic Bezier and its chord has 2/3 of the area of
// the control triangle.
TEST(SvgOutlineTest, BezierCurvesGiveTheAnalyticArea) {
  // A unit-square corner (0,0) (100,0) (0,100) closed by the quadratic from (100,0)
  // through control (100,100) to (0,100): 5000 + 2/3 * 5000.
  const double area = 5000 + 2.0 / 3 * 5000;
  const std::vector<std::string> paths = {
      "M0,0 L100,0 Q100,100 0,100 Z",
      // The same quadratic raised to a cubic: controls at 2/3 towards (100,100).
      "M0,0 L100,0 C100,66.66666666666667 66.66666666666667,100 0,100 Z",
      "m0 0 l100 0 q0 100 -100 100 z",
      // Two halves: Q to the curve's midpoint (75, 75) with control (100, 50), then T,
      // whose reflected control is (50, 100).
      "M0,0 L100,0 Q100,50 75,75 T0,100 Z",
      // Two cubic halves (de Casteljau at t = 1/2), the second with S: one path in
      // two literals.
      // NOLINTNEXTLINE(bugprone-suspicious-missing-comma)
      "M0,0 L100,0 C100,33.333333333333336 91.66666666666667,58.333333333333336 75,75 "
      "S33.333333333333336,100 0,100 Z"};
  for (const std::string& d : paths) {
    const Contour contour =
        AsContour(Read("<svg width=\"100\"><path d=\"" + d + "\"/></svg>"));
    EXPECT_NEAR(contour.area_um2(), area, 0.01 * 300) << d;
    EXPECT_LE(contour.area_um2(), area + 1e-6) << d;  // a convex curve's chords lie inside it
  }
}

// Verifies circle, ellipse and rounded rect elements against their analytic areas,
// under a document in micrometres.
TEST(SvgOutlineTest, CircleEllipseAndRoundedRectGiveTheirAreas) {
  const auto area_of = [](const std::string& shape) {
    return AsContour(Read("<svg width=\"100um\" height=\"100um\" viewBox=\"0 0 100 100\">" +
                          shape + "</svg>"))
        .area_um2();
  };
  const double slack = 0.01 * 2 * kPi * 30;  // tolerance x perimeter
  EXPECT_NEAR(area_of(R"svg(<circle cx="50" cy="40" r="30"/>)svg"), kPi * 30 * 30, slack);
  EXPECT_NEAR(area_of(R"svg(<ellipse cx="50" cy="40" rx="30" ry="12"/>)svg"), kPi * 30 * 12, slack);
  // Rounded corners of radii 10 x 5: the rectangle less four corner pieces of (4 - pi) r r / 4.
  EXPECT_NEAR(area_of(R"svg(<rect x="5" y="5" width="60" height="40" rx="10" ry="5"/>)svg"),
              60 * 40 - (4 - kPi) * 10 * 5, slack);
  // ry defaults to the given rx (30), then each is clamped to half the side (SVG 1.1
  // section 9.2): rx 10, ry 30.
  EXPECT_NEAR(area_of(R"svg(<rect width="20" height="60" rx="30"/>)svg"),
              20 * 60 - (4 - kPi) * 10 * 30, slack);
}

// Verifies arcs given with compact flags, a rotated ellipse axis and radii too small
// (scaled up to reach the end point: a half disc).
TEST(SvgOutlineTest, ReadsArcFlagsAndScalesUpSmallRadii) {
  const Contour half_disc = AsContour(Read(R"svg(<svg><path d="M0 0a1 1 0 0020 0z"/></svg>)svg"));
  EXPECT_NEAR(half_disc.area_um2(), kPi * 10 * 10 / 2, 0.01 * 40);
  const Contour rotated =
      AsContour(Read(R"svg(<svg><path d="M0,0 A20,10 90 1,1 0,0.001 Z"/></svg>)svg"));
  EXPECT_NEAR(rotated.area_um2(), kPi * 20 * 10, 0.02 * 100);
}

// Verifies a transformed L-shape against vertices worked out by hand: the polygon's
// scale(2,1), the group's translate(5,5) rotate(90) (which maps (x, y) to (-y, x)),
// 2 um per user unit from the document (2 mm over a viewBox of 1000), and y flipped:
// (x, y) -> (2 (5 - y), -2 (2 x + 5)).
TEST(SvgOutlineTest, AppliesNestedTransformsAndUnitsToAnLShape) {
  const DrawingOutline outline = Read(R"svg(<svg width="2mm" height="2mm" viewBox="0 0 1000 1000">
    <g transform="translate(5,5) rotate(90)">
      <polygon transform="scale(2,1)" points="0,0 20,0 20,10 10,10 10,30 0,30"/>
    </g></svg>)svg");
  EXPECT_FALSE(outline.curved);
  EXPECT_EQ(Rounded(outline.points_um),
            (std::vector<std::pair<double, double>>{
                {10, -10}, {10, -90}, {-10, -90}, {-10, -50}, {-50, -50}, {-50, -10}}));
}

TEST(SvgOutlineTest, AppliesMatrixSkewAndRotateAboutACentre) {
  // skewX(45): (x, y) -> (x + y, y); then matrix(1 0 0 1 3 4) translates by (3, 4).
  EXPECT_EQ(Rounded(Read(R"svg(<svg><polygon transform="matrix(1,0,0,1,3,4) skewX(45)"
                        points="0 0 10 0 10 10"/></svg>)svg").points_um),
            (std::vector<std::pair<double, double>>{{3, -4}, {13, -4}, {23, -14}}));
  // rotate(180 5 5) maps (x, y) to (10 - x, 10 - y); skewY(45): (x, y) -> (x, x + y).
  EXPECT_EQ(Rounded(Read(R"svg(<svg><polygon transform="rotate(180 5 5),skewY(45)"
                        points="0 0 2 0 0 2"/></svg>)svg").points_um),
            (std::vector<std::pair<double, double>>{{10, -10}, {8, -8}, {10, -8}}));
}

TEST(SvgOutlineTest, ConvertsDocumentUnits) {
  const auto width_of = [](const std::string& root_attributes, ObjectReadOptions options = {}) {
    const DrawingOutline outline =
        Read("<svg " + root_attributes + "><rect width=\"10\" height=\"5\"/></svg>", "", options);
    return outline.points_um[1].x - outline.points_um[0].x;
  };
  EXPECT_DOUBLE_EQ(width_of(""), 10);                   // a user unit stays 1 um
  EXPECT_DOUBLE_EQ(width_of("width=\"300\" viewBox=\"0 0 10 10\""), 10);  // no physical unit
  EXPECT_DOUBLE_EQ(width_of("width=\"1in\""), 10 * 25400.0 / 96);  // user units are px
  EXPECT_DOUBLE_EQ(width_of("width=\"20mm\" height=\"10mm\" viewBox=\"0 0 20 10\""), 10 * 1000.0);
  EXPECT_DOUBLE_EQ(width_of("width=\"72pt\" viewBox=\"0 0 1 1\""), 10 * 25400.0);
  EXPECT_DOUBLE_EQ(width_of("width=\"5cm\" viewBox=\"0 0 50 50\""), 10 * 1000.0);
  // meet: the smaller of the two scales.
  EXPECT_DOUBLE_EQ(width_of("width=\"100um\" height=\"50um\" viewBox=\"0 0 10 10\""), 50);
  ObjectReadOptions override;
  override.um_per_unit = 0.5;
  EXPECT_DOUBLE_EQ(width_of("width=\"20mm\" viewBox=\"0 0 20 10\"", override), 5);
  EXPECT_THAT(ReadError("<svg width=\"3em\"><rect width=\"1\" height=\"1\"/></svg>"),
              HasSubstr("svg <svg> width has unit \"em\", expected one of um mm cm q in pt pc px"));
}

// Verifies issue 12's finding: shapes in CDATA, comments, defs, clipPath, mask,
// symbol, marker, pattern, text, foreign namespaces, hidden by display or visibility
// (attribute or style, on the shape or an ancestor) are not the outline; the one
// visible shape is.
TEST(SvgOutlineTest, HiddenShapesAreNotTheOutline) {
  const DrawingOutline outline = Read(R"svg(<svg xmlns="http://www.w3.org/2000/svg" xmlns:x="urn:x">
    <![CDATA[<polygon points="0 0 500 0 0 500"/>]]>
    <!-- <polygon points="0 0 501 0 0 501"/> -->
    <defs><polygon id="d" points="0 0 502 0 0 502"/></defs>
    <clipPath id="c"><rect width="503" height="503"/></clipPath>
    <mask id="m"><circle r="504"/></mask>
    <symbol id="s"><polygon points="0 0 505 0 0 505"/></symbol>
    <marker id="k"><polygon points="0 0 506 0 0 506"/></marker>
    <pattern id="p"><polygon points="0 0 507 0 0 507"/></pattern>
    <text x="0" y="0">M 0 0 L 508 0 L 0 508<tspan><polygon points="0 0 508 0 0 508"/></tspan></text>
    <x:polygon points="0 0 509 0 0 509"/>
    <polygon display="none" points="0 0 510 0 0 510"/>
    <polygon style="fill:red; display : none" points="0 0 511 0 0 511"/>
    <g style="display:none"><polygon points="0 0 512 0 0 512"/></g>
    <polygon display=" None " points="0 0 517 0 0 517"/>
    <polygon style="DISPLAY:NONE !important" points="0 0 518 0 0 518"/>
    <polygon visibility="hidden" points="0 0 513 0 0 513"/>
    <g visibility="hidden"><polygon points="0 0 514 0 0 514"/>
      <polygon visibility="visible" points="0 0 7 0 0 7"/></g>
    <use href="#d"/>
    <line x1="0" y1="0" x2="515" y2="515"/>
    <path d="M 0 0 L 516 0"/>
  </svg>)svg");
  EXPECT_EQ(Rounded(outline.points_um),
            (std::vector<std::pair<double, double>>{{0, 0}, {7, 0}, {0, -7}}));
}

TEST(SvgOutlineTest, OnlyHiddenShapesGiveNoOutline) {
  EXPECT_EQ(ReadError(R"svg(<svg><defs><circle r="5"/></defs><circle r="5" display="none"/></svg>)svg"),
            "svg has no closed outline that encloses an area");
  EXPECT_THAT(ReadError(R"svg(<svg><style>.h { display: none }</style><circle r="5"/></svg>)svg"),
              HasSubstr("svg <style> on line 1 sets display or visibility"));
}

TEST(SvgOutlineTest, SeveralShapesNeedASelector) {
  const std::string svg = R"svg(<svg>
    <g id="parts"><rect id="small" width="10" height="10"/>
    <circle id="big" cx="50" cy="50" r="20"/></g></svg>)svg";
  EXPECT_THAT(ReadError(svg), HasSubstr("svg has 2 closed outlines, an object is one: <rect "
                                        "id=\"small\"> on line 2 (10 x 10 um); <circle id=\"big\"> "
                                        "on line 3 (40 x 40 um). Keep one, hide the others"));
  EXPECT_TRUE(Read(svg, "big").curved);
  EXPECT_FALSE(Read(svg, "small").curved);
  EXPECT_THAT(ReadError(svg, "parts"), HasSubstr("svg element #parts has 2 closed outlines"));
  EXPECT_THAT(ReadError(svg, "nothing"), HasSubstr("svg has no drawn element with id \"nothing\""));
}

TEST(SvgOutlineTest, BadValuesAreNamed) {
  EXPECT_THAT(ReadError(R"svg(<svg><path d="M 0 0 L 1e999 0 L 1 1"/></svg>)svg"),
              HasSubstr("<path> on line 1: svg path has a number that is not finite or out of "
                        "range: \"1e999 0 L 1 1\""));
  EXPECT_THAT(ReadError(R"svg(<svg><path d="M 0 0 L nan 0 L 1 1"/></svg>)svg"),
              HasSubstr("svg path command 'L' needs a number at offset 7, got \" nan 0 L 1 1\""));
  EXPECT_THAT(ReadError(R"svg(<svg><circle r="-2"/></svg>)svg"),
              HasSubstr("svg <circle> r must not be negative, got -2"));
  EXPECT_THAT(ReadError(R"svg(<svg><g transform="rotate(1,2)"><circle r="2"/></g></svg>)svg"),
              HasSubstr("<g> on line 1: svg transform rotate takes 1 or 3 numbers, got 2"));
  EXPECT_THAT(ReadError(R"svg(<svg><g transform="spin(3)"><circle r="2"/></g></svg>)svg"),
              HasSubstr("svg transform function \"spin\" is not one of matrix"));
  EXPECT_THAT(ReadError(R"svg(<svg><path d="L 0 0 1 1 0 1"/></svg>)svg"),
              HasSubstr("svg path must start with M or m, got 'L'"));
  EXPECT_THAT(ReadError("<svg><polygon points='0 0 1 0'"), HasSubstr("svg is not well-formed XML"));
  EXPECT_THAT(ReadError("<html/>"), HasSubstr("svg root element must be <svg>, got <html>"));
}

// Verifies that deep nesting neither overflows the stack (parser and walk are
// iterative) nor loses the transform of any level.
TEST(SvgOutlineTest, DeepNestingIsReadWithoutRecursion) {
  constexpr int kDepth = 200000;
  std::string svg = "<svg>";
  for (int i = 0; i < kDepth; ++i) svg += "<g transform='translate(1)'>";
  svg += "<polygon points='0 0 2 0 0 2'/>";
  for (int i = 0; i < kDepth; ++i) svg += "</g>";
  svg += "</svg>";
  EXPECT_EQ(Read(svg).points_um.front().x, kDepth);
}

}  // namespace
}  // namespace microdex::internal
