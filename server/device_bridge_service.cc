#include "server/device_bridge_service.h"

#include "planner/io/object_file.h"
#include "proto/convert.h"
#include "server/device_event_queue.h"
#include "server/device_bridge_command.h"
#include "server/device_bridge_execution.h"

namespace microdex::server {
namespace {

using grpc::Status;
using grpc::StatusCode;

v1::DeviceInfoReply InfoToProto(const dds::DeviceInfo& info) {
  v1::DeviceInfoReply out;
  out.set_device_id(info.device_id);
  out.set_stage_driver(info.stage_driver);
  out.set_software_version(info.software_version);
  out.set_object_name(info.object_name);
  out.set_object_id(info.object_id);
  *out.mutable_object() = ShapeToProto(ParseObjectJson(info.object_json));
  out.set_config_json(info.config_json);
  out.set_hand_digest(info.hand_digest);
  out.set_finger_radius_um(info.finger_radius_um);
  for (const FingerBase& b : info.bases) *out.add_bases() = FingerBaseToProto(b);
  out.set_calibration_rms_px(info.calibration_rms_px);
  out.set_calibrated_at_ns(info.calibrated_at_ns);
  return out;
}

}  // namespace

DeviceService::DeviceService(PlannerService& planner, DeviceBridge& bridge, ServiceDeps deps)
    : planner_(planner), bridge_(bridge), deps_(std::move(deps)) {}

grpc::ServerWriteReactor<v1::ExecuteEvent>* DeviceService::Execute(
    grpc::CallbackServerContext* context, const v1::ExecuteRequest* request) {
  return planner_.calls().RunStream<v1::ExecuteEvent>(
      context, "Execute",
      [this, request = *request](const std::shared_ptr<StreamCall<v1::ExecuteEvent>>& call) {
        // Before planning (on a worker: it waits for a fresh frame): the plan is made
        // from where the camera measures the object. With no device seen yet, the
        // request's own checks come first and the execution measures it after planning.
        std::optional<MeasuredStart> start;
        if (bridge_.LatestInfo()) {
          start = MeasureStart(bridge_, *deps_.problems->Build(request.plan().object(), request.plan().params()));
        }
        planner_.StartPlan(
            request.plan(), call->control(), ProgressSender(call, "maps"),
            [this, call, request, start](const Status& status, const v1::PlanReply& plan) {
              if (!status.ok()) {
                call->Fail(status);
                return;
              }
              // The plan may end on the computing worker: the execution, which blocks
              // until the device is done, goes back to the pool (admitted already, so
              // past its capacity).
              deps_.pool->Submit([this, call, request, plan, start] { Run(request, plan, start, call); });
            },
            start ? start->placed_rotation_deg : 0.0);
      });
}

void DeviceService::Run(const v1::ExecuteRequest& request, const v1::PlanReply& plan,
                        const std::optional<MeasuredStart>& start,
                        const std::shared_ptr<StreamCall<v1::ExecuteEvent>>& call) {
  RunGuarded(call, [&](const std::shared_ptr<StreamCall<v1::ExecuteEvent>>&) {
    v1::ExecuteEvent plan_event;
    *plan_event.mutable_plan() = plan;
    call->Send(std::move(plan_event));
    const std::shared_ptr<const Problem> problem =
        deps_.problems->Build(request.plan().object(), request.plan().params(), start ? start->placed_rotation_deg : 0.0);
    const ExecutionSink sink{[call](v1::ExecuteEvent event) { call->Send(std::move(event)); },
                             [call](v1::ExecuteEvent event) { call->Progress(std::move(event)); }};
    v1::ExecuteEvent result;
    *result.mutable_result() =
        RunExecution(bridge_, PlanFromProto(plan.plan()), *problem, request, start, *call->control(), sink);
    call->Finish({std::move(result)}, Status::OK);
  });
}

grpc::ServerWriteReactor<v1::WatchEvent>* DeviceService::Watch(grpc::CallbackServerContext* context,
                                                                const v1::WatchRequest*) {
  // On gRPC's thread: subscribing only queues, and a watch lasts until the client goes.
  return planner_.calls().RunStream<v1::WatchEvent>(
      context, "Watch",
      [this](const std::shared_ptr<StreamCall<v1::WatchEvent>>& call) {
        if (const std::optional<dds::ObjectPose> latest = bridge_.LatestPose()) {
          v1::WatchEvent event;
          *event.mutable_pose() = PoseToProto(*latest);
          call->Send(std::move(event));
        }
        // The listener runs on the bridge's thread: it only hands the events to the call.
        const std::uint64_t id = bridge_.Subscribe([call](const DeviceEvent& event) {
          v1::WatchEvent out;
          if (const auto* pose = std::get_if<dds::ObjectPose>(&event)) {
            *out.mutable_pose() = PoseToProto(*pose);
            call->Progress(std::move(out));
          } else if (const auto* status = std::get_if<dds::GoalStatus>(&event)) {
            *out.mutable_goal() = GoalToProto(*status);
            call->Send(std::move(out));
          } else if (const auto* progress = std::get_if<v1::ExecutionProgress>(&event)) {
            // Each one is a point of the execution figure: queued, never replaced.
            *out.mutable_execution() = *progress;
            call->Send(std::move(out));
          }
        });
        call->control()->OnCancelled([bridge = &bridge_, id] { bridge->Unsubscribe(id); });
      },
      RunOn::kHandler);
}

grpc::ServerUnaryReactor* DeviceService::EmergencyStop(grpc::CallbackServerContext* context,
                                                       const v1::EmergencyStopRequest* request,
                                                       v1::EmergencyStopReply* reply) {
  // On a worker: waiting for the device blocks.
  return planner_.calls().Answer(
      context, reply, "EmergencyStop", [this, request = *request](v1::EmergencyStopReply&) {
        if (!bridge_.WaitForDevice(std::chrono::seconds(2))) {
          return Status(StatusCode::UNAVAILABLE, "no microdex-device answers in DDS domain " +
                                                     std::to_string(bridge_.domain_id()));
        }
        bridge_.EmergencyStop({"microdex-server", request.reason(), request.release()});
        return Status::OK;
      });
}

grpc::ServerUnaryReactor* DeviceService::Home(grpc::CallbackServerContext* context,
                                              const v1::HomeRequest* request, v1::CommandReply* reply) {
  return Command(context, "Home", reply, [request = *request] { return HomeCommand(request); });
}

grpc::ServerUnaryReactor* DeviceService::ResetScene(grpc::CallbackServerContext* context,
                                                    const v1::ResetSceneRequest* request,
                                                    v1::CommandReply* reply) {
  return Command(context, "ResetScene", reply, [request = *request] { return ResetSceneCommand(request); });
}

grpc::ServerUnaryReactor* DeviceService::Info(grpc::CallbackServerContext* context,
                                              const v1::DeviceInfoRequest*, v1::DeviceInfoReply* reply) {
  return planner_.calls().Answer(context, reply, "Info", [this](v1::DeviceInfoReply& answer) {
    if (!bridge_.WaitForDevice(kDeviceWait) || !bridge_.LatestInfo()) {
      throw DeviceUnavailable("no microdex-device answers in DDS domain " +
                              std::to_string(bridge_.domain_id()));
    }
    answer = InfoToProto(*bridge_.LatestInfo());
    return Status::OK;
  });
}

grpc::ServerUnaryReactor* DeviceService::Command(grpc::CallbackServerContext* context, const char* method,
                                                 v1::CommandReply* reply,
                                                 std::function<dds::DeviceCommand()> make) {
  // On a worker: the command blocks until the device has done it.
  return planner_.calls().RunUnary(
      context, reply, method,
      [this, make = std::move(make)](const std::shared_ptr<UnaryCall<v1::CommandReply>>& call) {
        v1::CommandReply answer;
        *answer.mutable_goal() = RunCommand(bridge_, make(), *call->control());
        call->Finish(Status::OK, answer);
      });
}

}  // namespace microdex::server
