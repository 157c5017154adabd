#pragma once

#include <functional>
#include <span>
#include <vector>

#include <opencv2/core.hpp>

#include "planner/geometry/vec.h"
#include "vision/calibration.h"

namespace microdex::vision {

/// What the camera and the stage say at one calibration position.
struct CalibrationView {
  cv::Mat frame;                       ///< CV_8UC1, the fingers only (no object)
  std::vector<Vec2> fingers_stage_um;  ///< the stage's own reading of its fingers
};

/// Moves the fingers toward `targets_stage_um` (one per finger, stage frame), waits
/// until they stand still, and returns a frame of them with the stage's reading.
using MoveAndCapture = std::function<CalibrationView(std::span<const Vec2> targets_stage_um)>;

/// The calibration positions: every finger at its home plus each of a few offsets,
/// in finger radii (0,0), (3,0), (0,3), (-3,-3), (3,-3), times `finger_radius_um`.
/// One vector of targets per position.
std::vector<std::vector<Vec2>> CalibrationTargets(std::span<const Vec2> homes_stage_um,
                                                  double finger_radius_um);

/// Calibrates a camera against the stage from the fingers themselves: for every set
/// of `targets`, `move_and_capture` moves the fingers there and takes a frame; the
/// finger centres are detected in it (DetectFingerCentres, disks of about
/// `finger_radius_px`), each matched to the finger whose reading `nominal_stage_to_image`
/// maps nearest, and all pairs of detected centre and stage reading go into
/// CalibrateHomography (RANSAC). The stage readings, not the targets, are the stage
/// points, so a finger that stopped short of its target still calibrates right.
/// @throws std::invalid_argument when a frame's fingers cannot be detected or the
/// homography cannot be estimated (the message says why), or for no targets.
HomographyEstimate CalibrateCameraFromFingers(const MoveAndCapture& move_and_capture,
                                              std::span<const std::vector<Vec2>> targets,
                                              const cv::Matx33d& nominal_stage_to_image,
                                              double finger_radius_px);

}  // namespace microdex::vision
