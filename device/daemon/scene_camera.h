#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <opencv2/core/matx.hpp>

#include "device/daemon/simulated_lab.h"
#include "planner/geometry/pose.h"
#include "vision/pose_tracker.h"
#include "vision/synthetic_camera.h"

namespace microdex::device {

/// What the camera sees at one instant: the true world scene and the stage's own
/// reading of its fingers.
struct SceneSnapshot {
  std::vector<Vec2> fingers_world_um;  ///< where the fingers really are
  std::vector<Vec2> fingers_stage_um;  ///< what the stage reports (for masking them out)
  Pose2 object_world;                  ///< the object's true pose
};

/// The daemon's camera over the simulated lab: a synthetic camera looking down on the
/// world, calibrated against the stage at construction (the fingers go through a few
/// positions around their homes, their centres are detected in the frames and a
/// homography from image to stage is estimated by RANSAC), and a pose tracker on its
/// frames, whose poses are therefore in the stage frame, as the planner's are.
class SceneCamera {
 public:
  /// Calibrates through `driver` (simulated time, before the control loop runs) and
  /// returns the fingers to where they were; then starts the tracker (Restart).
  /// @throws std::runtime_error when calibration fails (the message says why).
  SceneCamera(const SimulatedLab& lab, StageDriver& driver, std::uint64_t seed);

  /// Starts the tracker afresh on a frame of the object where it lies now (its
  /// placement: the pose the operator put it at, taken as known), as after a new
  /// scene; the calibration stays.
  void Restart(const SimulatedLab& lab);

  /// Renders `scene` and tracks the object in the frame.
  vision::TrackResult Capture(const SceneSnapshot& scene);

  /// The calibration's RMS reprojection error, pixels, and its inliers of all points.
  double reprojection_px() const { return reprojection_px_; }
  int inliers() const { return inliers_; }
  int points() const { return points_; }
  /// The camera's scale, pixels per micrometre (nominal).
  double px_per_um() const { return px_per_um_; }

 private:
  std::unique_ptr<vision::SyntheticCamera> camera_;
  std::unique_ptr<vision::PoseTracker> tracker_;
  vision::TrackerOptions tracker_options_;
  cv::Matx33d image_to_stage_;
  double px_per_um_ = 0;
  double reprojection_px_ = 0;
  int inliers_ = 0;
  int points_ = 0;
  std::uint64_t frame_seed_;
};

/// A snapshot of `lab`'s world now.
SceneSnapshot Snapshot(const SimulatedLab& lab);

}  // namespace microdex::device
