#include "vision/pose_tracker.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "planner/base/number_text.h"
#include "vision/ecc_alignment.h"

namespace microdex::vision {
namespace {

constexpr int kMaxPyramidLevels = 5;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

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
  require(o.search_steps >= 0, "search_steps must be >= 0", o.search_steps);
  require(o.search_step_deg > 0 && o.search_step_deg < 180, "search_step_deg must be in (0, 180)",
          o.search_step_deg);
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
    const internal::Grid grid = internal::GridOf(options_, level);
    template_levels_.push_back(internal::Rectify(first_frame, stage_to_image_, pose_, grid));
    template_mask_levels_.push_back(internal::ValidMask(grid, pose_, stage_to_image_, frame_size_, fingers_stage_um,
                                                        internal::FingerMaskRadius(options_)));
  }
}

TrackResult PoseTracker::Track(const cv::Mat& frame, std::span<const Vec2> fingers_stage_um,
                               const std::optional<Pose2>& predicted_pose_stage) {
  CheckFrame(frame, frame_size_);
  const Pose2 prediction = predicted_pose_stage.value_or(
      Pose2{pose_.position_um + velocity_.position_um, pose_.theta_rad + velocity_.theta_rad});
  std::optional<internal::Alignment> best;
  // The prediction first; only when ECC does not converge from it, rotations around it
  // (nearest first), so a prediction off by more than ECC's basin is still found.
  for (int k = 0; k <= 2 * options_.search_steps; ++k) {
    const int side = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);
    const Pose2 start{prediction.position_um, prediction.theta_rad + side * options_.search_step_deg * kRadPerDeg};
    try {
      const internal::Alignment a = internal::AlignToTemplate(template_levels_, template_mask_levels_, frame,
                                                              stage_to_image_, start, fingers_stage_um, options_,
                                                              cv::MOTION_EUCLIDEAN);
      if (!best || a.score > best->score) best = a;
    } catch (const cv::Exception&) {
      continue;  // ECC diverged from this start
    }
    if (best->score >= options_.min_correlation) break;
  }
  if (!best || !(best->score >= options_.min_correlation)) {
    velocity_ = {};
    return {pose_, false, best ? best->score : 0.0};
  }
  velocity_ = {best->pose_stage.position_um - pose_.position_um, best->pose_stage.theta_rad - pose_.theta_rad};
  pose_ = best->pose_stage;
  return {pose_, true, best->score};
}

}  // namespace microdex::vision
