#pragma once

#include "microdex/v1/device.grpc.pb.h"
#include "server/device_bridge.h"
#include "server/device_bridge_execution.h"
#include "server/planner_service.h"

namespace microdex::server {

/// microdex.v1.Device: execution on the device through the DDS bridge (issue 6,
/// item 5), on gRPC's callback API. Execute plans through the planner service (same
/// problems, same map cache), then runs the execution on the worker pool, never in a
/// reaction; Watch streams the tracked pose (the latest first), every goal status and
/// every execution's progress to any number of clients until they cancel;
/// EmergencyStop sends one; Home and ResetScene send a command goal and answer with its
/// final update.
class DeviceService final : public v1::Device::CallbackService {
 public:
  /// `planner`, `bridge` and the dependencies outlive the service.
  DeviceService(PlannerService& planner, DeviceBridge& bridge, ServiceDeps deps);

  grpc::ServerWriteReactor<v1::ExecuteEvent>* Execute(grpc::CallbackServerContext* context,
                                                      const v1::ExecuteRequest* request) override;
  grpc::ServerWriteReactor<v1::WatchEvent>* Watch(grpc::CallbackServerContext* context,
                                                  const v1::WatchRequest* request) override;
  grpc::ServerUnaryReactor* EmergencyStop(grpc::CallbackServerContext* context,
                                          const v1::EmergencyStopRequest* request,
                                          v1::EmergencyStopReply* reply) override;
  grpc::ServerUnaryReactor* Home(grpc::CallbackServerContext* context, const v1::HomeRequest* request,
                                 v1::CommandReply* reply) override;
  grpc::ServerUnaryReactor* ResetScene(grpc::CallbackServerContext* context,
                                       const v1::ResetSceneRequest* request, v1::CommandReply* reply) override;
  grpc::ServerUnaryReactor* Info(grpc::CallbackServerContext* context, const v1::DeviceInfoRequest* request,
                                 v1::DeviceInfoReply* reply) override;

 private:
  /// Runs the command that `make` builds (on the worker pool) and answers `reply`.
  grpc::ServerUnaryReactor* Command(grpc::CallbackServerContext* context, const char* method,
                                    v1::CommandReply* reply, std::function<dds::DeviceCommand()> make);
  void Run(const v1::ExecuteRequest& request, const v1::PlanReply& plan, const std::optional<MeasuredStart>& start,
           const std::shared_ptr<StreamCall<v1::ExecuteEvent>>& call);

  PlannerService& planner_;
  DeviceBridge& bridge_;
  const ServiceDeps deps_;
};

}  // namespace microdex::server
