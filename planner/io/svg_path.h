#pragma once

#include <string_view>
#include <vector>

#include "planner/geometry/vec.h"

namespace microdex::internal {

/// One subpath of SVG path data, flattened: its points in the path's user units (the
/// start point first; a closing point equal to the start is kept as drawn) and
/// whether any piece of it is curved (C S Q T A).
struct FlatSubpath {
  std::vector<Vec2> points;
  bool curved = false;
};

/// The subpaths of SVG path data `d` (SVG 1.1 section 8.3): every command M L H V C S
/// Q T A Z, absolute and relative, with implicit repeats (coordinates after a moveto
/// are linetos), S and T reflecting the previous control point, arcs converted from
/// endpoint to centre form with out-of-range radii scaled up (implementation notes
/// F.6.5-F.6.6). Curves are flattened within `tolerance` user units.
/// @throws std::invalid_argument naming the command and offset of a missing or bad
/// number, or an unknown command.
std::vector<FlatSubpath> ParseSvgPathData(std::string_view d, double tolerance);

}  // namespace microdex::internal
