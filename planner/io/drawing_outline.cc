#include "planner/io/drawing_outline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace microdex::internal {
namespace {

/// Twice the signed area of the closed polygon `points` (the shoelace sum).
double TwiceArea(const std::vector<Vec2>& points) {
  double sum = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    sum += Cross(points[i], points[(i + 1) % points.size()]);
  }
  return sum;
}

/// The width and height of the bounding box of `points` (not empty).
Vec2 BoxSize(const std::vector<Vec2>& points) {
  Vec2 low = points.front(), high = points.front();
  for (const Vec2& p : points) {
    low = {std::min(low.x, p.x), std::min(low.y, p.y)};
    high = {std::max(high.x, p.x), std::max(high.y, p.y)};
  }
  return high - low;
}

/// True when `points` enclose an area that is not lost in rounding: the polygon's
/// area exceeds 1e-9 of its bounding box's.
bool EnclosesArea(const std::vector<Vec2>& points) {
  if (points.size() < 3) return false;
  const Vec2 size = BoxSize(points);
  const double box = size.x * size.y;
  return box > 0 && std::abs(TwiceArea(points)) > 2e-9 * box;
}

}  // namespace

DrawingOutline SelectOutline(std::vector<OutlineCandidate> candidates, std::string_view drawing,
                             std::string_view how_to_select) {
  std::erase_if(candidates, [](const OutlineCandidate& c) { return !EnclosesArea(c.outline.points_um); });
  if (candidates.size() == 1) return std::move(candidates.front().outline);
  if (candidates.empty()) {
    throw std::invalid_argument(std::string(drawing) + " has no closed outline that encloses an area");
  }
  std::string list;
  constexpr size_t kListed = 8;
  for (size_t i = 0; i < std::min(candidates.size(), kListed); ++i) {
    const Vec2 size = BoxSize(candidates[i].outline.points_um);
    list += (i == 0 ? "" : "; ") + candidates[i].description +
            fmt::format(" ({:.4g} x {:.4g} um)", size.x, size.y);
  }
  if (candidates.size() > kListed) list += "; ...";
  throw std::invalid_argument(std::string(drawing) + " has " + std::to_string(candidates.size()) +
                              " closed outlines, an object is one: " + list + ". " +
                              std::string(how_to_select));
}

}  // namespace microdex::internal
