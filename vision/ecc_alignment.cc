#include "vision/ecc_alignment.h"

#include <cmath>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "vision/stage_transforms.h"

namespace microdex::vision::internal {
namespace {

constexpr int kEccGaussianFilterSize = 5;

}  // namespace

cv::Matx33d Grid::PixelToObject() const {
  return {resolution_um_per_px, 0, -resolution_um_per_px * centre_px,
          0, resolution_um_per_px, -resolution_um_per_px * centre_px, 0, 0, 1};
}

Grid GridOf(const TrackerOptions& o, int level) {
  const double resolution = o.resolution_um_per_px * std::ldexp(1.0, level);
  const int half = static_cast<int>(std::ceil((o.object_radius_um + o.margin_um) / resolution));
  return {resolution, static_cast<double>(half), 2 * half + 1};
}

cv::Mat Rectify(const cv::Mat& frame, const cv::Matx33d& stage_to_image, const Pose2& pose, const Grid& grid) {
  cv::Mat out;
  cv::warpPerspective(frame, out, cv::Mat(stage_to_image * PoseMatrix(pose) * grid.PixelToObject()),
                      cv::Size(grid.size_px, grid.size_px), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                      cv::BORDER_REPLICATE);
  return out;
}

cv::Mat DiskMask(const Grid& grid) {
  cv::Mat mask = cv::Mat::zeros(grid.size_px, grid.size_px, CV_8U);
  const cv::Point centre(static_cast<int>(grid.centre_px), static_cast<int>(grid.centre_px));
  cv::circle(mask, centre, static_cast<int>(grid.centre_px), cv::Scalar(255), cv::FILLED);
  return mask;
}

cv::Mat ValidMask(const Grid& grid, const Pose2& pose, const cv::Matx33d& stage_to_image, cv::Size frame,
                  std::span<const Vec2> fingers_stage_um, double finger_mask_radius_um) {
  cv::Mat mask = DiskMask(grid);
  const cv::Matx33d to_image = stage_to_image * PoseMatrix(pose) * grid.PixelToObject();
  const double last = grid.size_px - 1.0;
  for (cv::Point2d corner : {cv::Point2d(0, 0), cv::Point2d(last, 0), cv::Point2d(0, last), cv::Point2d(last, last)}) {
    const cv::Point2d p = ToImage(to_image, {corner.x, corner.y});
    if (p.x < 0 || p.y < 0 || p.x > frame.width - 1 || p.y > frame.height - 1) {
      cv::Mat inside;
      cv::warpPerspective(cv::Mat(frame, CV_8U, cv::Scalar(255)), inside, cv::Mat(to_image), mask.size(),
                          cv::INTER_NEAREST | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT, cv::Scalar(0));
      mask &= inside;
      break;
    }
  }
  if (finger_mask_radius_um > 0) {
    const cv::Matx33d object_to_pixel = grid.PixelToObject().inv();
    for (Vec2 finger : fingers_stage_um) {
      const cv::Point2d f = ToImage(object_to_pixel, pose.ApplyInverse(finger));
      constexpr int kShift = 4;
      cv::circle(mask, cv::Point(static_cast<int>(std::lround(f.x * 16)), static_cast<int>(std::lround(f.y * 16))),
                 static_cast<int>(std::ceil(finger_mask_radius_um / grid.resolution_um_per_px * 16)), cv::Scalar(0),
                 cv::FILLED, cv::LINE_8, kShift);
    }
  }
  return mask;
}

double FingerMaskRadius(const TrackerOptions& o) {
  return o.finger_radius_um > 0 ? o.finger_radius_um + o.finger_mask_margin_um : 0.0;
}

Alignment AlignToTemplate(const std::vector<cv::Mat>& templates, const std::vector<cv::Mat>& template_masks,
                          const cv::Mat& frame, const cv::Matx33d& stage_to_image, const Pose2& estimate,
                          std::span<const Vec2> fingers_stage_um, const TrackerOptions& options, int motion) {
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, options.max_iterations,
                                  options.epsilon);
  Alignment out{estimate, 0.0};
  for (int level = static_cast<int>(templates.size()) - 1; level >= 0; --level) {
    const Grid grid = GridOf(options, level);
    const cv::Mat input = Rectify(frame, stage_to_image, out.pose_stage, grid);
    // The masks of the template and of this frame agree up to the small residual
    // motion that the finger mask margin covers.
    const cv::Mat mask = template_masks[level] & ValidMask(grid, out.pose_stage, stage_to_image, frame.size(),
                                                           fingers_stage_um, FingerMaskRadius(options));
    cv::Mat warp = cv::Mat::eye(2, 3, CV_32F);
    out.score = cv::findTransformECC(templates[level], input, warp, motion, criteria, mask, kEccGaussianFilterSize);
    // input(W u) = template(u): the object-frame correction p -> R p + d with
    // d = resolution * (R c + t - c), composed onto the estimate.
    const double angle = std::atan2(warp.at<float>(1, 0), warp.at<float>(0, 0));
    const double c = grid.centre_px, r = grid.resolution_um_per_px;
    const Vec2 d{r * (warp.at<float>(0, 0) * c + warp.at<float>(0, 1) * c + warp.at<float>(0, 2) - c),
                 r * (warp.at<float>(1, 0) * c + warp.at<float>(1, 1) * c + warp.at<float>(1, 2) - c)};
    out.pose_stage = {out.pose_stage.Apply(d), out.pose_stage.theta_rad + angle};
  }
  return out;
}

}  // namespace microdex::vision::internal
