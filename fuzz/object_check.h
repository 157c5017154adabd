#pragma once

#include <string>
#include <string_view>

#include "planner/geometry/contour.h"
#include "planner/io/drawing_outline.h"

namespace microdex::fuzz {

/// What the CLI and the server do with an object that a reader returned: validate and
/// normalize it into a contour, sample it at the default step and compute its
/// warnings. An invalid shape may only be refused with std::invalid_argument.
void CheckObject(const ObjectShape& shape);

/// A drawing reader: ReadSvgOutline or ReadDxfOutline.
using DrawingReader = internal::DrawingOutline (*)(std::string_view, const ObjectReadOptions&,
                                                   const std::string&);

/// The body of a drawing reader's target: `read` on `text`, whole and with `selector`
/// and a unit override, then CheckObject on the object that the outline makes (as
/// ReadObjectFile does).
void FuzzDrawing(std::string_view text, DrawingReader read, const std::string& selector);

}  // namespace microdex::fuzz
