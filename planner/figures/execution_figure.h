#pragma once

#include <span>
#include <string>
#include <vector>

#include "planner/geometry/vec.h"
#include "planner/figures/canvas.h"
#include "planner/trajectory/finger_trajectory.h"

namespace microdex {

/// The object's pose at one instant of an execution: its rotation from the start, in
/// degrees (counter-clockwise), and its displacement from the start, in um.
struct TimedPose {
  double time_s = 0;
  double rotation_deg = 0;
  Vec2 position_um;
};

/// An execution against its plan, as the paper's Fig. 17 and 19 show it: the planned
/// reference and the tracked poses over time.
struct ExecutionTrace {
  std::vector<TimedPose> planned;
  std::vector<TimedPose> tracked;
};

/// The planned series of an execution of `frames` (BuildTrajectory at the execution's
/// finger speed): each frame's time and its rotation from the first frame; the plan
/// holds the object in place, so the displacement stays 0.
std::vector<TimedPose> PlannedPoses(std::span<const TrajectoryFrame> frames);

/// The title of an execution's figure: "arbitrary 132 deg, open loop: planned 131.97
/// deg, tracked 129.64 deg".
std::string ExecutionTitle(const std::string& object, double requested_deg, const std::string& mode,
                           double planned_reached_deg, double tracked_final_deg);

/// The figure of `trace`: above, the rotation against time, planned (grey, thick) and
/// tracked (blue); below, the displacement's x and y against time, planned and
/// tracked; a legend and `title` ("arbitrary 132 deg, open
/// loop: tracked 129.6 deg").
/// @throws std::invalid_argument when `trace` has no planned or no tracked pose.
Figure ExecutionFigure(const ExecutionTrace& trace, const std::string& title);

}  // namespace microdex
