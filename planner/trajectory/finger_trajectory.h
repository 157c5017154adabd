#pragma once

#include <ostream>
#include <span>
#include <vector>

#include "planner/geometry/sampling.h"
#include "planner/search/hand_model.h"
#include "planner/search/plan.h"

namespace microdex {

/// One instant of an executed plan.
struct TrajectoryFrame {
  double time_s = 0;
  int step = 0;                        ///< the plan step being executed (0: the start grasp)
  double theta_rad = 0;                ///< object rotation (CCW)
  std::vector<Vec2> fingers_world_um;  ///< every finger's centre, world frame
  std::vector<bool> engaged;           ///< which fingers touch the object
};

/// How a plan becomes a timed trajectory.
struct TrajectoryOptions {
  double max_speed_um_per_s = 100.0;  ///< no finger centre moves faster
  double clearance_um = 0.0;          ///< for gaiting paths the plan lacks (FillPlanGeometry)
};

/// The timed motion of every finger centre along `plan` (MODEL.md section 8). During
/// a roll each engaged centre follows `RollingCentrePath` while the object turns
/// uniformly, sampled at sub-steps of at most 0.5 degrees and r / 20 of centre travel
/// (so the centre follows the arc, never the chord); during a gaiting step the moving
/// finger follows the step's waypoints and the others stand still; free fingers wait
/// where they are (their home at the start). Between frames the fastest centre moves
/// at `max_speed_um_per_s`.
/// @throws std::invalid_argument for a non-positive speed, a roll whose contacts do
/// not move one sample the way MODEL.md section 6 says, or a gaiting step without a
/// path (after FillPlanGeometry), naming the step.
std::vector<TrajectoryFrame> BuildTrajectory(const Plan& plan, const SampledContour& sampled,
                                             const HandModel& hand,
                                             const TrajectoryOptions& options = {});

/// Writes `frames` as CSV, one row per frame and finger: time_s, step, finger, x_um,
/// y_um (world frame), theta_deg (object rotation), engaged (0 or 1).
void WriteTrajectoryCsv(std::span<const TrajectoryFrame> frames, std::ostream& out);

}  // namespace microdex
