// DetectFingerCentres (declared in vision/calibration.h).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "vision/calibration.h"

#include "planner/base/number_text.h"

namespace microdex::vision {
namespace {

// A blob is a finger disk when its area is within this factor of pi r^2 ...
constexpr double kAreaTolerance = 0.5;
// ... and its circularity 4 pi A / P^2 is at least this.
constexpr double kMinCircularity = 0.7;
constexpr int kRefinements = 3;

struct Blob {
  cv::Point2d centre;
  double area_error = 0.0;  // |area / (pi r^2) - 1|
};

double Median(const cv::Mat& gray) {
  int histogram[256] = {};
  for (int r = 0; r < gray.rows; ++r) {
    const std::uint8_t* row = gray.ptr<std::uint8_t>(r);
    for (int c = 0; c < gray.cols; ++c) ++histogram[row[c]];
  }
  const long half = static_cast<long>(gray.total()) / 2;
  long seen = 0;
  for (int level = 0; level < 256; ++level) {
    seen += histogram[level];
    if (seen > half) return level;
  }
  return 255;
}

// The centroid of the disk near `centre`, weighting each pixel within radius_px + 4
// by (I - background) / (finger - background), without clamping, so that zero-mean
// noise in the ring around the disk adds no bias. `finger` is the mean level of the
// disk's interior.
cv::Point2d WeightedCentre(const cv::Mat& frame, cv::Point2d centre, double radius_px, double background) {
  for (int iteration = 0; iteration < kRefinements; ++iteration) {
    const double window = radius_px + 4.0, interior = std::max(1.0, radius_px - 3.0);
    const int x0 = std::max(0, static_cast<int>(std::floor(centre.x - window)));
    const int x1 = std::min(frame.cols - 1, static_cast<int>(std::ceil(centre.x + window)));
    const int y0 = std::max(0, static_cast<int>(std::floor(centre.y - window)));
    const int y1 = std::min(frame.rows - 1, static_cast<int>(std::ceil(centre.y + window)));
    double finger_sum = 0;
    int finger_count = 0;
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        if (std::hypot(x - centre.x, y - centre.y) <= interior) finger_sum += frame.at<std::uint8_t>(y, x), ++finger_count;
      }
    }
    const double contrast = finger_sum / std::max(1, finger_count) - background;
    if (!(contrast > 0.0)) return centre;
    double w_sum = 0, wx = 0, wy = 0;
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        if (std::hypot(x - centre.x, y - centre.y) > window) continue;
        const double w = (frame.at<std::uint8_t>(y, x) - background) / contrast;
        w_sum += w, wx += w * x, wy += w * y;
      }
    }
    if (!(w_sum > 0.0)) return centre;
    centre = {wx / w_sum, wy / w_sum};
  }
  return centre;
}

}  // namespace

std::vector<cv::Point2d> DetectFingerCentres(const cv::Mat& frame, int count, double radius_px) {
  if (frame.empty() || frame.type() != CV_8UC1) {
    throw std::invalid_argument("finger detection needs a non-empty 8-bit single-channel frame");
  }
  if (count <= 0) throw std::invalid_argument("finger count must be positive, got " + std::to_string(count));
  if (!(radius_px > 0.0) || !std::isfinite(radius_px)) {
    throw std::invalid_argument("finger radius must be positive, got " + NumberText(radius_px) + " px");
  }
  cv::Mat binary;
  cv::threshold(frame, binary, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(binary, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);

  const double expected_area = std::numbers::pi * radius_px * radius_px;
  const double background = Median(frame);
  std::vector<Blob> blobs;
  for (const auto& contour : contours) {
    const cv::Moments m = cv::moments(contour);
    const double perimeter = cv::arcLength(contour, true);
    const double area_error = std::abs(m.m00 / expected_area - 1.0);
    if (m.m00 <= 0 || area_error > kAreaTolerance) continue;
    if (4.0 * std::numbers::pi * m.m00 / (perimeter * perimeter) < kMinCircularity) continue;
    blobs.push_back({{m.m10 / m.m00, m.m01 / m.m00}, area_error});
  }
  if (static_cast<int>(blobs.size()) < count) {
    throw std::invalid_argument("finger detection found " + std::to_string(blobs.size()) + " disks of radius about " +
                                NumberText(radius_px) + " px, expected " + std::to_string(count));
  }
  std::sort(blobs.begin(), blobs.end(), [](const Blob& a, const Blob& b) { return a.area_error < b.area_error; });
  std::vector<cv::Point2d> centres;
  centres.reserve(count);
  for (int i = 0; i < count; ++i) centres.push_back(WeightedCentre(frame, blobs[i].centre, radius_px, background));
  std::sort(centres.begin(), centres.end(),
            [](const cv::Point2d& a, const cv::Point2d& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  return centres;
}

}  // namespace microdex::vision
