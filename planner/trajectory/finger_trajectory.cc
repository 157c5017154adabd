#include "planner/trajectory/finger_trajectory.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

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

// MODEL.md section 6: t -> t + 1 moves every contact j -> j - 1, and t -> t - 1 the
// other way; every centre follows its offset path while the object turns.
void AppendRoll(std::vector<TrajectoryFrame>& frames, const Plan& plan, std::size_t k,
                const SampledContour& sampled, const HandModel& hand, double speed) {
  const PlanStep& before = plan.steps[k - 1];
  const PlanStep& after = plan.steps[k];
  const int dt = after.rotation_index - before.rotation_index;
  if (dt != 1 && dt != -1) {
    ThrowForStep(k, "a roll changes the rotation index by one, got " + std::to_string(dt));
  }
  const double ds = -dt * sampled.step_um();
  std::vector<std::pair<int, std::vector<Vec2>>> paths;
  double longest = 0;
  for (const PlanContact& c : before.contacts) {
    const int next = ContactSample(after, c.finger);
    if (next != sampled.Wrap(c.sample - dt)) {
      ThrowForStep(k, "finger " + std::to_string(c.finger) + " rolls from sample " +
                          std::to_string(c.sample) + " to " + std::to_string(next) + ", not to " +
                          std::to_string(sampled.Wrap(c.sample - dt)));
    }
    paths.emplace_back(c.finger, RollingCentrePath(sampled.contour(), sampled.radius_um(),
                                                   sampled.sample(c.sample).s_um, ds));
    longest = std::max(longest, PathLength(paths.back().second));
  }
  const double theta0 = RotationRad(sampled, before.rotation_index);
  const double dtheta = RotationRad(sampled, after.rotation_index) - theta0;
  const int substeps = std::max(
      {1, static_cast<int>(std::ceil(std::abs(dtheta) / kMaxRollSubstepRad)),
       static_cast<int>(std::ceil(longest / (kMaxRollSubstepOfRadius * sampled.radius_um())))});
  for (int m = 1; m <= substeps; ++m) {
    const double alpha = static_cast<double>(m) / substeps;
    TrajectoryFrame frame = frames.back();
    frame.step = static_cast<int>(k);
    frame.theta_rad = theta0 + alpha * dtheta;
    for (const auto& [finger, path] : paths) {
      frame.fingers_world_um[finger] =
          hand.ToWorld(PointAtLengthFraction(path, alpha), frame.theta_rad);
    }
    Append(frames, std::move(frame), speed);
  }
}

void AppendGaiting(std::vector<TrajectoryFrame>& frames, const PlanStep& step, std::size_t k,
                   double speed) {
  if (step.path_world_um.empty()) {
    ThrowForStep(k, "no gaiting path for finger " + std::to_string(step.finger));
  }
  const int f = step.finger;
  for (std::size_t i = 0; i < step.path_world_um.size(); ++i) {
    TrajectoryFrame frame = frames.back();
    frame.step = static_cast<int>(k);
    frame.fingers_world_um[f] = step.path_world_um[i];
    frame.engaged[f] = step.action == StepAction::kAdd && i + 1 == step.path_world_um.size();
    Append(frames, std::move(frame), speed);
  }
}

}  // namespace

std::vector<TrajectoryFrame> BuildTrajectory(const Plan& plan, const SampledContour& sampled,
                                             const HandModel& hand,
                                             const TrajectoryOptions& options) {
  if (!(options.max_speed_um_per_s > 0) || !std::isfinite(options.max_speed_um_per_s)) {
    std::ostringstream message;
    message << "max_speed_um_per_s must be positive, got " << options.max_speed_um_per_s;
    throw std::invalid_argument(message.str());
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
  char line[160];
  for (const TrajectoryFrame& frame : frames) {
    const double theta_deg = frame.theta_rad * 180.0 / std::numbers::pi;
    for (std::size_t f = 0; f < frame.fingers_world_um.size(); ++f) {
      const Vec2 p = frame.fingers_world_um[f];
      std::snprintf(line, sizeof(line), "%.6f,%d,%zu,%.6f,%.6f,%.6f,%d\n", frame.time_s, frame.step,
                    f, p.x, p.y, theta_deg, frame.engaged[f] ? 1 : 0);
      out << line;
    }
  }
}

}  // namespace microdex
