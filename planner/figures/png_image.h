#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "planner/geometry/vec.h"

namespace microdex {

/// A colour with 8 bits per channel.
struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;

  friend bool operator==(Rgb, Rgb) = default;
};

/// Metrics of the built-in 5x7 bitmap font at scale 1, in pixels: each glyph is
/// kGlyphWidthPx x kGlyphHeightPx and advances kGlyphAdvancePx.
inline constexpr int kGlyphWidthPx = 5;
inline constexpr int kGlyphHeightPx = 7;
inline constexpr int kGlyphAdvancePx = 6;

/// The width in pixels of `text` drawn with the bitmap font at `scale`.
int TextWidthPx(std::string_view text, int scale);

/// An RGB raster image, row-major from the top-left pixel, with the drawing
/// operations the figures need. Coordinates are pixels (x right, y down); a pixel
/// is covered by a shape when its centre (x + 0.5, y + 0.5) is; drawing clips at the
/// borders.
class RgbImage {
 public:
  /// The largest width or height accepted.
  static constexpr int kMaxSidePx = 16384;

  /// A `width` x `height` image filled with `background`.
  /// @throws std::invalid_argument naming a side that is not in [1, kMaxSidePx].
  RgbImage(int width, int height, Rgb background = {255, 255, 255});

  int width() const { return width_; }
  int height() const { return height_; }
  /// The pixel at (x, y); both must be inside the image.
  Rgb At(int x, int y) const { return pixels_[static_cast<std::size_t>(y) * width_ + x]; }
  /// Sets pixel (x, y); ignored outside the image.
  void Set(int x, int y, Rgb colour);

  /// Fills the pixels whose centres lie in [x0, x1) x [y0, y1).
  void FillRect(double x0, double y0, double x1, double y1, Rgb colour);
  /// Fills the disc of `radius` around (cx, cy).
  void FillCircle(double cx, double cy, double radius, Rgb colour);
  /// Fills the polygon `points` (even-odd rule).
  void FillPolygon(std::span<const Vec2> points, Rgb colour);
  /// Draws the segment from `a` to `b` with a square pen `width` pixels wide.
  void DrawLine(Vec2 a, Vec2 b, double width, Rgb colour);
  /// Draws `text` with the bitmap font at integer `scale`, its box's top-left corner
  /// at (x, y). When `vertical`, the text is turned a quarter turn counter-clockwise
  /// (it reads bottom to top) and (x, y) is the top-left corner of the turned box.
  /// Characters outside printable ASCII are drawn as '?'.
  void DrawText(int x, int y, std::string_view text, int scale, bool vertical, Rgb colour);

  /// The pixels, row-major from the top-left.
  const std::vector<Rgb>& pixels() const { return pixels_; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<Rgb> pixels_;
};

/// The PNG encoding (8-bit RGB, no interlace) of `image`.
/// @throws std::runtime_error when libpng fails.
std::string EncodePng(const RgbImage& image);

/// Writes `image` as a PNG file at `path`.
/// @throws std::runtime_error naming `path` when it cannot be written.
void WritePng(const RgbImage& image, const std::string& path);

}  // namespace microdex
