#include "planner/trajectory/closed_loop.h"

#include <gtest/gtest.h>

#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include "planner/io/builtin_objects.h"
#include "planner/trajectory/plan_geometry.h"

namespace microdex {
namespace {

constexpr double kRadius = 5.0;

// The 200 um square (vertex 0 at (-100, -100), counter-clockwise), step 1 um: 800
// samples, a rotation step of d / r = 0.2 rad.
SampledContour Square() {
  ModelParams params;
  params.radius_um = kRadius;
  params.step_um = 1.0;
  return SampledContour(Contour::Make(BuiltinObject("square200")), params);
}

HandModel Hand(const SampledContour& sampled) {
  return HandModel(HandSpec{}, 3, sampled.contour(), kRadius, {0, 0});
}

PlanStep Step(const SampledContour& sampled, StepAction action, int finger, int t,
              const std::vector<std::pair<int, int>>& contacts) {
  PlanStep step;
  step.action = action;
  step.finger = finger;
  step.rotation_index = t;
  for (const auto& [f, j] : contacts) step.contacts.push_back({f, j, sampled.sample(j).s_um});
  return step;
}

// Fingers 0 and 1 mid-way along the bottom (sample 100) and top (sample 500) edges,
// one roll (t 0 -> 1: contacts j -> j - 1), then finger 2 is added on the right edge.
Plan SquarePlan(const SampledContour& sampled) {
  Plan plan;
  plan.status = PlanStatus::kFound;
  plan.steps = {Step(sampled, StepAction::kStart, -1, 0, {{0, 100}, {1, 500}}),
                Step(sampled, StepAction::kRoll, -1, 1, {{0, 99}, {1, 499}}),
                Step(sampled, StepAction::kAdd, 2, 1, {{0, 99}, {1, 499}, {2, 300}})};
  FillPlanGeometry(plan, sampled, Hand(sampled));
  return plan;
}

// The centre of a finger touching the bottom (s in [0, 200]) or top (s in [400, 600])
// edge at abscissa s, object frame.
Vec2 BottomCentre(double s) { return {-100 + s, -100 - kRadius}; }
Vec2 TopCentre(double s) { return {100 - (s - 400), 100 + kRadius}; }

void ExpectNear(Vec2 a, Vec2 b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
}

TEST(StepFrames, SplitsATrajectoryByStep) {
  const SampledContour sampled = Square();
  const std::vector<TrajectoryFrame> frames =
      BuildTrajectory(SquarePlan(sampled), sampled, Hand(sampled));
  std::size_t total = 0;
  for (int k = 0; k < 3; ++k) {
    const std::vector<TrajectoryFrame> part = StepFrames(frames, k);
    ASSERT_FALSE(part.empty());
    EXPECT_EQ(part.front().time_s, frames[total].time_s);
    for (const TrajectoryFrame& f : part) EXPECT_EQ(f.step, k);
    total += part.size();
  }
  EXPECT_EQ(total, frames.size());
}

// Verifies that with the object where the plan says, the corrected roll is the
// planned one: on an edge exact rolling moves the contact by r dtheta, as the plan does.
TEST(CorrectedStepFrames, MeasuredAsPlannedGivesThePlannedRoll) {
  const SampledContour sampled = Square();
  const HandModel hand = Hand(sampled);
  const Plan plan = SquarePlan(sampled);
  const std::vector<TrajectoryFrame> planned = BuildTrajectory(plan, sampled, hand);
  const std::vector<TrajectoryFrame> step = StepFrames(planned, 1);
  const std::vector<TrajectoryFrame> corrected = CorrectedStepFrames(
      plan, sampled, hand, 1, {{0, 0}, 0.0}, StepFrames(planned, 0).back().fingers_world_um);
  EXPECT_NEAR(corrected.back().theta_rad, 0.2, 1e-12);
  for (int f = 0; f < 3; ++f) {
    ExpectNear(corrected.back().fingers_world_um[f], step.back().fingers_world_um[f], 1e-9);
  }
  EXPECT_NEAR(corrected.back().time_s - corrected.front().time_s,
              step.back().time_s - StepFrames(planned, 0).back().time_s, 1e-9);
}

// The object is measured 0.05 rad short of the step's start and displaced by (3, -2):
// the fingers sit where rolling has brought them (contacts r * 0.05 back along the
// edges). The corrected roll turns by the 0.25 rad missing, the contacts travel
// r * 0.25 = 1.25 um and end at the planned samples 99 and 499, placed at the measured
// position and the planned rotation.
TEST(CorrectedStepFrames, RollsTheMissingRotationFromTheMeasuredPose) {
  const SampledContour sampled = Square();
  const HandModel hand = Hand(sampled);
  const Plan plan = SquarePlan(sampled);
  const Pose2 measured{{3, -2}, -0.05};
  const std::vector<Vec2> fingers{measured.Apply(BottomCentre(100 + kRadius * 0.05)),
                                  measured.Apply(TopCentre(500 + kRadius * 0.05)),
                                  hand.HomeWorld(2)};
  const std::vector<TrajectoryFrame> frames =
      CorrectedStepFrames(plan, sampled, hand, 1, measured, fingers);
  ASSERT_GE(frames.size(), 2u);
  EXPECT_EQ(frames.front().fingers_world_um, fingers);
  EXPECT_DOUBLE_EQ(frames.front().time_s, 0.0);
  const Pose2 end{{3, -2}, 0.2};
  EXPECT_NEAR(frames.back().theta_rad, 0.2, 1e-12);
  ExpectNear(frames.back().fingers_world_um[0], end.Apply(BottomCentre(99)), 1e-6);
  ExpectNear(frames.back().fingers_world_um[1], end.Apply(TopCentre(499)), 1e-6);
  EXPECT_EQ(frames.back().fingers_world_um[2], hand.HomeWorld(2));
  // Object-frame travel of finger 0 over the step.
  double travel = 0;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    const Pose2 a{{3, -2}, frames[i - 1].theta_rad}, b{{3, -2}, frames[i].theta_rad};
    travel += Norm(b.ApplyInverse(frames[i].fingers_world_um[0]) -
                   a.ApplyInverse(frames[i - 1].fingers_world_um[0]));
  }
  EXPECT_NEAR(travel, kRadius * 0.25, 1e-6);
}

// Verifies that a gaiting step follows the measured pose at its contact end only.
TEST(CorrectedStepFrames, GaitingPathFollowsTheMeasuredPoseAtTheContact) {
  const SampledContour sampled = Square();
  const HandModel hand = Hand(sampled);
  const Plan plan = SquarePlan(sampled);
  const PlanStep& add = plan.steps[2];
  const Pose2 measured{{1.5, 0.5}, 0.2};  // the planned rotation, shifted
  const std::vector<Vec2> fingers{measured.Apply(BottomCentre(99)), measured.Apply(TopCentre(499)),
                                  hand.HomeWorld(2)};
  const std::vector<TrajectoryFrame> frames =
      CorrectedStepFrames(plan, sampled, hand, 2, measured, fingers);
  ASSERT_EQ(frames.size(), add.path_world_um.size() + 1);
  ExpectNear(frames[1].fingers_world_um[2], add.path_world_um.front(), 1e-12);  // home end
  ExpectNear(frames.back().fingers_world_um[2], add.path_world_um.back() + Vec2{1.5, 0.5}, 1e-9);
  EXPECT_TRUE(frames.back().engaged[2]);
  EXPECT_FALSE(frames[frames.size() - 2].engaged[2]);
}

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// Verifies that the plan's last roll (0 -> 0.2 rad) ends at a requested 0.15 rad
// it overshoots, that the add after it has no roll end, and that a request beyond
// the planned end (or behind the roll's start) keeps the planned end: never extended.
TEST(ClosedLoopRollEndRad, ShortensTheLastRollToTheRequestedRotationOnly) {
  const SampledContour sampled = Square();
  Plan plan = SquarePlan(sampled);
  plan.rotation_deg_requested = 0.15 * kDegPerRad;
  EXPECT_NEAR(*ClosedLoopRollEndRad(plan, sampled, 1), 0.15, 1e-12);
  EXPECT_EQ(ClosedLoopRollEndRad(plan, sampled, 2), std::nullopt);
  plan.rotation_deg_requested = 0.2 * kDegPerRad;
  EXPECT_NEAR(*ClosedLoopRollEndRad(plan, sampled, 1), 0.2, 1e-12);
  for (double beyond : {0.25, -0.05}) {
    plan.rotation_deg_requested = beyond * kDegPerRad;
    EXPECT_NEAR(*ClosedLoopRollEndRad(plan, sampled, 1), 0.2, 1e-12) << beyond;
  }
}

// Verifies that only the LAST roll is shortened: with a second roll (0.2 -> 0.4 rad)
// after the first, a request of 0.15 rad leaves both at their planned ends (the
// request is not between 0.2 and 0.4), and 0.3 rad shortens the second only.
TEST(ClosedLoopRollEndRad, OnlyTheLastRollIsShortened) {
  const SampledContour sampled = Square();
  Plan plan = SquarePlan(sampled);
  plan.steps.insert(plan.steps.begin() + 2,
                    Step(sampled, StepAction::kRoll, -1, 2, {{0, 98}, {1, 498}}));
  plan.steps.back().rotation_index = 2;
  plan.rotation_deg_requested = 0.15 * kDegPerRad;
  EXPECT_NEAR(*ClosedLoopRollEndRad(plan, sampled, 1), 0.2, 1e-12);
  EXPECT_NEAR(*ClosedLoopRollEndRad(plan, sampled, 2), 0.4, 1e-12);
  plan.rotation_deg_requested = 0.3 * kDegPerRad;
  EXPECT_NEAR(*ClosedLoopRollEndRad(plan, sampled, 1), 0.2, 1e-12);
  EXPECT_NEAR(*ClosedLoopRollEndRad(plan, sampled, 2), 0.3, 1e-12);
}

// The roll from the planned start pose, told to end at 0.15 rad of its planned 0.2:
// the object turns to 0.15 rad and each contact travels r * 0.15 = 0.75 um along its
// edge (from samples 100 and 500 towards 99 and 499), stopping short of the planned
// samples.
TEST(CorrectedStepFrames, ShortenedRollEndsAtTheTargetRotation) {
  const SampledContour sampled = Square();
  const HandModel hand = Hand(sampled);
  const Plan plan = SquarePlan(sampled);
  const std::vector<Vec2> fingers{BottomCentre(100), TopCentre(500), hand.HomeWorld(2)};
  const std::vector<TrajectoryFrame> frames =
      CorrectedStepFrames(plan, sampled, hand, 1, {{0, 0}, 0.0}, fingers, {}, 0.15);
  EXPECT_NEAR(frames.back().theta_rad, 0.15, 1e-12);
  const Pose2 end{{0, 0}, 0.15};
  ExpectNear(frames.back().fingers_world_um[0], end.Apply(BottomCentre(100 - kRadius * 0.15)),
             1e-6);
  ExpectNear(frames.back().fingers_world_um[1], end.Apply(TopCentre(500 - kRadius * 0.15)), 1e-6);
}

// Verifies that a target past the roll's planned end (an uncertified grasp) or for a
// gaiting step is refused, naming it.
TEST(CorrectedStepFrames, RefusesATargetOutsideTheRoll) {
  const SampledContour sampled = Square();
  const HandModel hand = Hand(sampled);
  const Plan plan = SquarePlan(sampled);
  const std::vector<Vec2> fingers{BottomCentre(100), TopCentre(500), hand.HomeWorld(2)};
  try {
    CorrectedStepFrames(plan, sampled, hand, 1, {{0, 0}, 0.0}, fingers, {}, 0.25);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "plan step 1: target rotation 0.25 rad is outside the roll's planned span "
                 "(ends at 0.2 rad)");
  }
  try {
    CorrectedStepFrames(plan, sampled, hand, 2, {{0, 0}, 0.2}, fingers, {}, 0.2);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "plan step 2: a target rotation is for a roll only");
  }
}

TEST(CorrectedStepFrames, RejectsBadInputNamingIt) {
  const SampledContour sampled = Square();
  const HandModel hand = Hand(sampled);
  const Plan plan = SquarePlan(sampled);
  const std::vector<Vec2> fingers(3);
  try {
    CorrectedStepFrames(plan, sampled, hand, 3, {}, fingers);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "plan step 3 is out of range [1, 3)");
  }
  try {
    CorrectedStepFrames(plan, sampled, hand, 1, {}, std::vector<Vec2>(2));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "plan step 1: 2 start finger positions for a hand of 3");
  }
}

}  // namespace
}  // namespace microdex
