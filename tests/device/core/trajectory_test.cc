#include "device/core/trajectory.h"

#include <gtest/gtest.h>

#include <vector>

namespace microdex::device {
namespace {

TrajectoryFrame Frame(double t, std::vector<Vec2> fingers, std::vector<bool> engaged) {
  TrajectoryFrame frame;
  frame.time_s = t;
  frame.fingers_world_um = std::move(fingers);
  frame.engaged = std::move(engaged);
  return frame;
}

TEST(ToStageTrajectory, TimesStartAtZeroAndPositionsAreKept) {
  const std::vector<TrajectoryFrame> frames = {Frame(2.0, {{1, 2}, {3, 4}}, {true, false}),
                                               Frame(2.5, {{1, 3}, {3, 4}}, {true, true})};
  const Trajectory t = ToStageTrajectory(frames);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t[0].t_s, 0.0);
  EXPECT_DOUBLE_EQ(t[1].t_s, 0.5);
  EXPECT_EQ(t[1].fingers[0].position_um, (Vec2{1, 3}));
  EXPECT_FALSE(t[0].fingers[1].engaged);
  EXPECT_TRUE(t[1].fingers[1].engaged);
}

// Verifies that a frame that only changes contacts (no time passes) replaces the
// waypoint at its time, so that times increase strictly.
TEST(ToStageTrajectory, ZeroTimeFrameReplacesTheWaypointAtItsTime) {
  const std::vector<TrajectoryFrame> frames = {
      Frame(0.0, {{0, 0}}, {true}), Frame(0.0, {{0, 0}}, {false}), Frame(1.0, {{5, 0}}, {false})};
  const Trajectory t = ToStageTrajectory(frames);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_FALSE(t[0].fingers[0].engaged);
  EXPECT_DOUBLE_EQ(t[1].t_s, 1.0);
}

TEST(ToStageTrajectory, NoFramesGiveNoWaypoints) { EXPECT_TRUE(ToStageTrajectory({}).empty()); }

}  // namespace
}  // namespace microdex::device
