#include "planner/geometry/curve_flattening.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "planner/base/number_text.h"

namespace microdex {
namespace {

void CheckTolerance(double tolerance) {
  if (!(tolerance > 0.0) || !std::isfinite(tolerance)) {
    throw std::invalid_argument("chordal tolerance must be a positive number, got " +
                                NumberText(tolerance));
  }
}

/// ceil(`chords`) as a count, at least 1, after checking it against kMaxChordsPerCurve.
int ChordCount(double chords, double tolerance) {
  if (!(chords <= kMaxChordsPerCurve)) {  // also catches NaN from non-finite points
    throw std::invalid_argument("a curve needs " + NumberText(chords) +
                                " chords for a chordal tolerance of " + NumberText(tolerance) +
                                " um, more than " + std::to_string(kMaxChordsPerCurve) +
                                " (a non-finite or far too large coordinate)");
  }
  return std::max(1, static_cast<int>(std::ceil(chords)));
}

}  // namespace

void AppendQuadraticBezier(Vec2 p0, Vec2 p1, Vec2 p2, double tolerance, std::vector<Vec2>& out) {
  CheckTolerance(tolerance);
  const double second_difference = Norm(p0 - 2.0 * p1 + p2);
  const int n = ChordCount(std::sqrt(second_difference / (4.0 * tolerance)), tolerance);
  for (int i = 1; i < n; ++i) {
    const double t = static_cast<double>(i) / n, u = 1.0 - t;
    out.push_back(u * u * p0 + 2.0 * u * t * p1 + t * t * p2);
  }
  out.push_back(p2);
}

void AppendCubicBezier(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, double tolerance,
                       std::vector<Vec2>& out) {
  CheckTolerance(tolerance);
  const double second_difference =
      std::max(Norm(p0 - 2.0 * p1 + p2), Norm(p1 - 2.0 * p2 + p3));
  const int n = ChordCount(std::sqrt(3.0 * second_difference / (4.0 * tolerance)), tolerance);
  for (int i = 1; i < n; ++i) {
    const double t = static_cast<double>(i) / n, u = 1.0 - t;
    out.push_back(u * u * u * p0 + 3.0 * u * u * t * p1 + 3.0 * u * t * t * p2 + t * t * t * p3);
  }
  out.push_back(p3);
}

void AppendEllipticalArc(Vec2 centre, double rx, double ry, double rotation_rad, double start_rad,
                         double sweep_rad, double tolerance, std::vector<Vec2>& out) {
  CheckTolerance(tolerance);
  const double radius = std::max(std::abs(rx), std::abs(ry));
  // The largest chord angle a whose sagitta radius (1 - cos(a / 2)) on a circle of
  // `radius` is `tolerance`, written with asin, which keeps its precision when
  // tolerance << radius: 1 - cos(a / 2) = 2 sin^2(a / 4).
  const double quarter = std::numbers::pi / 2;
  const double chord_angle =
      tolerance >= radius ? quarter : 4.0 * std::asin(std::sqrt(tolerance / (2.0 * radius)));
  const int n = ChordCount(std::abs(sweep_rad) / std::min(chord_angle, quarter), tolerance);
  for (int i = 1; i <= n; ++i) {
    const double angle = start_rad + sweep_rad * i / n;
    out.push_back(centre + Rotate({rx * std::cos(angle), ry * std::sin(angle)}, rotation_rad));
  }
}

}  // namespace microdex
