#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <vector>

#include "tests/vision/error_message.h"
#include "tests/vision/scene.h"
#include "vision/calibration.h"
#include "vision/camera_model.h"
#include "vision/synthetic_camera.h"

namespace microdex::vision {
namespace {

using ::testing::HasSubstr;

constexpr double kFingerRadiusUm = 5.0;
constexpr double kPxPerUm = 1024.0 / 400.0;

SyntheticCamera FingerCamera() {
  return SyntheticCamera(DefaultCameraModel(), testing::BuiltinContour("disk"), kFingerRadiusUm);
}

std::vector<Vec2> RandomFingers(std::mt19937& rng) {
  std::uniform_real_distribution<double> coordinate(-170.0, 170.0);
  while (true) {
    std::vector<Vec2> fingers{{coordinate(rng), coordinate(rng)}, {coordinate(rng), coordinate(rng)},
                              {coordinate(rng), coordinate(rng)}};
    if (Norm(fingers[0] - fingers[1]) > 30 && Norm(fingers[1] - fingers[2]) > 30 && Norm(fingers[0] - fingers[2]) > 30) {
      return fingers;
    }
  }
}

// Verifies subpixel finger centres: every detected centre within 0.2 px of the
// projection of the true centre, over 20 random noisy, blurred frames.
TEST(DetectFingerCentresTest, FindsTrueCentresWithinTwoTenthsOfAPixel) {
  const SyntheticCamera camera = FingerCamera();
  std::mt19937 rng(11);
  double worst_px = 0;
  for (int frame = 0; frame < 20; ++frame) {
    const std::vector<Vec2> fingers = RandomFingers(rng);
    const std::vector<cv::Point2d> found =
        DetectFingerCentres(camera.RenderFingers(fingers, 100 + frame), 3, kFingerRadiusUm * kPxPerUm);
    ASSERT_EQ(found.size(), 3u);
    for (Vec2 finger : fingers) {
      const cv::Point2d truth = ToImage(camera.camera().stage_to_image, finger);
      double nearest = 1e9;
      for (const cv::Point2d& p : found) nearest = std::min(nearest, std::hypot(p.x - truth.x, p.y - truth.y));
      worst_px = std::max(worst_px, nearest);
    }
  }
  EXPECT_LT(worst_px, 0.2);
}

// Verifies the calibration chain: fingers moved over a grid of stage positions,
// detected in rendered frames, give the camera's homography back.
TEST(DetectFingerCentresTest, DetectedFingersCalibrateTheCamera) {
  const SyntheticCamera camera = FingerCamera();
  std::vector<cv::Point2d> image;
  std::vector<Vec2> stage;
  for (int step = 0; step < 8; ++step) {
    // Three fingers in a row along x, the row moving in y; x order is kept.
    const std::vector<Vec2> fingers{{-150.0 + 10 * step, -160.0 + 45 * step},
                                    {0.0 + 5 * step, -150.0 + 45 * step},
                                    {150.0 - 10 * step, -140.0 + 45 * step}};
    const std::vector<cv::Point2d> found =
        DetectFingerCentres(camera.RenderFingers(fingers, step), 3, kFingerRadiusUm * kPxPerUm);
    image.insert(image.end(), found.begin(), found.end());
    stage.insert(stage.end(), fingers.begin(), fingers.end());
  }
  const HomographyEstimate estimate = CalibrateHomography(image, stage);
  EXPECT_EQ(estimate.inliers, 24);
  EXPECT_LT(estimate.rms_reprojection_px, 0.2);
  for (double x = -180; x <= 180; x += 30) {
    for (double y = -180; y <= 180; y += 30) {
      const Vec2 back = ToStage(estimate.image_to_stage, ToImage(camera.camera().stage_to_image, {x, y}));
      EXPECT_LT(Norm(back - Vec2{x, y}), 0.2) << x << ", " << y;
    }
  }
}

TEST(DetectFingerCentresTest, SaysHowManyDisksItFound) {
  const SyntheticCamera camera = FingerCamera();
  const std::vector<Vec2> fingers{{-100, 0}, {100, 0}};
  EXPECT_THAT(testing::InvalidArgumentMessage(
                  [&] { DetectFingerCentres(camera.RenderFingers(fingers, 1), 3, kFingerRadiusUm * kPxPerUm); }),
              HasSubstr("found 2 disks"));
}

TEST(DetectFingerCentresTest, RefusesEmptyFrame) {
  EXPECT_THROW(DetectFingerCentres(cv::Mat(), 3, 10.0), std::invalid_argument);
}

}  // namespace
}  // namespace microdex::vision
