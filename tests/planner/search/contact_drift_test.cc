#include "planner/search/contact_drift.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "planner/io/builtin_objects.h"

namespace microdex {
namespace {

SampledContour Sampled(const std::string& object, double step_um) {
  ModelParams params = BuiltinScenarioParams(object);
  params.step_um = step_um;
  return SampledContour(Contour::Make(BuiltinObject(object)), params);
}

TEST(ContactDriftTest, PolygonContactsAdvanceExactlyOneStep) {
  for (double step : {1.0, 0.25, 3.0}) {
    const SampledContour sampled = Sampled("polygon", step);
    const ContourCurvature curvature(sampled, 20.0);
    for (int j = 0; j < sampled.size(); ++j) {
      EXPECT_EQ(curvature.RollAdvanceUm(j, sampled.Wrap(j + 1)), sampled.step_um());
      EXPECT_EQ(curvature.RollAdvanceUm(j, sampled.Wrap(j - 1)), sampled.step_um());
    }
  }
}

// The built-in disk: a 720-gon inscribed in a 50 um circle, coordinates rounded.
TEST(ContactDriftTest, DiskCurvatureIsTheInverseRadius) {
  const SampledContour sampled = Sampled("disk", 1.0);
  const ContourCurvature curvature(sampled, 20.0);
  const double length = sampled.contour().perimeter_um();
  EXPECT_NEAR(curvature.Mean(0, length), 2 * std::numbers::pi / length, 1e-12);
  EXPECT_NEAR(curvature.Mean(10, 40), 1.0 / 50, 2e-4);
  // One step truly advances dtheta / (1/R + 1/r), up to the polyline's rounding.
  const double r = sampled.radius_um(), dtheta = sampled.step_um() / r;
  double advanced = 0;
  for (int j = 10; j < 40; ++j) advanced += curvature.RollAdvanceUm(j + 1, j);
  EXPECT_NEAR(advanced / 30, dtheta / (1.0 / 50 + 1 / r), 1e-3);
}

TEST(ContactDriftTest, CurveCornersDoNotCountAsCurvature) {
  // The arbitrary object: a straight 100 um bottom edge (from its first vertex, a
  // corner), then a 50 um bulge tangent to it.
  const SampledContour sampled = Sampled("arbitrary", 1.0);
  const ContourCurvature curvature(sampled, 20.0);
  EXPECT_EQ(curvature.Mean(0.5, 99.5), 0);
  EXPECT_NEAR(curvature.Mean(110, 150), 1.0 / 50, 1e-3);
}

}  // namespace
}  // namespace microdex
