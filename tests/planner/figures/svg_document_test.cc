#include "planner/figures/svg_document.h"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace microdex {
namespace {

using ::testing::EndsWith;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using ::testing::ThrowsMessage;

TEST(XmlEscapeTest, EscapesTheFiveSpecialCharacters) {
  EXPECT_EQ(XmlEscape(R"(a<b & "c" > 'd')"), "a&lt;b &amp; &quot;c&quot; &gt; &apos;d&apos;");
}

TEST(SvgDocumentTest, RejectsNonPositiveSides) {
  EXPECT_THAT([] { SvgDocument(0, 5); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("SVG width must be positive, got 0")));
  EXPECT_THAT([] { SvgDocument(5, -2); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("SVG height must be positive, got -2")));
}

TEST(SvgDocumentTest, WritesAViewBoxOfItsSize) {
  const std::string svg = SvgDocument(120, 80.5).ToString();
  EXPECT_THAT(svg, StartsWith("<?xml"));
  EXPECT_THAT(svg, HasSubstr(R"(width="120" height="80.5" viewBox="0 0 120 80.5")"));
  EXPECT_THAT(svg, EndsWith("</svg>\n"));
}

TEST(SvgDocumentTest, WritesShapesWithTheirStyle) {
  SvgDocument document(10, 10);
  SvgStyle style;
  style.fill = "#ff0000";
  style.stroke = "black";
  style.stroke_width = 2;
  document.Circle({1.23456, 2}, 3, style);
  document.Line({0, 0}, {1, 1}, SvgStyle{});
  const Vec2 points[] = {{0, 0}, {1, 0}, {0, 1}};
  document.Polygon(points, style);
  document.Polyline(points, SvgStyle{});
  document.Rect({1, 2}, {4, 6}, style);
  const std::string svg = document.ToString();
  EXPECT_THAT(svg, HasSubstr(R"(<circle cx="1.235" cy="2" r="3" fill="#ff0000" stroke="black" stroke-width="2"/>)"));
  EXPECT_THAT(svg, HasSubstr(R"(<line x1="0" y1="0" x2="1" y2="1" fill="none" stroke="none"/>)"));
  EXPECT_THAT(svg, HasSubstr(R"(<polygon points="0,0 1,0 0,1" fill="#ff0000")"));
  EXPECT_THAT(svg, HasSubstr(R"(<polyline points="0,0 1,0 0,1")"));
  EXPECT_THAT(svg, HasSubstr(R"(<rect x="1" y="2" width="3" height="4")"));
}

TEST(SvgDocumentTest, EscapesText) {
  SvgDocument document(10, 10);
  document.Text({5, 5}, "M_2 <a & b>", 12, SvgTextAnchor::kMiddle, false, "#000000");
  EXPECT_THAT(document.ToString(), HasSubstr(">M_2 &lt;a &amp; b&gt;</text>"));
  EXPECT_THAT(document.ToString(), HasSubstr(R"(text-anchor="middle")"));
}

TEST(SvgDocumentTest, VerticalTextTurnsAboutItsAnchor) {
  SvgDocument document(10, 10);
  document.Text({3, 4}, "y", 12, SvgTextAnchor::kStart, true, "#000000");
  EXPECT_THAT(document.ToString(), HasSubstr(R"x(transform="rotate(-90 3 4)")x"));
}

TEST(SvgDocumentTest, ClosesGroupsLeftOpen) {
  SvgDocument document(10, 10);
  document.BeginGroup("outer");
  document.BeginGroup();
  document.EndGroup();
  EXPECT_THAT(document.ToString(), HasSubstr("<g id=\"outer\">\n<g>\n</g>\n</g>\n</svg>\n"));
}

TEST(SvgDocumentTest, EndGroupWithoutGroupIsALogicError) {
  SvgDocument document(10, 10);
  EXPECT_THROW(document.EndGroup(), std::logic_error);
}

// The expected texts are written out by hand from the SVG attribute syntax.
TEST(SvgDocumentTest, WritesTagsBeforeTheGeometry) {
  SvgDocument document(10, 10);
  document.Circle({1, 2}, 3, {}, {.id = "finger-0", .data = {{"colour", "#1f77b4"}}});
  document.Rect({0, 0}, {1, 1}, {}, {.class_name = "region"});
  document.Text({0, 0}, "x", 12, SvgTextAnchor::kMiddle, false, "#000000",
                {.id = "a\"b", .class_name = "c<d"});
  const std::string svg = document.ToString();
  EXPECT_THAT(svg, HasSubstr(R"(<circle id="finger-0" data-colour="#1f77b4" cx="1" cy="2" r="3")"));
  EXPECT_THAT(svg, HasSubstr(R"(<rect class="region" x="0" y="0" width="1" height="1")"));
  EXPECT_THAT(svg, HasSubstr(R"(<text id="a&quot;b" class="c&lt;d" x="0" y="0")"));
}

TEST(SvgDocumentTest, WritesStrokeOpacityAndNonScalingStrokes) {
  SvgDocument document(10, 10);
  document.Polyline({}, {.stroke = "red", .stroke_opacity = 0.35, .non_scaling_stroke = true});
  EXPECT_THAT(document.ToString(),
              HasSubstr(R"(<polyline points="" fill="none" stroke="red" stroke-width="1" )"
                        R"(stroke-opacity="0.35" vector-effect="non-scaling-stroke"/>)"));
}

TEST(SvgDocumentTest, MappedGroupWritesItsMatrix) {
  SvgDocument document(10, 10);
  document.BeginMappedGroup({2.5, -2.5}, {5, 7.25});
  document.EndGroup();
  EXPECT_THAT(document.ToString(), HasSubstr("<g transform=\"matrix(2.5 0 0 -2.5 5 7.25)\">\n</g>\n"));
}

TEST(SvgDocumentTest, ElementStringIsTheTaggedSvgElementAlone) {
  SvgDocument document(20, 10);
  document.BeginGroup();
  const std::string svg = document.ElementString({.id = "stage", .data = {{"scale", "1.5"}}});
  EXPECT_EQ(svg,
            "<svg id=\"stage\" data-scale=\"1.5\" xmlns=\"http://www.w3.org/2000/svg\" "
            "width=\"20\" height=\"10\" viewBox=\"0 0 20 10\">\n<g>\n</g>\n</svg>\n");
}

TEST(SvgNumberTest, RoundsToAThousandthInShortestForm) {
  EXPECT_EQ(SvgNumber(1.23456), "1.235");
  EXPECT_EQ(SvgNumber(640), "640");
  EXPECT_EQ(SvgNumber(-0.0001), "0");
  EXPECT_EQ(SvgNumber(-12.5), "-12.5");
}

TEST(SvgDocumentTest, NamesAPathThatCannotBeWritten) {
  EXPECT_THAT([] { SvgDocument(1, 1).WriteFile("/nonexistent-dir/x.svg"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("cannot write '/nonexistent-dir/x.svg': No such file or directory")));
}

}  // namespace
}  // namespace microdex
