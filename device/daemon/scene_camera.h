#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <opencv2/core/matx.hpp>

#include "device/daemon/simulated_lab.h"
#include "planner/geometry/pose.h"
#include "vision/object_localisation.h"
#include "vision/pose_tracker.h"
#include "vision/synthetic_camera.h"

namespace microdex::device {

/// What the camera sees at one instant: the true world scene and the stage's own
/// reading of its fingers.
struct SceneSnapshot {
  std::vector<Vec2> fingers_world_um;  ///< where the fingers really are
  std::vector<Vec2> fingers_stage_um;  ///< what the stage reports (for masking them out)
  Pose2 object_world;                  ///< the object's true pose
  /// The object's pose that the commanded finger motion implies (the daemon's
  /// MotionModel, stage frame): the tracker's prediction moves its last pose by the
  /// change of this one.
  Pose2 modelled_object_stage;
};

/// The object's motion as the commanded finger motion implies it: the exact rolling
/// model of the simulation (SimulatedObject) with the planned finger radius, fed with
/// the stage's own readings and engaged flags each control period, started at the
/// localised pose. It knows nothing of the truth; the tracker uses its change
/// between two frames as the prediction, so its slow drift does not matter.
class MotionModel {
 public:
  MotionModel(const SimulatedLab& lab, const Pose2& start_stage);
  /// One control period: the stage's fingers now.
  void Update(const SimulatedLab& lab);
  /// The modelled object pose, stage frame.
  const Pose2& pose() const { return object_.pose(); }

 private:
  SimulatedObject object_;
};

/// `last` moved by the motion from `model_then` to `model_now` (a rigid motion of the
/// stage plane): the prediction of a pose tracked when the model stood at `model_then`.
Pose2 MovedLikeModel(const Pose2& last, const Pose2& model_then, const Pose2& model_now);

/// The daemon's camera over the simulated lab: a synthetic camera looking down on the
/// world, calibrated against the stage at construction (the fingers go through a few
/// positions around their homes, their centres are detected in the frames and a
/// homography from image to stage is estimated by RANSAC), the object localised in
/// the first frame of a scene without being told its pose (vision::LocaliseObject),
/// and a pose tracker on its frames from there, predicting each frame's pose from the
/// commanded finger motion (MotionModel); its poses are in the stage frame, as the
/// planner's are.
class SceneCamera {
 public:
  /// Calibrates through `driver` (simulated time, before the control loop runs) and
  /// returns the fingers to where they were; then localises the object and starts the
  /// tracker (Restart). Capture predicts each pose from the modelled motion when
  /// `predict_from_motion`, else it is the former tracker (the baseline that
  /// benchmarks compare with): its constant-velocity guess, no search around it.
  /// @throws std::runtime_error when calibration fails (the message says why).
  SceneCamera(const SimulatedLab& lab, StageDriver& driver, std::uint64_t seed, bool predict_from_motion);

  /// Localises the object afresh in a frame of it where it lies now (the operator's
  /// placement, unknown to the camera), as after a new scene, and starts the tracker
  /// at the measured pose; the calibration stays. The owner restarts its MotionModel
  /// at `localisation().pose_stage` with it. When the object is not found the
  /// tracker stays stopped (Capture reports every frame lost) and `localisation()`
  /// says why.
  void Restart(const SimulatedLab& lab);

  /// The last localisation (Restart's).
  const vision::Localisation& localisation() const { return localisation_; }

  /// Renders `scene` and tracks the object in the frame, from the pose predicted by
  /// the change of `scene.modelled_object_stage` since the last tracked frame (see the
  /// constructor).
  vision::TrackResult Capture(const SceneSnapshot& scene);

  /// The calibration's RMS reprojection error, pixels, and its inliers of all points.
  double reprojection_px() const { return reprojection_px_; }
  int inliers() const { return inliers_; }
  int points() const { return points_; }
  /// The camera's scale, pixels per micrometre (nominal).
  double px_per_um() const { return px_per_um_; }

 private:
  std::unique_ptr<vision::SyntheticCamera> camera_;
  std::unique_ptr<vision::PoseTracker> tracker_;  // null while the object is not found
  vision::TrackerOptions tracker_options_;
  vision::Localisation localisation_;
  Pose2 model_at_last_track_;  // the modelled pose when the tracker last succeeded
  bool predict_from_motion_;
  cv::Matx33d image_to_stage_;
  double px_per_um_ = 0;
  double reprojection_px_ = 0;
  int inliers_ = 0;
  int points_ = 0;
  std::uint64_t frame_seed_;
};

/// A snapshot of `lab`'s world now, with the modelled object pose of `model`.
SceneSnapshot Snapshot(const SimulatedLab& lab, const MotionModel& model);

}  // namespace microdex::device
