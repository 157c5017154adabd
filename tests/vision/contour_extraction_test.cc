#include "vision/contour_extraction.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "tests/vision/error_message.h"
#include "tests/vision/scene.h"
#include "vision/camera_model.h"
#include "vision/synthetic_camera.h"

namespace microdex::vision {
namespace {

using ::testing::HasSubstr;

constexpr double kPxPerUm = 2.56;

/// The object rendered at the stage origin by a camera without rotation or
/// perspective, with the default noise and blur.
cv::Mat RenderedObject(const Contour& object) {
  return SyntheticCamera(OrthographicCameraModel(kPxPerUm), object, 5.0).Render({}, {}, 3);
}

/// Symmetric Hausdorff distance between two contours: vertices against the other
/// contour, and the source densely sampled (every 0.05 um) against the extracted one.
double HausdorffUm(const Contour& source, const Contour& extracted) {
  double worst = 0;
  for (Vec2 p : extracted.points()) worst = std::max(worst, source.DistanceTo(p));
  for (double s = 0; s < source.perimeter_um(); s += 0.05) worst = std::max(worst, extracted.DistanceTo(source.PointAt(s)));
  return worst;
}

class ExtractionTest : public ::testing::TestWithParam<std::string> {};

// Verifies that the contour extracted from a rendered image matches the source:
// both centred by Contour::Make, Hausdorff distance below one pixel, area within 1 %.
TEST_P(ExtractionTest, ExtractedContourMatchesTheSourceObject) {
  const Contour source = testing::BuiltinContour(GetParam());
  const ObjectShape shape = ExtractObject(RenderedObject(source), 1.0 / kPxPerUm, GetParam());
  const Contour extracted = Contour::Make(shape);
  const double hausdorff_um = HausdorffUm(source, extracted);
  EXPECT_LT(hausdorff_um, 1.0 / kPxPerUm);
  RecordProperty("hausdorff_um", std::to_string(hausdorff_um));
  EXPECT_NEAR(extracted.area_um2() / source.area_um2(), 1.0, 0.01);
  EXPECT_EQ(shape.kind, source.kind());
  if (source.kind() == ContourKind::kPolygon) {
    EXPECT_EQ(shape.points_um.size(), source.points().size());
  }
}

INSTANTIATE_TEST_SUITE_P(BuiltinObjects, ExtractionTest, ::testing::Values("arbitrary", "polygon", "ellipse"));

// Verifies the documented frame: x = column * scale, y = -row * scale.
TEST(ExtractContourTest, KeepsImageCoordinatesWithYUp) {
  cv::Mat image(200, 300, CV_8UC1, cv::Scalar(10));
  cv::rectangle(image, cv::Point(100, 50), cv::Point(199, 89), cv::Scalar(250), cv::FILLED);
  const std::vector<Vec2> points = ExtractContour(image, 2.0);
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (Vec2 p : points) {
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x), min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  // Pixels 100..199 cover x in [99.5, 199.5] px; rows 50..89 cover [49.5, 89.5] px.
  EXPECT_NEAR(min_x, 2.0 * 99.5, 0.5);
  EXPECT_NEAR(max_x, 2.0 * 199.5, 0.5);
  EXPECT_NEAR(max_y, -2.0 * 49.5, 0.5);
  EXPECT_NEAR(min_y, -2.0 * 89.5, 0.5);
}

TEST(ExtractContourTest, FindsADarkObjectWhenAskedTo) {
  cv::Mat image(200, 200, CV_8UC1, cv::Scalar(240));
  cv::circle(image, cv::Point(100, 100), 40, cv::Scalar(20), cv::FILLED);
  ExtractionOptions options;
  options.dark_object = true;
  const Contour contour = Contour::Make({"dark", ContourKind::kCurve, ExtractContour(image, 1.0, options)});
  // The area of the drawn disk is its pixel count (1 um per pixel).
  const double pixels = cv::countNonZero(image < 128);
  EXPECT_NEAR(contour.area_um2() / pixels, 1.0, 0.01);
}

std::string ExtractionError(const cv::Mat& image, double um_per_px) {
  return testing::InvalidArgumentMessage([&] { ExtractContour(image, um_per_px); });
}

TEST(ExtractContourTest, RefusesAnEmptyImage) {
  EXPECT_THAT(ExtractionError(cv::Mat(), 1.0), HasSubstr("the image is empty"));
}

TEST(ExtractContourTest, RefusesAnImageWithoutObject) {
  EXPECT_THAT(ExtractionError(cv::Mat(50, 50, CV_8UC1, cv::Scalar(77)), 1.0), HasSubstr("image is uniform"));
}

TEST(ExtractContourTest, RefusesNonPositiveScale) {
  cv::Mat image(50, 50, CV_8UC1, cv::Scalar(0));
  cv::circle(image, cv::Point(25, 25), 10, cv::Scalar(255), cv::FILLED);
  EXPECT_THAT(ExtractionError(image, 0.0), HasSubstr("um_per_px must be positive and finite, got 0"));
  EXPECT_THAT(ExtractionError(image, -1.0), HasSubstr("got -1"));
  EXPECT_THAT(ExtractionError(image, std::numeric_limits<double>::infinity()), HasSubstr("um_per_px must be positive"));
}

TEST(ExtractContourTest, RefusesAnObjectCutByTheBorder) {
  cv::Mat image(50, 50, CV_8UC1, cv::Scalar(0));
  cv::circle(image, cv::Point(0, 25), 10, cv::Scalar(255), cv::FILLED);
  EXPECT_THAT(ExtractionError(image, 1.0), HasSubstr("touches the image border"));
}

}  // namespace
}  // namespace microdex::vision
