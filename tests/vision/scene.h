#pragma once

// Scenes for the vision tests: built-in objects with fingers touching them.

#include <string>
#include <vector>

#include "planner/geometry/contour.h"
#include "planner/geometry/pose.h"
#include "planner/io/builtin_objects.h"
#include "vision/pose_tracker.h"

namespace microdex::vision::testing {

/// The normalized built-in object `name`.
inline Contour BuiltinContour(const std::string& name) { return Contour::Make(BuiltinObject(name)); }

/// The tracker's options for `object` (its characteristic length as the template
/// radius) with fingers of radius `finger_radius_um` masked out.
inline TrackerOptions TrackerOptionsFor(const Contour& object, double finger_radius_um) {
  TrackerOptions options;
  options.object_radius_um = object.characteristic_length_um();
  options.finger_radius_um = finger_radius_um;
  return options;
}

/// Stage centres of fingers of radius `radius_um` touching `object` at `pose`, from
/// the outside, at the given fractions of its perimeter.
inline std::vector<Vec2> TouchingFingers(const Contour& object, const Pose2& pose, double radius_um,
                                         const std::vector<double>& perimeter_fractions) {
  std::vector<Vec2> fingers;
  for (double fraction : perimeter_fractions) {
    const double s = fraction * object.perimeter_um();
    const Vec2 t = object.EdgeTangent(object.EdgeAt(s));
    const Vec2 outward{t.y, -t.x};  // right of a counter-clockwise tangent
    fingers.push_back(pose.Apply(object.PointAt(s) + radius_um * outward));
  }
  return fingers;
}

}  // namespace microdex::vision::testing
