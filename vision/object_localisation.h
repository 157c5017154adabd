#pragma once

#include <span>
#include <string>

#include <opencv2/core.hpp>

#include "planner/geometry/contour.h"
#include "planner/geometry/pose.h"
#include "planner/geometry/symmetry.h"
#include "vision/pose_tracker.h"

namespace microdex::vision {

/// Tuning of LocaliseObject beyond the tracker's options (its grid, ECC and finger mask).
struct LocalisationOptions {
  /// Rotation steps of the coarse sweep of the outline, degrees.
  double sweep_step_deg = 2.0;
  /// The found region's area may differ from the object's by this fraction at most.
  double area_tolerance = 0.25;
  /// The final ECC correlation against the outline must reach this (the confidence).
  double min_confidence = 0.7;
  /// The object must stand out of the background by this many noise deviations.
  double min_contrast_sigmas = 8.0;
};

/// What LocaliseObject found: the pose, or why there is none.
struct Localisation {
  bool found = false;
  /// Why the object was not found (empty when found).
  std::string reason;
  /// The object's pose in the stage frame; its rotation is in [-period / 2, period / 2)
  /// of `symmetry` ((-180, 180] degrees without one; 0 when every rotation looks the same).
  Pose2 pose_stage;
  /// The ECC correlation of the outline at the pose, 0..1.
  double confidence = 0;
  /// The object outline's symmetry: the rotation is known modulo its period.
  RotationalSymmetry symmetry;
};

/// Finds `object` in `frame` (CV_8UC1) with no prior pose: the frame is split into
/// object and background (Otsu, away from the fingers at `fingers_stage_um`), the
/// largest bright region must have the object's area and lie inside the frame; its
/// centroid, rectified to the stage through `image_to_stage`, is the position; the
/// rotation maximises the overlap of the region with the object's outline over a sweep
/// of one symmetry period; ECC of the outline against the frame (the tracker's
/// alignment) then refines position and rotation (position alone for a disk).
/// A frame without the object, with it cut by the border, or with a region of
/// another size is not found, with the reason.
/// @throws std::invalid_argument for a bad frame, homography or option.
Localisation LocaliseObject(const cv::Mat& frame, const cv::Matx33d& image_to_stage, const Contour& object,
                            const TrackerOptions& tracker, std::span<const Vec2> fingers_stage_um = {},
                            const LocalisationOptions& options = {});

}  // namespace microdex::vision
