#include "device/core/trajectory.h"

#include <algorithm>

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

Trajectory FreeMove(std::span<const Vec2> from, std::span<const Vec2> to, double speed_um_per_s,
                    double min_duration_s) {
  Waypoint start{0.0, {}}, arrive{0.0, {}};
  double distance = 0;
  for (std::size_t f = 0; f < from.size() && f < to.size(); ++f) {
    start.fingers.push_back({from[f], false});
    arrive.fingers.push_back({to[f], false});
    distance = std::max(distance, Norm(to[f] - from[f]));
  }
  arrive.t_s = std::max(distance / speed_um_per_s, min_duration_s);
  return {start, arrive};
}

}  // namespace microdex::device
