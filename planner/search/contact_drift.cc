#include "planner/search/contact_drift.h"

#include <algorithm>
#include <cmath>

namespace microdex {
namespace {

// The signed turning angle of the contour at vertex i (counter-clockwise positive).
double TurningAt(const Contour& contour, int i) {
  const int n = static_cast<int>(contour.points().size());
  const Vec2 before = contour.EdgeTangent((i + n - 1) % n);
  const Vec2 after = contour.EdgeTangent(i);
  return std::atan2(Cross(before, after), Dot(before, after));
}

// The turning of the vertices with abscissa in (lo, hi], 0 <= lo <= hi <= L.
double TurningIn(const Contour& contour, double lo_um, double hi_um) {
  const int n = static_cast<int>(contour.points().size());
  int i = 0;
  // First vertex with abscissa > lo, by bisection (abscissas increase with i).
  for (int count = n; count > 0;) {
    const int half = count / 2;
    if (contour.vertex_abscissa_um(i + half) <= lo_um) {
      i += half + 1;
      count -= half + 1;
    } else {
      count = half;
    }
  }
  double turning = 0;
  for (; i < n && contour.vertex_abscissa_um(i) <= hi_um; ++i) turning += TurningAt(contour, i);
  return turning;
}

}  // namespace

double SampleCurvature(const SampledContour& sampled, int j) {
  const Contour& contour = sampled.contour();
  const double length = contour.perimeter_um();
  const double d = sampled.step_um();
  const double lo = sampled.sample(j).s_um - d / 2;
  const double hi = sampled.sample(j).s_um + d / 2;
  // The window taken modulo L: vertex 0 sits at abscissa 0, equivalently at L.
  double turning;
  if (lo < 0) {
    turning = TurningIn(contour, lo + length, length) + TurningIn(contour, -1, hi);
  } else if (hi >= length) {
    turning = TurningIn(contour, lo, length) + TurningIn(contour, -1, hi - length);
  } else {
    turning = TurningIn(contour, lo, hi);
  }
  return turning / d;
}

double RollAdvanceUm(const SampledContour& sampled, int j) {
  const double r = sampled.radius_um();
  const double dtheta = sampled.step_um() / r;
  const double denominator = SampleCurvature(sampled, j) + 1 / r;
  // A concavity tighter than the finger cannot hold an admissible contact; guard the
  // estimate anyway.
  return denominator > 1e-12 ? dtheta / denominator : sampled.step_um();
}

}  // namespace microdex
