#pragma once

#include <string>
#include <string_view>

#include "planner/geometry/contour.h"

namespace microdex {

/// Parses an object JSON (docs/formats.md): {"name": "...", "kind": "polygon",
/// "vertices_um": [[x, y], ...]} or {"name": "...", "kind": "curve", "points_um":
/// [[x, y], ...]}. "name" is optional (empty when absent); "kind" and its list are not.
/// @throws std::invalid_argument naming the unknown key, the value of a wrong type or
/// the missing list. Geometry is checked later, by Contour::Make.
ObjectShape ParseObjectJson(std::string_view text);

/// Reads an object file by its extension (case-insensitive): .json (above; a missing
/// name becomes the file stem); .svg, the first <polygon points=...> or <path d=...>
/// with absolute or relative M L H V Z commands (one subpath, no transform; user units
/// read as um; y negated, since SVG's y axis points down); .dxf, the first LWPOLYLINE
/// (straight segments only). SVG and DXF give a polygon named after the file stem.
/// @throws std::invalid_argument whose message names the path.
ObjectShape ReadObjectFile(const std::string& path);

/// "builtin:NAME" gives BuiltinObject(NAME); anything else is read by ReadObjectFile.
ObjectShape ResolveObject(const std::string& spec);

/// The object JSON text of `shape`; ParseObjectJson gives `shape` back exactly.
std::string ObjectToJson(const ObjectShape& shape);

}  // namespace microdex
