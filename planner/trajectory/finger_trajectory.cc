#include "planner/trajectory/finger_trajectory.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "planner/search/gaiting_path.h"
#include "planner/trajectory/plan_geometry.h"
#include "planner/trajectory/rolling_path.h"

namespace microdex {
namespace {

constexpr double kMaxRollSubstepRad = 0.5 * std::numbers::pi / 180.0;
constexpr double kMaxRollSubstepOfRadius = 1.0 / 20.0;

using internal::ThrowForStep;

// Appends `next` with the time its fastest finger needs.
void Append(std::vector<TrajectoryFrame>& frames, TrajectoryFrame next, double speed) {
  const TrajectoryFrame& last = frames.back();
  double longest = 0;
  for (std::size_t f = 0; f < next.fingers_world_um.size(); ++f) {
    longest = std::max(longest, Norm(next.fingers_world_um[f] - last.fingers_world_um[f]));
  }
  next.time_s = last.time_s + longest / speed;
  frames.push_back(std::move(next));
}

// docs/model.md section 6: t -> t + 1 moves every contact j -> j - 1, and t -> t - 1 the
// other way; every centre follows its offset path while the object turns.
void AppendRoll(std::vector<TrajectoryFrame>& frames, const Plan& plan, std::size_t k,
                const SampledContour& sampled, const HandModel& hand, double speed) {
  const PlanStep& before = plan.steps[k - 1];
  const PlanStep& after = plan.steps[k];
  const int dt = internal::RollDirection(plan, k);
  const double ds = -dt * sampled.step_um();
  std::vector<internal::RollingFinger> paths;
  for (const PlanContact& c : before.contacts) {
    const int next = ContactSample(after, c.finger);
    if (next != sampled.Wrap(c.sample - dt)) {
      ThrowForStep(k, "finger " + std::to_string(c.finger) + " rolls from sample " +
                          std::to_string(c.sample) + " to " + std::to_string(next) + ", not to " +
                          std::to_string(sampled.Wrap(c.sample - dt)));
    }
    paths.push_back({c.finger, RollingCentrePath(sampled.contour(), sampled.radius_um(),
                                                 sampled.sample(c.sample).s_um, ds)});
  }
  const double theta0 = RotationRad(sampled, before.rotation_index);
  const double dtheta = RotationRad(sampled, after.rotation_index) - theta0;
  internal::AppendRollFrames(frames, static_cast<int>(k), paths, hand.object_position_um(), theta0,
                             dtheta, sampled.radius_um(), speed);
}

}  // namespace

namespace internal {

int RollDirection(const Plan& plan, std::size_t k) {
  const int dt = plan.steps[k].rotation_index - plan.steps[k - 1].rotation_index;
  if (dt != 1 && dt != -1) {
    ThrowForStep(k, "a roll changes the rotation index by one, got " + std::to_string(dt));
  }
  return dt;
}

void AppendRollFrames(std::vector<TrajectoryFrame>& frames, int step,
                      std::span<const RollingFinger> fingers, Vec2 position_um, double theta0_rad,
                      double dtheta_rad, double radius_um, double speed_um_per_s) {
  double longest = 0;
  for (const RollingFinger& f : fingers) longest = std::max(longest, PathLength(f.path_object_um));
  const int substeps = std::max(
      {1, static_cast<int>(std::ceil(std::abs(dtheta_rad) / kMaxRollSubstepRad)),
       static_cast<int>(std::ceil(longest / (kMaxRollSubstepOfRadius * radius_um)))});
  for (int m = 1; m <= substeps; ++m) {
    const double alpha = static_cast<double>(m) / substeps;
    TrajectoryFrame frame = frames.back();
    frame.step = step;
    frame.theta_rad = theta0_rad + alpha * dtheta_rad;
    const Pose2 placement{position_um, frame.theta_rad};
    for (const RollingFinger& f : fingers) {
      frame.fingers_world_um[f.finger] =
          placement.Apply(PointAtLengthFraction(f.path_object_um, alpha));
    }
    Append(frames, std::move(frame), speed_um_per_s);
  }
}

void AppendGaitingFrames(std::vector<TrajectoryFrame>& frames, int step, int finger,
                         std::span<const Vec2> path_world_um, bool add, double speed_um_per_s) {
  for (std::size_t i = 0; i < path_world_um.size(); ++i) {
    TrajectoryFrame frame = frames.back();
    frame.step = step;
    frame.fingers_world_um[finger] = path_world_um[i];
    frame.engaged[finger] = add && i + 1 == path_world_um.size();
    Append(frames, std::move(frame), speed_um_per_s);
  }
}

}  // namespace internal

namespace {

void AppendGaiting(std::vector<TrajectoryFrame>& frames, const PlanStep& step, std::size_t k,
                   double speed) {
  if (step.path_world_um.empty()) {
    ThrowForStep(k, "no gaiting path for finger " + std::to_string(step.finger));
  }
  internal::AppendGaitingFrames(frames, static_cast<int>(k), step.finger, step.path_world_um,
                                step.action == StepAction::kAdd, speed);
}

}  // namespace

std::vector<TrajectoryFrame> BuildTrajectory(const Plan& plan, const SampledContour& sampled,
                                             const HandModel& hand,
                                             const TrajectoryOptions& options) {
  if (!(options.max_speed_um_per_s > 0) || !std::isfinite(options.max_speed_um_per_s)) {
    throw std::invalid_argument(
        fmt::format("max_speed_um_per_s must be positive, got {:g}", options.max_speed_um_per_s));
  }
  if (plan.steps.empty()) return {};
  Plan filled = plan;
  FillPlanGeometry(filled, sampled, hand, options.clearance_um);
  const int fingers = hand.fingers();
  const PlanStep& start = filled.steps.front();
  TrajectoryFrame first;
  first.theta_rad = RotationRad(sampled, start.rotation_index);
  first.engaged.assign(fingers, false);
  for (int f = 0; f < fingers; ++f) {
    first.fingers_world_um.push_back(start.fingers_world_um[f].value_or(hand.HomeWorld(f)));
    first.engaged[f] = start.fingers_world_um[f].has_value();
  }
  std::vector<TrajectoryFrame> frames{first};
  for (std::size_t k = 1; k < filled.steps.size(); ++k) {
    const PlanStep& step = filled.steps[k];
    switch (step.action) {
      case StepAction::kRoll:
        AppendRoll(frames, filled, k, sampled, hand, options.max_speed_um_per_s);
        break;
      case StepAction::kAdd:
      case StepAction::kRemove:
        AppendGaiting(frames, step, k, options.max_speed_um_per_s);
        break;
      case StepAction::kStart:
        ThrowForStep(k, "only the first step can be a start");
    }
  }
  return frames;
}

void WriteTrajectoryCsv(std::span<const TrajectoryFrame> frames, std::ostream& out) {
  out << "time_s,step,finger,x_um,y_um,theta_deg,engaged\n";
  for (const TrajectoryFrame& frame : frames) {
    const double theta_deg = frame.theta_rad * 180.0 / std::numbers::pi;
    for (std::size_t f = 0; f < frame.fingers_world_um.size(); ++f) {
      const Vec2 p = frame.fingers_world_um[f];
      out << fmt::format("{:.6f},{},{},{:.6f},{:.6f},{:.6f},{}\n", frame.time_s, frame.step, f, p.x,
                         p.y, theta_deg, frame.engaged[f] ? 1 : 0);
    }
  }
}

}  // namespace microdex
