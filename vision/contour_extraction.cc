#include "vision/contour_extraction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "planner/base/number_text.h"
#include "vision/polygon_fit.h"

namespace microdex::vision {
namespace {

constexpr int kRegionMarginPx = 3;
constexpr double kMinObjectAreaPx = 9.0;
// Polygon sides shorter than this are corners rounded by blur (see FitPolygon).
constexpr double kMinPolygonSidePx = 4.0;

// `image` as CV_32F gray scaled to 0..255, the object bright.
cv::Mat NormalizedGray(const cv::Mat& image, bool dark_object) {
  cv::Mat gray;
  if (image.channels() == 3) {
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
  } else if (image.channels() == 1) {
    gray = image;
  } else {
    throw std::invalid_argument("contour extraction needs a gray or colour image, got " +
                                std::to_string(image.channels()) + " channels");
  }
  gray.convertTo(gray, CV_32F);
  double lo = 0, hi = 0;
  cv::minMaxLoc(gray, &lo, &hi);
  if (!(hi - lo > 1e-6 * std::max(1.0, std::abs(hi)))) {
    throw std::invalid_argument("contour extraction found no object: the image is uniform (level " +
                                NumberText(lo) + ")");
  }
  const double scale = 255.0 / (hi - lo);
  gray.convertTo(gray, CV_32F, dark_object ? -scale : scale, dark_object ? hi * scale : -lo * scale);
  return gray;
}

std::size_t Largest(const std::vector<std::vector<cv::Point>>& contours) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < contours.size(); ++i) {
    if (cv::contourArea(contours[i]) > cv::contourArea(contours[best])) best = i;
  }
  return best;
}

// The dense boundary of the largest bright object, in image pixels (subpixel).
std::vector<cv::Point2f> TraceBoundaryPx(const cv::Mat& image, const ExtractionOptions& options) {
  if (options.upsample < 1 || options.upsample > 16) {
    throw std::invalid_argument("upsample must be in 1..16, got " + std::to_string(options.upsample));
  }
  const cv::Mat gray = NormalizedGray(image, options.dark_object);
  cv::Mat gray8, binary;
  gray.convertTo(gray8, CV_8U);
  const double otsu = cv::threshold(gray8, binary, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  // The iso-level: halfway between the mean background and the mean object, where a
  // blurred edge crosses its true position.
  const double level = 0.5 * (cv::mean(gray, binary == 0)[0] + cv::mean(gray, binary)[0]);
  std::vector<std::vector<cv::Point>> coarse;
  cv::findContours(binary, coarse, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  if (coarse.empty() || cv::contourArea(coarse[Largest(coarse)]) < kMinObjectAreaPx) {
    throw std::invalid_argument("contour extraction found no object above the threshold level " +
                                NumberText(otsu));
  }
  const cv::Rect box = cv::boundingRect(coarse[Largest(coarse)]);
  if (box.x == 0 || box.y == 0 || box.br().x == image.cols || box.br().y == image.rows) {
    throw std::invalid_argument(
        "contour extraction: the largest object touches the image border (is the object darker than the "
        "background? then ask for a dark object)");
  }
  const cv::Rect region = (box + cv::Size(2 * kRegionMarginPx, 2 * kRegionMarginPx) -
                           cv::Point(kRegionMarginPx, kRegionMarginPx)) &
                          cv::Rect(0, 0, image.cols, image.rows);

  const int k = options.upsample;
  cv::Mat fine;
  cv::resize(gray(region), fine, region.size() * k, 0, 0, cv::INTER_LINEAR);
  cv::Mat fine_binary;
  cv::threshold(fine, fine_binary, level, 255, cv::THRESH_BINARY);
  fine_binary.convertTo(fine_binary, CV_8U);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(fine_binary, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  const std::vector<cv::Point>& chain = contours[Largest(contours)];

  // The chain runs through the centres of the outermost object pixels, on average half
  // a (fine) pixel inside the iso-line: push each point out along its normal.
  const double sign = cv::contourArea(chain, true) > 0 ? 1.0 : -1.0;
  std::vector<cv::Point2f> boundary;
  const std::size_t n = chain.size();
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point2d next = chain[(i + 1) % n], prev = chain[(i + n - 1) % n];
    cv::Point2d normal(next.y - prev.y, prev.x - next.x);
    const double length = std::hypot(normal.x, normal.y);
    if (length > 0) normal *= sign * 0.5 / length;  // outward: right of a positive (shoelace) chain
    const cv::Point2d p = cv::Point2d(chain[i]) + normal;
    boundary.emplace_back(static_cast<float>((p.x + 0.5) / k - 0.5 + region.x),
                          static_cast<float>((p.y + 0.5) / k - 0.5 + region.y));
  }
  return boundary;
}

std::vector<cv::Point2f> Simplify(const std::vector<cv::Point2f>& boundary, double tolerance_px) {
  if (!(tolerance_px > 0.0) || !std::isfinite(tolerance_px)) {
    throw std::invalid_argument("simplification tolerance must be positive, got " + NumberText(tolerance_px) +
                                " px");
  }
  std::vector<cv::Point2f> simplified;
  cv::approxPolyDP(boundary, simplified, tolerance_px, true);
  return simplified;
}

// `boundary` (closed) resampled every `spacing_px` of its length.
std::vector<cv::Point2d> Resampled(const std::vector<cv::Point2f>& boundary, double spacing_px) {
  const std::size_t n = boundary.size();
  std::vector<double> along(n + 1, 0.0);  // length from point 0 to point i (n: back to 0)
  for (std::size_t i = 0; i < n; ++i) {
    along[i + 1] = along[i] + cv::norm(boundary[(i + 1) % n] - boundary[i]);
  }
  const int count = std::max(3, static_cast<int>(std::round(along[n] / spacing_px)));
  std::vector<cv::Point2d> points;
  std::size_t segment = 0;
  for (int k = 0; k < count; ++k) {
    const double s = along[n] * k / count;
    while (segment + 1 < n && along[segment + 1] <= s) ++segment;
    const double length = along[segment + 1] - along[segment];
    const double u = length > 0 ? (s - along[segment]) / length : 0.0;
    const cv::Point2d a = boundary[segment], b = boundary[(segment + 1) % n];
    points.push_back(a + u * (b - a));
  }
  return points;
}

// `boundary` convolved along its length with a Gaussian of sd `sigma_px` (resampled
// every quarter pixel first, so that the kernel is the same everywhere).
std::vector<cv::Point2f> Smoothed(const std::vector<cv::Point2f>& boundary, double sigma_px) {
  if (!(sigma_px > 0.0) || !std::isfinite(sigma_px) || sigma_px > 100.0) {
    throw std::invalid_argument("smoothing must be in (0, 100] px, got " +
                                NumberText(sigma_px) + " px");
  }
  constexpr double kSpacingPx = 0.25;
  const std::vector<cv::Point2d> points = Resampled(boundary, kSpacingPx);
  const int n = static_cast<int>(points.size());
  const int half = std::min(n / 2, static_cast<int>(std::ceil(3.0 * sigma_px / kSpacingPx)));
  std::vector<double> kernel;
  double total = 0;
  for (int j = -half; j <= half; ++j) {
    const double d = j * kSpacingPx / sigma_px;
    kernel.push_back(std::exp(-0.5 * d * d));
    total += kernel.back();
  }
  std::vector<cv::Point2f> smoothed;
  for (int i = 0; i < n; ++i) {
    cv::Point2d sum(0, 0);
    for (int j = -half; j <= half; ++j) sum += kernel[j + half] * points[((i + j) % n + n) % n];
    smoothed.emplace_back(sum * (1.0 / total));
  }
  return smoothed;
}

// The boundary to simplify: smoothed when asked for.
std::vector<cv::Point2f> CurveBoundary(const std::vector<cv::Point2f>& boundary,
                                       const ExtractionOptions& options) {
  return options.smoothing_px == 0 ? boundary : Smoothed(boundary, options.smoothing_px);
}

// Image pixels to micrometres (to 0.001 um, as Contour::Make rounds) with y up,
// counter-clockwise.
std::vector<Vec2> ToMicrometres(const std::vector<cv::Point2f>& points_px, double um_per_px) {
  const auto round = [](double um) { return std::round(um * 1000.0) / 1000.0; };
  std::vector<Vec2> points;
  points.reserve(points_px.size());
  for (const cv::Point2f& p : points_px) points.push_back({round(p.x * um_per_px), round(-p.y * um_per_px)});
  double twice_area = 0;
  for (std::size_t i = 0; i < points.size(); ++i) twice_area += Cross(points[i], points[(i + 1) % points.size()]);
  if (twice_area < 0) std::reverse(points.begin(), points.end());
  return points;
}

void CheckInput(const cv::Mat& image, double um_per_px) {
  if (image.empty()) throw std::invalid_argument("contour extraction: the image is empty");
  if (!(um_per_px > 0.0) || !std::isfinite(um_per_px)) {
    throw std::invalid_argument("contour extraction: um_per_px must be positive and finite, got " +
                                NumberText(um_per_px));
  }
}

}  // namespace

std::vector<Vec2> ExtractContour(const cv::Mat& image, double um_per_px, const ExtractionOptions& options) {
  CheckInput(image, um_per_px);
  return ToMicrometres(
      Simplify(CurveBoundary(TraceBoundaryPx(image, options), options), options.tolerance_px),
      um_per_px);
}

ObjectShape ExtractObject(const cv::Mat& image, double um_per_px, const std::string& name,
                          const ExtractionOptions& options) {
  CheckInput(image, um_per_px);
  const std::vector<cv::Point2f> boundary = TraceBoundaryPx(image, options);
  if (!(options.polygon_tolerance_px > 0.0)) {
    throw std::invalid_argument("polygon_tolerance_px must be positive, got " +
                                NumberText(options.polygon_tolerance_px));
  }
  const std::vector<cv::Point2f> polygon =
      internal::FitPolygon(boundary, options.polygon_tolerance_px, kMinPolygonSidePx);
  if (polygon.size() >= 3 && static_cast<int>(polygon.size()) <= options.max_polygon_vertices) {
    return {name, ContourKind::kPolygon, ToMicrometres(polygon, um_per_px)};
  }
  return {name, ContourKind::kCurve,
          ToMicrometres(Simplify(CurveBoundary(boundary, options), options.tolerance_px), um_per_px)};
}

}  // namespace microdex::vision
