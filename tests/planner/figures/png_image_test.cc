#include "planner/figures/png_image.h"

#include <cstdint>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace microdex {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kInk{0, 0, 0};

std::uint32_t BigEndian32(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (int i = 0; i < 4; ++i) value = (value << 8) | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

// The bounding box of the non-white pixels: {x0, y0, x1, y1}, half-open.
std::array<int, 4> InkBox(const RgbImage& image) {
  std::array<int, 4> box = {image.width(), image.height(), 0, 0};
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (image.At(x, y) == kWhite) continue;
      box = {std::min(box[0], x), std::min(box[1], y), std::max(box[2], x + 1), std::max(box[3], y + 1)};
    }
  }
  return box;
}

TEST(RgbImageTest, RejectsSidesOutOfRange) {
  EXPECT_THAT([] { RgbImage(0, 5); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("image width must be in [1, 16384] pixels, got 0")));
  EXPECT_THAT([] { RgbImage(5, 20000); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("image height must be in [1, 16384] pixels, got 20000")));
}

TEST(RgbImageTest, FillRectCoversPixelsWhoseCentresAreInside) {
  RgbImage image(4, 4);
  image.FillRect(0.5, 0.5, 2.5, 1.5, kInk);  // centres x + 0.5 in [0.5, 2.5): x = 0, 1
  EXPECT_EQ(InkBox(image), (std::array<int, 4>{0, 0, 2, 1}));
}

TEST(RgbImageTest, DrawingClipsAtTheBorders) {
  RgbImage image(3, 3);
  image.FillRect(-10, -10, 10, 10, kInk);
  image.FillCircle(100, 100, 5, kWhite);
  image.Set(-1, 7, kWhite);
  EXPECT_EQ(InkBox(image), (std::array<int, 4>{0, 0, 3, 3}));
}

TEST(RgbImageTest, FillPolygonUsesTheEvenOddRule) {
  // A 6 x 6 square with a 2 x 2 square hole (the hole traced as a second loop).
  RgbImage image(8, 8);
  const Vec2 ring[] = {{1, 1}, {7, 1}, {7, 7}, {1, 7}, {1, 1}, {3, 3}, {3, 5}, {5, 5}, {5, 3}, {3, 3}};
  image.FillPolygon(ring, kInk);
  EXPECT_EQ(image.At(1, 1), kInk);
  EXPECT_EQ(image.At(6, 6), kInk);
  EXPECT_EQ(image.At(3, 3), kWhite);
  EXPECT_EQ(image.At(4, 4), kWhite);
  EXPECT_EQ(image.At(0, 0), kWhite);
}

TEST(TextWidthPxTest, CountsAdvanceWithoutTheLastGap) {
  EXPECT_EQ(TextWidthPx("", 2), 0);
  EXPECT_EQ(TextWidthPx("H", 1), kGlyphWidthPx);
  EXPECT_EQ(TextWidthPx("ab", 2), 2 * (kGlyphAdvancePx + kGlyphWidthPx));
}

TEST(RgbImageTest, TextFillsItsBox) {
  // 'H' touches all four corners of its 5 x 7 cell.
  RgbImage image(40, 40);
  image.DrawText(3, 4, "H", 2, false, kInk);
  EXPECT_EQ(InkBox(image), (std::array<int, 4>{3, 4, 3 + 10, 4 + 14}));
}

TEST(RgbImageTest, VerticalTextIsTurnedCounterClockwise) {
  // 'L' is a full left column and a full bottom row. Turned a quarter turn
  // counter-clockwise, the left column becomes the bottom row and the bottom row the
  // right column, in a 7 wide x 5 high box.
  RgbImage image(20, 20);
  image.DrawText(2, 3, "L", 1, true, kInk);
  EXPECT_EQ(InkBox(image), (std::array<int, 4>{2, 3, 9, 8}));
  for (int x = 2; x < 9; ++x) EXPECT_EQ(image.At(x, 7), kInk) << x;
  for (int y = 3; y < 8; ++y) EXPECT_EQ(image.At(8, y), kInk) << y;
  EXPECT_EQ(image.At(2, 3), kWhite);
}

TEST(RgbImageTest, VerticalTextReadsBottomToTop) {
  // The first character is at the bottom: "H." ends in a dot at the top.
  RgbImage first(20, 20), second(20, 20);
  first.DrawText(0, 0, "H.", 1, true, kInk);
  second.DrawText(0, 0, ".H", 1, true, kInk);
  // The bottom 5 rows hold the first character: all of 'H' spans 7 columns.
  int first_bottom = 0, second_bottom = 0;
  for (int x = 0; x < 7; ++x) {
    first_bottom += first.At(x, 10) == kInk;
    second_bottom += second.At(x, 10) == kInk;
  }
  EXPECT_EQ(first_bottom, 7);  // H's left column
  EXPECT_LT(second_bottom, 7);
}

TEST(EncodePngTest, WritesAnRgbPngOfTheImageSize) {
  const std::string png = EncodePng(RgbImage(7, 3, {10, 20, 30}));
  ASSERT_GE(png.size(), 33u);
  EXPECT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(BigEndian32(png, 16), 7u);
  EXPECT_EQ(BigEndian32(png, 20), 3u);
  EXPECT_EQ(png[24], 8);  // bit depth
  EXPECT_EQ(png[25], 2);  // colour type: RGB
  EXPECT_EQ(png.substr(png.size() - 8, 4), "IEND");
}

TEST(WritePngTest, NamesAPathThatCannotBeWritten) {
  EXPECT_THAT([] { WritePng(RgbImage(1, 1), "/nonexistent-dir/x.png"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("cannot write '/nonexistent-dir/x.png': No such file or directory")));
}

}  // namespace
}  // namespace microdex
