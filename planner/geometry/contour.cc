#include "planner/geometry/contour.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "planner/geometry/segment_grid.h"

namespace microdex {
namespace {

// docs/model.md section 1: coordinates are rounded to 0.001 um on input.
double RoundToNanometre(double v) { return std::round(v * 1000.0) / 1000.0; }

std::string Describe(Vec2 p) { return fmt::format("({:g}, {:g})", p.x, p.y); }

std::vector<Vec2> RoundAndDeduplicate(const ObjectShape& shape) {
  std::vector<Vec2> points;
  points.reserve(shape.points_um.size());
  for (std::size_t i = 0; i < shape.points_um.size(); ++i) {
    const Vec2 p = shape.points_um[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      throw std::invalid_argument("object '" + shape.name + "': point " + std::to_string(i) +
                                  " is not finite: " + Describe(p));
    }
    const Vec2 q{RoundToNanometre(p.x), RoundToNanometre(p.y)};
    if (points.empty() || !(points.back() == q)) points.push_back(q);
  }
  while (points.size() > 1 && points.back() == points.front()) points.pop_back();
  return points;
}

double SignedArea(const std::vector<Vec2>& p) {
  double twice = 0;
  for (std::size_t i = 0; i < p.size(); ++i) twice += Cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * twice;
}

Vec2 AreaCentroid(const std::vector<Vec2>& p, double area) {
  // Shifted to the first vertex for round-off, then shifted back.
  const Vec2 o = p[0];
  Vec2 sum;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 a = p[i] - o, b = p[(i + 1) % p.size()] - o;
    sum = sum + Cross(a, b) * (a + b);
  }
  return o + (1.0 / (6.0 * area)) * sum;
}

}  // namespace

Contour Contour::Make(const ObjectShape& shape, const ContourLimits& limits) {
  // A loose guard on the raw input bounds the work before normalization; the limit
  // itself applies to the normalized points.
  if (shape.points_um.size() > 4 * static_cast<std::size_t>(limits.max_points)) {
    throw std::invalid_argument("object '" + shape.name + "' has " +
                                std::to_string(shape.points_um.size()) +
                                " points, far more than the limit of " +
                                std::to_string(limits.max_points));
  }
  std::vector<Vec2> points = RoundAndDeduplicate(shape);
  if (static_cast<long long>(points.size()) > limits.max_points) {
    throw std::invalid_argument("object '" + shape.name + "' has " +
                                std::to_string(points.size()) +
                                " distinct points, more than the limit of " +
                                std::to_string(limits.max_points));
  }
  if (points.size() < 3) {
    throw std::invalid_argument("object '" + shape.name +
                                "' needs at least 3 distinct points, got " +
                                std::to_string(points.size()));
  }
  const double area = SignedArea(points);
  if (area == 0.0) {
    throw std::invalid_argument("object '" + shape.name + "' has zero area");
  }
  if (area < 0) std::reverse(points.begin() + 1, points.end());  // keep v0 first
  // The perimeter before the self-intersection test: its limit also bounds the
  // coordinates, so that the test's grid never meets an overflow (a finite but huge
  // point).
  std::vector<double> cumulative_um(1, 0.0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    cumulative_um.push_back(cumulative_um.back() + Norm(points[(i + 1) % points.size()] - points[i]));
  }
  const double perimeter_um = cumulative_um.back();
  if (!std::isfinite(perimeter_um)) {  // also under an infinite limit, as the server sets
    throw std::invalid_argument("object '" + shape.name +
                                "' has coordinates so large that its perimeter is not a finite number");
  }
  if (!(perimeter_um <= limits.max_perimeter_um)) {
    throw std::invalid_argument(fmt::format("object '{}' has a perimeter of {:g} um, more than the limit of {:g} um",
                                            shape.name, perimeter_um, limits.max_perimeter_um));
  }
  if (const auto crossing = internal::FindSelfIntersection(points)) {
    throw std::invalid_argument("object '" + shape.name + "' intersects itself: edge " +
                                std::to_string(crossing->first) + " crosses edge " +
                                std::to_string(crossing->second));
  }

  Contour c;
  c.name_ = shape.name;
  c.kind_ = shape.kind;
  c.canonical_points_ = points;
  c.area_um2_ = std::abs(area);
  c.centroid_input_ = AreaCentroid(points, c.area_um2_);
  c.points_.reserve(points.size());
  for (const Vec2& p : points) c.points_.push_back(p - c.centroid_input_);
  c.cumulative_um_ = std::move(cumulative_um);
  c.perimeter_um_ = perimeter_um;
  for (const Vec2& p : c.points_) {
    c.characteristic_length_um_ = std::max(c.characteristic_length_um_, Norm(p));
  }
  return c;
}

std::vector<int> Contour::CornerIndices(double corner_deg) const {
  const int n = static_cast<int>(points_.size());
  std::vector<int> corners;
  for (int i = 0; i < n; ++i) {
    if (kind_ == ContourKind::kPolygon) {
      corners.push_back(i);
      continue;
    }
    const Vec2 before = EdgeTangent((i + n - 1) % n), after = EdgeTangent(i);
    const double turn_deg =
        std::abs(std::atan2(Cross(before, after), Dot(before, after))) * 180.0 / std::numbers::pi;
    if (turn_deg > corner_deg) corners.push_back(i);
  }
  return corners;
}

int Contour::EdgeAt(double s_um) const {
  double s = std::fmod(s_um, perimeter_um_);
  if (s < 0) s += perimeter_um_;
  // Edges are half-open [v_i, v_(i+1)): a point on a vertex belongs to the edge that
  // starts there. Abscissae within 1e-9 um of a vertex count as on it.
  const auto it = std::upper_bound(cumulative_um_.begin(), cumulative_um_.end(), s + 1e-9);
  const int edge = static_cast<int>(it - cumulative_um_.begin()) - 1;
  return std::clamp(edge, 0, static_cast<int>(points_.size()) - 1);
}

Vec2 Contour::PointAt(double s_um) const {
  double s = std::fmod(s_um, perimeter_um_);
  if (s < 0) s += perimeter_um_;
  const int i = EdgeAt(s);
  const Vec2 a = points_[i], b = points_[(i + 1) % points_.size()];
  const double length = cumulative_um_[i + 1] - cumulative_um_[i];
  const double f = std::clamp((s - cumulative_um_[i]) / length, 0.0, 1.0);
  return a + f * (b - a);
}

Vec2 Contour::EdgeTangent(int i) const {
  const Vec2 a = points_[i], b = points_[(i + 1) % points_.size()];
  const Vec2 d = b - a;
  return (1.0 / Norm(d)) * d;
}

double Contour::DistanceTo(Vec2 q) const {
  double best_sq = INFINITY;
  const std::size_t n = points_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = points_[i], ab = points_[(i + 1) % n] - a, aq = q - a;
    const double f = std::clamp(Dot(aq, ab) / Dot(ab, ab), 0.0, 1.0);
    const Vec2 e = aq - f * ab;
    best_sq = std::min(best_sq, Dot(e, e));
  }
  return std::sqrt(best_sq);
}

bool Contour::Contains(Vec2 q) const {
  bool inside = false;
  const std::size_t n = points_.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = points_[i], b = points_[j];
    if ((a.y > q.y) != (b.y > q.y) && q.x < a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y)) {
      inside = !inside;
    }
  }
  return inside;
}

}  // namespace microdex
