#include "vision/object_localisation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "planner/io/object_file.h"
#include "tests/vision/scene.h"
#include "vision/camera_model.h"
#include "vision/synthetic_camera.h"

namespace microdex::vision {
namespace {

using ::testing::HasSubstr;

constexpr double kFingerRadiusUm = 5.0;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
/// The bounds of issue 13: within 1 um and 0.5 degree of the rendered pose.
constexpr double kPositionBoundUm = 1.0;
constexpr double kAngleBoundDeg = 0.5;
constexpr int kPlacements = 20;

Contour ObjectNamed(const std::string& spec) {
  if (spec.starts_with("examples/")) return Contour::Make(ReadObjectFile(std::string(MICRODEX_SOURCE_DIR) + "/" + spec));
  return testing::BuiltinContour(spec);
}

TrackerOptions OptionsFor(const Contour& object) { return testing::TrackerOptionsFor(object, kFingerRadiusUm); }

// Three fingers parked around the object, clear of it wherever it lies (as at their
// homes before an execution).
std::vector<Vec2> ParkedFingers(const Contour& object) {
  const double distance = object.characteristic_length_um() + 45.0;
  return {{0, distance}, {-distance, -0.5 * distance}, {distance, -0.5 * distance}};
}

// The angle between two rotations that the outline of `symmetry` cannot tell apart
// (0 for a disk), degrees.
double AngleErrorDeg(const RotationalSymmetry& symmetry, double measured_rad, double truth_rad) {
  if (symmetry.continuous()) return 0.0;
  return std::abs(measured_rad - symmetry.Nearest(truth_rad, measured_rad)) * kDegPerRad;
}

class LocalisationTest : public ::testing::TestWithParam<std::string> {};

// Verifies that 20 random placements (position within 40 um of the camera's centre,
// any rotation) are each found within the bounds, from the frame alone.
TEST_P(LocalisationTest, FindsRandomPlacementsWithinBounds) {
  const Contour object = ObjectNamed(GetParam());
  // The object anywhere in the placements, with a margin (as the daemon frames it).
  const CameraModel model = DefaultCameraModel(2 * (object.characteristic_length_um() + 80.0));
  const SyntheticCamera camera(model, object, kFingerRadiusUm);
  const std::vector<Vec2> fingers = ParkedFingers(object);
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> offset(-40.0, 40.0), turn(-std::numbers::pi, std::numbers::pi);
  std::vector<double> position_errors, angle_errors;
  for (int i = 0; i < kPlacements; ++i) {
    const Pose2 truth{{offset(rng), offset(rng)}, turn(rng)};
    const Localisation found = LocaliseObject(camera.Render(truth, fingers, i), model.stage_to_image.inv(), object,
                                              OptionsFor(object), fingers);
    ASSERT_TRUE(found.found) << "placement " << i << ": " << found.reason;
    position_errors.push_back(Norm(found.pose_stage.position_um - truth.position_um));
    angle_errors.push_back(AngleErrorDeg(found.symmetry, found.pose_stage.theta_rad, truth.theta_rad));
    EXPECT_LT(position_errors.back(), kPositionBoundUm) << "placement " << i;
    EXPECT_LT(angle_errors.back(), kAngleBoundDeg) << "placement " << i;
    EXPECT_GT(found.confidence, 0.7);
  }
  std::sort(position_errors.begin(), position_errors.end());
  std::sort(angle_errors.begin(), angle_errors.end());
  RecordProperty("max_position_um", std::to_string(position_errors.back()));
  RecordProperty("median_position_um", std::to_string(position_errors[kPlacements / 2]));
  RecordProperty("max_angle_deg", std::to_string(angle_errors.back()));
  RecordProperty("median_angle_deg", std::to_string(angle_errors[kPlacements / 2]));
}

INSTANTIATE_TEST_SUITE_P(Objects, LocalisationTest,
                         ::testing::Values("arbitrary", "polygon", "square200", "disk", "ellipse",
                                           "examples/objects/l_shape.json", "examples/objects/kidney.json",
                                           "examples/objects/gear.json"),
                         [](const auto& info) {
                           std::string name = info.param;
                           name = name.substr(name.find_last_of('/') + 1);
                           return name.substr(0, name.find('.'));
                         });

// Verifies that a symmetric outline is reported modulo its symmetry and says so: the
// square's rotation lies in [-45, 45) degrees, the disk's is 0, and the arbitrary
// object has none.
TEST(LocalisationSymmetryTest, ReportsTheRotationModuloTheSymmetry) {
  const CameraModel model = DefaultCameraModel();
  const Contour square = testing::BuiltinContour("square200");
  const SyntheticCamera square_camera(model, square, kFingerRadiusUm);
  const Pose2 turned{{5, -3}, 200.0 / kDegPerRad};
  const Localisation s =
      LocaliseObject(square_camera.Render(turned, {}, 1), model.stage_to_image.inv(), square, OptionsFor(square));
  ASSERT_TRUE(s.found) << s.reason;
  EXPECT_EQ(s.symmetry.order, 4);
  EXPECT_EQ(s.symmetry.Describe(), "modulo 90 deg");
  EXPECT_NEAR(s.pose_stage.theta_rad * kDegPerRad, 20.0, kAngleBoundDeg);

  const Contour disk = testing::BuiltinContour("disk");
  const SyntheticCamera disk_camera(model, disk, kFingerRadiusUm);
  const Localisation d =
      LocaliseObject(disk_camera.Render(turned, {}, 2), model.stage_to_image.inv(), disk, OptionsFor(disk));
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_TRUE(d.symmetry.continuous());
  EXPECT_EQ(d.symmetry.Describe(), "every rotation");
  EXPECT_EQ(d.pose_stage.theta_rad, 0.0);

  const Contour arbitrary = testing::BuiltinContour("arbitrary");
  EXPECT_EQ(SymmetryOf(arbitrary).order, 1);
}

// Verifies the refusals: the object far outside the field of view, and half outside
// it (cut by the border), are not found, and the reason says so.
TEST(LocalisationRefusalTest, RefusesAnObjectOutsideTheFieldOfView) {
  const Contour object = testing::BuiltinContour("arbitrary");
  const CameraModel model = DefaultCameraModel();  // 400 um across
  const SyntheticCamera camera(model, object, kFingerRadiusUm);
  const std::vector<Vec2> fingers = ParkedFingers(object);
  const Localisation away = LocaliseObject(camera.Render({{900, 0}, 0.2}, fingers, 1), model.stage_to_image.inv(),
                                           object, OptionsFor(object), fingers);
  EXPECT_FALSE(away.found);
  EXPECT_THAT(away.reason, HasSubstr("outside the field of view"));

  const Localisation cut = LocaliseObject(camera.Render({{200, 0}, 0.2}, {}, 2), model.stage_to_image.inv(), object,
                                          OptionsFor(object));
  EXPECT_FALSE(cut.found);
  EXPECT_THAT(cut.reason, HasSubstr("cut by the image border"));
}

// Verifies that a bright region of another size (here a finger disk, unmasked, with
// the object gone) is not taken for the object.
TEST(LocalisationRefusalTest, RefusesARegionOfAnotherSize) {
  const Contour object = testing::BuiltinContour("polygon");
  const CameraModel model = DefaultCameraModel();
  const SyntheticCamera camera(model, object, kFingerRadiusUm);
  const Localisation found = LocaliseObject(camera.RenderFingers(ParkedFingers(object), 3),
                                            model.stage_to_image.inv(), object, OptionsFor(object));
  EXPECT_FALSE(found.found);
  EXPECT_THAT(found.reason, HasSubstr("the object"));
  EXPECT_THAT(found.reason, HasSubstr("um^2"));
}

}  // namespace
}  // namespace microdex::vision
