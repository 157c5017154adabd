#include "planner/experiment/cost_figure.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "planner/figures/png_image.h"

namespace microdex {
namespace {

// A report of one object at two amplitudes: sticky costs 10 and 30 at 45 deg, non-sticky
// 160 at 45 deg; nothing converged at 90 deg.
ExperimentReport SyntheticReport() {
  ExperimentReport report;
  report.layout.objects = {"disk"};
  report.layout.rotations_deg = {45, 90};
  report.layout.trials = 2;
  report.layout.conditions = {Condition::kSticky, Condition::kNonSticky};
  const auto add = [&report](Condition c, double rotation, int trial, PlanStatus status, double cost) {
    TrialRecord r;
    r.object = "disk";
    r.condition = c;
    r.rotation_deg = rotation;
    r.trial = trial;
    r.status = status;
    r.cost_um = cost;
    report.records.push_back(r);
  };
  add(Condition::kSticky, 45, 0, PlanStatus::kFound, 10);
  add(Condition::kNonSticky, 45, 0, PlanStatus::kFound, 160);
  add(Condition::kSticky, 45, 1, PlanStatus::kFound, 30);
  add(Condition::kNonSticky, 45, 1, PlanStatus::kNoPath, 0);
  for (int t = 0; t < 2; ++t) {
    add(Condition::kSticky, 90, t, PlanStatus::kTimeout, 0);
    add(Condition::kNonSticky, 90, t, PlanStatus::kNoPath, 0);
  }
  report.summary = Summarize(report.layout, report.records);
  return report;
}

int CountColour(const RgbImage& image, Rgb colour) {
  int n = 0;
  for (const Rgb& p : image.pixels()) n += p == colour;
  return n;
}

TEST(CostFigureTest, DrawsABoxPerConditionInTheOverlayColours) {
  const Figure figure = CostDistributionFigure(SyntheticReport(), "disk", "costs");
  RgbImage image(figure.width, figure.height);
  PngCanvas canvas(image);
  figure.draw(canvas);
  EXPECT_GT(CountColour(image, {45, 105, 215}), 200);   // the sticky box (10 to 30 um)
  EXPECT_GT(CountColour(image, {245, 200, 25}), 20);    // the legend swatch at least
}

TEST(CostFigureTest, RejectsAnObjectOutsideTheStudy) {
  try {
    CostDistributionFigure(SyntheticReport(), "cube", "costs");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "object 'cube' is not part of the study");
  }
}

}  // namespace
}  // namespace microdex
