#pragma once

#include "planner/figures/canvas.h"

namespace microdex {

/// A canvas that draws on another one shifted by `offset`, so that a figure laid out
/// from (0, 0) can be placed inside a larger figure (side-by-side storyboards).
class OffsetCanvas final : public Canvas {
 public:
  OffsetCanvas(Canvas& inner, Vec2 offset) : inner_(inner), offset_(offset) {}
  void FillRect(Vec2 min, Vec2 max, Rgb colour) override;
  void Line(Vec2 a, Vec2 b, double width, Rgb colour) override;
  void Polygon(std::span<const Vec2> points, std::optional<Rgb> fill, std::optional<Rgb> stroke,
               double stroke_width) override;
  void FillCircle(Vec2 centre, double radius, Rgb colour) override;
  void Text(Vec2 anchor, std::string_view text, const TextStyle& style) override;
  void Grid(Vec2 min, Vec2 max, const CategoryGrid& grid, std::span<const Rgb> palette) override;

 private:
  Canvas& inner_;
  Vec2 offset_;
};

}  // namespace microdex
