#include "planner/figures/canvas.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "planner/base/file_io.h"

namespace microdex {
namespace {

// The text box of `text` in the bitmap font: its top-left corner and size.
struct TextBox {
  Vec2 top_left;
  Vec2 size;
};

TextBox BoxOf(Vec2 anchor, std::string_view text, const TextStyle& style) {
  const double length = TextWidthPx(text, style.scale);
  const double thickness = kGlyphHeightPx * style.scale;
  const double along = style.align == TextAlign::kLeft     ? 0.0
                       : style.align == TextAlign::kCenter ? 0.5 * length
                                                           : length;
  if (style.vertical) {
    return {{anchor.x - 0.5 * thickness, anchor.y - (length - along)}, {thickness, length}};
  }
  return {{anchor.x - along, anchor.y - 0.5 * thickness}, {length, thickness}};
}

// For each of `pixels` pixels from `origin_px` on, the cells [first, last) of size
// `cell_px` to sample: those whose centres fall in the pixel, or else the cell under
// the pixel centre.
std::vector<std::pair<int, int>> CellRanges(double origin_px, double cell_px, int cells,
                                            int first_pixel, int pixels) {
  std::vector<std::pair<int, int>> ranges(std::max(0, pixels));
  for (int k = 0; k < pixels; ++k) {
    const double px = first_pixel + k - origin_px;
    int first = static_cast<int>(std::ceil(px / cell_px - 0.5));
    int last = static_cast<int>(std::ceil((px + 1.0) / cell_px - 0.5));
    if (first >= last) {
      first = static_cast<int>(std::floor((px + 0.5) / cell_px));
      last = first + 1;
    }
    ranges[k] = {std::clamp(first, 0, cells), std::clamp(last, 0, cells)};
  }
  return ranges;
}

SvgStyle FillStyle(Rgb colour) {
  SvgStyle style;
  style.fill = SvgColour(colour);
  return style;
}

}  // namespace

CategoryGrid::CategoryGrid(int columns_in, int rows_in) : columns(columns_in), rows(rows_in) {
  if (columns < 0) throw std::invalid_argument("grid columns must be >= 0, got " + std::to_string(columns));
  if (rows < 0) throw std::invalid_argument("grid rows must be >= 0, got " + std::to_string(rows));
  cells.assign(static_cast<std::size_t>(columns) * rows, 0);
}

std::uint64_t CategoryGrid::Count(std::uint8_t code) const {
  return static_cast<std::uint64_t>(std::count(cells.begin(), cells.end(), code));
}

std::string SvgColour(Rgb colour) {
  return fmt::format("#{:02x}{:02x}{:02x}", colour.r, colour.g, colour.b);
}

void PngCanvas::FillRect(Vec2 min, Vec2 max, Rgb colour) {
  image_.FillRect(min.x, min.y, max.x, max.y, colour);
}

void PngCanvas::Line(Vec2 a, Vec2 b, double width, Rgb colour) {
  image_.DrawLine(a, b, width, colour);
}

void PngCanvas::Polygon(std::span<const Vec2> points, std::optional<Rgb> fill,
                        std::optional<Rgb> stroke, double stroke_width) {
  if (fill) image_.FillPolygon(points, *fill);
  if (!stroke) return;
  for (std::size_t i = 0; i < points.size(); ++i) {
    image_.DrawLine(points[i], points[(i + 1) % points.size()], stroke_width, *stroke);
  }
}

void PngCanvas::FillCircle(Vec2 centre, double radius, Rgb colour) {
  image_.FillCircle(centre.x, centre.y, radius, colour);
}

void PngCanvas::Text(Vec2 anchor, std::string_view text, const TextStyle& style) {
  const TextBox box = BoxOf(anchor, text, style);
  image_.DrawText(static_cast<int>(std::lround(box.top_left.x)),
                  static_cast<int>(std::lround(box.top_left.y)), text, style.scale,
                  style.vertical, style.colour);
}

void PngCanvas::Grid(Vec2 min, Vec2 max, const CategoryGrid& grid, std::span<const Rgb> palette) {
  if (grid.columns == 0 || grid.rows == 0) return;
  const int x0 = std::max(0, static_cast<int>(std::ceil(min.x - 0.5)));
  const int x1 = std::min(image_.width(), static_cast<int>(std::ceil(max.x - 0.5)));
  const int y0 = std::max(0, static_cast<int>(std::ceil(min.y - 0.5)));
  const int y1 = std::min(image_.height(), static_cast<int>(std::ceil(max.y - 0.5)));
  const double cell_w = (max.x - min.x) / grid.columns;
  const double cell_h = (max.y - min.y) / grid.rows;
  const auto columns = CellRanges(min.x, cell_w, grid.columns, x0, x1 - x0);
  // Rows count from the bottom: measure pixel rows upwards from max.y.
  const auto rows = CellRanges(-max.y, cell_h, grid.rows, -y1, y1 - y0);
  for (int y = y0; y < y1; ++y) {
    const auto [j0, j1] = rows[y1 - 1 - y];
    for (int x = x0; x < x1; ++x) {
      const auto [i0, i1] = columns[x - x0];
      std::uint8_t code = 0;
      for (int j = j0; j < j1; ++j) {
        for (int i = i0; i < i1; ++i) code = std::max(code, grid.at(i, j));
      }
      if (code != 0 && code <= palette.size()) image_.Set(x, y, palette[code - 1]);
    }
  }
}

void SvgCanvas::FillRect(Vec2 min, Vec2 max, Rgb colour) {
  document_.Rect(min, max, FillStyle(colour));
}

void SvgCanvas::Line(Vec2 a, Vec2 b, double width, Rgb colour) {
  SvgStyle style;
  style.stroke = SvgColour(colour);
  style.stroke_width = width;
  document_.Line(a, b, style);
}

void SvgCanvas::Polygon(std::span<const Vec2> points, std::optional<Rgb> fill,
                        std::optional<Rgb> stroke, double stroke_width) {
  SvgStyle style;
  if (fill) style.fill = SvgColour(*fill);
  if (stroke) style.stroke = SvgColour(*stroke);
  style.stroke_width = stroke_width;
  document_.Polygon(points, style);
}

void SvgCanvas::FillCircle(Vec2 centre, double radius, Rgb colour) {
  document_.Circle(centre, radius, FillStyle(colour));
}

void SvgCanvas::Text(Vec2 anchor, std::string_view text, const TextStyle& style) {
  static constexpr SvgTextAnchor kAnchors[] = {SvgTextAnchor::kStart, SvgTextAnchor::kMiddle,
                                               SvgTextAnchor::kEnd};
  // A monospace font advances 0.6 em: 10 units per scale match the bitmap's 6.
  document_.Text(anchor, text, 10.0 * style.scale, kAnchors[static_cast<int>(style.align)],
                 style.vertical, SvgColour(style.colour));
}

void SvgCanvas::Grid(Vec2 min, Vec2 max, const CategoryGrid& grid, std::span<const Rgb> palette) {
  if (grid.columns == 0 || grid.rows == 0) return;
  const double cell_w = (max.x - min.x) / grid.columns;
  const double cell_h = (max.y - min.y) / grid.rows;
  document_.BeginGroup("grid");
  for (int j = 0; j < grid.rows; ++j) {
    const double top = max.y - (j + 1) * cell_h;
    for (int i = 0; i < grid.columns;) {
      const std::uint8_t code = grid.at(i, j);
      int end = i + 1;
      while (end < grid.columns && grid.at(end, j) == code) ++end;
      if (code != 0 && code <= palette.size()) {
        SvgStyle style = FillStyle(palette[code - 1]);
        style.crisp_edges = true;
        document_.Rect({min.x + i * cell_w, top}, {min.x + end * cell_w, top + cell_h}, style);
      }
      i = end;
    }
  }
  document_.EndGroup();
}

std::string FigurePng(const Figure& figure) {
  RgbImage image(figure.width, figure.height);
  PngCanvas canvas(image);
  figure.draw(canvas);
  return EncodePng(image);
}

std::string FigureSvg(const Figure& figure) {
  SvgDocument document(figure.width, figure.height);
  document.Rect({0, 0}, {static_cast<double>(figure.width), static_cast<double>(figure.height)},
                FillStyle({255, 255, 255}));
  SvgCanvas canvas(document);
  figure.draw(canvas);
  return document.ToString();
}

void WriteFigure(const Figure& figure, const std::string& path) {
  const auto ends_with = [&path](std::string_view suffix) {
    return path.size() >= suffix.size() &&
           path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends_with(".png")) {
    WriteFile(path, FigurePng(figure));
  } else if (ends_with(".svg")) {
    WriteFile(path, FigureSvg(figure));
  } else {
    throw std::invalid_argument("figure file must end in .png or .svg, got '" + path + "'");
  }
}

}  // namespace microdex
