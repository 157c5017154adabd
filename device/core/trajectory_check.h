#pragma once

#include <optional>
#include <string>

#include "device/core/stage_driver.h"
#include "device/core/trajectory.h"

namespace microdex::device {

/// Why `trajectory` must not run on a stage with `limits`, or nullopt when it may.
/// Checked before any motion: an empty trajectory, a waypoint whose finger count is
/// not the stage's, a non-finite time or position, times not strictly increasing, a
/// waypoint outside a finger's travel box, and a segment on which a finger moves
/// faster than the speed limit (with a relative tolerance of 1e-6). The reason names
/// the waypoint index, the finger, the bad value and the limit, for example
/// "waypoint 4: finger 1 at x = 2350.000 um is outside its travel [-1200.000, 1200.000] um".
std::optional<std::string> CheckTrajectory(const Trajectory& trajectory, const StageLimits& limits);

}  // namespace microdex::device
