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

/// A straight move of the free (disengaged) fingers from `from` to `to` (one point
/// per finger each), no finger faster than `speed_um_per_s` (positive), lasting at
/// least `min_duration_s`: two waypoints, at 0 and at the end.
Trajectory FreeMove(std::span<const Vec2> from, std::span<const Vec2> to, double speed_um_per_s,
                    double min_duration_s);

}  // namespace microdex::device
