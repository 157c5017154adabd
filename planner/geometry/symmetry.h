#pragma once

#include <string>

#include "planner/geometry/contour.h"

namespace microdex {

/// The rotations that map an outline onto itself, about its object-frame origin (the
/// area centroid): a camera that sees only the outline measures a rotation modulo
/// `period_rad()`.
struct RotationalSymmetry {
  /// 1: none (the outline fixes the rotation); n > 1: the outline repeats every
  /// 360/n degrees; 0: every rotation (a disk).
  int order = 1;

  bool continuous() const { return order == 0; }
  /// The rotation that the outline repeats after, radians (0 when continuous).
  double period_rad() const;
  /// `theta_rad` reduced to [-period / 2, period / 2) (0 when continuous).
  double Reduce(double theta_rad) const;
  /// The rotation of `theta_rad` that is closest to `reference_rad` among those the
  /// outline cannot tell apart (`reference_rad` itself when continuous).
  double Nearest(double theta_rad, double reference_rad) const;
  /// "none", "every rotation" or "modulo 90 deg", for messages.
  std::string Describe() const;
};

/// The symmetry of `contour`: the largest order n <= `max_order` such that the outline
/// rotated by 360/n degrees lies within `tolerance_fraction` of its characteristic
/// length from itself (tested on its vertices and edge midpoints), or 0 when two
/// rotations unrelated to any small order (7.3 and 31.9 degrees) also map it onto
/// itself (a disk, whose polyline is symmetric only up to that tolerance).
RotationalSymmetry SymmetryOf(const Contour& contour, int max_order = 36,
                              double tolerance_fraction = 5e-3);

}  // namespace microdex
