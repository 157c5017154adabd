#include "planner/io/svg_document.h"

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

TEST(SvgDocumentTest, NamesAPathThatCannotBeWritten) {
  EXPECT_THAT([] { SvgDocument(1, 1).WriteFile("/nonexistent-dir/x.svg"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("cannot write '/nonexistent-dir/x.svg': No such file or directory")));
}

}  // namespace
}  // namespace microdex
