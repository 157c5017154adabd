#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "planner/geometry/vec.h"

namespace microdex::internal {

/// The first pair of edges (i < j) of the closed polygon `points` that intersect,
/// where edge i is [points[i], points[i+1]]: non-adjacent edges that touch or cross,
/// or adjacent edges that fold back onto each other. Uses a uniform grid of buckets,
/// so the cost is near linear for contours without long overlapping edges.
std::optional<std::pair<int, int>> FindSelfIntersection(const std::vector<Vec2>& points);

}  // namespace microdex::internal
