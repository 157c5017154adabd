#pragma once

#include <vector>

#include "planner/geometry/sampling.h"

namespace microdex {

/// The turning of the contour between abscissas, from its polyline: the turning angle
/// at each smooth vertex (not a corner for `corner_deg`), positive where convex.
/// Corners (every vertex of a polygon) count zero, since no contact sits on one, so a
/// straight edge has no curvature at all. Summed over an interval, vertex rounding
/// errors cancel, so it is accurate where a per-vertex curvature would be noisy.
class ContourCurvature {
 public:
  ContourCurvature(const SampledContour& sampled, double corner_deg);

  /// The mean curvature (1/um) over abscissas (a, b], 0 <= a < b <= L.
  double Mean(double a_um, double b_um) const;

  /// How far a contact truly moves along the contour in the rolling step from sample
  /// `from` to the adjacent sample `to` (docs/model.md section 6): dtheta / (kappa + 1/r),
  /// with kappa the mean curvature between them and dtheta = d / r. The model moves it
  /// by d; the difference is the drift that plans report.
  double RollAdvanceUm(int from, int to) const;

 private:
  // Smooth turning of the vertices with abscissa in (0, x]; vertex 0 counts at L.
  double TurningUpTo(double x_um) const;

  const SampledContour& sampled_;
  std::vector<double> abscissa_um_;  // of vertices 1 .. n-1, then L (vertex 0)
  std::vector<double> cumulative_;   // turning of the vertices up to each of those
};

}  // namespace microdex
