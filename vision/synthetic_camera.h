#pragma once

#include <cstdint>
#include <span>

#include <opencv2/core/mat.hpp>

#include "planner/geometry/contour.h"
#include "planner/geometry/pose.h"
#include "vision/camera_model.h"

namespace microdex::vision {

/// Gray levels of a synthetic frame (before blur and noise).
inline constexpr double kBackgroundGray = 30.0;  ///< the empty stage
inline constexpr double kFingerGray = 110.0;     ///< a finger tip seen from above
/// The object is bright (about 150..230) with a fixed texture in its own frame.
inline constexpr double kObjectBaseGray = 190.0;

/// Renders camera frames of a planar object and round finger tips on the stage, for
/// developing and testing calibration and tracking without hardware.
class SyntheticCamera {
 public:
  /// `object` is in its object frame (um); `finger_radius_um` > 0 is the radius of
  /// the finger disks.
  /// @throws std::invalid_argument naming a bad image size, noise, blur or radius.
  SyntheticCamera(CameraModel camera, Contour object, double finger_radius_um);

  /// A CV_8UC1 frame of the camera size: the object placed at `object_pose_stage`
  /// (bright, textured in its own frame so that rotation is observable even for a
  /// disk) on a dark background, the fingers at `fingers_stage_um` as mid-gray disks
  /// drawn on top (they occlude the object), with anti-aliased (area-coverage) edges,
  /// then Gaussian blur, then Gaussian noise drawn from `seed`. Parts outside the
  /// image are clipped. Deterministic in all its arguments.
  cv::Mat Render(const Pose2& object_pose_stage, std::span<const Vec2> fingers_stage_um,
                 std::uint64_t seed) const;

  /// Renders without the object (fingers only), as during calibration.
  cv::Mat RenderFingers(std::span<const Vec2> fingers_stage_um, std::uint64_t seed) const;

  /// The camera that frames are rendered with.
  const CameraModel& camera() const { return camera_; }
  /// The object, in its own frame (um).
  const Contour& object() const { return object_; }
  /// The radius of the finger disks (um).
  double finger_radius_um() const { return finger_radius_um_; }

 private:
  cv::Mat RenderScene(const Pose2* object_pose_stage, std::span<const Vec2> fingers_stage_um,
                      std::uint64_t seed) const;

  CameraModel camera_;
  Contour object_;
  double finger_radius_um_;
  cv::Mat texture_;                  // CV_32F gray levels over the object's bounding box
  cv::Matx33d texture_to_object_;    // texture pixel -> object frame (um)
};

}  // namespace microdex::vision
