#include "device/core/trajectory_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "device/core/simulated_stage.h"
#include "device/core/trajectory_follower.h"

namespace microdex::device {
namespace {

StageLimits TwoFingers() { return {{{{-100, -100}, {100, 100}}, {{-50, -50}, {50, 50}}}, 10.0}; }

// Two fingers moving 5 um in 1 s (5 um/s, half the limit).
Trajectory Good() {
  return {{0.0, {{{0, 0}, true}, {{10, 0}, true}}}, {1.0, {{{5, 0}, true}, {{10, 5}, true}}}};
}

void ExpectRefused(const Trajectory& t, const std::string& reason) {
  const std::optional<std::string> refusal = CheckTrajectory(t, TwoFingers());
  ASSERT_TRUE(refusal.has_value());
  EXPECT_EQ(*refusal, reason);
}

TEST(CheckTrajectory, AcceptsAGoodTrajectory) {
  EXPECT_EQ(CheckTrajectory(Good(), TwoFingers()), std::nullopt);
}

TEST(CheckTrajectory, RefusesAnEmptyTrajectory) {
  ExpectRefused({}, "the trajectory has no waypoints");
}

TEST(CheckTrajectory, RefusesAWrongFingerCount) {
  Trajectory t = Good();
  t[1].fingers.pop_back();
  ExpectRefused(t, "waypoint 1: 1 fingers, the stage has 2");
}

TEST(CheckTrajectory, RefusesNonFiniteValues) {
  Trajectory t = Good();
  t[1].fingers[0].position_um.y = std::numeric_limits<double>::quiet_NaN();
  ExpectRefused(t, "waypoint 1: finger 0 at (5, nan) um is not finite");
  t = Good();
  t[1].t_s = std::numeric_limits<double>::infinity();
  ExpectRefused(t, "waypoint 1: time inf s is not finite");
}

TEST(CheckTrajectory, RefusesTimesThatDoNotIncrease) {
  Trajectory t = Good();
  t[1].t_s = 0.0;
  ExpectRefused(t, "waypoint 1: time 0.000000 s does not follow 0.000000 s of waypoint 0");
}

TEST(CheckTrajectory, RefusesAWaypointOutsideTravel) {
  Trajectory t = Good();
  t[0].fingers[1].position_um = {60, 0};
  t[1].fingers[1].position_um = {60, 5};
  ExpectRefused(t,
                "waypoint 0: finger 1 at x = 60.000 um is outside its travel [-50.000, "
                "50.000] um");
}

TEST(CheckTrajectory, RefusesASegmentAboveTheSpeedLimit) {
  Trajectory t = Good();
  t[1].fingers[1].position_um = {10, 12};  // 12 um in 1 s
  ExpectRefused(t, "waypoint 1: finger 1 moves at 12.000 um/s, above the limit of 10.000 um/s");
}

// Verifies that a refused trajectory moves nothing: the follower does not start and
// the stage stays where it was however long it is updated.
TEST(CheckTrajectory, RefusedTrajectoryMovesNothing) {
  SimulatedStageConfig config;
  config.limits = TwoFingers();
  config.initial_um = {{1, 1}, {2, 2}};
  SimulatedStage stage(config);
  Trajectory t = Good();
  t[1].fingers[0].position_um = {500, 0};
  TrajectoryFollower follower;
  ASSERT_TRUE(follower.StartChecked(t, stage.Limits()).has_value());
  EXPECT_FALSE(follower.running());
  for (int i = 0; i < 100; ++i) follower.Tick(0.01, stage);
  stage.Update(1.0);
  EXPECT_EQ(stage.Read(), (std::vector<Vec2>{{1, 1}, {2, 2}}));
}

}  // namespace
}  // namespace microdex::device
