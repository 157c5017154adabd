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

SceneSnapshot Snapshot(const SimulatedLab& lab) {
  return {lab.world->stage().TrueFingerCentres(), lab.world->stage().Read(), lab.world->ObjectPose()};
}

SceneCamera::SceneCamera(const SimulatedLab& lab, StageDriver& driver, std::uint64_t seed)
    : frame_seed_(seed) {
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
  Restart(lab);
}

void SceneCamera::Restart(const SimulatedLab& lab) {
  const SceneSnapshot scene = Snapshot(lab);
  const cv::Mat first = camera_->Render(scene.object_world, scene.fingers_world_um, frame_seed_++);
  tracker_ = std::make_unique<vision::PoseTracker>(first, scene.object_world, image_to_stage_,
                                                   tracker_options_, scene.fingers_stage_um);
}

vision::TrackResult SceneCamera::Capture(const SceneSnapshot& scene) {
  const cv::Mat frame = camera_->Render(scene.object_world, scene.fingers_world_um, frame_seed_++);
  return tracker_->Track(frame, scene.fingers_stage_um);
}

}  // namespace microdex::device
