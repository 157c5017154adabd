#include "planner/trajectory/plan_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "planner/search/gaiting_path.h"

namespace microdex {
namespace {

constexpr double kRadius = 5.0;

// A 40 um square: 160 samples of 1 um, sample j at abscissa j from (-20, -20).
SampledContour Square() {
  ModelParams params;
  params.radius_um = kRadius;
  params.step_um = 1.0;
  return SampledContour(
      Contour::Make(
          {"square", ContourKind::kPolygon, {{-20, -20}, {20, -20}, {20, 20}, {-20, 20}}}),
      params);
}

PlanStep Step(StepAction action, int finger, int t, std::vector<PlanContact> contacts) {
  PlanStep step;
  step.action = action;
  step.finger = finger;
  step.rotation_index = t;
  step.contacts = std::move(contacts);
  return step;
}

TEST(RotationRadTest, IsTheIndexTimesStepOverRadius) {
  const SampledContour sampled = Square();
  EXPECT_NEAR(RotationRad(sampled, 3), 3 * 1.0 / kRadius, 1e-12);
  EXPECT_NEAR(RotationRad(sampled, -2), -2 * 1.0 / kRadius, 1e-12);
}

TEST(FillPlanGeometryTest, FillsCentresInBothFramesAndGaitingPaths) {
  const SampledContour sampled = Square();
  const HandModel hand(HandSpec{}, 3, sampled.contour(), kRadius, {100, 50});
  Plan plan;
  plan.steps = {Step(StepAction::kStart, -1, 0, {{0, 20, 20}, {1, 100, 100}}),
                Step(StepAction::kAdd, 2, 0, {{0, 20, 20}, {1, 100, 100}, {2, 60, 60}}),
                Step(StepAction::kRoll, -1, 1, {{0, 19, 19}, {1, 99, 99}, {2, 59, 59}}),
                Step(StepAction::kRemove, 0, 1, {{1, 99, 99}, {2, 59, 59}})};
  FillPlanGeometry(plan, sampled, hand);
  const PlanStep& roll = plan.steps[2];
  ASSERT_EQ(roll.fingers_object_um.size(), 3u);
  const double theta = 1.0 / kRadius;
  // Sample 59 is on the right edge at (20, -1): centre (25, -1).
  EXPECT_NEAR(Norm(*roll.fingers_object_um[2] - Vec2{25, -1}), 0, 1e-9);
  EXPECT_NEAR(Norm(*roll.fingers_world_um[2] - (Vec2{100, 50} + Rotate({25, -1}, theta))), 0, 1e-9);
  EXPECT_FALSE(plan.steps[3].fingers_object_um[0].has_value());
  EXPECT_FALSE(plan.steps[0].fingers_world_um[2].has_value());
  EXPECT_TRUE(roll.path_world_um.empty());
  // The add goes from home to the contact, the remove from the contact to home.
  const std::vector<Vec2>& add = plan.steps[1].path_world_um;
  ASSERT_FALSE(add.empty());
  EXPECT_NEAR(Norm(add.front() - hand.HomeWorld(2)), 0, 1e-9);
  EXPECT_NEAR(Norm(add.back() - *plan.steps[1].fingers_world_um[2]), 0, 1e-9);
  const std::vector<Vec2>& remove = plan.steps[3].path_world_um;
  ASSERT_FALSE(remove.empty());
  EXPECT_NEAR(Norm(remove.front() - *plan.steps[2].fingers_world_um[0]), 0, 1e-9);
  EXPECT_NEAR(Norm(remove.back() - hand.HomeWorld(0)), 0, 1e-9);
}

TEST(FillPlanGeometryTest, KeepsWhatIsAlreadyFilled) {
  const SampledContour sampled = Square();
  const HandModel hand(HandSpec{}, 2, sampled.contour(), kRadius, {});
  Plan plan;
  plan.steps = {Step(StepAction::kStart, -1, 0, {{0, 20, 20}}),
                Step(StepAction::kAdd, 1, 0, {{0, 20, 20}, {1, 100, 100}})};
  plan.steps[1].path_world_um = {{1, 2}, {3, 4}};
  plan.steps[1].fingers_object_um = {Vec2{7, 7}, std::nullopt};
  plan.steps[1].fingers_world_um = {Vec2{8, 8}, std::nullopt};
  FillPlanGeometry(plan, sampled, hand);
  EXPECT_EQ(plan.steps[1].path_world_um, (std::vector<Vec2>{{1, 2}, {3, 4}}));
  EXPECT_EQ(*plan.steps[1].fingers_world_um[0], (Vec2{8, 8}));
}

TEST(FillPlanGeometryTest, RejectsAContactOutOfRange) {
  const SampledContour sampled = Square();
  const HandModel hand(HandSpec{}, 2, sampled.contour(), kRadius, {});
  Plan plan;
  plan.steps = {Step(StepAction::kStart, -1, 0, {{0, 20, 20}, {2, 30, 30}})};
  try {
    FillPlanGeometry(plan, sampled, hand);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "plan step 0: finger 2 out of range");
  }
}

}  // namespace
}  // namespace microdex
