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

/// Where an execution reports as it goes: `send` in order (goal updates, progress),
/// `latest` newest only (feedback and tracked poses).
struct ExecutionSink {
  std::function<void(v1::ExecuteEvent)> send;
  std::function<void(v1::ExecuteEvent)> latest;
};

/// Executes the found `plan` of `problem` on the device behind `bridge`, on the
/// calling thread (a worker of the pool; it blocks until the device is done). Open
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
/// Before any motion the device's info must match the problem's object and hand,
/// and every goal names them (the daemon checks them too).
/// @throws std::invalid_argument for a bad finger speed or link timeout;
/// DeviceUnavailable when no device answers; DeviceMismatch when it holds another
/// object or hand.
v1::ExecuteResult RunExecution(DeviceBridge& bridge, const Plan& plan, const Problem& problem,
                               const v1::ExecuteRequest& request, const CallControl& control,
                               const ExecutionSink& sink);

/// The tracked pose message of a DDS pose.
v1::TrackedPose PoseToProto(const dds::ObjectPose& pose);
/// The goal update message of a DDS goal status.
v1::GoalUpdate GoalToProto(const dds::GoalStatus& status);

}  // namespace microdex::server
