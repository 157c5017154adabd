#include "device/core/trajectory_follower.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "device/core/simulated_stage.h"

namespace microdex::device {
namespace {

constexpr double kDt = 0.001;

SimulatedStage OneFingerStage(double speed = 1000.0) {
  SimulatedStageConfig config;
  config.limits = {{{{-1000, -1000}, {1000, 1000}}}, speed};
  config.initial_um = {{0, 0}};
  return SimulatedStage(config);
}

// 100 um along x in 1 s, then 100 um along y in 1 s.
Trajectory LShape() {
  return {{0.0, {{{0, 0}, false}}}, {1.0, {{{100, 0}, true}}}, {2.0, {{{100, 100}, true}}}};
}

// A fault-injecting driver: a stage whose drives are jammed (it accepts commands and
// reports its position, but never moves).
class JammedStage : public StageDriver {
 public:
  explicit JammedStage(SimulatedStage stage) : stage_(std::move(stage)) {}
  const StageLimits& Limits() const override { return stage_.Limits(); }
  void Command(std::span<const FingerTarget> setpoints) override { stage_.Command(setpoints); }
  std::vector<Vec2> Read() const override { return stage_.Read(); }
  void Stop() override {
    stage_.Stop();
    ++stops_;
  }
  void Update(double) override {}
  int stops() const { return stops_; }

 private:
  SimulatedStage stage_;
  int stops_ = 0;
};

TEST(TrajectoryFollower, InterpolatesLinearlyBetweenWaypoints) {
  TrajectoryFollower follower;
  follower.Start(LShape());
  EXPECT_EQ(follower.SetpointAt(0.25)[0].position_um, (Vec2{25, 0}));
  EXPECT_EQ(follower.SetpointAt(1.5)[0].position_um, (Vec2{100, 50}));
  EXPECT_EQ(follower.SetpointAt(9.0)[0].position_um, (Vec2{100, 100}));
  EXPECT_FALSE(follower.SetpointAt(0.5)[0].engaged);  // the flags of the waypoint reached
  EXPECT_TRUE(follower.SetpointAt(1.0)[0].engaged);
}

TEST(TrajectoryFollower, FollowsToTheEndAndSucceeds) {
  SimulatedStage stage = OneFingerStage();
  TrajectoryFollower follower;
  follower.Start(LShape());
  int ticks = 0;
  for (; follower.running() && ticks < 10000; ++ticks) {
    follower.Tick(kDt, stage);
    if (ticks == 499) {
      EXPECT_NEAR(follower.progress(), 0.25, 1e-9);
      EXPECT_EQ(follower.current_waypoint(), 0u);
    }
  }
  EXPECT_TRUE(follower.succeeded());
  EXPECT_EQ(follower.current_waypoint(), 2u);
  EXPECT_DOUBLE_EQ(follower.progress(), 1.0);
  EXPECT_NEAR(ticks, 2000, 2);
  EXPECT_NEAR(stage.Read()[0].x, 100, 1e-9);
  EXPECT_NEAR(stage.Read()[0].y, 100, 1e-9);
  // The stage is faster than the setpoint: it reaches each setpoint within a tick.
  EXPECT_LT(follower.max_following_error_um(), 1e-9);
}

// Verifies that a stage slower than the trajectory lags behind by the speed difference
// and stalls once the lag has exceeded the threshold for the timeout.
TEST(TrajectoryFollower, SlowStageStalls) {
  SimulatedStage stage = OneFingerStage(50.0);  // the trajectory asks for 100 um/s
  TrajectoryFollower follower({.stall_error_um = 20, .stall_timeout_s = 0.2});
  follower.Start(LShape());
  while (follower.running()) follower.Tick(kDt, stage);
  ASSERT_TRUE(follower.aborted());
  EXPECT_NE(follower.reason().find("stalled: following error"), std::string::npos)
      << follower.reason();
  // The lag grows at 50 um/s: 20 um at 0.4 s, plus the 0.2 s timeout.
  EXPECT_NEAR(stage.Read()[0].x, 50.0 * 0.6, 0.2);
}

TEST(TrajectoryFollower, JammedStageStallsAndIsStopped) {
  JammedStage stage(OneFingerStage());
  TrajectoryFollower follower({.stall_error_um = 5, .stall_timeout_s = 0.1});
  follower.Start(LShape());
  int ticks = 0;
  while (follower.running()) {
    follower.Tick(kDt, stage);
    ++ticks;
  }
  ASSERT_TRUE(follower.aborted());
  EXPECT_EQ(stage.stops(), 1);
  EXPECT_EQ(stage.Read()[0], (Vec2{0, 0}));
  // 5 um of lag at 100 um/s after 0.05 s, then 0.1 s.
  EXPECT_NEAR(ticks, 150, 2);
}

TEST(TrajectoryFollower, CancelStopsTheStageAtOnce) {
  SimulatedStage stage = OneFingerStage();
  TrajectoryFollower follower;
  follower.Start(LShape());
  for (int i = 0; i < 300; ++i) follower.Tick(kDt, stage);
  follower.Cancel(stage);
  EXPECT_TRUE(follower.aborted());
  EXPECT_EQ(follower.reason(), "cancelled");
  const std::vector<Vec2> at_cancel = stage.Read();
  EXPECT_NEAR(at_cancel[0].x, 30, 1e-9);
  for (int i = 0; i < 300; ++i) {
    follower.Tick(kDt, stage);  // ignored: not running
    stage.Update(kDt);
  }
  EXPECT_EQ(stage.Read(), at_cancel);
}

TEST(TrajectoryFollower, EmptyTrajectoryIsRejected) {
  TrajectoryFollower follower;
  EXPECT_THROW(follower.Start({}), std::invalid_argument);
  EXPECT_EQ(follower.state(), FollowerState::kIdle);
}

}  // namespace
}  // namespace microdex::device
