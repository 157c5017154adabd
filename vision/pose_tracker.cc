#include "vision/pose_tracker.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "planner/base/number_text.h"
#include "vision/stage_transforms.h"

namespace microdex::vision {
namespace {

constexpr int kMaxPyramidLevels = 5;
constexpr int kEccGaussianFilterSize = 5;

void CheckOptions(const TrackerOptions& o) {
  auto require = [](bool ok, const std::string& what, double value) {
    if (!ok) throw std::invalid_argument("tracker option " + what + ", got " + NumberText(value));
  };
  require(o.object_radius_um > 0 && std::isfinite(o.object_radius_um), "object_radius_um must be positive", o.object_radius_um);
  require(o.margin_um >= 0 && std::isfinite(o.margin_um), "margin_um must be >= 0", o.margin_um);
  require(o.resolution_um_per_px > 0 && std::isfinite(o.resolution_um_per_px), "resolution_um_per_px must be positive",
          o.resolution_um_per_px);
  require(o.pyramid_levels >= 1 && o.pyramid_levels <= kMaxPyramidLevels, "pyramid_levels must be in 1..5",
          o.pyramid_levels);
  require(o.max_iterations >= 1, "max_iterations must be >= 1", o.max_iterations);
  require(o.epsilon > 0, "epsilon must be positive", o.epsilon);
  require(o.min_correlation > 0 && o.min_correlation < 1, "min_correlation must be in (0, 1)", o.min_correlation);
  require(o.finger_radius_um >= 0, "finger_radius_um must be >= 0", o.finger_radius_um);
  require(o.finger_mask_margin_um >= 0, "finger_mask_margin_um must be >= 0", o.finger_mask_margin_um);
}

void CheckFrame(const cv::Mat& frame, cv::Size expected) {
  if (frame.empty() || frame.type() != CV_8UC1) {
    throw std::invalid_argument("tracking needs a non-empty 8-bit single-channel frame");
  }
  if (expected.area() > 0 && frame.size() != expected) {
    throw std::invalid_argument("frame is " + std::to_string(frame.cols) + " x " + std::to_string(frame.rows) +
                                ", the tracker's first frame was " + std::to_string(expected.width) + " x " +
                                std::to_string(expected.height));
  }
}

// The sampling grid of one pyramid level: template pixel (u, v) is the object-frame
// point resolution * (u - centre, v - centre).
struct Grid {
  double resolution_um_per_px;
  double centre_px;
  int size_px;

  cv::Matx33d PixelToObject() const {
    return {resolution_um_per_px, 0, -resolution_um_per_px * centre_px,
            0, resolution_um_per_px, -resolution_um_per_px * centre_px, 0, 0, 1};
  }
};

Grid GridOf(const TrackerOptions& o, int level) {
  const double resolution = o.resolution_um_per_px * std::ldexp(1.0, level);
  const int half = static_cast<int>(std::ceil((o.object_radius_um + o.margin_um) / resolution));
  return {resolution, static_cast<double>(half), 2 * half + 1};
}

// The frame resampled on `grid` in the frame of an object at `pose`.
cv::Mat Rectify(const cv::Mat& frame, const cv::Matx33d& stage_to_image, const Pose2& pose, const Grid& grid) {
  cv::Mat out;
  cv::warpPerspective(frame, out, cv::Mat(stage_to_image * PoseMatrix(pose) * grid.PixelToObject()),
                      cv::Size(grid.size_px, grid.size_px), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                      cv::BORDER_REPLICATE);
  return out;
}

// Pixels of `grid` that carry object information for an object at `pose`: inside the
// template disk, inside the frame, away from the fingers.
cv::Mat ValidMask(const Grid& grid, const Pose2& pose, const cv::Matx33d& stage_to_image, cv::Size frame,
                  std::span<const Vec2> fingers_stage_um, double finger_mask_radius_um) {
  cv::Mat mask = cv::Mat::zeros(grid.size_px, grid.size_px, CV_8U);
  const cv::Point centre(static_cast<int>(grid.centre_px), static_cast<int>(grid.centre_px));
  cv::circle(mask, centre, static_cast<int>(grid.centre_px), cv::Scalar(255), cv::FILLED);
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

}  // namespace

PoseTracker::PoseTracker(const cv::Mat& first_frame, const Pose2& initial_pose_stage, const cv::Matx33d& image_to_stage,
                         const TrackerOptions& options, std::span<const Vec2> fingers_stage_um)
    : options_(options), frame_size_(first_frame.size()), image_to_stage_(image_to_stage), pose_(initial_pose_stage) {
  CheckOptions(options_);
  CheckFrame(first_frame, {});
  const double det = cv::determinant(image_to_stage_);
  if (!std::isfinite(det) || std::abs(det) < 1e-300) {
    throw std::invalid_argument("image_to_stage must be a finite invertible homography, its determinant is " +
                                NumberText(det));
  }
  stage_to_image_ = image_to_stage_.inv();
  for (int level = 0; level < options_.pyramid_levels; ++level) {
    const Grid grid = GridOf(options_, level);
    template_levels_.push_back(Rectify(first_frame, stage_to_image_, pose_, grid));
    template_mask_levels_.push_back(
        ValidMask(grid, pose_, stage_to_image_, frame_size_, fingers_stage_um, FingerMaskRadius(options_)));
  }
}

TrackResult PoseTracker::Track(const cv::Mat& frame, std::span<const Vec2> fingers_stage_um) {
  CheckFrame(frame, frame_size_);
  Pose2 estimate{pose_.position_um + velocity_.position_um, pose_.theta_rad + velocity_.theta_rad};
  double score = 0.0;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, options_.max_iterations,
                                  options_.epsilon);
  try {
    for (int level = options_.pyramid_levels - 1; level >= 0; --level) {
      const Grid grid = GridOf(options_, level);
      const cv::Mat input = Rectify(frame, stage_to_image_, estimate, grid);
      // The masks of the template and of this frame agree up to the small residual
      // motion that the finger mask margin covers.
      const cv::Mat mask = template_mask_levels_[level] &
                           ValidMask(grid, estimate, stage_to_image_, frame_size_, fingers_stage_um,
                                     FingerMaskRadius(options_));
      cv::Mat warp = cv::Mat::eye(2, 3, CV_32F);
      score = cv::findTransformECC(template_levels_[level], input, warp, cv::MOTION_EUCLIDEAN, criteria, mask,
                                   kEccGaussianFilterSize);
      // input(W u) = template(u): the object-frame correction p -> R p + d with
      // d = resolution * (R c + t - c), composed onto the estimate.
      const double angle = std::atan2(warp.at<float>(1, 0), warp.at<float>(0, 0));
      const double c = grid.centre_px, r = grid.resolution_um_per_px;
      const Vec2 d{r * (warp.at<float>(0, 0) * c + warp.at<float>(0, 1) * c + warp.at<float>(0, 2) - c),
                   r * (warp.at<float>(1, 0) * c + warp.at<float>(1, 1) * c + warp.at<float>(1, 2) - c)};
      estimate = {estimate.Apply(d), estimate.theta_rad + angle};
    }
  } catch (const cv::Exception&) {
    velocity_ = {};
    return {pose_, false, 0.0};
  }
  if (!(score >= options_.min_correlation)) {
    velocity_ = {};
    return {pose_, false, score};
  }
  velocity_ = {estimate.position_um - pose_.position_um, estimate.theta_rad - pose_.theta_rad};
  pose_ = estimate;
  return {pose_, true, score};
}

}  // namespace microdex::vision
