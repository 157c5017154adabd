#pragma once

#include <span>
#include <vector>

#include "planner/geometry/vec.h"
#include "planner/trajectory/finger_trajectory.h"

namespace microdex::device {

/// One finger's setpoint: where its centre should be (stage frame, um) and whether it
/// should hold the object (adhesive contact) there.
struct FingerTarget {
  Vec2 position_um;
  bool engaged = false;
};

/// One timed waypoint of a trajectory: every finger's target at `t_s` seconds from
/// the start of the goal.
struct Waypoint {
  double t_s = 0;
  std::vector<FingerTarget> fingers;
};

/// What the device executes: waypoints with strictly increasing times, one target per
/// finger each; between waypoints every finger moves linearly.
using Trajectory = std::vector<Waypoint>;

/// The stage trajectory of planner frames: one waypoint per frame, times taken from
/// the first frame's (so the trajectory starts at 0), positions unchanged (the
/// planner's world frame is nominally the stage frame; calibration errors are what
/// makes them differ in reality).
Trajectory ToStageTrajectory(std::span<const TrajectoryFrame> frames);

}  // namespace microdex::device
