#include "planner/maps/polar_polygon.h"

#include <algorithm>
#include <cmath>

namespace microdex::internal {
namespace {

// Generator planes closer than this to a candidate ray leave it to PolarCone.
constexpr double kClear = 1e-5;
// Below this, two generators count as parallel.
constexpr double kParallel = 1e-6;

}  // namespace

std::optional<PolarPolygon> PolarPolygon::Make(std::span<const Vec3> g) {
  const int n = static_cast<int>(g.size());
  if (n < 3 || n > kMaxGenerators) return std::nullopt;
  PolarPolygon polygon;

  // Extreme rays: y on two generator planes and strictly inside every other one.
  struct Candidate {
    Vec3 ray;
    int plane_a, plane_b;
  };
  std::array<Candidate, kMaxVertices> found{};
  int count = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const Vec3 cross = Cross(g[i], g[j]);
      const double length = Norm(cross);
      if (length < kParallel) return std::nullopt;
      for (const double sign : {1.0, -1.0}) {
        const Vec3 y = (sign / length) * cross;
        bool inside = true, ambiguous = false;
        for (int k = 0; k < n && inside; ++k) {
          if (k == i || k == j) continue;
          const double d = Dot(y, g[k]);
          if (d > kClear) inside = false;
          if (std::abs(d) <= kClear) ambiguous = true;
        }
        if (!inside) continue;
        if (ambiguous || count == kMaxVertices) return std::nullopt;
        found[count++] = {y, i, j};
      }
    }
  }
  if (count < 3) return std::nullopt;

  // Cyclic order: consecutive rays share a generator plane, which holds their edge.
  // Each edge plane holds exactly two rays of a proper polygon.
  std::array<bool, kMaxVertices> used{};
  int at = 0, plane = found[0].plane_b;
  for (int step = 0; step < count; ++step) {
    used[at] = true;
    polygon.vertex_[step] = found[at].ray;
    int next = -1;
    for (int i = 0; i < count; ++i) {
      if (i == at || (found[i].plane_a != plane && found[i].plane_b != plane)) continue;
      if (next >= 0) return std::nullopt;
      next = i;
    }
    if (next < 0 || (used[next] != (step + 1 == count))) return std::nullopt;
    plane = found[next].plane_a == plane ? found[next].plane_b : found[next].plane_a;
    at = next;
  }
  if (at != 0) return std::nullopt;
  polygon.count_ = count;
  return polygon;
}

}  // namespace microdex::internal
