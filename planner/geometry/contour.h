#pragma once

#include <string>
#include <vector>

#include "planner/geometry/vec.h"

namespace microdex {

/// How a contour's points are to be read (docs/model.md section 1).
enum class ContourKind {
  kPolygon,  ///< the points are the vertices of a polygon; every vertex is a corner
  kCurve,    ///< the points are a dense polyline approximating a smooth boundary
};

/// An object as a user gives it: a name and a closed contour in any frame.
struct ObjectShape {
  std::string name;
  ContourKind kind = ContourKind::kPolygon;
  std::vector<Vec2> points_um;
};

/// Bounds on what an object may be, so that one request cannot exhaust memory.
struct ContourLimits {
  int max_points = 100000;           ///< points of the contour after normalization
  double max_perimeter_um = 100000;  ///< perimeter of the contour
  int max_samples = 20000;           ///< samples that the step may give
};

/// A validated, normalized object contour in the object frame (docs/model.md section 1):
/// coordinates rounded to 0.001 um, duplicates and the closing point dropped,
/// counter-clockwise, origin at the area centroid.
class Contour {
 public:
  /// Normalizes and validates `shape`.
  /// @throws std::invalid_argument naming the bad value: fewer than 3 distinct points,
  /// a non-finite coordinate, a self-intersection, zero area, or too many points or
  /// too long a perimeter for `limits`.
  static Contour Make(const ObjectShape& shape, const ContourLimits& limits = {});

  const std::string& name() const { return name_; }
  ContourKind kind() const { return kind_; }
  /// The vertices, counter-clockwise, in the object frame.
  const std::vector<Vec2>& points() const { return points_; }
  /// The vertices after rounding and orientation, before the centroid shift: the
  /// canonical geometry that a cache key is made of.
  const std::vector<Vec2>& canonical_points() const { return canonical_points_; }
  /// The centroid of the canonical points (the object frame origin, in the input frame).
  Vec2 centroid_input() const { return centroid_input_; }
  double perimeter_um() const { return perimeter_um_; }
  double area_um2() const { return area_um2_; }
  /// L_c: the largest distance from the origin to a contour point.
  double characteristic_length_um() const { return characteristic_length_um_; }
  /// Curvilinear abscissa of vertex `i` (counter-clockwise from vertex 0).
  double vertex_abscissa_um(int i) const { return cumulative_um_[i]; }

  /// Indices of the vertices that are corners: all of them for a polygon, those whose
  /// turning angle exceeds `corner_deg` for a curve.
  std::vector<int> CornerIndices(double corner_deg) const;
  /// The edge `[v_i, v_(i+1))` that holds abscissa `s_um` (taken modulo the perimeter).
  int EdgeAt(double s_um) const;
  /// The point at abscissa `s_um` (modulo the perimeter).
  Vec2 PointAt(double s_um) const;
  /// Unit counter-clockwise tangent of edge `i`.
  Vec2 EdgeTangent(int i) const;
  /// Euclidean distance from `q` to the contour (the boundary, not the region).
  double DistanceTo(Vec2 q) const;
  /// True when `q` lies strictly inside the contour (even-odd rule).
  bool Contains(Vec2 q) const;

 private:
  std::string name_;
  ContourKind kind_ = ContourKind::kPolygon;
  std::vector<Vec2> points_;
  std::vector<Vec2> canonical_points_;
  std::vector<double> cumulative_um_;  // abscissa of each vertex, plus the perimeter at the end
  Vec2 centroid_input_;
  double perimeter_um_ = 0;
  double area_um2_ = 0;
  double characteristic_length_um_ = 0;
};

}  // namespace microdex
