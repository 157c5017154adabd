#include "vision/stage_transforms.h"

#include <cmath>

namespace microdex::vision {
namespace {

cv::Point2d Apply(const cv::Matx33d& h, double x, double y) {
  const cv::Vec3d q = h * cv::Vec3d(x, y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

}  // namespace

cv::Matx33d PoseMatrix(const Pose2& pose) {
  const double c = std::cos(pose.theta_rad), s = std::sin(pose.theta_rad);
  return {c, -s, pose.position_um.x, s, c, pose.position_um.y, 0, 0, 1};
}

cv::Point2d ToImage(const cv::Matx33d& stage_to_image, Vec2 stage_um) {
  return Apply(stage_to_image, stage_um.x, stage_um.y);
}

Vec2 ToStage(const cv::Matx33d& image_to_stage, cv::Point2d image_px) {
  const cv::Point2d q = Apply(image_to_stage, image_px.x, image_px.y);
  return {q.x, q.y};
}

}  // namespace microdex::vision
