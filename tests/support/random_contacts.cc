#include "tests/support/random_contacts.h"

#include <cmath>
#include <numbers>

namespace microdex::test {

ObjectShape RandomStarShape(ContourKind kind, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ObjectShape shape;
  shape.kind = kind;
  if (kind == ContourKind::kPolygon) {
    shape.name = "random_polygon";
    const int n = 5 + static_cast<int>(unit(rng) * 5);
    for (int i = 0; i < n; ++i) {
      const double angle = 2 * std::numbers::pi * (i + 0.8 * unit(rng)) / n;
      shape.points_um.push_back(Rotate({30 + 90 * unit(rng), 0}, angle));
    }
    return shape;
  }
  shape.name = "random_curve";
  constexpr int kHarmonics = 4;
  double amplitude[kHarmonics], phase[kHarmonics];
  for (int h = 0; h < kHarmonics; ++h) {
    amplitude[h] = 12 * unit(rng) / (h + 1);
    phase[h] = 2 * std::numbers::pi * unit(rng);
  }
  const double base = 50 + 20 * unit(rng);
  constexpr int kPoints = 400;
  for (int i = 0; i < kPoints; ++i) {
    const double angle = 2 * std::numbers::pi * i / kPoints;
    double radius = base;
    for (int h = 0; h < kHarmonics; ++h)
      radius += amplitude[h] * std::cos((h + 2) * angle + phase[h]);
    shape.points_um.push_back(Rotate({radius, 0}, angle));
  }
  return shape;
}

std::shared_ptr<const SampledContour> SampledWithSamples(const ObjectShape& shape,
                                                         ModelParams params, int samples) {
  Contour contour = Contour::Make(shape);
  params.step_um = contour.perimeter_um() / samples;
  return std::make_shared<const SampledContour>(std::move(contour), params);
}

std::shared_ptr<const GraspModel> ModelWithSamples(const ObjectShape& shape, ModelParams params,
                                                   int samples) {
  auto sampled = SampledWithSamples(shape, params, samples);
  params.step_um = sampled->step_um();
  return std::make_shared<const GraspModel>(std::move(sampled), params);
}

std::vector<int> RandomAdmissibleSet(const GraspModel& model, int k, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> pick(0, model.samples() - 1);
  std::vector<int> set(k);
  for (int attempt = 0; attempt < 1000; ++attempt) {
    for (int& j : set) j = pick(rng);
    if (model.IsAdmissibleSet(set)) return set;
  }
  return {};
}

Vec3 RandomWrench(double force_uN, double lc_um, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  return {force_uN * unit(rng), force_uN * unit(rng), force_uN * lc_um * unit(rng)};
}

}  // namespace microdex::test
