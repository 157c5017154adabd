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

// Verifies that a free move lasts as long as its farthest finger needs at the speed
// (3-4-5: 50 um at 100 um/s is 0.5 s) with every finger free, and never less than
// the minimum duration (a move of nothing still takes it).
TEST(FreeMove, FarthestFingerSetsTheDurationAndAllAreFree) {
  const std::vector<Vec2> from = {{0, 0}, {10, 10}}, to = {{30, 40}, {10, 20}};
  const Trajectory move = FreeMove(from, to, 100.0, 0.1);
  ASSERT_EQ(move.size(), 2u);
  EXPECT_DOUBLE_EQ(move[0].t_s, 0.0);
  EXPECT_DOUBLE_EQ(move[1].t_s, 0.5);
  EXPECT_EQ(move[1].fingers[0].position_um, (Vec2{30, 40}));
  for (const Waypoint& w : move) {
    for (const FingerTarget& f : w.fingers) EXPECT_FALSE(f.engaged);
  }
  EXPECT_DOUBLE_EQ(FreeMove(from, from, 100.0, 0.1)[1].t_s, 0.1);
}

}  // namespace
}  // namespace microdex::device
