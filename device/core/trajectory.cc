#include "device/core/trajectory.h"

namespace microdex::device {

Trajectory ToStageTrajectory(std::span<const TrajectoryFrame> frames) {
  Trajectory trajectory;
  if (frames.empty()) return trajectory;
  const double t0 = frames.front().time_s;
  for (const TrajectoryFrame& frame : frames) {
    Waypoint waypoint{frame.time_s - t0, {}};
    for (std::size_t f = 0; f < frame.fingers_world_um.size(); ++f) {
      waypoint.fingers.push_back({frame.fingers_world_um[f], frame.engaged[f]});
    }
    // A frame without motion (a change of contact only) replaces the one at its time.
    if (!trajectory.empty() && waypoint.t_s <= trajectory.back().t_s) {
      trajectory.back().fingers = std::move(waypoint.fingers);
    } else {
      trajectory.push_back(std::move(waypoint));
    }
  }
  return trajectory;
}

}  // namespace microdex::device
