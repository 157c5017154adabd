#include "device/daemon/scene_camera.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "device/core/stage_settle.h"
#include "vision/camera_model.h"
#include "vision/stage_calibration.h"

namespace microdex::device {
namespace {

double ObjectRadiusUm(const Contour& contour) {
  double radius = 0;
  for (const Vec2& p : contour.points()) radius = std::max(radius, Norm(p));
  return radius;
}

// The field of view that holds the object and every finger home with a margin.
double FieldOfViewUm(const SimulatedLab& lab) {
  const double r = lab.params.radius_um;
  double half = Norm(lab.params.object_position_um) + ObjectRadiusUm(lab.contour) + 4 * r;
  for (int f = 0; f < lab.hand.fingers(); ++f) {
    half = std::max(half, std::max(std::abs(lab.hand.HomeWorld(f).x), std::abs(lab.hand.HomeWorld(f).y)) + 6 * r);
  }
  return 2 * half;
}

Vec2 Clamp(Vec2 p, const FingerTravel& box) {
  return {std::clamp(p.x, box.min_um.x, box.max_um.x), std::clamp(p.y, box.min_um.y, box.max_um.y)};
}

}  // namespace

MotionModel::MotionModel(const SimulatedLab& lab, const Pose2& start_stage)
    : object_(lab.contour, lab.params.radius_um, start_stage) {}

void MotionModel::Update(const SimulatedLab& lab) {
  object_.Update(lab.world->stage().Read(), lab.world->stage().Engaged());
}

Pose2 MovedLikeModel(const Pose2& last, const Pose2& model_then, const Pose2& model_now) {
  // now o then^-1 o last: `last` in the frame of the model then, placed by the model now.
  const Vec2 relative = model_then.ApplyInverse(last.position_um);
  return {model_now.Apply(relative), model_now.theta_rad + last.theta_rad - model_then.theta_rad};
}

SceneSnapshot Snapshot(const SimulatedLab& lab, const MotionModel& model) {
  return {lab.world->stage().TrueFingerCentres(), lab.world->stage().Read(), lab.world->ObjectPose(),
          model.pose()};
}

SceneCamera::SceneCamera(const SimulatedLab& lab, StageDriver& driver, std::uint64_t seed,
                         bool predict_from_motion)
    : predict_from_motion_(predict_from_motion), frame_seed_(seed) {
  const vision::CameraModel model = vision::DefaultCameraModel(FieldOfViewUm(lab));
  px_per_um_ = model.width_px / FieldOfViewUm(lab);
  camera_ = std::make_unique<vision::SyntheticCamera>(model, lab.contour, lab.true_radius_um);

  // Calibration: finger centres seen in the image against the stage's own reading.
  const std::vector<Vec2> start = driver.Read();
  const StageLimits& limits = driver.Limits();
  std::vector<Vec2> homes;
  for (int f = 0; f < lab.hand.fingers(); ++f) homes.push_back(lab.hand.HomeWorld(f));
  const auto move_and_capture = [&](std::span<const Vec2> targets) {
    std::vector<Vec2> reachable;
    for (size_t f = 0; f < targets.size(); ++f) {
      reachable.push_back(Clamp(targets[f], limits.travel[f]));
    }
    MoveAndSettle(driver, reachable);
    const std::vector<Vec2> seen = lab.world->stage().TrueFingerCentres();
    return vision::CalibrationView{camera_->RenderFingers(seen, seed++), driver.Read()};
  };
  const vision::HomographyEstimate estimate = vision::CalibrateCameraFromFingers(
      move_and_capture, vision::CalibrationTargets(homes, lab.params.radius_um),
      model.stage_to_image, lab.true_radius_um * px_per_um_);
  MoveAndSettle(driver, start);
  image_to_stage_ = estimate.image_to_stage;
  reprojection_px_ = estimate.rms_reprojection_px;
  inliers_ = estimate.inliers;
  points_ = estimate.points;

  tracker_options_.object_radius_um = ObjectRadiusUm(lab.contour);
  tracker_options_.finger_radius_um = lab.true_radius_um;
  // The former tracker, for comparison: no search around its guess either.
  if (!predict_from_motion_) tracker_options_.search_steps = 0;
  Restart(lab);
}

void SceneCamera::Restart(const SimulatedLab& lab) {
  const std::vector<Vec2> fingers_world = lab.world->stage().TrueFingerCentres();
  const std::vector<Vec2> fingers_stage = lab.world->stage().Read();
  const cv::Mat first = camera_->Render(lab.world->ObjectPose(), fingers_world, frame_seed_++);
  localisation_ = vision::LocaliseObject(first, image_to_stage_, lab.contour, tracker_options_, fingers_stage);
  tracker_.reset();
  // The owner's MotionModel starts at the measured pose, as the tracker does.
  model_at_last_track_ = localisation_.pose_stage;
  if (!localisation_.found) return;
  tracker_ = std::make_unique<vision::PoseTracker>(first, localisation_.pose_stage, image_to_stage_,
                                                   tracker_options_, fingers_stage);
}

vision::TrackResult SceneCamera::Capture(const SceneSnapshot& scene) {
  const cv::Mat frame = camera_->Render(scene.object_world, scene.fingers_world_um, frame_seed_++);
  if (!tracker_) return {Pose2{}, false, 0.0};
  std::optional<Pose2> predicted;
  if (predict_from_motion_) {
    predicted = MovedLikeModel(tracker_->pose_stage(), model_at_last_track_, scene.modelled_object_stage);
  }
  const vision::TrackResult result = tracker_->Track(frame, scene.fingers_stage_um, predicted);
  if (result.ok) model_at_last_track_ = scene.modelled_object_stage;
  return result;
}

}  // namespace microdex::device
