#pragma once

// opencv2/core.hpp, not only matx.hpp: it defines Matx operations such as inv().
#include <opencv2/core.hpp>

#include "planner/geometry/pose.h"

namespace microdex::vision {

/// The homogeneous 3 x 3 matrix of `pose` (object frame -> stage frame).
cv::Matx33d PoseMatrix(const Pose2& pose);

/// The image point of stage point `stage_um` under `stage_to_image`.
cv::Point2d ToImage(const cv::Matx33d& stage_to_image, Vec2 stage_um);

/// The stage point of image point `image_px` under `image_to_stage`.
Vec2 ToStage(const cv::Matx33d& image_to_stage, cv::Point2d image_px);

}  // namespace microdex::vision
