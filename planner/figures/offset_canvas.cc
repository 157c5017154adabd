#include "planner/figures/offset_canvas.h"

#include <vector>

namespace microdex {

void OffsetCanvas::FillRect(Vec2 min, Vec2 max, Rgb colour) {
  inner_.FillRect(min + offset_, max + offset_, colour);
}

void OffsetCanvas::Line(Vec2 a, Vec2 b, double width, Rgb colour) {
  inner_.Line(a + offset_, b + offset_, width, colour);
}

void OffsetCanvas::Polygon(std::span<const Vec2> points, std::optional<Rgb> fill,
                           std::optional<Rgb> stroke, double stroke_width) {
  std::vector<Vec2> shifted(points.begin(), points.end());
  for (Vec2& p : shifted) p = p + offset_;
  inner_.Polygon(shifted, fill, stroke, stroke_width);
}

void OffsetCanvas::FillCircle(Vec2 centre, double radius, Rgb colour) {
  inner_.FillCircle(centre + offset_, radius, colour);
}

void OffsetCanvas::Text(Vec2 anchor, std::string_view text, const TextStyle& style) {
  inner_.Text(anchor + offset_, text, style);
}

void OffsetCanvas::Grid(Vec2 min, Vec2 max, const CategoryGrid& grid,
                        std::span<const Rgb> palette) {
  inner_.Grid(min + offset_, max + offset_, grid, palette);
}

}  // namespace microdex
