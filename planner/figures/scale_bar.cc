#include "planner/figures/scale_bar.h"

#include <cmath>

namespace microdex {

double ScaleBarLengthUm(double view_um) {
  const double limit = 0.25 * view_um;
  const double power = std::pow(10.0, std::floor(std::log10(limit)));
  for (const double factor : {5.0, 2.0}) {
    if (factor * power <= limit) return factor * power;
  }
  return power;
}

void DrawScaleBar(Canvas& canvas, Vec2 left_px, double length_px) {
  constexpr Rgb kInk{20, 20, 20};
  const Vec2 right_px = left_px + Vec2{length_px, 0};
  canvas.Line(left_px, right_px, 3.0, kInk);
  for (const Vec2 end : {left_px, right_px}) {
    canvas.Line(end - Vec2{0, 5}, end + Vec2{0, 5}, 1.5, kInk);
  }
}

}  // namespace microdex
