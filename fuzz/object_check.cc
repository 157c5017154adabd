#include "fuzz/object_check.h"

#include <stdexcept>

#include "planner/geometry/sampling.h"
#include "planner/io/object_warnings.h"
#include "planner/contact/params.h"

namespace microdex::fuzz {

void CheckObject(const ObjectShape& shape) {
  try {
    const Contour contour = Contour::Make(shape);
    const ModelParams params;
    ObjectWarnings(shape.name, contour, params);
    const SampledContour sampled(contour, params);
    if (sampled.size() < 3) __builtin_trap();  // a valid contour has at least 3 samples
  } catch (const std::invalid_argument&) {
    // A refused shape: the message names the bad value (checked by the unit tests).
  }
}

void FuzzDrawing(std::string_view text, DrawingReader read, const std::string& selector) {
  for (const bool selected : {false, true}) {
    ObjectReadOptions options;
    if (selected) options.um_per_unit = 2.5;
    try {
      const internal::DrawingOutline outline = read(text, options, selected ? selector : "");
      ObjectShape shape;
      shape.name = "drawing";
      shape.kind = outline.curved ? ContourKind::kCurve : ContourKind::kPolygon;
      shape.points_um = outline.points_um;
      CheckObject(shape);
    } catch (const std::invalid_argument&) {
    }
  }
}

}  // namespace microdex::fuzz
