#include "device/core/simulated_stage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "planner/io/builtin_objects.h"

namespace microdex::device {
namespace {

SimulatedStageConfig Config() {
  SimulatedStageConfig config;
  config.limits = {{{{-100, -100}, {100, 100}}, {{-100, -100}, {100, 100}}}, 50.0};
  config.initial_um = {{0, 0}, {10, 10}};
  config.calibration_scale_error = 0;
  config.calibration_rotation_deg = 0;
  return config;
}

std::vector<FingerTarget> Targets(Vec2 a, Vec2 b) { return {{a, true}, {b, false}}; }

TEST(SimulatedStage, MovesNoFasterThanItsSpeedLimit) {
  SimulatedStage stage(Config());
  stage.Command(Targets({30, 0}, {10, 10}));
  stage.Update(0.1);  // 5 um per axis at most
  EXPECT_NEAR(stage.Read()[0].x, 5.0, 1e-12);
  for (int i = 0; i < 10; ++i) stage.Update(0.1);
  EXPECT_NEAR(stage.Read()[0].x, 30.0, 1e-12);
  EXPECT_EQ(stage.Read()[1], (Vec2{10, 10}));
  EXPECT_EQ(stage.Engaged(), (std::vector<bool>{true, false}));
}

TEST(SimulatedStage, StaysInsideItsTravel) {
  SimulatedStage stage(Config());
  stage.Command(Targets({500, -500}, {10, 10}));
  for (int i = 0; i < 100; ++i) stage.Update(0.1);
  EXPECT_EQ(stage.Read()[0], (Vec2{100, -100}));
}

TEST(SimulatedStage, StopHaltsAtOnceAndHolds) {
  SimulatedStage stage(Config());
  stage.Command(Targets({80, 80}, {-80, -80}));
  stage.Update(0.5);
  stage.Stop();
  const std::vector<Vec2> stopped = stage.Read();
  EXPECT_NEAR(stopped[0].x, 25.0, 1e-12);
  for (int i = 0; i < 100; ++i) stage.Update(0.1);
  EXPECT_EQ(stage.Read(), stopped);
}

// Verifies the dead band: approaching the same setpoint from below and from above
// lands backlash_um apart, whatever the distance travelled.
TEST(SimulatedStage, BacklashSeparatesApproachesFromBothSides) {
  SimulatedStageConfig config = Config();
  config.backlash_um = 2.0;
  SimulatedStage stage(config);
  double sum_from_below = 0, sum_from_above = 0;
  const int n = 20;
  for (int i = 0; i < n; ++i) {
    const double excursion = 10.0 + i;
    for (const double start : {-excursion, excursion}) {
      stage.Command(Targets({start, 0}, {10, 10}));
      for (int k = 0; k < 100; ++k) stage.Update(0.1);
      stage.Command(Targets({0, 0}, {10, 10}));
      for (int k = 0; k < 100; ++k) stage.Update(0.1);
      (start < 0 ? sum_from_below : sum_from_above) += stage.Read()[0].x;
    }
  }
  EXPECT_NEAR(sum_from_above / n - sum_from_below / n, 2.0, 1e-9);
}

// Verifies the landing scatter: its sample standard deviation over many moves matches
// repeatability_um (chi-square: 4000 samples give a relative sd of about 1.1 %).
TEST(SimulatedStage, RepeatabilityScattersLandingsWithTheConfiguredSd) {
  SimulatedStageConfig config = Config();
  config.repeatability_um = 1.5;
  config.seed = 7;
  SimulatedStage stage(config);
  std::vector<double> x, y;
  for (int i = 0; i < 2000; ++i) {
    stage.Command(Targets({i % 2 == 0 ? 50.0 : -50.0, 0}, {10, 10}));
    for (int k = 0; k < 30; ++k) stage.Update(0.1);
    if (i % 2 == 0) {
      x.push_back(stage.Read()[0].x - 50.0);
      y.push_back(stage.Read()[0].y);
    }
  }
  double sum = 0, sum2 = 0;
  for (const std::vector<double>* v : {&x, &y}) {
    for (double e : *v) {
      sum += e;
      sum2 += e * e;
    }
  }
  const double n = 2.0 * x.size();
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4 * 1.5 / std::sqrt(n));
  EXPECT_NEAR(sd, 1.5, 1.5 * 0.05);
}

TEST(SimulatedStage, HoldingASetpointDrawsNoNewScatter) {
  SimulatedStageConfig config = Config();
  config.repeatability_um = 1.5;
  SimulatedStage stage(config);
  stage.Command(Targets({20, 0}, {10, 10}));
  for (int k = 0; k < 30; ++k) stage.Update(0.1);
  const std::vector<Vec2> landed = stage.Read();
  for (int k = 0; k < 30; ++k) {
    stage.Command(Targets({20, 0}, {10, 10}));
    stage.Update(0.1);
  }
  EXPECT_EQ(stage.Read(), landed);
}

TEST(SimulatedStage, TrueCentresCarryTheCalibrationError) {
  SimulatedStageConfig config = Config();
  config.calibration_scale_error = 0.005;
  config.calibration_rotation_deg = 0.2;
  const SimulatedStage stage(config);
  const double angle = 0.2 * std::numbers::pi / 180.0;
  const Vec2 world = stage.TrueFingerCentres()[1];
  EXPECT_NEAR(world.x, 1.005 * (10 * std::cos(angle) - 10 * std::sin(angle)), 1e-12);
  EXPECT_NEAR(world.y, 1.005 * (10 * std::sin(angle) + 10 * std::cos(angle)), 1e-12);
  // WorldToStage undoes it.
  const Pose2 back = stage.WorldToStage({world, 1.0});
  EXPECT_NEAR(back.position_um.x, 10, 1e-12);
  EXPECT_NEAR(back.position_um.y, 10, 1e-12);
  EXPECT_NEAR(back.theta_rad, 1.0 - angle, 1e-15);
}

TEST(SimulatedStage, RejectsBadConfigurations) {
  SimulatedStageConfig config = Config();
  config.limits.max_speed_um_per_s = 0;
  EXPECT_THROW(
      {
        try {
          SimulatedStage stage(config);
        } catch (const std::invalid_argument& e) {
          EXPECT_STREQ(e.what(), "max_speed_um_per_s must be positive, got 0");
          throw;
        }
      },
      std::invalid_argument);
  config = Config();
  config.limits.travel[1] = {{5, 0}, {-5, 10}};
  EXPECT_THROW(SimulatedStage{config}, std::invalid_argument);
  config = Config();
  config.backlash_um = -1;
  EXPECT_THROW(SimulatedStage{config}, std::invalid_argument);
  SimulatedStage stage(Config());
  EXPECT_THROW(stage.Command(std::vector<FingerTarget>(3)), std::invalid_argument);
}

TEST(DefaultSimulatedStage, UsesTheHandsTravelBoxesAndHomes) {
  ModelParams params = BuiltinScenarioParams("polygon");
  const Contour contour = Contour::Make(BuiltinObject("polygon"));
  const HandModel hand(params.hand, params.fingers, contour, params.radius_um,
                       params.object_position_um);
  const SimulatedStageConfig config = DefaultSimulatedStage(hand, contour, params.radius_um);
  ASSERT_EQ(config.limits.travel.size(), 3u);
  for (int f = 0; f < 3; ++f) {
    EXPECT_EQ(config.limits.travel[f].min_um, hand.bases()[f].region_min_um);
    EXPECT_EQ(config.limits.travel[f].max_um, hand.bases()[f].region_max_um);
    EXPECT_EQ(config.initial_um[f], hand.HomeWorld(f));
  }
}

}  // namespace
}  // namespace microdex::device
