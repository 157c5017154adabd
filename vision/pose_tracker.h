#pragma once

#include <optional>
#include <span>
#include <vector>

// opencv2/core.hpp, not only matx.hpp: it defines Matx operations such as inv().
#include <opencv2/core.hpp>

#include "planner/geometry/pose.h"

namespace microdex::vision {

/// Tuning of PoseTracker.
struct TrackerOptions {
  /// Radius (um) of the disk around the object origin that holds the object: the
  /// template covers it plus `margin_um` (use the contour's characteristic length).
  double object_radius_um = 100.0;
  /// Background around the object included in the template (um): its edge is the
  /// strongest signal.
  double margin_um = 8.0;
  /// Sampling of the rectified template, in um per template pixel.
  double resolution_um_per_px = 0.6;
  /// Coarse-to-fine levels; each coarser level halves the sampling.
  int pyramid_levels = 2;
  /// ECC iterations per level at most.
  int max_iterations = 40;
  /// ECC stops when its correlation coefficient changes by less than this.
  double epsilon = 1e-4;
  /// Below this ECC correlation the track is reported lost (ECC stopping at
  /// max_iterations is not a failure by itself; a poor alignment shows here).
  double min_correlation = 0.85;
  /// Radius of the finger disks (um), for masking them out when their positions are
  /// given to Track; 0 disables masking.
  double finger_radius_um = 0.0;
  /// Extra mask radius around each finger (um): blur and residual motion.
  double finger_mask_margin_um = 4.0;
  /// When ECC does not converge from the predicted pose, it is tried again from
  /// rotations `search_step_deg` apart on both sides of it, `search_steps` each way
  /// (0: only the prediction).
  int search_steps = 3;
  double search_step_deg = 8.0;
};

/// One tracking answer.
struct TrackResult {
  /// The object pose in the stage frame; the previous pose when `ok` is false.
  Pose2 pose_stage;
  /// False when ECC failed to converge or its correlation fell below the threshold.
  bool ok = false;
  /// The ECC correlation coefficient of the final alignment (0 when it failed).
  double score = 0.0;
};

/// Tracks the planar pose of an object from camera frames. The template is the first
/// frame rectified into the object frame (through the homography and the initial
/// pose); each new frame is rectified around the predicted pose (given, or constant
/// velocity; when ECC does not converge from it, from rotations around it) and aligned to the template by ECC with a Euclidean warp (cv::findTransformECC),
/// coarse-to-fine. Rectifying through the homography makes the warp exactly rigid,
/// even under perspective. Finger disks occlude the object: when their stage
/// positions are given (and finger_radius_um > 0), pixels near them in either image
/// are masked out; without positions the tracker relies on ECC's robustness, which
/// costs accuracy (measured on the tests' 100-degree sequence of `polygon`: worst
/// angle error 0.76 degree unmasked, 0.08 masked). Converges from a jump of 15 degrees
/// and 10 um between frames (2 levels, `arbitrary`; PoseTrackerTest).
class PoseTracker {
 public:
  /// `first_frame` (CV_8UC1) shows the object at `initial_pose_stage`, with fingers at
  /// `fingers_stage_um` (masked out of the template when finger_radius_um > 0).
  /// @throws std::invalid_argument naming a bad frame, homography or option.
  PoseTracker(const cv::Mat& first_frame, const Pose2& initial_pose_stage,
              const cv::Matx33d& image_to_stage, const TrackerOptions& options = {},
              std::span<const Vec2> fingers_stage_um = {});

  /// The pose of the object in `frame` (CV_8UC1, the size of the first frame), with
  /// the fingers at `fingers_stage_um` when known, searched from
  /// `predicted_pose_stage` (e.g. the motion the fingers were commanded applied to the
  /// last pose) or, without one, from the last pose moved by the last frame's change.
  /// @throws std::invalid_argument for a frame of another size or type.
  TrackResult Track(const cv::Mat& frame, std::span<const Vec2> fingers_stage_um = {},
                    const std::optional<Pose2>& predicted_pose_stage = std::nullopt);

  /// The last pose tracked successfully (the initial pose at first).
  const Pose2& pose_stage() const { return pose_; }

 private:
  TrackerOptions options_;
  cv::Size frame_size_;
  cv::Matx33d image_to_stage_;
  cv::Matx33d stage_to_image_;
  std::vector<cv::Mat> template_levels_;       // CV_8U, finest first
  std::vector<cv::Mat> template_mask_levels_;  // CV_8U, finest first
  Pose2 pose_;
  Pose2 velocity_;  // change of pose over the last frame (zero after a failure)
};

}  // namespace microdex::vision
