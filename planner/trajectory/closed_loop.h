#pragma once

#include <span>
#include <vector>

#include "planner/geometry/pose.h"
#include "planner/geometry/sampling.h"
#include "planner/search/hand_model.h"
#include "planner/search/plan.h"
#include "planner/trajectory/finger_trajectory.h"

namespace microdex {

/// The frames of `frames` (from BuildTrajectory) that execute plan step `step`: those
/// with `frame.step == step`, in order (for step 0, the start frame).
std::vector<TrajectoryFrame> StepFrames(std::span<const TrajectoryFrame> frames, int step);

/// The frames of plan step `step` (>= 1) re-planned from the object's measured pose
/// (closed loop between steps, issue 6): the step's object-frame finger paths are
/// placed in the world with `measured_pose` instead of the planned placement
/// (hand.ToWorld at the planned rotation). For a roll the object is to end at the
/// step's planned rotation theta_k: the rotation still missing, theta_k -
/// measured_pose.theta_rad, is rolled, so each contact travels ds = -r (theta_k -
/// theta_measured) along the contour (the planned roll's ds scaled) on the
/// RollingCentrePath of BuildTrajectory, while the frame's rotation goes uniformly
/// from the measured to the planned one and the position stays the measured one.
/// For an add or remove step the gaiting waypoints are moved rigidly with the
/// measured pose (relative to the planned placement). Times start at 0 and follow
/// `options.max_speed_um_per_s` from the fingers' positions at the start of the step,
/// which the first frame holds (`start_fingers_world_um`, one per finger).
/// @throws std::invalid_argument for a step out of range, a count of start fingers
/// other than the hand's, or the errors of BuildTrajectory, naming the step.
std::vector<TrajectoryFrame> CorrectedStepFrames(const Plan& plan, const SampledContour& sampled,
                                                 const HandModel& hand, int step,
                                                 const Pose2& measured_pose,
                                                 std::span<const Vec2> start_fingers_world_um,
                                                 const TrajectoryOptions& options = {});

}  // namespace microdex
