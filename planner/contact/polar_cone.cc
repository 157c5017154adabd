#include "planner/contact/polar_cone.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace microdex {
namespace {

// Below this, unit vectors count as linearly dependent when seeding the cone.
constexpr double kIndependence = 1e-12;

double Det(const Vec3& a, const Vec3& b, const Vec3& c) { return Dot(a, Cross(b, c)); }

// The ray of {y : y.a = 0, y.b = 0} on the side where y.c < 0.
Vec3 EdgeRay(const Vec3& a, const Vec3& b, const Vec3& c) {
  Vec3 r = Normalized(Cross(a, b));
  return Dot(r, c) > 0 ? -r : r;
}

// Room for kMaxRays rays, left uninitialised (a Vec3 zero-initialises): scratch that
// clipping writes before it reads.
class RayScratch {
 public:
  Vec3* data() { return reinterpret_cast<Vec3*>(storage_); }

 private:
  alignas(Vec3) unsigned char storage_[PolarCone::kMaxRays * sizeof(Vec3)];
};

// Sutherland-Hodgman on the spherical polygon of `count` rays in cyclic order, whose
// dots with the unit generator are `d`: writes the rays of {y : y.g <= tol} to `out`
// (room for kMaxRays) and returns how many.
int ClipPolygon(const Vec3* rays, const double* d, int count, Vec3* out) {
  int kept = 0;
  auto push = [&](const Vec3& r) {
    if (kept == PolarCone::kMaxRays) throw std::length_error("PolarCone: too many rays");
    out[kept++] = r;
  };
  for (int i = 0; i < count; ++i) {
    const int next = i + 1 == count ? 0 : i + 1;
    if (d[i] <= kStrictTolerance) push(rays[i]);
    const bool crosses = (d[i] < -kStrictTolerance && d[next] > kStrictTolerance) ||
                         (d[i] > kStrictTolerance && d[next] < -kStrictTolerance);
    if (crosses) push(Normalized(std::abs(d[next]) * rays[i] + std::abs(d[i]) * rays[next]));
  }
  return kept;
}

}  // namespace

void PolarCone::CutUnit(const Vec3& unit) {
  if (state_ == State::kZero || unit == Vec3{}) return;
  if (state_ == State::kRays) {
    ClipRays(unit);
    return;
  }
  if (pending_count_ == kMaxCuts) throw std::length_error("PolarCone: too many cuts");
  pending_[pending_count_++] = unit;
  if (pending_count_ >= 3) BuildFromPending();
}

// Seeds the simplicial cone of the three most independent pending generators, then
// clips it by the others. Stays pending while the generators span at most a plane.
void PolarCone::BuildFromPending() {
  int best_i = -1, best_j = -1;
  double best_cross = kIndependence;
  for (int i = 0; i < pending_count_; ++i) {
    for (int j = i + 1; j < pending_count_; ++j) {
      const double c = Norm(Cross(pending_[i], pending_[j]));
      if (c > best_cross) best_cross = c, best_i = i, best_j = j;
    }
  }
  if (best_i < 0) return;
  int best_k = -1;
  double best_det = kIndependence;
  for (int k = 0; k < pending_count_; ++k) {
    const double d = std::abs(Det(pending_[best_i], pending_[best_j], pending_[k]));
    if (d > best_det) best_det = d, best_k = k;
  }
  if (best_k < 0) return;
  const Vec3 &a = pending_[best_i], &b = pending_[best_j], &c = pending_[best_k];
  rays_[0] = EdgeRay(b, c, a);
  rays_[1] = EdgeRay(c, a, b);
  rays_[2] = EdgeRay(a, b, c);
  ray_count_ = 3;
  state_ = State::kRays;
  for (int m = 0; m < pending_count_ && state_ == State::kRays; ++m) {
    if (m != best_i && m != best_j && m != best_k) ClipRays(pending_[m]);
  }
}

void PolarCone::ClipRays(const Vec3& unit_g) {
  std::array<double, kMaxRays> d;  // entries past ray_count_ are never read
  bool all_in = true;
  for (int i = 0; i < ray_count_; ++i) {
    d[i] = Dot(rays_[i], unit_g);
    all_in = all_in && d[i] <= kStrictTolerance;
  }
  if (all_in) return;
  RayScratch out;
  ray_count_ = ClipPolygon(rays_.data(), d.data(), ray_count_, out.data());
  std::copy_n(out.data(), ray_count_, rays_.begin());
  if (ray_count_ == 0) state_ = State::kZero;
}

bool PolarCone::IsZeroWith(std::span<const Vec3> units) const {
  const int m = static_cast<int>(units.size());
  if (m > kMaxCutsWith) throw std::length_error("PolarCone: too many cuts at once");
  if (state_ == State::kZero) return true;
  if (state_ == State::kPending) {
    PolarCone cone = *this;
    for (const Vec3& u : units) cone.CutUnit(u);
    return cone.IsZero();
  }
  // The dots of P's rays with every cut. A ray within all of them is kept unchanged
  // by every cut, so P cannot become {0}.
  std::array<std::array<double, kMaxRays>, kMaxCutsWith> d;
  for (int i = 0; i < ray_count_; ++i) {
    bool kept = true;
    for (int k = 0; k < m; ++k) {
      d[k][i] = Dot(rays_[i], units[k]);
      kept = kept && d[k][i] <= kStrictTolerance;
    }
    if (kept) return false;
  }
  // Then cut as ClipRays does, into scratch; a cut keeps no ray exactly when every
  // ray is outside it.
  std::array<RayScratch, 2> scratch;
  const Vec3* rays = rays_.data();
  int count = ray_count_;
  for (int k = 0; k < m; ++k) {
    if (rays != rays_.data()) {
      for (int i = 0; i < count; ++i) d[k][i] = Dot(rays[i], units[k]);
    }
    bool all_in = true, all_out = true;
    for (int i = 0; i < count; ++i) {
      all_in = all_in && d[k][i] <= kStrictTolerance;
      all_out = all_out && !(d[k][i] <= kStrictTolerance);
    }
    if (all_out) return true;
    if (all_in) continue;
    if (k + 1 == m) return false;
    Vec3* out = scratch[k % 2].data();
    count = ClipPolygon(rays, d[k].data(), count, out);
    rays = out;
  }
  return false;
}

bool PolarCone::ConeContains(const Vec3& q) const {
  switch (state_) {
    case State::kZero:
      return true;
    case State::kRays:
      for (int i = 0; i < ray_count_; ++i) {
        if (Dot(rays_[i], q) > kMembershipTolerance * NormL1(rays_[i])) return false;
      }
      return true;
    case State::kPending:
      break;
  }
  return ConeDistance(std::span<const Vec3>(pending_.data(), pending_count_), q) <=
         kMembershipTolerance;
}

double HullMargin(std::span<const Vec3> p) {
  constexpr double kCoplanar = 1e-12;
  const int n = static_cast<int>(p.size());
  double margin = std::numeric_limits<double>::infinity();
  bool any_facet = false;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      for (int k = j + 1; k < n; ++k) {
        const Vec3 normal = Cross(p[j] - p[i], p[k] - p[i]);
        const double length = Norm(normal);
        if (length < kCoplanar) continue;
        const Vec3 unit = (1.0 / length) * normal;
        const double offset = Dot(unit, p[i]);
        double above = -INFINITY, below = INFINITY;
        for (int m = 0; m < n; ++m) {
          const double s = Dot(unit, p[m]) - offset;
          above = std::max(above, s);
          below = std::min(below, s);
        }
        if (above <= kCoplanar && below >= -kCoplanar) return -std::abs(offset);  // flat hull
        if (above <= kCoplanar) {
          margin = std::min(margin, offset);
          any_facet = true;
        } else if (below >= -kCoplanar) {
          margin = std::min(margin, -offset);
          any_facet = true;
        }
      }
    }
  }
  return any_facet ? margin : 0.0;
}

double ConeDistance(std::span<const Vec3> g, const Vec3& q) {
  // The projection of q onto cone(g) lies in the relative interior of a face spanned
  // by at most three generators: try the apex, every ray, pair and triple.
  const int n = static_cast<int>(g.size());
  double best = Norm(q);
  for (int i = 0; i < n; ++i) {
    const Vec3 u = Normalized(g[i]);
    const double t = Dot(q, u);
    if (t > 0) best = std::min(best, Norm(q - t * u));
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const Vec3 &a = g[i], &b = g[j];
      const double aa = Dot(a, a), ab = Dot(a, b), bb = Dot(b, b);
      const double det = aa * bb - ab * ab;
      if (det <= kIndependence * aa * bb) continue;
      const double qa = Dot(q, a), qb = Dot(q, b);
      const double x = (qa * bb - qb * ab) / det, y = (qb * aa - qa * ab) / det;
      if (x >= 0 && y >= 0) best = std::min(best, Norm(q - x * a - y * b));
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      for (int k = j + 1; k < n; ++k) {
        const double det = Det(g[i], g[j], g[k]);
        if (std::abs(det) <= kIndependence * Norm(g[i]) * Norm(g[j]) * Norm(g[k])) continue;
        // Cramer's rule for q = x g_i + y g_j + z g_k.
        const double x = Det(q, g[j], g[k]) / det, y = Det(g[i], q, g[k]) / det,
                     z = Det(g[i], g[j], q) / det;
        if (x >= 0 && y >= 0 && z >= 0) return 0.0;
      }
    }
  }
  return best;
}

}  // namespace microdex
