#include "vision/stage_calibration.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "vision/stage_transforms.h"

namespace microdex::vision {
namespace {

// The calibration moves: offsets of every finger from its home, in finger radii.
constexpr double kCalibrationOffsets[][2] = {{0, 0}, {3, 0}, {0, 3}, {-3, -3}, {3, -3}};

// The detection nearest to `nominal`.
cv::Point2d Nearest(std::span<const cv::Point2d> found, const cv::Point2d& nominal) {
  double best = std::numeric_limits<double>::infinity();
  cv::Point2d match;
  for (const cv::Point2d& p : found) {
    const double d = std::hypot(p.x - nominal.x, p.y - nominal.y);
    if (d < best) best = d, match = p;
  }
  return match;
}

}  // namespace

std::vector<std::vector<Vec2>> CalibrationTargets(std::span<const Vec2> homes_stage_um,
                                                  double finger_radius_um) {
  std::vector<std::vector<Vec2>> targets;
  for (const auto& offset : kCalibrationOffsets) {
    std::vector<Vec2>& position = targets.emplace_back();
    for (const Vec2& home : homes_stage_um) {
      position.push_back(home + finger_radius_um * Vec2{offset[0], offset[1]});
    }
  }
  return targets;
}

HomographyEstimate CalibrateCameraFromFingers(const MoveAndCapture& move_and_capture,
                                              std::span<const std::vector<Vec2>> targets,
                                              const cv::Matx33d& nominal_stage_to_image,
                                              double finger_radius_px) {
  if (targets.empty()) {
    throw std::invalid_argument("calibration needs at least one position, got 0");
  }
  std::vector<cv::Point2d> image_px;
  std::vector<Vec2> stage_um;
  for (const std::vector<Vec2>& position : targets) {
    const CalibrationView view = move_and_capture(position);
    const int fingers = static_cast<int>(view.fingers_stage_um.size());
    const std::vector<cv::Point2d> found =
        DetectFingerCentres(view.frame, fingers, finger_radius_px);
    for (const Vec2& reading : view.fingers_stage_um) {
      image_px.push_back(Nearest(found, ToImage(nominal_stage_to_image, reading)));
      stage_um.push_back(reading);
    }
  }
  return CalibrateHomography(image_px, stage_um);
}

}  // namespace microdex::vision
