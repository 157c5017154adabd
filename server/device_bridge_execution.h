#pragma once

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "microdex/v1/device.pb.h"
#include "planner/search/plan.h"
#include "server/calls.h"
#include "server/device_bridge.h"
#include "server/problem.h"

namespace microdex::server {

/// The device holds another object or hand than the plan's (FAILED_PRECONDITION).
class DeviceMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Why the device behind `info` must not execute a plan of `problem`: the reason
/// naming both objects (names and ids) or both hands, or nullopt when they match.
std::optional<std::string> IdentityMismatch(const Problem& problem, const dds::DeviceInfo& info);

/// The latest tracked pose once one captured after `after_ns` has come (a pose the
/// bridge kept may be a previous daemon's, or show the scene before a reset).
/// @throws DeviceUnavailable when none comes within a few seconds.
dds::ObjectPose FreshPose(const DeviceBridge& bridge, std::int64_t after_ns);

/// What an execution starts from, measured on the device before it plans: the device's
/// info (its object and hand those of the problem) and the object's pose as its camera
/// sees it (localised after the last reset, tracked since).
struct MeasuredStart {
  dds::DeviceInfo device;
  dds::ObjectPose pose;
  /// The rotation the plan is made for (ProblemBuilder::Build): the measured one
  /// modulo the outline's symmetry, in [-period / 2, period / 2) (0 for a disk), rounded
  /// to 0.1 degree so that executions from one placement share their maps.
  double placed_rotation_deg = 0;
};

/// The measured start of an execution of `problem` (the object as given) on the device
/// behind `bridge`: its info and a pose captured after this call.
/// @throws DeviceUnavailable when no device answers; DeviceMismatch when the device
/// holds another object or hand (IdentityMismatch) or its camera has not found the object.
MeasuredStart MeasureStart(const DeviceBridge& bridge, const Problem& problem);

/// Where an execution reports as it goes: `send` in order (goal updates, progress),
/// `latest` newest only (feedback and tracked poses).
struct ExecutionSink {
  std::function<void(v1::ExecuteEvent)> send;
  std::function<void(v1::ExecuteEvent)> latest;
};

/// Executes the found `plan` of `problem` (the object as placed at
/// `start.placed_rotation_deg`, at the configuration's object position) on the device
/// behind `bridge`, on the calling thread (a worker of the pool; it blocks until the
/// device is done). The object lies where the camera measured it (`start`, checked
/// again before any motion: it must not have moved by more than 2 um or 2 degrees):
/// the plan's motion is translated by the measured position's offset from the
/// configured one (the contact model does not depend on where the object lies; the
/// daemon checks the translated motion against the fingers' travel), and the
/// requested rotation counts from the measured start rotation. Open
/// loop: one goal, an approach from the fingers' current positions to the start
/// grasp followed by the planned trajectory (BuildTrajectory at the request's finger
/// speed). Closed loop: the approach and start grasp, then one goal per plan step
/// built by CorrectedStepFrames from the tracked pose after the previous step, the last
/// roll ending at the requested rotation when that shortens it (ClosedLoopRollEndRad).
/// Heartbeats go out while it runs; the client's cancellation (`control`) cancels the
/// goal. The tracked rotation is unwrapped over the pose stream, from the pose at
/// the start. At each feedback of the device while the plan's trajectory runs (at its
/// time in the goal, with the rotation tracked last), and once after the end, an
/// ExecutionProgress goes to `sink.send` and to every listener of `bridge`
/// (DeviceBridge::Announce: the Watch streams).
/// Without `measured` (no device was seen before planning) the start is measured
/// here, after the request's own checks, for a plan made at rotation 0.
/// Every goal names the device's object and hand (the daemon checks them too). The
/// result reports the measured start pose and the outline's symmetry.
/// @throws std::invalid_argument for a bad finger speed or link timeout;
/// DeviceUnavailable when no device answers; DeviceMismatch when the object moved
/// since `start` was measured.
v1::ExecuteResult RunExecution(DeviceBridge& bridge, const Plan& plan, const Problem& problem,
                               const v1::ExecuteRequest& request, const std::optional<MeasuredStart>& measured,
                               const CallControl& control, const ExecutionSink& sink);

/// The tracked pose message of a DDS pose.
v1::TrackedPose PoseToProto(const dds::ObjectPose& pose);
/// The goal update message of a DDS goal status.
v1::GoalUpdate GoalToProto(const dds::GoalStatus& status);

}  // namespace microdex::server
