// The pieces that make figures readable without help: scale bars, wrapped titles,
// the comparison table and the execution figure's input checks.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/contact/grasp_model.h"
#include "planner/figures/execution_figure.h"
#include "planner/io/builtin_objects.h"
#include "planner/maps/lazy_maps.h"
#include "planner/search/planner.h"
#include "planner/trajectory/plan_geometry.h"
#include "planner/figures/plan_comparison.h"
#include "planner/figures/plot_axes.h"
#include "planner/figures/scale_bar.h"

namespace microdex {
namespace {

// A quarter of the view, rounded down to 1, 2 or 5 times a power of ten.
TEST(ScaleBarTest, LengthIsTheLargestRoundValueInAQuarterOfTheView) {
  EXPECT_DOUBLE_EQ(ScaleBarLengthUm(100), 20);   // 25
  EXPECT_DOUBLE_EQ(ScaleBarLengthUm(40), 10);    // 10
  EXPECT_DOUBLE_EQ(ScaleBarLengthUm(7), 1);      // 1.75
  EXPECT_DOUBLE_EQ(ScaleBarLengthUm(300), 50);   // 75
  EXPECT_DOUBLE_EQ(ScaleBarLengthUm(0.9), 0.2);  // 0.225
}

// The font advances 6 px per character at scale 1: 10 characters in 60 px.
TEST(WrapTextTest, BreaksAtSpacesWithinTheWidth) {
  EXPECT_EQ(WrapText("aaaa bbbb cccc", 60, 1), (std::vector<std::string>{"aaaa bbbb", "cccc"}));
  EXPECT_EQ(WrapText("short", 600, 2), (std::vector<std::string>{"short"}));
  EXPECT_EQ(WrapText("averyveryverylongword x", 30, 1),
            (std::vector<std::string>{"averyveryverylongword", "x"}));
  EXPECT_TRUE(WrapText("", 100, 1).empty());
}

TEST(ComparisonTableTest, PadsColumnsToTheirWidestCell) {
  const std::vector<std::array<std::string, 3>> rows = {
      {"", "sticky", "non-sticky"}, {"cost (um)", "8.000", "157.531"}, {"adds", "0", "3"}};
  EXPECT_EQ(ComparisonTableText(rows),
            "           sticky  non-sticky\n"
            "cost (um)  8.000   157.531\n"
            "adds       0       3\n");
}

TEST(ExecutionFigureTest, RefusesATraceWithoutPoses) {
  ExecutionTrace trace;
  trace.planned = {{0, 0, {}}, {1, 10, {}}};
  try {
    ExecutionFigure(trace, "no tracking");
    FAIL() << "accepted a trace without tracked poses";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "an execution figure needs planned and tracked poses, got 2 and 0");
  }
}

// The planned series of a real plan (the built-in polygon's 206 degrees): it starts at
// time 0 and rotation 0, its times never decrease, the object stays in place, and it
// ends at the rotation the planner says the plan reaches (goal index times the step).
TEST(PlannedPosesTest, EndsAtThePlansReachedRotation) {
  const ModelParams params = BuiltinScenarioParams("polygon");
  auto sampled = std::make_shared<const SampledContour>(Contour::Make(BuiltinObject("polygon")), params);
  const HandModel hand(params.hand, params.fingers, sampled->contour(), params.radius_um,
                       params.object_position_um);
  PlanRequest request;
  request.rotate_deg = BuiltinDefaultRotationDeg("polygon");
  Plan plan = PlanRotation(LazyMaps(std::make_shared<const GraspModel>(sampled, params)), hand, request, {});
  ASSERT_EQ(plan.status, PlanStatus::kFound);
  FillPlanGeometry(plan, *sampled, hand);
  const std::vector<TimedPose> poses = PlannedPoses(BuildTrajectory(plan, *sampled, hand));
  ASSERT_GE(poses.size(), 2u);
  EXPECT_EQ(poses.front().time_s, 0.0);
  EXPECT_EQ(poses.front().rotation_deg, 0.0);
  for (size_t i = 1; i < poses.size(); ++i) EXPECT_GE(poses[i].time_s, poses[i - 1].time_s);
  for (const TimedPose& pose : poses) EXPECT_EQ(Norm(pose.position_um), 0.0);
  EXPECT_NEAR(poses.back().rotation_deg, plan.rotation_deg_reached, 1e-9);
  EXPECT_NEAR(plan.rotation_deg_reached, plan.goal_index * plan.rotation_step_deg, 1e-9);
  EXPECT_TRUE(PlannedPoses({}).empty());
}

TEST(ExecutionTitleTest, NamesTheObjectModeAndBothRotations) {
  EXPECT_EQ(ExecutionTitle("arbitrary", 132, "open loop", 131.966, 129.644),
            "arbitrary 132 deg, open loop: planned 131.97 deg, tracked 129.64 deg");
}

}  // namespace
}  // namespace microdex
