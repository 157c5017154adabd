#pragma once

#include <span>
#include <vector>

// opencv2/core.hpp, not only matx.hpp: it defines Matx operations such as inv().
#include <opencv2/core.hpp>

#include "planner/geometry/pose.h"
#include "vision/pose_tracker.h"

// The object-frame resampling and ECC alignment that PoseTracker and LocaliseObject
// share.
namespace microdex::vision::internal {

/// The sampling grid of one pyramid level: template pixel (u, v) is the object-frame
/// point resolution * (u - centre, v - centre).
struct Grid {
  double resolution_um_per_px;
  double centre_px;
  int size_px;

  /// Template pixel -> object frame (um).
  cv::Matx33d PixelToObject() const;
};

/// The grid of pyramid level `level` (0 finest) for `options`: the object disk plus
/// the margin, at the resolution halved per level.
Grid GridOf(const TrackerOptions& options, int level);

/// The frame resampled on `grid` in the frame of an object at `pose`.
cv::Mat Rectify(const cv::Mat& frame, const cv::Matx33d& stage_to_image, const Pose2& pose, const Grid& grid);

/// The template disk of `grid` (255 inside).
cv::Mat DiskMask(const Grid& grid);

/// Pixels of `grid` that carry object information for an object at `pose`: inside
/// the template disk, inside the frame, farther than `finger_mask_radius_um` from the
/// fingers (0: no finger mask).
cv::Mat ValidMask(const Grid& grid, const Pose2& pose, const cv::Matx33d& stage_to_image, cv::Size frame,
                  std::span<const Vec2> fingers_stage_um, double finger_mask_radius_um);

/// The finger mask radius of `options` (0 when fingers are not masked).
double FingerMaskRadius(const TrackerOptions& options);

/// What AlignToTemplate found.
struct Alignment {
  Pose2 pose_stage;
  double score = 0;  ///< the ECC correlation coefficient at the finest level
};

/// Aligns `frame` to the object-frame `templates` (CV_8U, finest first, on the
/// grids of GridOf) with masks `template_masks`, from `estimate`, coarse to fine by
/// cv::findTransformECC with `motion` (cv::MOTION_EUCLIDEAN or cv::MOTION_TRANSLATION).
/// @throws cv::Exception when ECC diverges.
Alignment AlignToTemplate(const std::vector<cv::Mat>& templates, const std::vector<cv::Mat>& template_masks,
                          const cv::Mat& frame, const cv::Matx33d& stage_to_image, const Pose2& estimate,
                          std::span<const Vec2> fingers_stage_um, const TrackerOptions& options, int motion);

}  // namespace microdex::vision::internal
