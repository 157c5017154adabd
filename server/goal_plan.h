#pragma once

#include <span>
#include <string>

#include "device/core/trajectory.h"
#include "device/dds/messages.h"
#include "planner/trajectory/finger_trajectory.h"

namespace microdex::server {

/// The plan annotation of one goal of an execution (`execution`: its id, scenario,
/// start, requested and planned rotation) whose `trajectory` ends with the planned
/// `frames` (an approach may come first): the planned rotation at each frame, on the
/// goal's clock, for the daemon's recording.
dds::GoalPlan GoalPlanOf(const dds::GoalPlan& execution, const device::Trajectory& trajectory,
                         std::span<const TrajectoryFrame> frames, bool last);

}  // namespace microdex::server
