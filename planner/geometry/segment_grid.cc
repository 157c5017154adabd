#include "planner/geometry/segment_grid.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace microdex::internal {
namespace {

int Orientation(Vec2 a, Vec2 b, Vec2 c) {
  const double v = Cross(b - a, c - a);
  return (v > 0) - (v < 0);
}

bool OnSegment(Vec2 a, Vec2 b, Vec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

bool SegmentsTouch(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const int o1 = Orientation(a, b, c), o2 = Orientation(a, b, d);
  const int o3 = Orientation(c, d, a), o4 = Orientation(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && OnSegment(a, b, c)) || (o2 == 0 && OnSegment(a, b, d)) ||
         (o3 == 0 && OnSegment(c, d, a)) || (o4 == 0 && OnSegment(c, d, b));
}

// Adjacent edges a->b and b->c overlap only when c folds back along a->b.
bool FoldsBack(Vec2 a, Vec2 b, Vec2 c) {
  return Orientation(a, b, c) == 0 && Dot(b - a, c - b) < 0;
}

}  // namespace

std::optional<std::pair<int, int>> FindSelfIntersection(const std::vector<Vec2>& points) {
  const int n = static_cast<int>(points.size());
  auto end = [&](int i) { return points[(i + 1) % n]; };
  for (int i = 0; i < n; ++i) {
    if (FoldsBack(points[i], end(i), end((i + 1) % n))) {
      return std::pair{std::min(i, (i + 1) % n), std::max(i, (i + 1) % n)};
    }
  }
  if (n == 3) return std::nullopt;

  Vec2 lo = points[0], hi = points[0];
  double total_length = 0;
  for (int i = 0; i < n; ++i) {
    lo = {std::min(lo.x, points[i].x), std::min(lo.y, points[i].y)};
    hi = {std::max(hi.x, points[i].x), std::max(hi.y, points[i].y)};
    total_length += Norm(end(i) - points[i]);
  }
  // Cells about as large as an average edge, at most ~4n cells per axis pair.
  const double cell = std::max({total_length / n, (hi.x - lo.x) / (2.0 * n + 1),
                                (hi.y - lo.y) / (2.0 * n + 1), 1e-6});
  auto cell_of = [&](double v, double origin) {
    return static_cast<long long>(std::floor((v - origin) / cell));
  };
  std::unordered_map<long long, std::vector<int>> buckets;
  const long long stride = cell_of(hi.x, lo.x) + 3;
  std::vector<long long> cells;
  // The cells an edge passes through: those around points spaced half a cell apart
  // along it (a cell's neighbours catch the corners cut between two points), so the
  // work grows with the edge length, not with its bounding box.
  auto cells_of = [&](Vec2 a, Vec2 b) {
    cells.clear();
    const int steps = 1 + static_cast<int>(2.0 * Norm(b - a) / cell);
    for (int s = 0; s <= steps; ++s) {
      const Vec2 p = a + (static_cast<double>(s) / steps) * (b - a);
      const long long cx = cell_of(p.x, lo.x), cy = cell_of(p.y, lo.y);
      for (long long y = cy - 1; y <= cy + 1; ++y) {
        for (long long x = cx - 1; x <= cx + 1; ++x) cells.push_back((y + 1) * stride + x + 1);
      }
    }
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  };
  std::optional<std::pair<int, int>> found;
  for (int i = 0; i < n && !found; ++i) {
    const Vec2 a = points[i], b = end(i);
    cells_of(a, b);
    for (long long key : cells) {
      auto& bucket = buckets[key];
      for (int j : bucket) {
        const bool adjacent = (j + 1) % n == i || (i + 1) % n == j;
        if (!adjacent && SegmentsTouch(points[j], end(j), a, b)) {
          found = std::pair{std::min(i, j), std::max(i, j)};
          break;
        }
      }
      if (found) break;
      bucket.push_back(i);
    }
  }
  return found;
}

}  // namespace microdex::internal
