#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "planner/geometry/vec.h"
#include "vision/stage_transforms.h"

namespace microdex::vision {

/// An estimated camera-to-stage homography and how well it explains the data.
struct HomographyEstimate {
  /// Maps homogeneous image pixels to homogeneous stage points (um).
  cv::Matx33d image_to_stage;
  /// Root mean square distance, in pixels, between the observed image points and the
  /// stage points mapped into the image, over the inliers.
  double rms_reprojection_px = 0.0;
  int inliers = 0;  ///< correspondences consistent with the homography
  int points = 0;   ///< correspondences given
  /// One flag per correspondence: 1 for an inlier, 0 for an outlier.
  std::vector<std::uint8_t> inlier_mask;
};

/// Estimates the homography from corresponding image points (px) and stage points
/// (um), e.g. observed finger centres and the commanded stage positions: RANSAC
/// (cv::findHomography, `ransac_threshold_px` on the reprojection error in the image),
/// then a least-squares refinement on the inliers.
/// @throws std::invalid_argument naming the problem: spans of different sizes, fewer
/// than 4 points, a non-finite coordinate, all points (nearly) collinear in either
/// frame, or no homography found.
HomographyEstimate CalibrateHomography(std::span<const cv::Point2d> image_px,
                                       std::span<const Vec2> stage_um,
                                       double ransac_threshold_px = 3.0);

/// Subpixel centres of the `count` finger disks of radius about `radius_px` in a
/// CV_8UC1 frame of mid-gray disks on a dark background (no object touching them, as
/// during calibration): a threshold halfway between background and finger level,
/// blobs whose area and shape match a disk, then intensity-weighted centroids.
/// Sorted by x, then y.
/// @throws std::invalid_argument for an empty or non-8-bit frame, a non-positive
/// count or radius, or fewer than `count` disks found (the message says how many).
std::vector<cv::Point2d> DetectFingerCentres(const cv::Mat& frame, int count, double radius_px);

}  // namespace microdex::vision
