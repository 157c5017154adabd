#include "vision/calibration.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "planner/base/number_text.h"

namespace microdex::vision {
namespace {

constexpr int kMinPoints = 4;
// Smallest over largest spread (eigenvalues of the point covariance) below which a
// point set counts as collinear.
constexpr double kCollinearRatio = 1e-8;

template <class Point>
void CheckSpread(std::span<const Point> points, const char* frame) {
  double mx = 0, my = 0;
  for (const Point& p : points) mx += p.x, my += p.y;
  mx /= points.size(), my /= points.size();
  double sxx = 0, syy = 0, sxy = 0;
  for (const Point& p : points) {
    sxx += (p.x - mx) * (p.x - mx), syy += (p.y - my) * (p.y - my), sxy += (p.x - mx) * (p.y - my);
  }
  const double mean = 0.5 * (sxx + syy);
  const double root = std::hypot(0.5 * (sxx - syy), sxy);
  const double largest = mean + root, smallest = mean - root;
  if (!(largest > 0.0) || smallest <= kCollinearRatio * largest) {
    throw std::invalid_argument(std::string("calibration points are degenerate in the ") + frame +
                                " frame: all of them lie on one line or one point");
  }
}

void CheckInput(std::span<const cv::Point2d> image_px, std::span<const Vec2> stage_um) {
  if (image_px.size() != stage_um.size()) {
    throw std::invalid_argument("calibration needs one stage point per image point, got " +
                                std::to_string(image_px.size()) + " image and " +
                                std::to_string(stage_um.size()) + " stage points");
  }
  if (image_px.size() < kMinPoints) {
    throw std::invalid_argument("calibration needs at least 4 point pairs, got " +
                                std::to_string(image_px.size()));
  }
  for (std::size_t i = 0; i < image_px.size(); ++i) {
    if (!std::isfinite(image_px[i].x) || !std::isfinite(image_px[i].y) || !std::isfinite(stage_um[i].x) ||
        !std::isfinite(stage_um[i].y)) {
      throw std::invalid_argument("calibration point pair " + std::to_string(i) + " has a non-finite coordinate");
    }
  }
  CheckSpread(image_px, "image");
  CheckSpread(stage_um, "stage");
}

double ReprojectionErrorPx(const cv::Matx33d& stage_to_image, cv::Point2d image, Vec2 stage) {
  const cv::Point2d d = ToImage(stage_to_image, stage) - image;
  return std::hypot(d.x, d.y);
}

}  // namespace

HomographyEstimate CalibrateHomography(std::span<const cv::Point2d> image_px, std::span<const Vec2> stage_um,
                                       double ransac_threshold_px) {
  CheckInput(image_px, stage_um);
  if (!(ransac_threshold_px > 0.0)) {
    throw std::invalid_argument("ransac_threshold_px must be positive, got " + NumberText(ransac_threshold_px));
  }
  std::vector<cv::Point2d> image(image_px.begin(), image_px.end()), stage;
  for (Vec2 p : stage_um) stage.emplace_back(p.x, p.y);

  // Stage -> image, so that the RANSAC threshold and the error are in pixels.
  const cv::Mat ransac = cv::findHomography(stage, image, cv::RANSAC, ransac_threshold_px, cv::noArray(), 5000, 0.9999);
  if (ransac.empty()) throw std::invalid_argument("calibration found no homography consistent with the points");
  cv::Matx33d stage_to_image(ransac);

  HomographyEstimate estimate;
  estimate.points = static_cast<int>(image.size());
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<cv::Point2d> image_in, stage_in;
    for (std::size_t i = 0; i < image.size(); ++i) {
      if (ReprojectionErrorPx(stage_to_image, image[i], stage_um[i]) <= ransac_threshold_px) {
        image_in.push_back(image[i]), stage_in.push_back(stage[i]);
      }
    }
    if (image_in.size() < kMinPoints) {
      throw std::invalid_argument("calibration found only " + std::to_string(image_in.size()) +
                                  " inliers, fewer than 4");
    }
    const cv::Mat refined = cv::findHomography(stage_in, image_in, 0);
    if (refined.empty()) throw std::invalid_argument("calibration refinement on the inliers failed");
    stage_to_image = cv::Matx33d(refined);
  }

  double sum_sq = 0;
  estimate.inlier_mask.assign(image.size(), 0);
  for (std::size_t i = 0; i < image.size(); ++i) {
    const double e = ReprojectionErrorPx(stage_to_image, image[i], stage_um[i]);
    if (e <= ransac_threshold_px) {
      estimate.inlier_mask[i] = 1, ++estimate.inliers, sum_sq += e * e;
    }
  }
  estimate.rms_reprojection_px = std::sqrt(sum_sq / estimate.inliers);
  const cv::Matx33d inverse = stage_to_image.inv();
  estimate.image_to_stage = inverse * (1.0 / inverse(2, 2));
  return estimate;
}

}  // namespace microdex::vision
