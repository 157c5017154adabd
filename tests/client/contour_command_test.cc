#include <algorithm>
#include <regex>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "planner/io/builtin_objects.h"
#include "planner/io/object_file.h"
#include "tests/client/run_cli.h"
#include "vision/camera_model.h"
#include "vision/synthetic_camera.h"

namespace microdex {
namespace {

using testing::CliResult;
using testing::RunCli;
using testing::TestDir;
using ::testing::HasSubstr;

constexpr double kPxPerUm = 2.56;

/// Writes a PNG of the built-in object `name` rendered by a camera with kPxPerUm
/// pixels per um, no rotation or perspective, default noise and blur.
std::string WriteRenderedObject(const std::filesystem::path& dir, const std::string& name) {
  const Contour object = Contour::Make(BuiltinObject(name));
  const cv::Mat image =
      vision::SyntheticCamera(vision::OrthographicCameraModel(kPxPerUm), object, 5.0).Render({}, {}, 9);
  std::string path = (dir / (name + ".png")).string();
  EXPECT_TRUE(cv::imwrite(path, image));
  return path;
}

double WorstDistanceUm(const Contour& from, const Contour& to) {
  double worst = 0;
  for (Vec2 p : from.points()) worst = std::max(worst, to.DistanceTo(p));
  return worst;
}

// Verifies the round trip image -> object file -> object: the file re-loads as the
// rendered built-in object (within a pixel, area within 1 %).
TEST(ContourCommandTest, ObjectFileFromRenderedImageMatchesTheObject) {
  const auto dir = TestDir();
  const std::string image = WriteRenderedObject(dir, "polygon");
  const CliResult result =
      RunCli(dir, "contour '" + image + "' --um-per-px " + std::to_string(1.0 / kPxPerUm) + " --out hexagon.json --name hexagon");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("wrote hexagon.json: polygon, 6 points"));

  const ObjectShape shape = ReadObjectFile((dir / "hexagon.json").string());
  EXPECT_EQ(shape.name, "hexagon");
  EXPECT_EQ(shape.kind, ContourKind::kPolygon);
  const Contour extracted = Contour::Make(shape);
  const Contour source = Contour::Make(BuiltinObject("polygon"));
  EXPECT_LT(WorstDistanceUm(extracted, source), 1.0 / kPxPerUm);
  EXPECT_LT(WorstDistanceUm(source, extracted), 1.0 / kPxPerUm);
  EXPECT_NEAR(extracted.area_um2() / source.area_um2(), 1.0, 0.01);
}

// Verifies that `plan` accepts the written object file (a curve, here).
TEST(ContourCommandTest, PlanAcceptsTheExtractedObject) {
  const auto dir = TestDir();
  const std::string image = WriteRenderedObject(dir, "arbitrary");
  const CliResult extracted = RunCli(dir, "contour '" + image + "' --um-per-px " + std::to_string(1.0 / kPxPerUm));
  ASSERT_EQ(extracted.exit_code, 0) << extracted.err;
  EXPECT_EQ(ParseObjectJson(extracted.out).kind, ContourKind::kCurve);
  testing::WriteText(dir, "arbitrary.json", extracted.out);
  const CliResult plan = RunCli(dir, "plan --object arbitrary.json --rotate 20 --no-files");
  EXPECT_EQ(plan.exit_code, 0) << plan.err;
  EXPECT_THAT(plan.out, HasSubstr("status    found"));
}

TEST(ContourCommandTest, RequiresTheScale) {
  const auto dir = TestDir();
  const CliResult result = RunCli(dir, "contour '" + WriteRenderedObject(dir, "polygon") + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("contour needs --um-per-px"));
}

TEST(ContourCommandTest, RefusesNonPositiveScale) {
  const auto dir = TestDir();
  const CliResult result = RunCli(dir, "contour '" + WriteRenderedObject(dir, "polygon") + "' --um-per-px -2");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("um_per_px must be positive and finite, got -2"));
}

TEST(ContourCommandTest, NamesAnUnreadableImage) {
  const auto dir = TestDir();
  testing::WriteText(dir, "not_an_image.png", "hello");
  const CliResult result = RunCli(dir, "contour not_an_image.png --um-per-px 1");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("cannot read an image from 'not_an_image.png'"));
}

// Verifies --epsilon-um: the printed fitted error stays within it (Douglas-Peucker
// keeps every traced point within the tolerance), and a larger tolerance gives fewer
// points.
TEST(ContourCommandTest, PrintsTheFittedErrorWithinEpsilon) {
  const auto dir = TestDir();
  const std::string image = WriteRenderedObject(dir, "arbitrary");
  const auto points_and_error = [&](const std::string& epsilon) {
    const CliResult run = RunCli(dir, "contour '" + image + "' --um-per-px " +
                                          std::to_string(1.0 / kPxPerUm) + " --epsilon-um " +
                                          epsilon + " --out a.json");
    EXPECT_EQ(run.exit_code, 0) << run.err;
    std::smatch match;
    EXPECT_TRUE(std::regex_search(run.out, match,
                                  std::regex(R"(curve, (\d+) points, .*fitted within ([0-9.e-]+) um)")))
        << run.out;
    return std::pair(std::stoi(match[1]), std::stod(match[2]));
  };
  const auto [fine_points, fine_error] = points_and_error("0.1");
  const auto [coarse_points, coarse_error] = points_and_error("0.5");
  EXPECT_LE(fine_error, 0.1 + 0.002);  // + the 0.001 um rounding of both outlines
  EXPECT_LE(coarse_error, 0.5 + 0.002);
  EXPECT_LT(coarse_points, fine_points);
}

// Verifies --smooth-um: a smoothed curve of the arbitrary object (its round parts)
// that plans, and a non-positive value refused with the value named.
TEST(ContourCommandTest, SmoothsACurveAndRefusesANonPositiveSmoothing) {
  const auto dir = TestDir();
  const std::string image = WriteRenderedObject(dir, "arbitrary");
  const std::string scale = " --um-per-px " + std::to_string(1.0 / kPxPerUm);
  const CliResult run = RunCli(dir, "contour '" + image + "'" + scale + " --smooth-um 0.5 --out a.json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("wrote a.json: curve"));
  const CliResult plan = RunCli(dir, "plan --object a.json --rotate 30 --no-files");
  EXPECT_EQ(plan.exit_code, 0) << plan.err;
  const CliResult bad = RunCli(dir, "contour '" + image + "'" + scale + " --smooth-um -1");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("--smooth-um must be positive, got -1"));
}

}  // namespace
}  // namespace microdex
