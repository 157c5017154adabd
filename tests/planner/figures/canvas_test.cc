#include "planner/figures/canvas.h"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace microdex {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kRed{255, 0, 0};
constexpr Rgb kBlue{0, 0, 255};

TEST(CategoryGridTest, RejectsNegativeSides) {
  EXPECT_THAT([] { CategoryGrid(-1, 2); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("grid columns must be >= 0, got -1")));
  EXPECT_THAT([] { CategoryGrid(2, -3); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("grid rows must be >= 0, got -3")));
}

TEST(PngCanvasTest, GridRowsCountFromTheBottom) {
  // A 2 x 2 grid on 4 x 4 pixels: each cell is 2 x 2 pixels; cell (0, 0) is the
  // bottom-left quarter of the image.
  RgbImage image(4, 4);
  PngCanvas canvas(image);
  CategoryGrid grid(2, 2);
  grid.set(0, 0, 1);
  grid.set(1, 1, 2);
  const Rgb palette[] = {kRed, kBlue};
  canvas.Grid({0, 0}, {4, 4}, grid, palette);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      const Rgb expected = (x < 2 && y >= 2) ? kRed : (x >= 2 && y < 2) ? kBlue : kWhite;
      EXPECT_EQ(image.At(x, y), expected) << x << ", " << y;
    }
  }
}

TEST(PngCanvasTest, GridDrawnSmallKeepsTheLargestCode) {
  // Four cells on two pixels: pixel 0 holds cells 0 and 1, pixel 1 cells 2 and 3.
  RgbImage image(2, 1);
  PngCanvas canvas(image);
  CategoryGrid grid(4, 1);
  grid.set(1, 0, 1);
  grid.set(2, 0, 2);
  grid.set(3, 0, 1);
  const Rgb palette[] = {kRed, kBlue};
  canvas.Grid({0, 0}, {2, 1}, grid, palette);
  EXPECT_EQ(image.At(0, 0), kRed);
  EXPECT_EQ(image.At(1, 0), kBlue);
}

TEST(SvgCanvasTest, GridDrawsOneRectanglePerRunInARow) {
  SvgDocument document(30, 20);
  SvgCanvas canvas(document);
  CategoryGrid grid(3, 2);
  grid.set(0, 0, 1);
  grid.set(1, 0, 1);  // bottom row: one run of code 1, then an empty cell
  grid.set(0, 1, 2);
  grid.set(1, 1, 2);
  grid.set(2, 1, 2);  // top row: one run of code 2
  const Rgb palette[] = {kRed, kBlue};
  canvas.Grid({0, 0}, {30, 20}, grid, palette);
  const std::string svg = document.ToString();
  EXPECT_THAT(svg, HasSubstr(R"(<rect x="0" y="10" width="20" height="10" fill="#ff0000")"));
  EXPECT_THAT(svg, HasSubstr(R"(<rect x="0" y="0" width="30" height="10" fill="#0000ff")"));
  std::size_t rects = 0;
  for (std::size_t at = svg.find("<rect"); at != std::string::npos; at = svg.find("<rect", at + 1)) ++rects;
  EXPECT_EQ(rects, 2u);
}

TEST(SvgColourTest, WritesHexTriplets) { EXPECT_EQ(SvgColour({1, 171, 255}), "#01abff"); }

TEST(WriteFigureTest, RejectsUnknownExtension) {
  const Figure figure{10, 10, [](Canvas&) {}};
  EXPECT_THAT([&] { WriteFigure(figure, "figure.jpg"); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("figure file must end in .png or .svg, got 'figure.jpg'")));
}

TEST(WriteFigureTest, NamesAPathThatCannotBeWritten) {
  const Figure figure{10, 10, [](Canvas&) {}};
  EXPECT_THAT([&] { WriteFigure(figure, "/nonexistent-dir/figure.png"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("'/nonexistent-dir/figure.png'")));
}

}  // namespace
}  // namespace microdex
