#include "planner/contact/params.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "planner/base/number_text.h"

namespace microdex {
namespace {

[[noreturn]] void Fail(const std::string& field, const std::string& rule,
                       const std::string& value) {
  throw std::invalid_argument(field + " must be " + rule + ", got " + value);
}

void RequireFinite(const std::string& field, double value) {
  if (!std::isfinite(value)) Fail(field, "finite", NumberText(value));
}

void RequireFinite(const std::string& field, Vec2 v) {
  if (!std::isfinite(v.x) || !std::isfinite(v.y)) Fail(field, "finite", NumberListText({v.x, v.y}));
}

void RequireFinite(const std::string& field, const Vec3& v) {
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
    Fail(field, "finite", NumberListText({v.x, v.y, v.z}));
  }
}

void RequirePositive(const std::string& field, double value) {
  RequireFinite(field, value);
  if (!(value > 0)) Fail(field, "positive", NumberText(value));
}

void RequireNonNegative(const std::string& field, double value) {
  RequireFinite(field, value);
  if (value < 0) Fail(field, "non-negative", NumberText(value));
}

void ValidateHand(const HandSpec& hand, int fingers) {
  const std::string& preset = hand.preset;
  if (preset != "default" && preset != "triangular" && preset != "rectangular" &&
      preset != "custom") {
    Fail("hand.preset", "one of default, triangular, rectangular, custom", "\"" + preset + "\"");
  }
  // A custom hand, or a preset already expanded into bases, has one base per finger.
  if (preset != "custom" && hand.bases.empty()) return;
  if (static_cast<int>(hand.bases.size()) != fingers) {
    Fail("hand.bases", "one base per finger (" + std::to_string(fingers) + ")",
         std::to_string(hand.bases.size()) + " bases");
  }
  for (size_t i = 0; i < hand.bases.size(); ++i) {
    const FingerBase& base = hand.bases[i];
    const std::string field = "hand.bases[" + std::to_string(i) + "].";
    RequireFinite(field + "home_um", base.home_um);
    RequireFinite(field + "region_min_um", base.region_min_um);
    RequireFinite(field + "region_max_um", base.region_max_um);
    if (base.region_min_um.x > base.region_max_um.x ||
        base.region_min_um.y > base.region_max_um.y) {
      Fail(field + "region_min_um", "at most region_max_um " + NumberListText({base.region_max_um.x, base.region_max_um.y}),
           NumberListText({base.region_min_um.x, base.region_min_um.y}));
    }
  }
}

}  // namespace

void ValidateParams(const ModelParams& params) {
  if (params.fingers < 2 || params.fingers > 5) {
    Fail("fingers", "between 2 and 5", std::to_string(params.fingers));
  }
  RequirePositive("radius_um", params.radius_um);
  RequireNonNegative("mu", params.mu);
  RequireNonNegative("pull_off_uN", params.pull_off_uN);
  RequirePositive("step_um", params.step_um);
  // docs/model.md section 6: a rotation step is step_um / radius_um radians.
  const double steps_per_turn = 2 * std::numbers::pi * params.radius_um / params.step_um;
  if (!(steps_per_turn <= kMaxRotationStepsPerTurn)) {
    Fail("radius_um / step_um", "at most " + NumberText(std::floor(kMaxRotationStepsPerTurn / (2 * std::numbers::pi))) +
             " (one turn in at most " + std::to_string(kMaxRotationStepsPerTurn) + " rotation steps)",
         NumberText(params.radius_um) + " / " + NumberText(params.step_um));
  }
  RequireNonNegative("gap_um", params.gap_um);
  if (!(params.corner_deg > 0 && params.corner_deg < 180)) {
    Fail("corner_deg", "in (0, 180)", NumberText(params.corner_deg));
  }
  RequireNonNegative("corner_clearance_um", params.corner_clearance_um);
  RequireNonNegative("min_margin", params.min_margin);
  RequireFinite("w_ext", params.w_ext);
  RequireFinite("w_sub", params.w_sub);
  // docs/model.md section 6: every cost must be positive.
  RequirePositive("cost_add_um", params.cost_add_um);
  RequirePositive("cost_readd_um", params.cost_readd_um);
  RequirePositive("cost_remove_um", params.cost_remove_um);
  ValidateHand(params.hand, params.fingers);
  RequireFinite("object_position_um", params.object_position_um);
  if (!(params.object_rotation_deg >= -180 && params.object_rotation_deg <= 180)) {
    Fail("object_rotation_deg", "in [-180, 180]", NumberText(params.object_rotation_deg));
  }
}

}  // namespace microdex
