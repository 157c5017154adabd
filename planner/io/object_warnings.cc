#include "planner/io/object_warnings.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace microdex {
std::vector<std::string> ObjectWarnings(const std::string& name, const Contour& contour,
                                        const ModelParams& params) {
  std::vector<std::string> warnings;
  const std::vector<Vec2>& points = contour.points();
  const auto [min_x, max_x] = std::minmax_element(
      points.begin(), points.end(), [](Vec2 a, Vec2 b) { return a.x < b.x; });
  const auto [min_y, max_y] = std::minmax_element(
      points.begin(), points.end(), [](Vec2 a, Vec2 b) { return a.y < b.y; });
  const double width = max_x->x - min_x->x, height = max_y->y - min_y->y;
  const double size = std::max(width, height);
  if (size < kUsualObjectMinUm || size > kUsualObjectMaxUm) {
    warnings.push_back(fmt::format(
        "object '{}' is {:.4g} x {:.4g} um, outside the usual {:g} to {:g} um: check the file's units "
        "(--um-per-unit)",
        name.c_str(), width, height, kUsualObjectMinUm, kUsualObjectMaxUm));
  }
  if (params.radius_um > contour.characteristic_length_um()) {
    warnings.push_back(fmt::format(
        "the finger radius {:.4g} um is larger than object '{}' ({:.4g} um from its centroid to its "
        "farthest point): few or no contacts will be admissible",
        params.radius_um, name.c_str(), contour.characteristic_length_um()));
  }
  // The sampling rule: S = round(perimeter / step).
  const double samples = std::round(contour.perimeter_um() / params.step_um);
  if (samples > kManySamples) {
    warnings.push_back(fmt::format(
        "object '{}' gives {:.0f} samples (perimeter {:.4g} um at step {:.4g} um), more than {}: the "
        "maps will take long and much memory (a larger --step-um gives fewer)",
        name.c_str(), samples, contour.perimeter_um(), params.step_um, kManySamples));
  }
  return warnings;
}

}  // namespace microdex
