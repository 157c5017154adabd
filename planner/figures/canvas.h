#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "planner/geometry/vec.h"
#include "planner/figures/png_image.h"
#include "planner/figures/svg_document.h"

namespace microdex {

/// A grid of small category codes over a rectangle (0 = empty, not drawn): cell
/// (i, j) is column i from the left and row j from the bottom.
struct CategoryGrid {
  /// A `columns` x `rows` grid of zeros.
  /// @throws std::invalid_argument naming a side that is negative.
  CategoryGrid(int columns, int rows);

  std::uint8_t at(int i, int j) const { return cells[static_cast<std::size_t>(j) * columns + i]; }
  void set(int i, int j, std::uint8_t code) {
    cells[static_cast<std::size_t>(j) * columns + i] = code;
  }
  /// How many cells hold `code`.
  std::uint64_t Count(std::uint8_t code) const;

  int columns = 0;
  int rows = 0;
  std::vector<std::uint8_t> cells;  ///< row-major from the bottom row
};

/// Where a text's anchor is along the text.
enum class TextAlign { kLeft, kCenter, kRight };

/// How text is drawn: `scale` times the 5x7 bitmap font's size (the SVG backend uses
/// a monospace font of the same advance), aligned along the text by `align` and
/// centred across it; `vertical` text is turned a quarter turn counter-clockwise.
struct TextStyle {
  int scale = 2;
  TextAlign align = TextAlign::kLeft;
  bool vertical = false;
  Rgb colour{0, 0, 0};
};

/// The drawing surface that figures are written against, so that one layout gives
/// both the PNG and the SVG of a figure. Coordinates are canvas units (PNG pixels),
/// x right and y down.
class Canvas {
 public:
  virtual ~Canvas() = default;

  virtual void FillRect(Vec2 min, Vec2 max, Rgb colour) = 0;
  virtual void Line(Vec2 a, Vec2 b, double width, Rgb colour) = 0;
  /// A closed polygon, filled and/or stroked.
  virtual void Polygon(std::span<const Vec2> points, std::optional<Rgb> fill,
                       std::optional<Rgb> stroke, double stroke_width) = 0;
  virtual void FillCircle(Vec2 centre, double radius, Rgb colour) = 0;
  virtual void Text(Vec2 anchor, std::string_view text, const TextStyle& style) = 0;
  /// Paints `grid` over the rectangle [min, max], code c in `palette[c - 1]`. Where
  /// a pixel covers several cells, the largest code wins (so rare categories stay
  /// visible when a large grid is drawn small).
  virtual void Grid(Vec2 min, Vec2 max, const CategoryGrid& grid, std::span<const Rgb> palette) = 0;
};

/// Draws on an `RgbImage`.
class PngCanvas final : public Canvas {
 public:
  explicit PngCanvas(RgbImage& image) : image_(image) {}
  void FillRect(Vec2 min, Vec2 max, Rgb colour) override;
  void Line(Vec2 a, Vec2 b, double width, Rgb colour) override;
  void Polygon(std::span<const Vec2> points, std::optional<Rgb> fill, std::optional<Rgb> stroke,
               double stroke_width) override;
  void FillCircle(Vec2 centre, double radius, Rgb colour) override;
  void Text(Vec2 anchor, std::string_view text, const TextStyle& style) override;
  void Grid(Vec2 min, Vec2 max, const CategoryGrid& grid, std::span<const Rgb> palette) override;

 private:
  RgbImage& image_;
};

/// Draws into an `SvgDocument` (grids as one rectangle per run of equal cells in a row).
class SvgCanvas final : public Canvas {
 public:
  explicit SvgCanvas(SvgDocument& document) : document_(document) {}
  void FillRect(Vec2 min, Vec2 max, Rgb colour) override;
  void Line(Vec2 a, Vec2 b, double width, Rgb colour) override;
  void Polygon(std::span<const Vec2> points, std::optional<Rgb> fill, std::optional<Rgb> stroke,
               double stroke_width) override;
  void FillCircle(Vec2 centre, double radius, Rgb colour) override;
  void Text(Vec2 anchor, std::string_view text, const TextStyle& style) override;
  void Grid(Vec2 min, Vec2 max, const CategoryGrid& grid, std::span<const Rgb> palette) override;

 private:
  SvgDocument& document_;
};

/// `colour` as an SVG colour string, "#rrggbb".
std::string SvgColour(Rgb colour);

/// A figure: its size in canvas units and how to draw it on a white canvas.
struct Figure {
  int width = 0;
  int height = 0;
  std::function<void(Canvas&)> draw;
};

/// The PNG file of `figure` (the bytes that WriteFigure writes to a ".png").
std::string FigurePng(const Figure& figure);
/// The SVG file of `figure` (the text that WriteFigure writes to a ".svg").
std::string FigureSvg(const Figure& figure);

/// Writes `figure` as PNG or SVG, as the extension of `path` says (".png", ".svg").
/// @throws std::invalid_argument for another extension; std::runtime_error naming
/// `path` when it cannot be written.
void WriteFigure(const Figure& figure, const std::string& path);

}  // namespace microdex
