#include "planner/geometry/sampling.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace microdex {
namespace {

// docs/model.md section 2: the sample nearest to abscissa `s_um` along the contour, ties
// going to the lower index.
int NearestSample(double s_um, double step_um, int count) {
  const double x = s_um / step_um;
  const double k = std::floor(x);
  const int nearest = static_cast<int>(x - k > 0.5 ? k + 1 : k);
  return nearest % count;
}

void MarkVertexSamples(const Contour& contour, const SamplingSpec& spec, double step_um,
                       std::vector<Sample>& samples) {
  const int count = static_cast<int>(samples.size());
  const double perimeter = contour.perimeter_um();
  for (int corner : contour.CornerIndices(spec.corner_deg)) {
    const double s_corner = contour.vertex_abscissa_um(corner);
    samples[NearestSample(s_corner, step_um, count)].vertex = true;
    if (spec.corner_clearance_um <= 0) continue;
    for (Sample& sample : samples) {
      double along = std::abs(sample.s_um - s_corner);
      along = std::min(along, perimeter - along);
      if (along <= spec.corner_clearance_um) sample.vertex = true;
    }
  }
}

}  // namespace

SampledContour::SampledContour(Contour contour, const SamplingSpec& spec,
                               const ContourLimits& limits)
    : contour_(std::move(contour)), radius_um_(spec.radius_um) {
  if (!(spec.step_um > 0) || !std::isfinite(spec.step_um)) {
    throw std::invalid_argument(fmt::format("step_um must be positive, got {:g}", spec.step_um));
  }
  if (!(spec.radius_um > 0) || !std::isfinite(spec.radius_um)) {
    throw std::invalid_argument(fmt::format("radius_um must be positive, got {:g}", spec.radius_um));
  }
  const double perimeter = contour_.perimeter_um();
  const double wanted = std::round(perimeter / spec.step_um);
  if (wanted > limits.max_samples) {
    throw std::invalid_argument(fmt::format(
        "step_um {:g} gives {:g} samples on a perimeter of {:g} um, more than the limit of {}",
        spec.step_um, wanted, perimeter, limits.max_samples));
  }
  const int count = std::max(3, static_cast<int>(wanted));
  step_um_ = perimeter / count;  // docs/model.md section 2: d = L / S

  samples_.resize(count);
  for (int j = 0; j < count; ++j) {
    Sample& sample = samples_[j];
    sample.s_um = j * step_um_;
    sample.edge = contour_.EdgeAt(sample.s_um);
    sample.point_um = contour_.PointAt(sample.s_um);
    sample.tangent = contour_.EdgeTangent(sample.edge);
    sample.normal = {sample.tangent.y, -sample.tangent.x};
    sample.centre_um = sample.point_um + radius_um_ * sample.normal;
  }
  MarkVertexSamples(contour_, spec, step_um_, samples_);
  // docs/model.md section 3: the disc must not enter the object (no second contact).
  for (Sample& sample : samples_) {
    sample.admissible = !sample.vertex && !contour_.Contains(sample.centre_um) &&
                        contour_.DistanceTo(sample.centre_um) >= radius_um_ * (1 - 1e-6);
  }
}

}  // namespace microdex
