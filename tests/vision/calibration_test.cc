#include "vision/calibration.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "tests/vision/error_message.h"
#include "vision/camera_model.h"

namespace microdex::vision {
namespace {

using ::testing::HasSubstr;

/// A 7 x 7 grid of stage points spanning +-180 um, the last `outliers` of whose
/// image points are moved 20..50 px away; the others get N(0, sigma_px) noise.
struct Correspondences {
  std::vector<cv::Point2d> image_px;
  std::vector<Vec2> stage_um;
};

Correspondences NoisyGrid(const cv::Matx33d& stage_to_image, double sigma_px, int outliers) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, sigma_px);
  std::uniform_real_distribution<double> gross(20.0, 50.0);
  Correspondences c;
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 7; ++j) {
      const Vec2 stage{-180.0 + 60.0 * i, -180.0 + 60.0 * j};
      c.stage_um.push_back(stage);
      c.image_px.push_back(ToImage(stage_to_image, stage) + cv::Point2d(noise(rng), noise(rng)));
    }
  }
  for (int k = 0; k < outliers; ++k) c.image_px[c.image_px.size() - 1 - 3 * k] += cv::Point2d(gross(rng), -gross(rng));
  return c;
}

std::string CalibrationError(std::span<const cv::Point2d> image, std::span<const Vec2> stage) {
  return testing::InvalidArgumentMessage([&] { CalibrateHomography(image, stage); });
}

// Verifies that RANSAC plus refinement recovers the default camera's homography
// (rotation, y flip, perspective) from noisy correspondences with gross outliers.
TEST(CalibrateHomographyTest, RecoversKnownHomographyAndFlagsOutliers) {
  const CameraModel camera = DefaultCameraModel();
  const double sigma_px = 0.3;
  const int outliers = 5;
  const Correspondences c = NoisyGrid(camera.stage_to_image, sigma_px, outliers);
  const HomographyEstimate estimate = CalibrateHomography(c.image_px, c.stage_um);

  const int n = static_cast<int>(c.image_px.size());
  EXPECT_EQ(estimate.points, n);
  EXPECT_EQ(estimate.inliers, n - outliers);
  for (int k = 0; k < outliers; ++k) EXPECT_EQ(estimate.inlier_mask[n - 1 - 3 * k], 0) << "outlier " << k;
  // The 2-D residual of a least-squares fit with 8 parameters on m = n - outliers
  // points has rms sigma * sqrt(2 - 8 / m).
  const int m = n - outliers;
  const double expected_rms = sigma_px * std::sqrt(2.0 - 8.0 / m);
  EXPECT_NEAR(estimate.rms_reprojection_px, expected_rms, 0.25 * expected_rms);

  // Points anywhere in the field map to within 3 standard deviations of the fit's
  // prediction error, about sigma * sqrt(2 * 8 / m) px (8 parameters spread over m
  // points), converted to um by the camera scale (2.56 px/um).
  const double px_per_um = 1024.0 / 400.0;
  const double bound_um = 3.0 * sigma_px * std::sqrt(2.0 * 8.0 / m) / px_per_um;
  double worst_um = 0;
  for (double x = -190; x <= 190; x += 19) {
    for (double y = -190; y <= 190; y += 19) {
      const Vec2 back = ToStage(estimate.image_to_stage, ToImage(camera.stage_to_image, {x, y}));
      worst_um = std::max(worst_um, Norm(back - Vec2{x, y}));
    }
  }
  EXPECT_LT(worst_um, bound_um);
}

// Verifies that exact correspondences give the homography back to the precision of
// the solver (OpenCV's Levenberg-Marquardt stops near 1e-5 px).
TEST(CalibrateHomographyTest, ExactDataGivesTheHomographyBack) {
  const CameraModel camera = DefaultCameraModel(300.0, -10.0);
  const Correspondences c = NoisyGrid(camera.stage_to_image, 0.0, 0);
  const HomographyEstimate estimate = CalibrateHomography(c.image_px, c.stage_um);
  EXPECT_EQ(estimate.inliers, 49);
  EXPECT_LT(estimate.rms_reprojection_px, 1e-4);
  for (double x = -150; x <= 150; x += 30) {
    for (double y = -150; y <= 150; y += 30) {
      const Vec2 back = ToStage(estimate.image_to_stage, ToImage(camera.stage_to_image, {x, y}));
      EXPECT_LT(Norm(back - Vec2{x, y}), 1e-4) << x << ", " << y;
    }
  }
}

TEST(CalibrateHomographyTest, RefusesFewerThanFourPoints) {
  const std::vector<cv::Point2d> image{{0, 0}, {10, 0}, {0, 10}};
  const std::vector<Vec2> stage{{0, 0}, {1, 0}, {0, 1}};
  EXPECT_THAT(CalibrationError(image, stage), HasSubstr("at least 4 point pairs, got 3"));
}

TEST(CalibrateHomographyTest, RefusesMismatchedCounts) {
  const std::vector<cv::Point2d> image{{0, 0}, {10, 0}, {0, 10}, {10, 10}};
  const std::vector<Vec2> stage{{0, 0}, {1, 0}, {0, 1}};
  EXPECT_THAT(CalibrationError(image, stage), HasSubstr("got 4 image and 3 stage points"));
}

TEST(CalibrateHomographyTest, RefusesCollinearPoints) {
  const std::vector<cv::Point2d> image{{0, 0}, {10, 1}, {0, 10}, {10, 10}, {5, 3}};
  const std::vector<Vec2> stage{{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}};
  EXPECT_THAT(CalibrationError(image, stage), HasSubstr("degenerate in the stage frame"));
}

TEST(CalibrateHomographyTest, RefusesNonFiniteCoordinates) {
  const std::vector<cv::Point2d> image{{0, 0}, {10, 0}, {0, std::numeric_limits<double>::quiet_NaN()}, {10, 10}};
  const std::vector<Vec2> stage{{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  EXPECT_THAT(CalibrationError(image, stage), HasSubstr("pair 2 has a non-finite coordinate"));
}

}  // namespace
}  // namespace microdex::vision
