#include "vision/polygon_fit.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace microdex::vision::internal {
namespace {

// Part of each side, at either end, left out of the line fit (rounded corners).
constexpr double kCornerTrimFraction = 0.15;
// |sin| of the angle between consecutive sides below which they count as parallel.
constexpr double kMinSideSine = 0.05;

struct Line {
  cv::Point2d point, direction;  // direction of unit length
};

// Indices in `boundary` of the Douglas-Peucker vertices (a subsequence of it).
std::vector<std::size_t> SimplifiedIndices(const std::vector<cv::Point2f>& boundary, double tolerance_px) {
  std::vector<cv::Point2f> simplified;
  cv::approxPolyDP(boundary, simplified, tolerance_px, true);
  std::vector<std::size_t> indices;
  indices.reserve(simplified.size());
  for (const cv::Point2f& v : simplified) {
    indices.push_back(std::find(boundary.begin(), boundary.end(), v) - boundary.begin());
  }
  std::sort(indices.begin(), indices.end());
  return indices;
}

Line FitSide(const std::vector<cv::Point2f>& boundary, std::size_t from, std::size_t to) {
  const std::size_t n = boundary.size(), length = (to + n - from) % n;
  const std::size_t trim = static_cast<std::size_t>(kCornerTrimFraction * length);
  std::vector<cv::Point2f> middle;
  for (std::size_t k = trim; k + trim <= length; ++k) middle.push_back(boundary[(from + k) % n]);
  cv::Vec4f line;
  cv::fitLine(middle, line, cv::DIST_L2, 0, 0.01, 0.01);
  return {{line[2], line[3]}, {line[0], line[1]}};
}

std::optional<cv::Point2d> Intersect(const Line& a, const Line& b) {
  const double cross = a.direction.cross(b.direction);
  if (std::abs(cross) < kMinSideSine) return std::nullopt;
  const double t = (b.point - a.point).cross(b.direction) / cross;
  return a.point + t * a.direction;
}

}  // namespace

std::vector<cv::Point2f> FitPolygon(const std::vector<cv::Point2f>& boundary, double tolerance_px,
                                    double min_side_px) {
  const std::vector<std::size_t> corners = SimplifiedIndices(boundary, tolerance_px);
  std::vector<Line> sides;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const std::size_t from = corners[i], to = corners[(i + 1) % corners.size()];
    if (cv::norm(boundary[to] - boundary[from]) >= min_side_px) sides.push_back(FitSide(boundary, from, to));
  }
  if (sides.size() < 3) return {};
  std::vector<cv::Point2f> polygon;
  for (std::size_t i = 0; i < sides.size(); ++i) {
    const std::optional<cv::Point2d> vertex = Intersect(sides[i], sides[(i + 1) % sides.size()]);
    if (!vertex) return {};
    polygon.emplace_back(static_cast<float>(vertex->x), static_cast<float>(vertex->y));
  }
  return polygon;
}

}  // namespace microdex::vision::internal
