#include "vision/pose_tracker.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "tests/vision/error_message.h"
#include "tests/vision/scene.h"
#include "vision/camera_model.h"
#include "vision/synthetic_camera.h"

namespace microdex::vision {
namespace {

using ::testing::HasSubstr;

constexpr double kFingerRadiusUm = 5.0;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

/// Stated tracking bounds: every tracked pose within 0.5 um and 0.1 degree of the
/// rendered one (the camera has 0.39 um pixels, 2 gray levels of noise, 0.8 px blur).
constexpr double kPositionBoundUm = 0.5;
constexpr double kAngleBoundDeg = 0.1;

struct Step {
  Pose2 pose;
  std::vector<Vec2> fingers;
};

// A rotation by 100 degrees in 1-degree steps with a drift of 0.2 um per step along
// x, three fingers touching the object at slowly rolling contact points.
std::vector<Step> RollingSequence(const Contour& object) {
  std::vector<Step> steps;
  for (int k = 0; k <= 100; ++k) {
    const Pose2 pose{{10.0 + 0.2 * k, -5.0 + 0.1 * k}, k / kDegPerRad};
    const double roll = -0.001 * k;
    steps.push_back({pose, testing::TouchingFingers(object, pose, kFingerRadiusUm,
                                                    {0.05 + roll, 0.38 + roll, 0.71 + roll})});
  }
  return steps;
}

TrackerOptions OptionsFor(const Contour& object) { return testing::TrackerOptionsFor(object, kFingerRadiusUm); }

class TrackerSequenceTest : public ::testing::TestWithParam<std::string> {};

// Verifies that every pose of a rendered rotation through 100 degrees, with fingers
// occluding the object, is tracked within the stated bounds.
TEST_P(TrackerSequenceTest, TracksEveryPoseWithinBounds) {
  const Contour object = testing::BuiltinContour(GetParam());
  const CameraModel model = DefaultCameraModel();
  const SyntheticCamera camera(model, object, kFingerRadiusUm);
  const std::vector<Step> steps = RollingSequence(object);
  PoseTracker tracker(camera.Render(steps[0].pose, steps[0].fingers, 0), steps[0].pose, model.stage_to_image.inv(),
                      OptionsFor(object), steps[0].fingers);
  double worst_um = 0, worst_deg = 0;
  for (std::size_t k = 1; k < steps.size(); ++k) {
    const TrackResult result = tracker.Track(camera.Render(steps[k].pose, steps[k].fingers, k), steps[k].fingers);
    ASSERT_TRUE(result.ok) << "frame " << k << " score " << result.score;
    worst_um = std::max(worst_um, Norm(result.pose_stage.position_um - steps[k].pose.position_um));
    worst_deg = std::max(worst_deg, std::abs(result.pose_stage.theta_rad - steps[k].pose.theta_rad) * kDegPerRad);
  }
  EXPECT_LT(worst_um, kPositionBoundUm);
  EXPECT_LT(worst_deg, kAngleBoundDeg);
  RecordProperty("worst_position_um", std::to_string(worst_um));
  RecordProperty("worst_angle_deg", std::to_string(worst_deg));
}

INSTANTIATE_TEST_SUITE_P(BuiltinObjects, TrackerSequenceTest, ::testing::Values("arbitrary", "polygon"));

// Verifies that rotation is observable on a disk, through its texture alone.
TEST(PoseTrackerTest, TracksTheRotationOfADisk) {
  const Contour disk = testing::BuiltinContour("disk");
  const CameraModel model = DefaultCameraModel();
  const SyntheticCamera camera(model, disk, kFingerRadiusUm);
  const Pose2 start{{0, 0}, 0.0};
  PoseTracker tracker(camera.Render(start, {}, 0), start, model.stage_to_image.inv(), OptionsFor(disk));
  TrackResult result;
  for (int k = 1; k <= 30; ++k) result = tracker.Track(camera.Render({{0, 0}, 1.5 * k / kDegPerRad}, {}, k));
  ASSERT_TRUE(result.ok);
  EXPECT_NEAR(result.pose_stage.theta_rad * kDegPerRad, 45.0, kAngleBoundDeg);
}

// Verifies the capture range stated in PoseTracker's comment: one jump of 15 degrees
// and 10 um between two frames, fingers moving with the object.
TEST(PoseTrackerTest, CatchesAJumpOf15DegreesAnd10Um) {
  const Contour object = testing::BuiltinContour("arbitrary");
  const CameraModel model = DefaultCameraModel();
  const SyntheticCamera camera(model, object, kFingerRadiusUm);
  const Pose2 start{{0, 0}, 0.0}, jumped{{10.0, 0.0}, 15.0 / kDegPerRad};
  const std::vector<double> contacts{0.05, 0.38, 0.71};
  const std::vector<Vec2> before = testing::TouchingFingers(object, start, kFingerRadiusUm, contacts);
  const std::vector<Vec2> after = testing::TouchingFingers(object, jumped, kFingerRadiusUm, contacts);
  PoseTracker tracker(camera.Render(start, before, 0), start, model.stage_to_image.inv(), OptionsFor(object), before);
  const TrackResult result = tracker.Track(camera.Render(jumped, after, 1), after);
  ASSERT_TRUE(result.ok);
  EXPECT_LT(Norm(result.pose_stage.position_um - jumped.position_um), kPositionBoundUm);
  EXPECT_NEAR(result.pose_stage.theta_rad * kDegPerRad, 15.0, kAngleBoundDeg);
}

// Verifies the failure indicator: a frame without the object, then a blank frame,
// are reported lost with the last good pose kept.
TEST(PoseTrackerTest, ReportsLossWhenTheObjectIsGone) {
  const Contour object = testing::BuiltinContour("polygon");
  const CameraModel model = DefaultCameraModel();
  const SyntheticCamera camera(model, object, kFingerRadiusUm);
  const Pose2 start{{-20, 15}, 0.3};
  const std::vector<Vec2> fingers = testing::TouchingFingers(object, start, kFingerRadiusUm, {0.1, 0.5, 0.8});
  PoseTracker tracker(camera.Render(start, fingers, 0), start, model.stage_to_image.inv(), OptionsFor(object),
                      fingers);

  const TrackResult removed = tracker.Track(camera.RenderFingers(fingers, 1), fingers);
  EXPECT_FALSE(removed.ok);
  EXPECT_EQ(removed.pose_stage.position_um, start.position_um);
  EXPECT_EQ(removed.pose_stage.theta_rad, start.theta_rad);

  const TrackResult blank = tracker.Track(cv::Mat(model.height_px, model.width_px, CV_8UC1, cv::Scalar(30)));
  EXPECT_FALSE(blank.ok);
  EXPECT_EQ(blank.pose_stage.theta_rad, start.theta_rad);

  // The object back in place: tracking resumes.
  const TrackResult back = tracker.Track(camera.Render(start, fingers, 2), fingers);
  EXPECT_TRUE(back.ok);
  EXPECT_LT(Norm(back.pose_stage.position_um - start.position_um), kPositionBoundUm);
}

TEST(PoseTrackerTest, RefusesAFrameOfAnotherSize) {
  const Contour object = testing::BuiltinContour("polygon");
  const CameraModel model = DefaultCameraModel();
  const SyntheticCamera camera(model, object, kFingerRadiusUm);
  PoseTracker tracker(camera.Render({}, {}, 0), {}, model.stage_to_image.inv(), OptionsFor(object));
  EXPECT_THAT(testing::InvalidArgumentMessage([&] { tracker.Track(cv::Mat(100, 200, CV_8UC1, cv::Scalar(0))); }),
              HasSubstr("frame is 200 x 100"));
}

TEST(PoseTrackerTest, RefusesBadOptions) {
  const cv::Mat frame(64, 64, CV_8UC1, cv::Scalar(0));
  TrackerOptions options;
  options.resolution_um_per_px = 0.0;
  EXPECT_THAT(testing::InvalidArgumentMessage([&] { PoseTracker(frame, {}, cv::Matx33d::eye(), options); }),
              HasSubstr("resolution_um_per_px must be positive"));
}

}  // namespace
}  // namespace microdex::vision
