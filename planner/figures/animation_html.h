#pragma once

#include <string>

#include "planner/geometry/sampling.h"
#include "planner/search/hand_model.h"
#include "planner/search/plan.h"
#include "planner/trajectory/finger_trajectory.h"

namespace microdex {

/// How a plan's animation plays.
struct AnimationOptions {
  TrajectoryOptions trajectory;  ///< the timing of the motion (finger speed) and clearance
  int size_px = 640;             ///< side of the drawing
  std::string title;             ///< shown above the drawing (empty: "microdex plan")
};

/// A self-contained HTML page (inline SVG and a small script, nothing fetched) that
/// plays `plan` as `BuildTrajectory` times it: the object turning at its world pose,
/// the finger discs (filled when engaged, rings when free, numbered), the gaiting
/// path of the current step and the travel regions of a limited hand, with play,
/// pause and a time slider. The frames are embedded as JSON in
/// `<script type="application/json" id="microdex-frames">`: {"fingers": N,
/// "captions": [one per step], "paths": [world waypoints per step, empty but for
/// gaiting steps], "movers": [the finger each step moves, 0 for start and roll],
/// "frames": [[time_s, theta_deg, step, x_0, y_0, engaged_0, ...]]}.
/// @throws std::invalid_argument as BuildTrajectory does, or for `size_px` outside
/// [100, 4000].
std::string AnimationHtml(const Plan& plan, const SampledContour& sampled, const HandModel& hand,
                          const AnimationOptions& options = {});

}  // namespace microdex
