#include "device/daemon/scene_camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "vision/calibration.h"
#include "vision/camera_model.h"
#include "vision/stage_transforms.h"

namespace microdex::device {
namespace {

// The calibration moves: offsets of every finger from its home, in finger radii.
constexpr double kCalibrationOffsets[][2] = {{0, 0}, {3, 0}, {0, 3}, {-3, -3}, {3, -3}};
// Simulated time steps of the calibration moves.
constexpr double kMoveStepS = 0.005;
constexpr int kMaxMoveSteps = 20000;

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

// Commands `targets` and runs the stage until it stands still there.
void MoveTo(StageDriver& driver, const std::vector<Vec2>& targets) {
  std::vector<FingerTarget> setpoints;
  for (const Vec2& t : targets) setpoints.push_back({t, false});
  driver.Command(setpoints);
  std::vector<Vec2> previous = driver.Read();
  for (int i = 0; i < kMaxMoveSteps; ++i) {
    driver.Update(kMoveStepS);
    const std::vector<Vec2> now = driver.Read();
    double moved = 0;
    for (size_t f = 0; f < now.size(); ++f) moved = std::max(moved, Norm(now[f] - previous[f]));
    if (moved == 0 && i > 0) return;
    previous = now;
  }
  throw std::runtime_error("calibration: the stage did not settle");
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
  std::vector<cv::Point2d> image_px;
  std::vector<Vec2> stage_um;
  const int fingers = static_cast<int>(start.size());
  for (const auto& offset : kCalibrationOffsets) {
    std::vector<Vec2> targets;
    for (int f = 0; f < fingers; ++f) {
      const Vec2 want = lab.hand.HomeWorld(f) + lab.params.radius_um * Vec2{offset[0], offset[1]};
      targets.push_back(Clamp(want, limits.travel[f]));
    }
    MoveTo(driver, targets);
    const std::vector<Vec2> measured = driver.Read();
    const cv::Mat frame = camera_->RenderFingers(lab.world->stage().TrueFingerCentres(), seed++);
    const std::vector<cv::Point2d> found =
        vision::DetectFingerCentres(frame, fingers, lab.true_radius_um * px_per_um_);
    // Which detection is which finger: the one nearest to the finger's nominal image point.
    for (int f = 0; f < fingers; ++f) {
      const cv::Point2d nominal = vision::ToImage(model.stage_to_image, measured[f]);
      double best = std::numeric_limits<double>::infinity();
      cv::Point2d match;
      for (const cv::Point2d& p : found) {
        const double d = std::hypot(p.x - nominal.x, p.y - nominal.y);
        if (d < best) best = d, match = p;
      }
      image_px.push_back(match);
      stage_um.push_back(measured[f]);
    }
  }
  MoveTo(driver, start);
  const vision::HomographyEstimate estimate = vision::CalibrateHomography(image_px, stage_um);
  image_to_stage_ = estimate.image_to_stage;
  reprojection_px_ = estimate.rms_reprojection_px;
  inliers_ = estimate.inliers;
  points_ = estimate.points;

  vision::TrackerOptions options;
  options.object_radius_um = ObjectRadiusUm(lab.contour);
  options.finger_radius_um = lab.true_radius_um;
  const SceneSnapshot scene = Snapshot(lab);
  const cv::Mat first = camera_->Render(scene.object_world, scene.fingers_world_um, frame_seed_++);
  tracker_ = std::make_unique<vision::PoseTracker>(
      first, Pose2{lab.params.object_position_um, 0.0}, image_to_stage_, options,
      scene.fingers_stage_um);
}

vision::TrackResult SceneCamera::Capture(const SceneSnapshot& scene) {
  const cv::Mat frame = camera_->Render(scene.object_world, scene.fingers_world_um, frame_seed_++);
  return tracker_->Track(frame, scene.fingers_stage_um);
}

}  // namespace microdex::device
