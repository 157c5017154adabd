#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "tests/vision/error_message.h"
#include "tests/vision/scene.h"
#include "vision/camera_model.h"
#include "vision/stage_calibration.h"
#include "vision/stage_transforms.h"
#include "vision/synthetic_camera.h"

namespace microdex::vision {
namespace {

using ::testing::HasSubstr;

constexpr double kFingerRadiusUm = 10.0;
constexpr double kPxPerUm = 1024.0 / 400.0;  // DefaultCameraModel()
// The simulated calibration error of the stage: world = (1 + e) R(rot) stage.
constexpr double kScaleError = 0.005;
constexpr double kRotationRad = 0.2 * std::numbers::pi / 180.0;

Vec2 StageToWorld(Vec2 p) {
  const double c = std::cos(kRotationRad), s = std::sin(kRotationRad);
  return (1 + kScaleError) * Vec2{c * p.x - s * p.y, s * p.x + c * p.y};
}

// Three finger homes 120 degrees apart, 100 um from the origin.
std::vector<Vec2> Homes() {
  std::vector<Vec2> homes;
  for (int f = 0; f < 3; ++f) {
    const double a = std::numbers::pi / 2 + f * 2 * std::numbers::pi / 3;
    homes.push_back({100 * std::cos(a), 100 * std::sin(a)});
  }
  return homes;
}

// Verifies the whole chain (rendering, detection, RANSAC) against a known ground
// truth: the camera sees the fingers where the stage's calibration error really puts
// them, the stage points are the stage's readings, so the estimate must be the
// camera's homography composed with the stage-to-world error. Bound: 0.15 um over the
// disk the fingers covered, about 0.4 px, twice DetectFingerCentres' tested 0.2 px;
// the camera's own (world) homography is off by up to ~0.6 um there, so the bound
// tells an absorbed error from an ignored one.
TEST(CalibrateCameraFromFingersTest, RecoversTheStageHomographyFromRenderedFrames) {
  const SyntheticCamera camera(DefaultCameraModel(), testing::BuiltinContour("disk"), kFingerRadiusUm);
  std::uint64_t seed = 7;
  int views = 0;
  const auto move_and_capture = [&](std::span<const Vec2> targets) {
    ++views;
    std::vector<Vec2> world;
    for (const Vec2& t : targets) world.push_back(StageToWorld(t));
    return CalibrationView{camera.RenderFingers(world, seed++), {targets.begin(), targets.end()}};
  };
  const std::vector<std::vector<Vec2>> targets = CalibrationTargets(Homes(), kFingerRadiusUm);
  const HomographyEstimate estimate = CalibrateCameraFromFingers(
      move_and_capture, targets, camera.camera().stage_to_image, kFingerRadiusUm * kPxPerUm);
  EXPECT_EQ(views, 5);
  EXPECT_EQ(estimate.points, 15);
  EXPECT_EQ(estimate.inliers, 15);
  EXPECT_LT(estimate.rms_reprojection_px, 0.3);
  double worst_um = 0, worst_nominal_um = 0;
  const cv::Matx33d image_to_world = camera.camera().stage_to_image.inv();
  for (double x = -130; x <= 130; x += 10) {
    for (double y = -130; y <= 130; y += 10) {
      if (std::hypot(x, y) > 130) continue;
      const cv::Point2d image = ToImage(camera.camera().stage_to_image, StageToWorld({x, y}));
      worst_um = std::max(worst_um, Norm(ToStage(estimate.image_to_stage, image) - Vec2{x, y}));
      worst_nominal_um = std::max(worst_nominal_um, Norm(ToStage(image_to_world, image) - Vec2{x, y}));
    }
  }
  EXPECT_LT(worst_um, 0.15);
  EXPECT_GT(worst_nominal_um, 0.5);
}

// Verifies that the stage's readings, not the targets, are the stage points: every
// finger stops 2 um short in x of where it was sent, and the estimate still maps the
// image onto the true stage frame.
TEST(CalibrateCameraFromFingersTest, UsesTheStageReadingsNotTheTargets) {
  const SyntheticCamera camera(DefaultCameraModel(), testing::BuiltinContour("disk"), kFingerRadiusUm);
  std::uint64_t seed = 3;
  const auto move_and_capture = [&](std::span<const Vec2> targets) {
    std::vector<Vec2> reached;
    for (const Vec2& t : targets) reached.push_back(t - Vec2{2.0, 0.0});
    return CalibrationView{camera.RenderFingers(reached, seed++), reached};
  };
  const HomographyEstimate estimate =
      CalibrateCameraFromFingers(move_and_capture, CalibrationTargets(Homes(), kFingerRadiusUm),
                                 camera.camera().stage_to_image, kFingerRadiusUm * kPxPerUm);
  const Vec2 point{20.0, -40.0};
  EXPECT_LT(Norm(ToStage(estimate.image_to_stage, ToImage(camera.camera().stage_to_image, point)) - point),
            0.15);
}

TEST(CalibrateCameraFromFingersTest, RefusesNoPositions) {
  const auto never = [](std::span<const Vec2>) -> CalibrationView { return {}; };
  EXPECT_THAT(testing::InvalidArgumentMessage([&] {
                CalibrateCameraFromFingers(never, {}, cv::Matx33d::eye(), 10.0);
              }),
              HasSubstr("at least one position, got 0"));
}

TEST(CalibrationTargetsTest, OffsetsEveryHomeByTheSameMultiplesOfTheRadius) {
  const std::vector<Vec2> homes{{0, 0}, {50, 10}};
  const std::vector<std::vector<Vec2>> targets = CalibrationTargets(homes, 2.0);
  ASSERT_EQ(targets.size(), 5u);
  for (const std::vector<Vec2>& position : targets) {
    ASSERT_EQ(position.size(), 2u);
    EXPECT_DOUBLE_EQ(position[1].x - position[0].x, 50.0);
    EXPECT_DOUBLE_EQ(position[1].y - position[0].y, 10.0);
  }
  EXPECT_DOUBLE_EQ(targets[1][0].x, 6.0);   // (3, 0) radii
  EXPECT_DOUBLE_EQ(targets[3][0].y, -6.0);  // (-3, -3) radii
}

}  // namespace
}  // namespace microdex::vision
