#include "vision/camera_model.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "planner/base/number_text.h"

namespace microdex::vision {
namespace {

constexpr int kImageSizePx = 1024;

// Image centre, pixel centres at integer coordinates.
cv::Matx33d CentreTranslation() {
  const double c = (kImageSizePx - 1) / 2.0;
  return {1, 0, c, 0, 1, c, 0, 0, 1};
}

void CheckPositive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string(name) + " must be positive and finite, got " +
                                NumberText(value));
  }
}

}  // namespace

CameraModel DefaultCameraModel(double field_of_view_um, double rotation_deg) {
  CheckPositive(field_of_view_um, "field_of_view_um");
  const double px_per_um = kImageSizePx / field_of_view_um;
  const double a = rotation_deg * std::numbers::pi / 180.0;
  const cv::Matx33d scale_flip(px_per_um, 0, 0, 0, -px_per_um, 0, 0, 0, 1);
  const cv::Matx33d rotation(std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1);
  // About 0.1 % change of scale from one side of the field to the other.
  const double tilt = 1e-3 / field_of_view_um;
  const cv::Matx33d perspective(1, 0, 0, 0, 1, 0, tilt, -0.5 * tilt, 1);
  CameraModel camera;
  camera.stage_to_image = CentreTranslation() * scale_flip * rotation * perspective;
  return camera;
}

CameraModel OrthographicCameraModel(double px_per_um) {
  CheckPositive(px_per_um, "px_per_um");
  CameraModel camera;
  camera.stage_to_image =
      CentreTranslation() * cv::Matx33d(px_per_um, 0, 0, 0, -px_per_um, 0, 0, 0, 1);
  return camera;
}

}  // namespace microdex::vision
