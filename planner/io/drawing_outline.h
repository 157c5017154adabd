#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "planner/geometry/vec.h"
#include "planner/io/object_file.h"

namespace microdex::internal {

/// The outline that a drawing (SVG or DXF) gives: its points in micrometres, in the
/// drawing's orientation with y up, and whether any piece of it was a curve (which
/// makes the object a `curve`, else a `polygon`).
struct DrawingOutline {
  std::vector<Vec2> points_um;
  bool curved = false;
};

/// A closed outline that a drawing offers, and the words that name it in a message
/// ("<path id=\"body\">", "LWPOLYLINE on layer CUT").
struct OutlineCandidate {
  std::string description;
  DrawingOutline outline;
};

/// The one candidate that encloses an area (degenerate ones, such as a construction
/// line drawn as a path, are dropped).
/// @throws std::invalid_argument saying that `drawing` ("svg", "dxf") has no closed
/// outline, or listing the candidates (with their sizes) when there are several,
/// with `how_to_select` telling the user how to pick one.
DrawingOutline SelectOutline(std::vector<OutlineCandidate> candidates, std::string_view drawing,
                             std::string_view how_to_select);

/// The outline of an SVG document (docs/object-formats.md): the one visible closed
/// shape (<path> subpath, <polygon>, <polyline>, <rect>, <circle>, <ellipse>) outside
/// <defs>, <clipPath>, <mask>, <symbol>, <marker>, <pattern> and <text>, under every
/// transform, in the document's physical units (or options.um_per_unit per user unit),
/// y negated since SVG's y axis points down. `selector`, when not empty, keeps only the
/// element with that id and its descendants.
/// @throws std::invalid_argument naming the bad element, attribute or value.
DrawingOutline ReadSvgOutline(std::string_view svg, const ObjectReadOptions& options,
                              const std::string& selector);

/// The outline of an ASCII DXF file (docs/object-formats.md): the one closed loop of
/// its ENTITIES section, an LWPOLYLINE or POLYLINE (bulges as arcs), a CIRCLE, or LINE
/// and ARC entities joined end to end; in $INSUNITS (or options.um_per_unit per drawing
/// unit). `selector`, when not empty, keeps only the entities of that layer.
/// @throws std::invalid_argument naming the bad group, value and line.
DrawingOutline ReadDxfOutline(std::string_view dxf, const ObjectReadOptions& options,
                              const std::string& selector);

}  // namespace microdex::internal
