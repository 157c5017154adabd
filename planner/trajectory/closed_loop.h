#pragma once

#include <optional>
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

/// The rotation (radians, absolute as RotationRad) at which closed loop ends roll step
/// `step` (>= 1) of `plan`, so that it ends at the plan's requested rotation
/// (steps[0]'s rotation plus rotation_deg_requested) rather than at the planner's
/// discretisation of it: for the plan's LAST roll, the requested rotation when it lies
/// between the rotation before that roll and the planned one after it (the roll is
/// shortened; every grasp on the way is between the roll's two certified end grasps,
/// the contacts staying between them); the planned rotation for any other roll. It
/// never extends a roll past its planned sample: that grasp is not certified. None for
/// an add or remove step: it does not turn the object, and its correction follows the
/// measured pose (so the steps after a shortened roll keep its rotation).
/// @throws std::invalid_argument for a step out of range.
std::optional<double> ClosedLoopRollEndRad(const Plan& plan, const SampledContour& sampled,
                                           int step);

/// The frames of plan step `step` (>= 1) re-planned from the object's measured pose
/// (closed loop between steps, issue 6). The first frame holds the fingers where they
/// are (`start_fingers_world_um`, one per finger; engaged as after step - 1) at time
/// 0; the following frames are timed at `options.max_speed_um_per_s` as in
/// BuildTrajectory.
/// - A roll is to end at `target_rotation_rad` (ClosedLoopRollEndRad, or by default the
///   step's planned rotation; call both theta_k), from the measured
///   theta_m: the object-frame paths are placed in the world at the measured position
///   (not the planned object position) while the rotation goes uniformly from theta_m
///   to theta_k. Each engaged finger's contact starts where the finger is: the contour
///   point closest to its centre in the measured object frame. It rolls on the
///   RollingCentrePath of BuildTrajectory in the direction of the missing rotation,
///   by the contour travel whose centre path is r |theta_k - theta_m| long: exact
///   no-slip rolling of a non-rotating finger (dlambda = -r dtheta along the offset
///   curve, see device/core/simulated_object.h), where BuildTrajectory moves the
///   contact by ds = -r dtheta along the contour (the same on edges, shorter around
///   convex vertices). So the travel is extended or shortened both for the rotation
///   missing and for the contour's curvature.
/// - An add or remove step moves its gaiting waypoints with the correction T =
///   measured placement after the planned one (hand.ToWorld at theta_k) inverted, in
///   full at the contact end and fading linearly to none at the home end.
/// @throws std::invalid_argument for a step out of range, a count of start fingers
/// other than the hand's, a roll that changes the rotation index by other than one,
/// a target rotation outside the roll's planned span (or given for a gaiting step),
/// or the errors of FillPlanGeometry and BuildTrajectory, naming the step.
std::vector<TrajectoryFrame> CorrectedStepFrames(const Plan& plan, const SampledContour& sampled,
                                                 const HandModel& hand, int step,
                                                 const Pose2& measured_pose,
                                                 std::span<const Vec2> start_fingers_world_um,
                                                 const TrajectoryOptions& options = {},
                                                 std::optional<double> target_rotation_rad = {});

}  // namespace microdex
