#include "vision/object_localisation.h"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "vision/ecc_alignment.h"
#include "vision/stage_transforms.h"

namespace microdex::vision {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr int kShift = 4;  // subpixel bits of the rasterised outline


void CheckInput(const cv::Mat& frame, const cv::Matx33d& image_to_stage, const LocalisationOptions& o) {
  if (frame.empty() || frame.type() != CV_8UC1) {
    throw std::invalid_argument("localisation needs a non-empty 8-bit single-channel frame");
  }
  const double det = cv::determinant(image_to_stage);
  if (!std::isfinite(det) || std::abs(det) < 1e-300) {
    throw std::invalid_argument("image_to_stage must be a finite invertible homography, its determinant is " +
                                fmt::format("{:g}", det));
  }
  if (!(o.sweep_step_deg > 0 && o.sweep_step_deg <= 45)) {
    throw std::invalid_argument("sweep_step_deg must be in (0, 45], got " + fmt::format("{:g}", o.sweep_step_deg));
  }
  if (!(o.area_tolerance > 0 && o.area_tolerance < 1)) {
    throw std::invalid_argument("area_tolerance must be in (0, 1), got " + fmt::format("{:g}", o.area_tolerance));
  }
  if (!(o.min_confidence > 0 && o.min_confidence < 1)) {
    throw std::invalid_argument("min_confidence must be in (0, 1), got " + fmt::format("{:g}", o.min_confidence));
  }
  if (!(o.min_contrast_sigmas > 0)) {
    throw std::invalid_argument("min_contrast_sigmas must be positive, got " + fmt::format("{:g}", o.min_contrast_sigmas));
  }
}

// Otsu's split of the valid pixels' gray levels: the threshold, the mean of each
// class and the background class's standard deviation.
struct Split {
  int threshold = 0;
  double background_mean = 0, object_mean = 0, background_sd = 0;
};

Split OtsuSplit(const cv::Mat& frame, const cv::Mat& valid) {
  std::array<double, 256> histogram{};
  for (int r = 0; r < frame.rows; ++r) {
    const uchar* gray = frame.ptr<uchar>(r);
    const uchar* ok = valid.ptr<uchar>(r);
    for (int c = 0; c < frame.cols; ++c) {
      if (ok[c] != 0) histogram[gray[c]] += 1;
    }
  }
  double total = 0, sum = 0;
  for (int g = 0; g < 256; ++g) total += histogram[g], sum += g * histogram[g];
  Split best;
  double best_variance = -1, weight0 = 0, sum0 = 0;
  for (int t = 0; t < 255; ++t) {
    weight0 += histogram[t];
    sum0 += t * histogram[t];
    const double weight1 = total - weight0;
    if (weight0 == 0 || weight1 == 0) continue;
    const double m0 = sum0 / weight0, m1 = (sum - sum0) / weight1;
    const double variance = weight0 * weight1 * (m1 - m0) * (m1 - m0);
    if (variance > best_variance) best_variance = variance, best = {t, m0, m1, 0};
  }
  double squares = 0, count = 0;
  for (int g = 0; g <= best.threshold; ++g) {
    squares += histogram[g] * (g - best.background_mean) * (g - best.background_mean);
    count += histogram[g];
  }
  best.background_sd = count > 0 ? std::sqrt(squares / count) : 0;
  return best;
}

// Micrometres of stage per image pixel around image point `p` (the square root of the
// local area scale of `image_to_stage`).
double UmPerPx(const cv::Matx33d& image_to_stage, cv::Point2d p) {
  const Vec2 o = ToStage(image_to_stage, p);
  const Vec2 dx = ToStage(image_to_stage, p + cv::Point2d(1, 0)) - o;
  const Vec2 dy = ToStage(image_to_stage, p + cv::Point2d(0, 1)) - o;
  return std::sqrt(std::abs(dx.x * dy.y - dx.y * dy.x));
}

// The outline of `object` rotated by `theta_rad` and shifted by `offset_um`, rasterised
// on `grid` (255 inside); LINE_AA gives anti-aliased edges.
cv::Mat Silhouette(const Contour& object, double theta_rad, Vec2 offset_um, const internal::Grid& grid,
                   int line_type) {
  std::vector<cv::Point> polygon;
  for (Vec2 p : object.points()) {
    const Vec2 q = Rotate(p, theta_rad) + offset_um;
    polygon.emplace_back(static_cast<int>(std::lround((grid.centre_px + q.x / grid.resolution_um_per_px) * 16)),
                         static_cast<int>(std::lround((grid.centre_px + q.y / grid.resolution_um_per_px) * 16)));
  }
  cv::Mat out = cv::Mat::zeros(grid.size_px, grid.size_px, CV_8U);
  const cv::Point* points = polygon.data();
  const int count = static_cast<int>(polygon.size());
  cv::fillPoly(out, &points, &count, 1, cv::Scalar(255), line_type, kShift);
  return out;
}

// The centroid of the set pixels of `mask` on `grid`, object frame of its grid (um).
Vec2 CentroidOn(const cv::Mat& mask, const internal::Grid& grid) {
  const cv::Moments m = cv::moments(mask, true);
  return {grid.resolution_um_per_px * (m.m10 / m.m00 - grid.centre_px),
          grid.resolution_um_per_px * (m.m01 / m.m00 - grid.centre_px)};
}

Localisation NotFound(Localisation out, std::string reason) {
  out.found = false;
  out.reason = "the object is not found in the frame: " + std::move(reason);
  return out;
}

}  // namespace

Localisation LocaliseObject(const cv::Mat& frame, const cv::Matx33d& image_to_stage, const Contour& object,
                            const TrackerOptions& tracker, std::span<const Vec2> fingers_stage_um,
                            const LocalisationOptions& options) {
  CheckInput(frame, image_to_stage, options);
  const cv::Matx33d stage_to_image = image_to_stage.inv();
  Localisation out;
  out.symmetry = SymmetryOf(object);

  // Object against background, away from the fingers.
  cv::Mat valid(frame.size(), CV_8U, cv::Scalar(255));
  const double mask_radius_um = internal::FingerMaskRadius(tracker);
  for (Vec2 finger : fingers_stage_um) {
    const cv::Point2d centre = ToImage(stage_to_image, finger);
    const double radius_px = mask_radius_um / UmPerPx(image_to_stage, centre);
    cv::circle(valid, cv::Point(static_cast<int>(std::lround(centre.x)), static_cast<int>(std::lround(centre.y))),
               static_cast<int>(std::ceil(radius_px)), cv::Scalar(0), cv::FILLED);
  }
  const Split split = OtsuSplit(frame, valid);
  const double contrast = split.object_mean - split.background_mean;
  if (!(contrast >= options.min_contrast_sigmas * std::max(split.background_sd, 1.0))) {
    return NotFound(out, fmt::format("the frame is uniform (its brightest pixels stand {:.1f} gray levels above the "
                                "rest, noise {:.1f}): the object lies outside the field of view",
                                contrast, split.background_sd));
  }

  // The largest bright region: inside the frame, of the object's area.
  const cv::Mat bright = (frame > split.threshold) & valid;
  cv::Mat labels, stats, centroids;
  const int regions = cv::connectedComponentsWithStats(bright, labels, stats, centroids, 8, CV_32S);
  int largest = 0;
  for (int i = 1; i < regions; ++i) {
    if (largest == 0 || stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(largest, cv::CC_STAT_AREA)) largest = i;
  }
  if (largest == 0) return NotFound(out, "no region stands out of the background");
  const cv::Rect box(stats.at<int>(largest, cv::CC_STAT_LEFT), stats.at<int>(largest, cv::CC_STAT_TOP),
                     stats.at<int>(largest, cv::CC_STAT_WIDTH), stats.at<int>(largest, cv::CC_STAT_HEIGHT));
  const cv::Point2d centre_px(centroids.at<double>(largest, 0), centroids.at<double>(largest, 1));
  const Vec2 rough_um = ToStage(image_to_stage, centre_px);
  if (box.x == 0 || box.y == 0 || box.x + box.width == frame.cols || box.y + box.height == frame.rows) {
    return NotFound(out, fmt::format("the largest bright region, around stage ({:.1f}, {:.1f}) um, is cut by the image "
                                "border: the object lies partly outside the field of view",
                                rough_um.x, rough_um.y));
  }
  const double um_per_px = UmPerPx(image_to_stage, centre_px);
  const double area_um2 = stats.at<int>(largest, cv::CC_STAT_AREA) * um_per_px * um_per_px;
  if (std::abs(area_um2 / object.area_um2() - 1) > options.area_tolerance) {
    return NotFound(out, fmt::format("the largest bright region covers {:.0f} um^2, the object {:.0f} um^2 (at most {:.0f} % "
                                "apart)",
                                area_um2, object.area_um2(), 100 * options.area_tolerance));
  }

  // Position: the region's centroid, measured on the stage-aligned grid (rectified,
  // so free of perspective), at the coarsest level.
  const cv::Mat region = (labels == largest);
  const int coarsest = tracker.pyramid_levels - 1;
  const internal::Grid coarse = internal::GridOf(tracker, coarsest);
  const cv::Mat seen_rough = internal::Rectify(region, stage_to_image, {rough_um, 0}, coarse) > 127;
  const Vec2 centre_um = rough_um + CentroidOn(seen_rough, coarse);
  const cv::Mat seen = internal::Rectify(region, stage_to_image, {centre_um, 0}, coarse) > 127;
  const cv::Mat seen_valid =
      internal::ValidMask(coarse, {centre_um, 0}, stage_to_image, frame.size(), fingers_stage_um, mask_radius_um);

  // Rotation: the outline over one symmetry period, least area of disagreement.
  double theta_rad = 0;
  if (!out.symmetry.continuous()) {
    const double period_deg = 360.0 / out.symmetry.order;
    double least = -1;
    for (double deg = 0; deg < period_deg; deg += options.sweep_step_deg) {
      const cv::Mat model = Silhouette(object, deg * kRadPerDeg, {}, coarse, cv::LINE_8);
      const double disagreement = cv::countNonZero((seen ^ model) & seen_valid);
      if (least < 0 || disagreement < least) least = disagreement, theta_rad = deg * kRadPerDeg;
    }
  }

  // Refinement: ECC of the outline (blurred like an optical edge) against the frame.
  std::vector<cv::Mat> templates, masks;
  for (int level = 0; level < tracker.pyramid_levels; ++level) {
    const internal::Grid grid = internal::GridOf(tracker, level);
    // 8-bit, as the rectified frame it is aligned with (ECC wants both of one type).
    cv::Mat outline = Silhouette(object, 0, {}, grid, cv::LINE_AA);
    cv::GaussianBlur(outline, outline, cv::Size(), 1.0);
    templates.push_back(outline);
    masks.push_back(internal::DiskMask(grid));
  }
  const int motion = out.symmetry.continuous() ? cv::MOTION_TRANSLATION : cv::MOTION_EUCLIDEAN;
  internal::Alignment aligned;
  try {
    aligned = internal::AlignToTemplate(templates, masks, frame, stage_to_image, {centre_um, theta_rad},
                                        fingers_stage_um, tracker, motion);
  } catch (const cv::Exception&) {
    return NotFound(out, fmt::format("the outline does not align with the region around ({:.1f}, {:.1f}) um", centre_um.x,
                                centre_um.y));
  }
  out.confidence = aligned.score;
  if (!(aligned.score >= options.min_confidence)) {
    return NotFound(out, fmt::format("the outline matches the region around ({:.1f}, {:.1f}) um with correlation {:.3f} only",
                                centre_um.x, centre_um.y, aligned.score) +
                             fmt::format(" (at least {:.3f})", options.min_confidence));
  }
  out.found = true;
  out.pose_stage = {aligned.pose_stage.position_um, out.symmetry.Reduce(aligned.pose_stage.theta_rad)};
  return out;
}

}  // namespace microdex::vision
