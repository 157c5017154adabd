#include "planner/trajectory/rolling_path.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace microdex {
namespace {

constexpr double kAbscissaTolerance = 1e-9;  // as Contour::EdgeAt
constexpr double kMaxArcStepRad = 2.0 * std::numbers::pi / 180.0;

// The part of one edge that the contact crosses, as offset points.
struct Piece {
  int edge;
  Vec2 start;
  Vec2 end;
};

Vec2 Normal(const Contour& contour, int edge) {
  const Vec2 t = contour.EdgeTangent(edge);
  return {t.y, -t.x};
}

// The centre over abscissa `s_um` of edge `edge` (s within the edge's span).
Vec2 OffsetPoint(const Contour& contour, double radius_um, int edge, double s_um) {
  const int n = static_cast<int>(contour.points().size());
  const Vec2 a = contour.points()[edge], b = contour.points()[(edge + 1) % n];
  const double start = contour.vertex_abscissa_um(edge);
  const double length = contour.vertex_abscissa_um(edge + 1) - start;
  const double f = std::clamp((s_um - start) / length, 0.0, 1.0);
  return a + f * (b - a) + radius_um * Normal(contour, edge);
}

double Wrap(double s_um, double perimeter_um) {
  double s = std::fmod(s_um, perimeter_um);
  if (s < 0) s += perimeter_um;
  return s;
}

// The edges crossed from s_from by ds, each with the span crossed, plus empty pieces
// at the ends when the sample's own edge (the one starting at a vertex) differs.
std::vector<Piece> Pieces(const Contour& contour, double radius_um, double s_from_um,
                          double ds_um) {
  const int n = static_cast<int>(contour.points().size());
  const double perimeter = contour.perimeter_um();
  const int dir = ds_um < 0 ? -1 : 1;
  std::vector<Piece> pieces;
  const auto add_point_piece = [&](double s) {
    const int e = contour.EdgeAt(s);
    const Vec2 c = OffsetPoint(contour, radius_um, e, Wrap(s, perimeter));
    return Piece{e, c, c};
  };
  pieces.push_back(add_point_piece(s_from_um));
  double s = Wrap(s_from_um, perimeter), remaining = std::abs(ds_um);
  while (remaining > kAbscissaTolerance) {
    int e = contour.EdgeAt(s);
    if (dir < 0 && s - contour.vertex_abscissa_um(e) <= kAbscissaTolerance) {
      e = (e + n - 1) % n;
      s = contour.vertex_abscissa_um(e + 1);
    }
    const double lo = contour.vertex_abscissa_um(e), hi = contour.vertex_abscissa_um(e + 1);
    const double step = std::min(dir > 0 ? hi - s : s - lo, remaining);
    const double next = s + dir * step;
    pieces.push_back(
        {e, OffsetPoint(contour, radius_um, e, s), OffsetPoint(contour, radius_um, e, next)});
    remaining -= step;
    s = Wrap(next, perimeter);
  }
  pieces.push_back(add_point_piece(s_from_um + ds_um));
  // Drop the empty end pieces that lie on the same edge as their neighbour.
  if (pieces.size() > 2 && pieces[0].edge == pieces[1].edge) pieces.erase(pieces.begin());
  if (pieces.size() > 2 && pieces[pieces.size() - 1].edge == pieces[pieces.size() - 2].edge) {
    pieces.pop_back();
  }
  if (pieces.size() == 2 && pieces[0].edge == pieces[1].edge) pieces.pop_back();
  return pieces;
}

}  // namespace

std::vector<Vec2> RollingCentrePath(const Contour& contour, double radius_um, double s_from_um,
                                    double ds_um) {
  std::vector<Piece> pieces = Pieces(contour, radius_um, s_from_um, ds_um);
  const int dir = ds_um < 0 ? -1 : 1;
  // Positive where the contact passes a convex vertex between pieces k - 1 and k.
  const auto turn = [&](std::size_t k) {
    return dir *
           Cross(contour.EdgeTangent(pieces[k - 1].edge), contour.EdgeTangent(pieces[k].edge));
  };
  // Concave vertices: both offset lines are cut where they meet, when that point lies
  // on both pieces (it does when both ends are admissible contacts).
  for (std::size_t k = 1; k < pieces.size(); ++k) {
    if (turn(k) >= 0) continue;
    const Vec2 t1 = contour.EdgeTangent(pieces[k - 1].edge),
               t2 = contour.EdgeTangent(pieces[k].edge);
    const Vec2 n1 = Normal(contour, pieces[k - 1].edge), n2 = Normal(contour, pieces[k].edge);
    const double lambda = radius_um * Cross(n2 - n1, t2) / Cross(t1, t2);
    const Vec2 x = pieces[k - 1].end + lambda * t1;
    const double back = Norm(pieces[k - 1].end - pieces[k - 1].start);
    const double ahead = Norm(pieces[k].end - pieces[k].start);
    const double on_first = -dir * lambda, on_second = Dot(x - pieces[k].start, dir * t2);
    if (on_first >= 0 && on_first <= back && on_second >= 0 && on_second <= ahead) {
      pieces[k - 1].end = x;
      pieces[k].start = x;
    }
  }
  std::vector<Vec2> path;
  const auto append = [&path](Vec2 p) {
    if (path.empty() || Norm(p - path.back()) > 1e-12) path.push_back(p);
  };
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (k > 0 && turn(k) > 0) {
      // Convex vertex: turn about it from one normal to the next.
      const Vec2 n1 = Normal(contour, pieces[k - 1].edge), n2 = Normal(contour, pieces[k].edge);
      const Vec2 vertex = pieces[k - 1].end - radius_um * n1;
      const double angle = std::atan2(Cross(n1, n2), Dot(n1, n2));
      const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(angle) / kMaxArcStepRad)));
      for (int i = 1; i < steps; ++i) append(vertex + radius_um * Rotate(n1, angle * i / steps));
    }
    append(pieces[k].start);
    append(pieces[k].end);
  }
  return path;
}

Vec2 PointAtLengthFraction(std::span<const Vec2> path, double f) {
  double total = 0;
  for (std::size_t i = 1; i < path.size(); ++i) total += Norm(path[i] - path[i - 1]);
  double wanted = std::clamp(f, 0.0, 1.0) * total;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double length = Norm(path[i] - path[i - 1]);
    if (wanted <= length && length > 0) {
      return path[i - 1] + (wanted / length) * (path[i] - path[i - 1]);
    }
    wanted -= length;
  }
  return path.back();
}

}  // namespace microdex
