#include "vision/synthetic_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "planner/base/number_text.h"
#include "vision/stage_transforms.h"

namespace microdex::vision {
namespace {

constexpr double kTextureUmPerPx = 0.25;
constexpr int kSupersampling = 4;
constexpr int kFingerPolygonVertices = 96;

// The object's texture at object-frame point p (um), for characteristic length l_um:
// a gentle gradient and three blobs, none of them symmetric, so that any rotation shows.
double TextureGray(Vec2 p, double l_um) {
  struct Blob {
    double x, y, sigma, amplitude;
  };
  static constexpr Blob kBlobs[] = {
      {0.35, 0.20, 0.15, 30.0}, {-0.30, 0.30, 0.20, -35.0}, {0.05, -0.40, 0.10, 25.0}};
  double gray = kObjectBaseGray + 15.0 * (p.x - 0.5 * p.y) / l_um;
  for (const Blob& b : kBlobs) {
    const double dx = p.x / l_um - b.x, dy = p.y / l_um - b.y;
    gray += b.amplitude * std::exp(-(dx * dx + dy * dy) / (2.0 * b.sigma * b.sigma));
  }
  return gray;
}

// The image rectangle (clipped to the frame) that holds the polygon, one pixel wider.
cv::Rect RegionOf(const std::vector<cv::Point2d>& polygon, cv::Size frame) {
  double x0 = polygon[0].x, x1 = x0, y0 = polygon[0].y, y1 = y0;
  for (const cv::Point2d& p : polygon) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const cv::Rect clip(0, 0, frame.width, frame.height);
  if (!(x1 > -2 && y1 > -2 && x0 < frame.width + 2 && y0 < frame.height + 2)) return {};
  const cv::Rect box(cv::Point(static_cast<int>(std::floor(x0)) - 1, static_cast<int>(std::floor(y0)) - 1),
                     cv::Point(static_cast<int>(std::ceil(x1)) + 2, static_cast<int>(std::ceil(y1)) + 2));
  return box & clip;
}

// The fraction of each pixel of `region` covered by `polygon` (image px), CV_32F in
// [0, 1], from a supersampled scan conversion with subpixel vertices.
cv::Mat Coverage(const std::vector<cv::Point2d>& polygon, const cv::Rect& region) {
  constexpr int kShift = 8;
  std::vector<cv::Point> fine;
  fine.reserve(polygon.size());
  for (const cv::Point2d& p : polygon) {
    // A pixel centre at image x lies at supersampled (x - x0 + 0.5) * k - 0.5.
    const double u = ((p.x - region.x + 0.5) * kSupersampling - 0.5) * (1 << kShift);
    const double v = ((p.y - region.y + 0.5) * kSupersampling - 0.5) * (1 << kShift);
    fine.emplace_back(static_cast<int>(std::lround(u)), static_cast<int>(std::lround(v)));
  }
  cv::Mat mask = cv::Mat::zeros(region.height * kSupersampling, region.width * kSupersampling, CV_8U);
  const cv::Point* points = fine.data();
  const int count = static_cast<int>(fine.size());
  cv::fillPoly(mask, &points, &count, 1, cv::Scalar(255), cv::LINE_8, kShift);
  cv::Mat coverage;
  cv::resize(mask, coverage, region.size(), 0, 0, cv::INTER_AREA);
  coverage.convertTo(coverage, CV_32F, 1.0 / 255.0);
  return coverage;
}

// frame(region) <- frame * (1 - coverage) + paint * coverage.
void Composite(cv::Mat& frame, const cv::Rect& region, const cv::Mat& coverage, const cv::Mat& paint) {
  cv::Mat target = frame(region);
  cv::Mat keep = 1.0 - coverage;
  target = target.mul(keep) + paint.mul(coverage);
}

void CheckCamera(const CameraModel& camera, double finger_radius_um) {
  if (camera.width_px <= 0 || camera.height_px <= 0) {
    throw std::invalid_argument("camera size must be positive, got " + std::to_string(camera.width_px) +
                                " x " + std::to_string(camera.height_px));
  }
  if (!(camera.noise_sigma >= 0.0) || !std::isfinite(camera.noise_sigma)) {
    throw std::invalid_argument("noise_sigma must be >= 0, got " + NumberText(camera.noise_sigma));
  }
  if (!(camera.blur_sigma_px >= 0.0) || !std::isfinite(camera.blur_sigma_px)) {
    throw std::invalid_argument("blur_sigma_px must be >= 0, got " + NumberText(camera.blur_sigma_px));
  }
  if (!(finger_radius_um > 0.0) || !std::isfinite(finger_radius_um)) {
    throw std::invalid_argument("finger_radius_um must be positive, got " + NumberText(finger_radius_um));
  }
}

}  // namespace

SyntheticCamera::SyntheticCamera(CameraModel camera, Contour object, double finger_radius_um)
    : camera_(camera), object_(std::move(object)), finger_radius_um_(finger_radius_um) {
  CheckCamera(camera_, finger_radius_um_);
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  for (Vec2 p : object_.points()) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const double margin = 2.0;
  x0 -= margin, y0 -= margin;
  const int cols = static_cast<int>(std::ceil((x1 + margin - x0) / kTextureUmPerPx)) + 1;
  const int rows = static_cast<int>(std::ceil((y1 + margin - y0) / kTextureUmPerPx)) + 1;
  texture_to_object_ = cv::Matx33d(kTextureUmPerPx, 0, x0, 0, kTextureUmPerPx, y0, 0, 0, 1);
  texture_.create(rows, cols, CV_32F);
  const double l_um = object_.characteristic_length_um();
  for (int r = 0; r < rows; ++r) {
    float* row = texture_.ptr<float>(r);
    for (int c = 0; c < cols; ++c) {
      row[c] = static_cast<float>(TextureGray({x0 + c * kTextureUmPerPx, y0 + r * kTextureUmPerPx}, l_um));
    }
  }
}

cv::Mat SyntheticCamera::Render(const Pose2& object_pose_stage, std::span<const Vec2> fingers_stage_um,
                                std::uint64_t seed) const {
  return RenderScene(&object_pose_stage, fingers_stage_um, seed);
}

cv::Mat SyntheticCamera::RenderFingers(std::span<const Vec2> fingers_stage_um, std::uint64_t seed) const {
  return RenderScene(nullptr, fingers_stage_um, seed);
}

cv::Mat SyntheticCamera::RenderScene(const Pose2* object_pose_stage, std::span<const Vec2> fingers_stage_um,
                                     std::uint64_t seed) const {
  const cv::Size size(camera_.width_px, camera_.height_px);
  cv::Mat frame(size, CV_32F, cv::Scalar(kBackgroundGray));
  if (object_pose_stage != nullptr) {
    const cv::Matx33d object_to_image = camera_.stage_to_image * PoseMatrix(*object_pose_stage);
    std::vector<cv::Point2d> outline;
    for (Vec2 p : object_.points()) outline.push_back(ToImage(object_to_image, p));
    const cv::Rect region = RegionOf(outline, size);
    if (!region.empty()) {
      const cv::Matx33d shift(1, 0, -region.x, 0, 1, -region.y, 0, 0, 1);
      cv::Mat paint;
      cv::warpPerspective(texture_, paint, cv::Mat(shift * object_to_image * texture_to_object_),
                          region.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
      Composite(frame, region, Coverage(outline, region), paint);
    }
  }
  for (Vec2 centre : fingers_stage_um) {
    std::vector<cv::Point2d> disk;
    for (int i = 0; i < kFingerPolygonVertices; ++i) {
      const double a = 2.0 * std::numbers::pi * i / kFingerPolygonVertices;
      disk.push_back(ToImage(camera_.stage_to_image, centre + finger_radius_um_ * Vec2{std::cos(a), std::sin(a)}));
    }
    const cv::Rect region = RegionOf(disk, size);
    if (region.empty()) continue;
    Composite(frame, region, Coverage(disk, region), cv::Mat(region.size(), CV_32F, cv::Scalar(kFingerGray)));
  }
  if (camera_.blur_sigma_px > 0.0) {
    cv::GaussianBlur(frame, frame, cv::Size(), camera_.blur_sigma_px, camera_.blur_sigma_px, cv::BORDER_REPLICATE);
  }
  if (camera_.noise_sigma > 0.0) {
    cv::Mat noise(size, CV_32F);
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, camera_.noise_sigma);
    frame += noise;
  }
  cv::Mat image;
  frame.convertTo(image, CV_8U);
  return image;
}

}  // namespace microdex::vision
