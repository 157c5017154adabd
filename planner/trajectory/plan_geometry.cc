#include "planner/trajectory/plan_geometry.h"

#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/search/gaiting_path.h"

namespace microdex {
namespace {

using internal::ThrowForStep;

std::vector<Vec2> OtherCentres(const std::vector<PlanContact>& contacts, int finger,
                               const SampledContour& sampled) {
  std::vector<Vec2> centres;
  for (const PlanContact& c : contacts) {
    if (c.finger != finger) centres.push_back(sampled.sample(c.sample).centre_um);
  }
  return centres;
}

}  // namespace

int ContactSample(const PlanStep& step, int finger) {
  for (const PlanContact& c : step.contacts) {
    if (c.finger == finger) return c.sample;
  }
  return -1;
}

namespace internal {

void ThrowForStep(std::size_t step, const std::string& what) {
  throw std::invalid_argument("plan step " + std::to_string(step) + ": " + what);
}

}  // namespace internal

double RotationRad(const SampledContour& sampled, int rotation_index) {
  return rotation_index * sampled.step_um() / sampled.radius_um();
}

void FillPlanGeometry(Plan& plan, const SampledContour& sampled, const HandModel& hand,
                      double clearance_um) {
  const int fingers = hand.fingers();
  GaitingCache gaiting_cache;
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    PlanStep& step = plan.steps[k];
    for (const PlanContact& c : step.contacts) {
      if (c.finger < 0 || c.finger >= fingers) {
        ThrowForStep(k, "finger " + std::to_string(c.finger) + " out of range");
      }
      if (c.sample < 0 || c.sample >= sampled.size()) {
        ThrowForStep(k, "sample " + std::to_string(c.sample) + " out of range");
      }
    }
    const double theta = RotationRad(sampled, step.rotation_index);
    step.rotation_deg = theta * 180.0 / std::numbers::pi;
    const auto filled = [fingers](const std::vector<std::optional<Vec2>>& centres) {
      return static_cast<int>(centres.size()) == fingers;
    };
    if (!filled(step.fingers_object_um) || !filled(step.fingers_world_um)) {
      step.fingers_object_um.assign(fingers, std::nullopt);
      step.fingers_world_um.assign(fingers, std::nullopt);
      for (const PlanContact& c : step.contacts) {
        const Vec2 centre = sampled.sample(c.sample).centre_um;
        step.fingers_object_um[c.finger] = centre;
        step.fingers_world_um[c.finger] = hand.ToWorld(centre, theta);
      }
    }
    const bool add = step.action == StepAction::kAdd;
    if ((!add && step.action != StepAction::kRemove) || !step.path_world_um.empty()) continue;
    // docs/model.md section 7: the finger moves while the object stands still.
    if (k == 0 || step.finger < 0 || step.finger >= fingers) {
      ThrowForStep(k,
                   "an add or remove step needs a previous step and a valid finger, got finger " +
                       std::to_string(step.finger));
    }
    const int f = step.finger;
    const int sample = ContactSample(add ? step : plan.steps[k - 1], f);
    if (sample < 0) {
      ThrowForStep(k, "finger " + std::to_string(f) + " has no contact to move to or from");
    }
    const GaitingEnd contact{true, sample}, home{false, 0};
    const std::vector<Vec2> others = OtherCentres(step.contacts, f, sampled);
    std::optional<std::vector<Vec2>> path = PlanGaitingPath(
        sampled, hand, f, theta, add ? home : contact, add ? contact : home, others, clearance_um,
        gaiting_cache);
    if (path) step.path_world_um = std::move(*path);
  }
}

}  // namespace microdex
