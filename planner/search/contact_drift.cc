#include "planner/search/contact_drift.h"

#include <algorithm>
#include <cmath>

namespace microdex {

ContourCurvature::ContourCurvature(const SampledContour& sampled, double corner_deg)
    : sampled_(sampled) {
  const Contour& contour = sampled.contour();
  const int n = static_cast<int>(contour.points().size());
  std::vector<bool> corner(n, false);
  for (int i : contour.CornerIndices(corner_deg)) corner[i] = true;
  double total = 0;
  for (int k = 1; k <= n; ++k) {
    const int i = k % n;  // vertex 0 last, at abscissa L
    if (!corner[i]) {
      const Vec2 before = contour.EdgeTangent((i + n - 1) % n), after = contour.EdgeTangent(i);
      total += std::atan2(Cross(before, after), Dot(before, after));
    }
    abscissa_um_.push_back(i == 0 ? contour.perimeter_um() : contour.vertex_abscissa_um(i));
    cumulative_.push_back(total);
  }
}

double ContourCurvature::TurningUpTo(double x_um) const {
  const auto end = std::upper_bound(abscissa_um_.begin(), abscissa_um_.end(), x_um);
  return end == abscissa_um_.begin() ? 0.0 : cumulative_[end - abscissa_um_.begin() - 1];
}

double ContourCurvature::Mean(double a_um, double b_um) const {
  return (TurningUpTo(b_um) - TurningUpTo(a_um)) / (b_um - a_um);
}

double ContourCurvature::RollAdvanceUm(int from, int to) const {
  const double length = sampled_.contour().perimeter_um();
  // The step covers (s_lo, s_hi], where sample 0 as the upper end sits at L.
  const int lo = sampled_.Wrap(to - from) == 1 ? from : to;
  const int hi = sampled_.Wrap(lo + 1);
  const double s_lo = sampled_.sample(lo).s_um;
  const double s_hi = hi == 0 ? length : sampled_.sample(hi).s_um;
  const double r = sampled_.radius_um();
  const double denominator = Mean(s_lo, s_hi) + 1 / r;
  // A concavity tighter than the finger holds no admissible contact; guard anyway.
  return denominator > 1e-12 ? sampled_.step_um() / r / denominator : sampled_.step_um();
}

}  // namespace microdex
