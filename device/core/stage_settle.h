#pragma once

#include <span>

#include "device/core/stage_driver.h"
#include "planner/geometry/vec.h"

namespace microdex::device {

/// Commands `targets_um` (stage frame, fingers disengaged) and updates `driver` in
/// steps of `step_s` of simulated time until its reading stands still, as a setup
/// move before the control loop runs (calibration).
/// @throws std::runtime_error when the stage has not settled after `max_steps`.
void MoveAndSettle(StageDriver& driver, std::span<const Vec2> targets_um, double step_s = 0.005,
                   int max_steps = 20000);

}  // namespace microdex::device
