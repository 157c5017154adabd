#pragma once

#include <span>
#include <vector>

#include "planner/geometry/contour.h"
#include "planner/geometry/vec.h"

namespace microdex {

/// The object-frame path of a finger centre of radius `radius_um` while its contact
/// slides along `contour` from abscissa `s_from_um` by `ds_um` (negative: clockwise),
/// as during a roll (docs/model.md sections 6 and 8): the offset curve of the contour, not
/// the chord. Along an edge the centre is `p + r n`; around a convex vertex it turns
/// on a circle of radius r about the vertex (pieces of at most 2 degrees); at a
/// concave vertex it passes through the point where the two edges' offset lines
/// meet. The path starts at the centre of a contact at `s_from_um` and ends at that
/// of `s_from_um + ds_um` as `Sample::centre_um` defines them (the edge that starts
/// at a vertex holds it).
std::vector<Vec2> RollingCentrePath(const Contour& contour, double radius_um, double s_from_um,
                                    double ds_um);

/// The point at fraction `f` (clamped to [0, 1]) of the length of the polyline
/// `path` (not empty).
Vec2 PointAtLengthFraction(std::span<const Vec2> path, double f);

}  // namespace microdex
