// The smoothed-curve option of the contour extraction (ExtractionOptions::smoothing_px,
// `microdex contour --smooth-um`) on an analytic image: an ellipse rendered by its
// exact pixel coverage, whose true outline is known.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/contour_extraction.h"

namespace microdex::vision {
namespace {

constexpr double kCx = 100.3, kCy = 80.7, kA = 70.0, kB = 45.0;  // image pixels
constexpr double kUmPerPx = 0.5;

bool InsideEllipse(double x, double y) {
  const double u = (x - kCx) / kA, v = (y - kCy) / kB;
  return u * u + v * v <= 1.0;
}

// Pixel (column c, row r) covers [c - 0.5, c + 0.5] x [r - 0.5, r + 0.5]; its level is
// the background plus the object's share of it, counted on 16 x 16 subsamples.
cv::Mat RenderedEllipse() {
  cv::Mat image(160, 200, CV_8U);
  constexpr int kSub = 16;
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) {
      int inside = 0;
      for (int i = 0; i < kSub; ++i) {
        for (int j = 0; j < kSub; ++j) {
          inside += InsideEllipse(c - 0.5 + (i + 0.5) / kSub, r - 0.5 + (j + 0.5) / kSub);
        }
      }
      image.at<std::uint8_t>(r, c) =
          static_cast<std::uint8_t>(std::lround(40 + 180.0 * inside / (kSub * kSub)));
    }
  }
  return image;
}

// The distance, in pixels, from image point (x, y) to the true ellipse: the nearest of
// 4000 samples of its parametrisation, refined by a ternary search around it.
double DistanceToEllipsePx(double x, double y) {
  const auto distance = [x, y](double t) {
    return std::hypot(x - (kCx + kA * std::cos(t)), y - (kCy + kB * std::sin(t)));
  };
  constexpr int kSamples = 4000;
  constexpr double kStep = 2 * M_PI / kSamples;
  int best = 0;
  for (int k = 1; k < kSamples; ++k) {
    if (distance(k * kStep) < distance(best * kStep)) best = k;
  }
  double lo = (best - 1) * kStep, hi = (best + 1) * kStep;
  for (int i = 0; i < 100; ++i) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (distance(m1) < distance(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  return distance(0.5 * (lo + hi));
}

double WorstDistancePx(const std::vector<Vec2>& points_um) {
  double worst = 0;
  for (const Vec2& p : points_um) {
    worst = std::max(worst, DistanceToEllipsePx(p.x / kUmPerPx, -p.y / kUmPerPx));
  }
  return worst;
}

// Vertices where the outline turns clockwise: a convex outline, traced
// counter-clockwise, has none.
int ConcaveVertices(const std::vector<Vec2>& points) {
  int concave = 0;
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = points[(i + n - 1) % n], b = points[i], c = points[(i + 1) % n];
    concave += Cross(b - a, c - b) < 0;
  }
  return concave;
}

// Verifies that the smoothed outline is convex like the ellipse, where the outline as
// traced has the pixel staircase (concave vertices), and that it stays as close to
// the true outline as the traced one, within the smoothing's shrinkage: the test
// would fail without the smoothing.
TEST(ContourSmoothingTest, SmoothedEllipseIsConvexAndOnTheTrueOutline) {
  const cv::Mat image = RenderedEllipse();
  ExtractionOptions traced;
  traced.tolerance_px = 0.01;
  const std::vector<Vec2> raw = ExtractContour(image, kUmPerPx, traced);
  EXPECT_GT(ConcaveVertices(raw), 10) << "the traced outline should show the staircase";

  ExtractionOptions smooth;  // the default simplification, a quarter pixel
  smooth.smoothing_px = 1.5;
  const std::vector<Vec2> smoothed = ExtractContour(image, kUmPerPx, smooth);
  EXPECT_EQ(ConcaveVertices(smoothed), 0);
  // The shrinkage sigma^2 / (2 R) is at most 1.5^2 / (2 * 45^2 / 70) = 0.04 px.
  const double raw_worst = WorstDistancePx(raw), worst = WorstDistancePx(smoothed);
  RecordProperty("traced_worst_px", std::to_string(raw_worst));
  RecordProperty("smoothed_worst_px", std::to_string(worst));
  EXPECT_LT(worst, raw_worst + 0.04);
  EXPECT_LT(worst, 0.25);
}

// Verifies that a negative smoothing is refused with the value named.
TEST(ContourSmoothingTest, RefusesANegativeSmoothing) {
  ExtractionOptions options;
  options.smoothing_px = -1;
  try {
    ExtractContour(RenderedEllipse(), kUmPerPx, options);
    FAIL() << "a negative smoothing was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("-1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace microdex::vision
