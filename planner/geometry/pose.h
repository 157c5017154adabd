#pragma once

#include "planner/geometry/vec.h"

namespace microdex {

/// A rigid placement of the plane: rotate by `theta_rad` (counter-clockwise), then
/// translate by `position_um`. Maps object-frame points into the world (or stage) frame.
struct Pose2 {
  Vec2 position_um;
  double theta_rad = 0.0;

  /// The world point of object-frame point `p`.
  Vec2 Apply(Vec2 p) const { return position_um + Rotate(p, theta_rad); }
  /// The object-frame point of world point `q` (the inverse of Apply).
  Vec2 ApplyInverse(Vec2 q) const { return Rotate(q - position_um, -theta_rad); }
};

}  // namespace microdex
