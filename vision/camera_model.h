#pragma once

// opencv2/core.hpp, not only matx.hpp: it defines Matx operations such as inv().
#include <opencv2/core.hpp>

namespace microdex::vision {

/// A camera looking down on the stage: the image size, the homography from stage
/// coordinates (um, y up) to image pixels (x right, y down; pixel centres at integer
/// coordinates), and the image degradations a synthetic camera applies.
struct CameraModel {
  int width_px = 1024;   ///< image columns
  int height_px = 1024;  ///< image rows
  /// Maps homogeneous stage points (x_um, y_um, 1) to homogeneous image points.
  cv::Matx33d stage_to_image = cv::Matx33d::eye();
  /// Standard deviation of the additive Gaussian noise, in gray levels (0..255).
  double noise_sigma = 2.0;
  /// Standard deviation of the Gaussian optical blur, in pixels (0: none).
  double blur_sigma_px = 0.8;
};

/// A 1024 x 1024 camera whose field of view spans `field_of_view_um` across, centred
/// on the stage origin (stage (0, 0) is the image centre), rotated by `rotation_deg`
/// about the optical axis, with the image y axis pointing down and a slight
/// perspective tilt (about 0.1 % scale change across the field), so that calibration
/// has a non-trivial homography to recover.
/// @throws std::invalid_argument when `field_of_view_um` is not positive and finite.
CameraModel DefaultCameraModel(double field_of_view_um = 400.0, double rotation_deg = 3.0);

/// A 1024 x 1024 camera with `px_per_um` pixels per micrometre, no rotation and no
/// perspective: image = centre + px_per_um * (x, -y). Its inverse scale is exact, as
/// a contour extraction test needs.
/// @throws std::invalid_argument when `px_per_um` is not positive and finite.
CameraModel OrthographicCameraModel(double px_per_um);

}  // namespace microdex::vision
