#pragma once

#include <ostream>
#include <span>
#include <vector>

#include "planner/geometry/pose.h"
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

/// The timed motion of every finger centre along `plan` (docs/model.md section 8). During
/// a roll each engaged centre follows `RollingCentrePath` while the object turns
/// uniformly, sampled at sub-steps of at most 0.5 degrees and r / 20 of centre travel
/// (so the centre follows the arc, never the chord); during a gaiting step the moving
/// finger follows the step's waypoints and the others stand still; free fingers wait
/// where they are (their home at the start). Between frames the fastest centre moves
/// at `max_speed_um_per_s`.
/// @throws std::invalid_argument for a non-positive speed, a roll whose contacts do
/// not move one sample the way docs/model.md section 6 says, or a gaiting step without a
/// path (after FillPlanGeometry), naming the step.
std::vector<TrajectoryFrame> BuildTrajectory(const Plan& plan, const SampledContour& sampled,
                                             const HandModel& hand,
                                             const TrajectoryOptions& options = {});

/// Writes `frames` as CSV, one row per frame and finger: time_s, step, finger, x_um,
/// y_um (world frame), theta_deg (object rotation), engaged (0 or 1).
void WriteTrajectoryCsv(std::span<const TrajectoryFrame> frames, std::ostream& out);

namespace internal {

/// The change of rotation index of roll step `k` (>= 1) of `plan`: +1 or -1.
/// @throws std::invalid_argument naming the step when it is another change.
int RollDirection(const Plan& plan, std::size_t k);

/// One engaged finger's centre path during a roll, object frame (RollingCentrePath).
struct RollingFinger {
  int finger = 0;
  std::vector<Vec2> path_object_um;
};

/// Appends to `frames` (not empty) the sub-steps of a roll, labelled `step`: the
/// object at `position_um` turns uniformly from `theta0_rad` by `dtheta_rad` while each
/// rolling finger's centre advances along its path in proportion (sub-steps of at most
/// 0.5 degrees and r / 20 of centre travel); other fingers keep their last positions.
void AppendRollFrames(std::vector<TrajectoryFrame>& frames, int step,
                      std::span<const RollingFinger> fingers, Vec2 position_um, double theta0_rad,
                      double dtheta_rad, double radius_um, double speed_um_per_s);

/// Appends to `frames` (not empty) finger `finger` moving through `path_world_um`
/// while the others keep still, labelled `step`; an added finger (`add`) engages at the
/// last waypoint, a removed one disengages at the first.
void AppendGaitingFrames(std::vector<TrajectoryFrame>& frames, int step, int finger,
                         std::span<const Vec2> path_world_um, bool add, double speed_um_per_s);

}  // namespace internal

}  // namespace microdex
