#pragma once

#include <string_view>
#include <vector>

#include "planner/geometry/vec.h"

namespace microdex::internal {

/// The outline of the first <polygon points=...> or <path d=...> element of an SVG
/// document (path commands M L H V Z, absolute or relative, one subpath; no transform
/// attribute). Coordinates as written: the caller decides the y axis.
/// @throws std::invalid_argument naming what is missing or not supported.
std::vector<Vec2> ReadSvgOutline(std::string_view svg);

/// The vertices of the first LWPOLYLINE entity of an ASCII DXF file; arcs (non-zero
/// bulges) are not supported.
/// @throws std::invalid_argument naming what is missing or not supported.
std::vector<Vec2> ReadDxfOutline(std::string_view dxf);

}  // namespace microdex::internal
