#include "planner/search/hand_model.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "planner/base/number_text.h"

namespace microdex {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

Vec2 Direction(double angle_deg) {
  const double a = angle_deg * std::numbers::pi / 180.0;
  return {std::cos(a), std::sin(a)};
}

// Finger f's base angle: 90 + 360 f / N degrees.
double BaseAngleDeg(int f, int fingers) { return 90.0 + 360.0 * f / fingers; }

FingerBase Box(Vec2 home_um, Vec2 centre_um, Vec2 half_um) {
  return {home_um, centre_um - half_um, centre_um + half_um};
}

std::vector<FingerBase> DefaultBases(int fingers, double lc_um, double radius_um, Vec2 o) {
  std::vector<FingerBase> bases;
  bases.reserve(fingers);
  const Vec2 lo{-kInfinity, -kInfinity}, hi{kInfinity, kInfinity};
  for (int f = 0; f < fingers; ++f) {
    bases.push_back(
        {o + (1.5 * lc_um + 4.0 * radius_um) * Direction(BaseAngleDeg(f, fingers)), lo, hi});
  }
  return bases;
}

std::vector<FingerBase> TriangularBases(int fingers, double scale_um, Vec2 o) {
  std::vector<FingerBase> bases;
  const Vec2 half{1.5 * scale_um, 1.5 * scale_um};
  for (int f = 0; f < fingers; ++f) {
    const Vec2 u = Direction(BaseAngleDeg(f, fingers));
    bases.push_back(Box(o + 1.5 * scale_um * u, o + 0.75 * scale_um * u, half));
  }
  return bases;
}

// Homes of one side: spread over y in [-0.75 R, 0.75 R], first finger highest.
double SideHomeY(int index, int count, double scale_um) {
  return count == 1 ? 0.0 : 0.75 * scale_um * (1.0 - 2.0 * index / (count - 1));
}

std::vector<FingerBase> RectangularBases(int fingers, double scale_um, Vec2 o) {
  std::vector<FingerBase> bases;
  const int left = (fingers + 1) / 2;
  const Vec2 half{1.5 * scale_um, 1.5 * scale_um};
  for (int f = 0; f < fingers; ++f) {
    const bool on_left = f < left;
    const double side = on_left ? -1.0 : 1.0;
    const int index = on_left ? f : f - left, count = on_left ? left : fingers - left;
    const Vec2 home = o + Vec2{side * 1.5 * scale_um, SideHomeY(index, count, scale_um)};
    bases.push_back(Box(home, o + Vec2{side * 0.75 * scale_um, 0.0}, half));
  }
  return bases;
}

void CheckBases(const std::vector<FingerBase>& bases, int fingers) {
  if (static_cast<int>(bases.size()) != fingers) {
    throw std::invalid_argument("hand.bases must be one base per finger (" +
                                std::to_string(fingers) + "), got " + std::to_string(bases.size()) +
                                " bases");
  }
  for (std::size_t i = 0; i < bases.size(); ++i) {
    const FingerBase& b = bases[i];
    const std::string field = "hand.bases[" + std::to_string(i) + "].";
    if (!(b.region_min_um.x <= b.region_max_um.x && b.region_min_um.y <= b.region_max_um.y)) {
      throw std::invalid_argument(field + "region_min_um must be at most region_max_um " +
                                  NumberListText({b.region_max_um.x, b.region_max_um.y}) + ", got " + NumberListText({b.region_min_um.x, b.region_min_um.y}));
    }
    const Vec2 h = b.home_um;
    if (!(std::isfinite(h.x) && std::isfinite(h.y) && h.x >= b.region_min_um.x &&
          h.x <= b.region_max_um.x && h.y >= b.region_min_um.y && h.y <= b.region_max_um.y)) {
      throw std::invalid_argument(field + "home_um must lie in its region, got " + NumberListText({h.x, h.y}));
    }
  }
}

}  // namespace

HandModel::HandModel(const HandSpec& spec, int fingers, const Contour& contour, double radius_um,
                     Vec2 object_position_um)
    : object_position_um_(object_position_um), radius_um_(radius_um) {
  if (!(radius_um > 0)) {
    throw std::invalid_argument("radius_um must be positive, got " + NumberText(radius_um));
  }
  if (fingers < 1) {
    throw std::invalid_argument("fingers must be positive, got " + std::to_string(fingers));
  }
  const double lc_um = contour.characteristic_length_um();
  const double scale_um = lc_um + radius_um;
  const std::string& preset = spec.preset;
  if (preset != "default" && preset != "triangular" && preset != "rectangular" &&
      preset != "custom") {
    throw std::invalid_argument(
        "hand.preset must be one of default, triangular, rectangular, custom, got \"" + preset +
        "\"");
  }
  // A preset already expanded into bases (params.h) is taken as given, like "custom".
  if (preset == "custom" || !spec.bases.empty()) {
    bases_ = spec.bases;
    unlimited_ = false;
  } else if (preset == "default") {
    bases_ = DefaultBases(fingers, lc_um, radius_um, object_position_um);
  } else if (preset == "triangular") {
    bases_ = TriangularBases(fingers, scale_um, object_position_um);
    unlimited_ = false;
  } else {
    bases_ = RectangularBases(fingers, scale_um, object_position_um);
    unlimited_ = false;
  }
  CheckBases(bases_, fingers);
}

bool HandModel::ReachesWorld(int finger, Vec2 world_um) const {
  const FingerBase& b = bases_[finger];
  return world_um.x >= b.region_min_um.x && world_um.x <= b.region_max_um.x &&
         world_um.y >= b.region_min_um.y && world_um.y <= b.region_max_um.y;
}

bool HandModel::Reaches(int finger, Vec2 centre_object_um, double theta_rad) const {
  return unlimited_ || ReachesWorld(finger, ToWorld(centre_object_um, theta_rad));
}

Vec2 HandModel::ToWorld(Vec2 object_um, double theta_rad) const {
  return Rotate(object_um, theta_rad) + object_position_um_;
}

Vec2 HandModel::ToObject(Vec2 world_um, double theta_rad) const {
  return Rotate(world_um - object_position_um_, -theta_rad);
}

Vec2 HandModel::HomeWorld(int finger) const { return bases_[finger].home_um; }

}  // namespace microdex
