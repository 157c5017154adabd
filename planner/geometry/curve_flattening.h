#pragma once

#include <vector>

#include "planner/geometry/vec.h"

namespace microdex {

/// Curves flattened to polylines whose chords lie within a stated tolerance of the
/// curve: no point of the curve is farther than `tolerance` from the polyline. Each
/// function appends the points after the curve's start point (which the caller has
/// already appended) up to and including its end point, so that consecutive pieces
/// join without a duplicate.
///
/// Every function bounds its output: it throws std::invalid_argument naming the chord
/// count when a curve would need more than kMaxChordsPerCurve chords (a curve far
/// larger than its tolerance, as hostile input gives), and when `tolerance` is not a
/// positive finite number.
inline constexpr int kMaxChordsPerCurve = 100000;

/// A quadratic Bezier curve p0 p1 p2 at uniform parameters, as many chords as Wang's
/// bound n = ceil(sqrt(|p0 - 2 p1 + p2| / (4 tolerance))) asks for.
void AppendQuadraticBezier(Vec2 p0, Vec2 p1, Vec2 p2, double tolerance, std::vector<Vec2>& out);

/// A cubic Bezier curve p0 p1 p2 p3 at uniform parameters, as many chords as Wang's
/// bound n = ceil(sqrt(3 M / (4 tolerance))) asks for, M the larger of
/// |p0 - 2 p1 + p2| and |p1 - 2 p2 + p3|.
void AppendCubicBezier(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, double tolerance,
                       std::vector<Vec2>& out);

/// An arc of the ellipse centred at `centre` with semi-axes `rx`, `ry` (the x axis
/// rotated by `rotation_rad`), from parametric angle `start_rad` through `sweep_rad`
/// (positive: from the ellipse's x axis towards its y axis). Chords of equal parametric
/// angle, each at most 4 asin(sqrt(tolerance / (2 max(rx, ry)))), which bounds the distance
/// to the curve by `tolerance` (the ellipse is a linear image of a circle whose largest
/// stretch is max(rx, ry)); at least one chord per quarter turn.
void AppendEllipticalArc(Vec2 centre, double rx, double ry, double rotation_rad, double start_rad,
                         double sweep_rad, double tolerance, std::vector<Vec2>& out);

}  // namespace microdex
