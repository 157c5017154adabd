#pragma once

#include <optional>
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

/// The default largest distance between a curve of a drawing and the chords that
/// replace it, in um: well under the default sampling step (0.25 um), well above the
/// 0.001 um to which coordinates are rounded.
inline constexpr double kDefaultChordalToleranceUm = 0.01;

/// How a drawing (SVG, DXF) becomes an object.
struct ObjectReadOptions {
  /// Micrometres per drawing unit (an SVG user unit, a DXF drawing unit), over the
  /// units the file states; empty: the file's units (none stated: 1 um per unit).
  std::optional<double> um_per_unit;
  /// The largest distance, in um, between a curve and its chords.
  double chordal_tolerance_um = kDefaultChordalToleranceUm;
};

/// Reads an object file by its extension (case-insensitive): .json (above; a missing
/// name becomes the file stem); .svg and .dxf, the drawing's one closed outline as
/// docs/object-formats.md describes (a `curve` when any piece of it is curved, else a
/// `polygon`, named after the file stem). A drawing's path may end in "#NAME" to pick
/// one outline: the SVG element with id NAME, the DXF layer NAME.
/// @throws std::invalid_argument whose message names the path.
ObjectShape ReadObjectFile(const std::string& path, const ObjectReadOptions& options = {});

/// "builtin:NAME" gives BuiltinObject(NAME); anything else is read by ReadObjectFile.
ObjectShape ResolveObject(const std::string& spec, const ObjectReadOptions& options = {});

/// The object JSON text of `shape`; ParseObjectJson gives `shape` back exactly.
std::string ObjectToJson(const ObjectShape& shape);

}  // namespace microdex
