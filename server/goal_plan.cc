#include "server/goal_plan.h"

namespace microdex::server {

dds::GoalPlan GoalPlanOf(const dds::GoalPlan& execution, const device::Trajectory& trajectory,
                         std::span<const TrajectoryFrame> frames, bool last) {
  dds::GoalPlan plan = execution;
  plan.last = last;
  plan.planned.clear();
  if (frames.empty() || trajectory.empty()) return plan;
  // The frames end the trajectory; ToStageTrajectory merges frames of one instant, so
  // their times, not their indices, place them on the goal's clock.
  const double start_s = trajectory.back().t_s - (frames.back().time_s - frames.front().time_s);
  for (const TrajectoryFrame& frame : frames) {
    plan.planned.push_back({start_s + frame.time_s - frames.front().time_s, frame.theta_rad, frame.step});
  }
  return plan;
}

}  // namespace microdex::server
