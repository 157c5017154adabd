#include "planner/maps/polar_polygon.h"

#include <algorithm>
#include <cmath>

namespace microdex::internal {
namespace {

// Clipping decisions closer than this to a plane are left to PolarCone.
constexpr double kClear = 1e-5;
// The margin that a kIn of StrictWith proves, 100 times kStrictTolerance.
constexpr double kCertainMargin = 1e-7;
// The depth inside every constraint that a kOut of StrictWith proves.
constexpr double kCertainDepth = 1e-7;
// Below this, two generators count as parallel.
constexpr double kParallel = 1e-6;

}  // namespace

// Every point of `ring` is at least kClear outside the last cut. The generators are
// spanning with margin kCertainMargin if shifting every edge of the polygon out by it
// moves no point by kClear - kCertainMargin: at a vertex of interior angle a the
// shift is margin / sin(a / 2), where sin^2(a / 2) = (1 + n_in . n_out) / 2, as long
// as no edge is short enough to vanish (it shortens by at most 2 margin / min sin).
Verdict PolarPolygon::Emptied(const Ring& ring) {
  constexpr double kMinSin = kCertainMargin / (kClear - kCertainMargin);
  constexpr double kMinEdge = 2 * kCertainMargin / kMinSin;
  // The chord between unit rays is at least kMinEdge when their cosine is at most:
  constexpr double kMaxCos = 1 - kMinEdge * kMinEdge / 2;
  for (int i = 0; i < ring.count; ++i) {
    const int next = i + 1 == ring.count ? 0 : i + 1;
    const Vec3& n_in = ring.edge_normal[i == 0 ? ring.count - 1 : i - 1];
    if ((1 + Dot(n_in, ring.edge_normal[i])) / 2 < kMinSin * kMinSin) return Verdict::kUnsure;
    const double cos_scaled = Dot(ring.vertex[i], ring.vertex[next]);
    if (cos_scaled > 0 &&
        cos_scaled * cos_scaled > kMaxCos * kMaxCos * ring.norm2[i] * ring.norm2[next]) {
      return Verdict::kUnsure;
    }
  }
  return Verdict::kIn;
}

std::optional<PolarPolygon> PolarPolygon::Make(std::span<const Vec3> g) {
  const int n = static_cast<int>(g.size());
  if (n < 3 || n > kMaxGenerators) return std::nullopt;
  PolarPolygon polygon;
  std::copy(g.begin(), g.end(), polygon.generators_.begin());
  polygon.generator_count_ = n;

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
  Ring& ring = polygon.ring_;
  std::array<bool, kMaxVertices> used{};
  int at = 0, plane = found[0].plane_b;
  for (int step = 0; step < count; ++step) {
    used[at] = true;
    ring.vertex[step] = found[at].ray;
    ring.edge_normal[step] = g[plane];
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
  ring.count = count;
  ring.norm2.fill(1.0);

  Vec3 centre;
  for (int i = 0; i < count; ++i) centre = centre + ring.vertex[i];
  centre = Normalized(centre);
  auto deep = [&](const Vec3& p) {
    for (int k = 0; k < n; ++k) {
      if (Dot(p, g[k]) > -kCertainDepth) return false;
    }
    return true;
  };
  // Probes: the centre, and points towards each vertex and each edge midpoint.
  auto add = [&](const Vec3& point) {
    const Vec3 probe = Normalized(point);
    if (polygon.probe_count_ < kMaxProbes && probe != Vec3{} && deep(probe)) {
      polygon.probes_[polygon.probe_count_++] = probe;
    }
  };
  add(centre);
  for (int i = 0; i < count; ++i) add(centre + 3.0 * ring.vertex[i]);
  for (int i = 0; i < count; ++i)
    add(centre + 1.5 * (ring.vertex[i] + ring.vertex[(i + 1) % count]));
  return polygon;
}

Verdict PolarPolygon::StrictWith(std::span<const Vec3> third, Scratch& scratch) const {
  for (int p = 0; p < probe_count_; ++p) {
    bool inside = true;
    for (const Vec3& h : third) inside = inside && Dot(probes_[p], h) <= -kCertainDepth;
    if (inside) return Verdict::kOut;
  }
  const Ring* ring = &ring_;
  std::array<double, kMaxVertices> d;
  for (const Vec3& h : third) {
    bool any_in = false, any_out = false;
    for (int i = 0; i < ring->count; ++i) {
      d[i] = Dot(ring->vertex[i], h);
      if (d[i] * d[i] < kClear * kClear * ring->norm2[i]) return Verdict::kUnsure;
      (d[i] < 0 ? any_in : any_out) = true;
    }
    if (!any_in) return Emptied(*ring);
    if (!any_out) continue;
    Ring& clipped = scratch.rings[ring == &scratch.rings[0] ? 1 : 0];
    int count = 0;
    for (int i = 0; i < ring->count; ++i) {
      const int next = i + 1 == ring->count ? 0 : i + 1;
      const bool in = d[i] < 0, next_in = d[next] < 0;
      if (count + 2 > kMaxVertices) return Verdict::kUnsure;
      if (in) {
        clipped.vertex[count] = ring->vertex[i];
        clipped.norm2[count] = ring->norm2[i];
        clipped.edge_normal[count++] = ring->edge_normal[i];
      }
      if (in != next_in) {
        // Where the arc from vertex i to next meets the plane of h (a positive
        // combination of both rays).
        const Vec3 w = std::abs(d[next]) * ring->vertex[i] + std::abs(d[i]) * ring->vertex[next];
        clipped.vertex[count] = w;
        clipped.norm2[count] = Dot(w, w);
        clipped.edge_normal[count++] = in ? h : ring->edge_normal[i];
      }
    }
    clipped.count = count;
    ring = &clipped;
  }
  // Not spanning if a point of the clipped polygon is deep inside every constraint.
  Vec3 centre;
  for (int i = 0; i < ring->count; ++i) {
    centre = centre + (1 / std::sqrt(ring->norm2[i])) * ring->vertex[i];
  }
  centre = Normalized(centre);
  for (int k = 0; k < generator_count_; ++k) {
    if (Dot(centre, generators_[k]) > -kCertainDepth) return Verdict::kUnsure;
  }
  for (const Vec3& h : third) {
    if (Dot(centre, h) > -kCertainDepth) return Verdict::kUnsure;
  }
  return Verdict::kOut;
}

}  // namespace microdex::internal
