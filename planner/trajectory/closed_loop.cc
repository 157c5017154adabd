#include "planner/trajectory/closed_loop.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "planner/base/number_text.h"
#include "planner/search/gaiting_path.h"
#include "planner/trajectory/plan_geometry.h"
#include "planner/trajectory/rolling_path.h"

namespace microdex {
namespace {

using internal::ThrowForStep;

constexpr int kBisections = 50;

// The abscissa of the contour point closest to `q` (object frame).
double ClosestAbscissa(const Contour& contour, Vec2 q) {
  const std::vector<Vec2>& p = contour.points();
  const int n = static_cast<int>(p.size());
  double best = std::numeric_limits<double>::infinity(), best_s = 0;
  for (int i = 0; i < n; ++i) {
    const Vec2 a = p[i], ab = p[(i + 1) % n] - p[i];
    const double f = std::clamp(Dot(q - a, ab) / Dot(ab, ab), 0.0, 1.0);
    const double d = Norm(q - (a + f * ab));
    if (d < best) {
      best = d;
      best_s = contour.vertex_abscissa_um(i) + f * Norm(ab);
    }
  }
  return best_s;
}

// The contour travel from `s_um` (signed as `direction`) whose rolling centre path is
// `length_um` long, by bisection (the path grows with the travel).
double TravelForPathLength(const Contour& contour, double radius_um, double s_um, double length_um,
                           int direction) {
  const auto length = [&](double travel) {
    return PathLength(RollingCentrePath(contour, radius_um, s_um, direction * travel));
  };
  double lo = 0, hi = length_um;
  while (length(hi) < length_um) hi *= 2;
  for (int i = 0; i < kBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    (length(mid) < length_um ? lo : hi) = mid;
  }
  return direction * 0.5 * (lo + hi);
}

// Whether `x` lies between `a` and `b` (inclusive, in either order).
bool Between(double x, double a, double b) { return std::min(a, b) <= x && x <= std::max(a, b); }

void ThrowForRange(const Plan& plan, int step) {
  if (step < 1 || step >= static_cast<int>(plan.steps.size())) {
    throw std::invalid_argument("plan step " + std::to_string(step) + " is out of range [1, " +
                                std::to_string(plan.steps.size()) + ")");
  }
}

void AppendCorrectedRoll(std::vector<TrajectoryFrame>& frames, const Plan& plan, int k,
                         const SampledContour& sampled, const Pose2& measured,
                         std::optional<double> target_rad, double speed) {
  internal::RollDirection(plan, k);
  const PlanStep& before = plan.steps[k - 1];
  const PlanStep& after = plan.steps[k];
  const double planned = RotationRad(sampled, after.rotation_index);
  const double target = target_rad.value_or(planned);
  if (!Between(target, RotationRad(sampled, before.rotation_index), planned)) {
    ThrowForStep(k, "target rotation " + NumberText(target) +
                        " rad is outside the roll's planned span (ends at " +
                        NumberText(planned) + " rad)");
  }
  const double r = sampled.radius_um();
  const double missing = target - measured.theta_rad;
  std::vector<internal::RollingFinger> paths;
  for (const PlanContact& c : before.contacts) {
    const Vec2 centre = measured.ApplyInverse(frames.front().fingers_world_um[c.finger]);
    const double s_now = ClosestAbscissa(sampled.contour(), centre);
    const double ds = missing == 0
                          ? 0.0
                          : TravelForPathLength(sampled.contour(), r, s_now, r * std::abs(missing),
                                                missing > 0 ? -1 : 1);
    paths.push_back({c.finger, RollingCentrePath(sampled.contour(), r, s_now, ds)});
  }
  internal::AppendRollFrames(frames, k, paths, measured.position_um, measured.theta_rad, missing, r,
                             speed);
}

void AppendCorrectedGaiting(std::vector<TrajectoryFrame>& frames, const PlanStep& step, int k,
                            const HandModel& hand, const Pose2& measured, double speed) {
  if (step.path_world_um.empty()) {
    ThrowForStep(k, "no gaiting path for finger " + std::to_string(step.finger));
  }
  const bool add = step.action == StepAction::kAdd;
  const Pose2 planned{hand.object_position_um(), step.rotation_deg * std::numbers::pi / 180.0};
  const std::size_t n = step.path_world_um.size();
  std::vector<Vec2> path;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = step.path_world_um[i];
    const Vec2 moved = measured.Apply(planned.ApplyInverse(p));
    // Weight 1 at the contact end (the last waypoint of an add, the first of a remove).
    const double along = n > 1 ? static_cast<double>(i) / (n - 1) : 1.0;
    const double weight = add ? along : 1.0 - along;
    path.push_back(p + weight * (moved - p));
  }
  internal::AppendGaitingFrames(frames, k, step.finger, path, add, speed);
}

}  // namespace

std::optional<double> ClosedLoopRollEndRad(const Plan& plan, const SampledContour& sampled,
                                           int step) {
  ThrowForRange(plan, step);
  if (plan.steps[step].action != StepAction::kRoll) return std::nullopt;
  const double planned = RotationRad(sampled, plan.steps[step].rotation_index);
  for (std::size_t k = step + 1; k < plan.steps.size(); ++k) {
    if (plan.steps[k].action == StepAction::kRoll) return planned;  // not the last roll
  }
  const double requested = RotationRad(sampled, plan.steps.front().rotation_index) +
                           plan.rotation_deg_requested * std::numbers::pi / 180.0;
  const double before = RotationRad(sampled, plan.steps[step - 1].rotation_index);
  return Between(requested, before, planned) ? requested : planned;
}

std::vector<TrajectoryFrame> StepFrames(std::span<const TrajectoryFrame> frames, int step) {
  std::vector<TrajectoryFrame> out;
  for (const TrajectoryFrame& frame : frames) {
    if (frame.step == step) out.push_back(frame);
  }
  return out;
}

std::vector<TrajectoryFrame> CorrectedStepFrames(const Plan& plan, const SampledContour& sampled,
                                                 const HandModel& hand, int step,
                                                 const Pose2& measured_pose,
                                                 std::span<const Vec2> start_fingers_world_um,
                                                 const TrajectoryOptions& options,
                                                 std::optional<double> target_rotation_rad) {
  ThrowForRange(plan, step);
  if (static_cast<int>(start_fingers_world_um.size()) != hand.fingers()) {
    ThrowForStep(step, std::to_string(start_fingers_world_um.size()) +
                           " start finger positions for a hand of " +
                           std::to_string(hand.fingers()));
  }
  if (!(options.max_speed_um_per_s > 0) || !std::isfinite(options.max_speed_um_per_s)) {
    ThrowForStep(step, "max_speed_um_per_s must be positive");
  }
  Plan filled = plan;
  FillPlanGeometry(filled, sampled, hand, options.clearance_um);
  TrajectoryFrame first;
  first.step = step;
  first.theta_rad = measured_pose.theta_rad;
  first.fingers_world_um.assign(start_fingers_world_um.begin(), start_fingers_world_um.end());
  first.engaged.assign(hand.fingers(), false);
  for (const PlanContact& c : filled.steps[step - 1].contacts) first.engaged[c.finger] = true;
  std::vector<TrajectoryFrame> frames{first};
  const PlanStep& current = filled.steps[step];
  switch (current.action) {
    case StepAction::kRoll:
      AppendCorrectedRoll(frames, filled, step, sampled, measured_pose, target_rotation_rad,
                          options.max_speed_um_per_s);
      break;
    case StepAction::kAdd:
    case StepAction::kRemove:
      if (target_rotation_rad) ThrowForStep(step, "a target rotation is for a roll only");
      AppendCorrectedGaiting(frames, current, step, hand, measured_pose,
                             options.max_speed_um_per_s);
      break;
    case StepAction::kStart:
      ThrowForStep(step, "only the first step can be a start");
  }
  return frames;
}

}  // namespace microdex
