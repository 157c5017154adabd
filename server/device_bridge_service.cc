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

Status QueueFull(const WorkerPool& pool) {
  return Status(StatusCode::RESOURCE_EXHAUSTED, "the server's queue is full (" +
                                                    std::to_string(pool.capacity()) +
                                                    " requests waiting); retry later");
}

// The status of the exception being handled by an execution.
Status ExecutionFailure() {
  try {
    throw;
  } catch (const DeviceUnavailable& e) {
    return Status(StatusCode::UNAVAILABLE, e.what());
  } catch (const DeviceMismatch& e) {
    return Status(StatusCode::FAILED_PRECONDITION, e.what());
  } catch (const std::invalid_argument& e) {
    return Status(StatusCode::INVALID_ARGUMENT, e.what());
  } catch (const std::exception& e) {
    return Status(StatusCode::INTERNAL, e.what());
  }
}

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
  auto call = StreamCall<v1::ExecuteEvent>::Start(context, "Execute", deps_.recorder);
  if (const std::optional<Status> denied = planner_.Admit(*context)) {
    call->Fail(*denied);
  } else if (!deps_.pool->TrySubmit([this, call, request = *request] {
               auto progress = [call](double fraction) {
                 v1::ExecuteEvent event;
                 event.mutable_progress()->set_stage("maps");
                 event.mutable_progress()->set_fraction_done(fraction);
                 call->Progress(std::move(event));
               };
               planner_.StartPlan(request.plan(), call->control(), progress,
                                  [this, call, request](const Status& status, const v1::PlanReply& plan) {
                                    if (!status.ok()) {
                                      call->Fail(status);
                                      return;
                                    }
                                    deps_.pool->Submit([this, call, request, plan] { Run(request, plan, call); });
                                  });
             })) {
    call->Fail(QueueFull(*deps_.pool));
  }
  return call.get();
}

void DeviceService::Run(const v1::ExecuteRequest& request, const v1::PlanReply& plan,
                        const std::shared_ptr<StreamCall<v1::ExecuteEvent>>& call) {
  try {
    v1::ExecuteEvent plan_event;
    *plan_event.mutable_plan() = plan;
    call->Send(std::move(plan_event));
    const std::shared_ptr<const Problem> problem =
        deps_.problems->Build(request.plan().object(), request.plan().params());
    const ExecutionSink sink{[call](v1::ExecuteEvent event) { call->Send(std::move(event)); },
                             [call](v1::ExecuteEvent event) { call->Progress(std::move(event)); }};
    v1::ExecuteEvent result;
    *result.mutable_result() =
        RunExecution(bridge_, PlanFromProto(plan.plan()), *problem, request, *call->control(), sink);
    call->Finish({std::move(result)}, Status::OK);
  } catch (...) {
    call->Fail(ExecutionFailure());
  }
}

grpc::ServerWriteReactor<v1::WatchEvent>* DeviceService::Watch(grpc::CallbackServerContext* context,
                                                                const v1::WatchRequest*) {
  auto call = StreamCall<v1::WatchEvent>::Start(context, "Watch", deps_.recorder);
  if (const std::optional<Status> denied = planner_.Admit(*context)) {
    call->Fail(*denied);
    return call.get();
  }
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
    }
  });
  call->control()->OnCancelled([bridge = &bridge_, id] { bridge->Unsubscribe(id); });
  return call.get();
}

grpc::ServerUnaryReactor* DeviceService::EmergencyStop(grpc::CallbackServerContext* context,
                                                       const v1::EmergencyStopRequest* request,
                                                       v1::EmergencyStopReply* reply) {
  auto call = UnaryCall<v1::EmergencyStopReply>::Start(context, reply, "EmergencyStop", deps_.recorder);
  if (const std::optional<Status> denied = planner_.Admit(*context)) {
    call->Finish(*denied);
  } else if (!deps_.pool->TrySubmit([this, call, request = *request] {
               if (!bridge_.WaitForDevice(std::chrono::seconds(2))) {
                 call->Finish(Status(StatusCode::UNAVAILABLE, "no microdex-device answers in DDS domain " +
                                                                  std::to_string(bridge_.domain_id())));
                 return;
               }
               bridge_.EmergencyStop({"microdex-server", request.reason(), request.release()});
               call->Finish(Status::OK);
             })) {
    call->Finish(QueueFull(*deps_.pool));
  }
  return call.get();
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
  auto call = UnaryCall<v1::DeviceInfoReply>::Start(context, reply, "Info", deps_.recorder);
  if (const std::optional<Status> denied = planner_.Admit(*context)) {
    call->Finish(*denied);
  } else if (!deps_.pool->TrySubmit([this, call] {
               try {
                 if (!bridge_.WaitForDevice(kDeviceWait) || !bridge_.LatestInfo()) {
                   throw DeviceUnavailable("no microdex-device answers in DDS domain " +
                                           std::to_string(bridge_.domain_id()));
                 }
                 call->Finish(Status::OK, InfoToProto(*bridge_.LatestInfo()));
               } catch (...) {
                 call->Finish(ExecutionFailure());
               }
             })) {
    call->Finish(QueueFull(*deps_.pool));
  }
  return call.get();
}

grpc::ServerUnaryReactor* DeviceService::Command(grpc::CallbackServerContext* context, const char* method,
                                                 v1::CommandReply* reply,
                                                 std::function<dds::DeviceCommand()> make) {
  auto call = UnaryCall<v1::CommandReply>::Start(context, reply, method, deps_.recorder);
  if (const std::optional<Status> denied = planner_.Admit(*context)) {
    call->Finish(*denied);
  } else if (!deps_.pool->TrySubmit([this, call, make = std::move(make)] {
               try {
                 v1::CommandReply answer;
                 *answer.mutable_goal() = RunCommand(bridge_, make(), *call->control());
                 call->Finish(Status::OK, answer);
               } catch (...) {
                 call->Finish(ExecutionFailure());
               }
             })) {
    call->Finish(QueueFull(*deps_.pool));
  }
  return call.get();
}

}  // namespace microdex::server
