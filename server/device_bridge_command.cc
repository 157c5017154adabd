#include "server/device_bridge_command.h"

#include <atomic>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "planner/base/number_text.h"
#include "planner/io/object_file.h"
#include "proto/convert.h"
#include "server/device_bridge_execution.h"
#include "server/device_event_queue.h"

namespace microdex::server {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// How long a command may take once answered (a Home at half the speed limit over
// the travel boxes takes seconds; a reset of the hand calibrates its camera).
constexpr milliseconds kCommandWait(60000);

std::atomic<std::uint64_t> command_counter{0};

double LinkTimeout(bool has, double value) {
  if (has && (!(value >= 0) || !std::isfinite(value))) {
    throw std::invalid_argument(
        "link_timeout_ms must be 0 (the device's default) or a finite positive number, got " +
        NumberText(value));
  }
  return has ? value : 0.0;
}

}  // namespace

dds::DeviceCommand HomeCommand(const v1::HomeRequest& request) {
  dds::DeviceCommand command;
  command.kind = dds::CommandKind::kHome;
  command.link_timeout_ms = LinkTimeout(request.has_link_timeout_ms(), request.link_timeout_ms());
  return command;
}

dds::DeviceCommand ResetSceneCommand(const v1::ResetSceneRequest& request) {
  dds::DeviceCommand command;
  command.kind = dds::CommandKind::kResetScene;
  command.link_timeout_ms = LinkTimeout(request.has_link_timeout_ms(), request.link_timeout_ms());
  if (request.has_pose()) {
    const v1::Placement& pose = request.pose();
    if (!std::isfinite(pose.x_um()) || !std::isfinite(pose.y_um()) || !std::isfinite(pose.theta_deg())) {
      throw std::invalid_argument("the pose must be finite, got (" + NumberText(pose.x_um()) + ", " +
                                  NumberText(pose.y_um()) + ") um, " + NumberText(pose.theta_deg()) +
                                  " deg");
    }
    command.pose = Pose2{Vec2{pose.x_um(), pose.y_um()}, pose.theta_deg() * std::numbers::pi / 180};
  } else if (request.placement_case() == v1::ResetSceneRequest::kRandomSeed) {
    command.seed = request.random_seed();
  }
  switch (request.object().ref_case()) {
    case v1::ObjectRef::kBuiltin: command.object_spec = "builtin:" + request.object().builtin(); break;
    case v1::ObjectRef::kShape: command.object_json = ObjectToJson(ShapeFromProto(request.object().shape())); break;
    case v1::ObjectRef::kObjectId:
      throw std::invalid_argument("a reset cannot place a registered object ('" + request.object().object_id() +
                                  "'): the device does not read the server's store; send the shape");
    case v1::ObjectRef::REF_NOT_SET: break;
  }
  command.config_json = request.config_json();
  return command;
}

v1::GoalUpdate RunCommand(DeviceBridge& bridge, dds::DeviceCommand command, const CallControl& control) {
  if (!bridge.WaitForDevice(kDeviceWait)) {
    throw DeviceUnavailable("no microdex-device answers in DDS domain " + std::to_string(bridge.domain_id()));
  }
  const bool reset = command.kind == dds::CommandKind::kResetScene;
  command.goal_id = bridge.executor() + (reset ? "-reset-" : "-home-") + std::to_string(++command_counter);
  const std::string id = command.goal_id;
  const DeviceBridge::Lease lease(bridge, HeartbeatPeriod(command.link_timeout_ms));
  DeviceEventQueue events(bridge);
  bridge.SendCommand(std::move(command));
  const Clock::time_point sent = Clock::now();
  bool answered = false, cancel_sent = false;
  while (true) {
    if (control.IsCancelled() && !cancel_sent) {
      bridge.Cancel(id);
      cancel_sent = true;
    }
    const Clock::time_point now = Clock::now();
    if ((!answered && now - sent > kAnswerWait) || now - sent > kCommandWait) {
      bridge.Cancel(id);
      throw DeviceUnavailable(answered ? "the device did not finish the command in time"
                                       : "the device did not answer the command");
    }
    const std::optional<DeviceEvent> event = events.Next(milliseconds(50));
    const auto* status = event ? std::get_if<dds::GoalStatus>(&*event) : nullptr;
    if (status == nullptr || status->goal_id != id) continue;
    answered = true;
    if (!dds::IsTerminal(status->state)) continue;
    if (reset && status->state == dds::GoalState::kSucceeded) FreshPose(bridge, status->stamp_ns);
    return GoalToProto(*status);
  }
}

}  // namespace microdex::server
