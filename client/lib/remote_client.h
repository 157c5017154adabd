#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <grpcpp/grpcpp.h>

#include "microdex/v1/device.grpc.pb.h"
#include "microdex/v1/microdex.grpc.pb.h"
#include "planner/experiment/experiment_spec.h"
#include "planner/io/object_file.h"
#include "planner/maps/full_maps.h"
#include "planner/contact/params.h"
#include "planner/search/plan.h"
#include "planner/search/planner.h"

namespace microdex::client {

/// How to reach a microdex-server.
struct ConnectOptions {
  std::string address;  ///< "127.0.0.1:50051"
  std::string token;    ///< bearer token; empty: none
  std::string ca_file;  ///< PEM roots for TLS; empty: plaintext
  /// The name the server's certificate is checked against; empty: the host of `address`.
  std::string tls_server_name;
};

/// A server's answer to a maps request.
struct RemoteMaps {
  v1::MapsSummary summary;
  std::optional<FullMaps> maps;  ///< when asked for (checksum verified)
};

/// A server's answer to an experiment (the events of ExperimentEvent, gathered).
struct RemoteExperiment {
  std::vector<v1::ExperimentResult> results;
  std::vector<v1::StudyFigure> figures;
  std::string report_json;  ///< the Experiment JSON (docs/formats.md)
  std::vector<std::string> warnings;  ///< the objects' warnings, as PlanReply's
};

/// A small C++ client of microdex.v1.Planner: one channel, the token on every call, and
/// the planner's own types in and out, so that a command prints a remote answer with
/// the code that prints an offline one. Calls that fail throw: INVALID_ARGUMENT as
/// std::invalid_argument with the server's reason (the offline command's message),
/// every other code as RemoteError.
class RemoteClient {
 public:
  explicit RemoteClient(const ConnectOptions& options);

  /// Waits until the health service reports SERVING; false at `timeout`.
  bool WaitUntilServing(std::chrono::milliseconds timeout) const;
  /// The health service's status for `service` ("" for the whole server): "SERVING",
  /// "NOT_SERVING", ..., or "UNREACHABLE: <reason>".
  std::string HealthStatus(const std::string& service = "") const;

  /// Plans `request` for `object` under `params` (every field sent, so the server uses
  /// exactly these parameters); `warnings` (may be null) receives the server's warnings
  /// about the object.
  Plan PlanRotation(const v1::ObjectRef& object, const ModelParams& params,
                    const PlanRequest& request,
                    std::vector<std::string>* warnings = nullptr) const;
  /// Computes (or fetches from the server's cache) the maps of `object` under
  /// `params`; with `include_maps` also transfers the maps. `progress` (may be null)
  /// receives the computation's progress.
  RemoteMaps ComputeMaps(const v1::ObjectRef& object, const ModelParams& params,
                         bool include_maps, const std::function<void(double)>& progress) const;
  /// Runs the study `spec` on the server (every object inline with every parameter, so
  /// the server runs exactly `spec`); `progress` (may be null) receives its progress.
  RemoteExperiment RunExperiment(const ExperimentSpec& spec,
                                 const std::function<void(double)>& progress) const;
  /// Registers `shape`; returns its content id.
  std::string RegisterObject(const ObjectShape& shape) const;
  v1::ServerInfo ServerInfo() const;

  /// Executes `request` on the device behind the server (microdex.v1.Device/Execute);
  /// `on_event` (may be null) sees every event as it comes. Returns the result.
  v1::ExecuteResult Execute(const v1::ExecuteRequest& request,
                            const std::function<void(const v1::ExecuteEvent&)>& on_event) const;
  /// Streams the device's tracked poses (the latest first) and goal updates to
  /// `on_event` until it returns false or, with `idle_timeout`, until no event came for
  /// that long. Returns false when it stopped for the idle timeout.
  bool Watch(const std::function<bool(const v1::WatchEvent&)>& on_event,
             std::optional<std::chrono::milliseconds> idle_timeout = std::nullopt) const;
  /// Sends an emergency stop (or with `release`, clears one) to the device.
  void EmergencyStop(const std::string& reason, bool release) const;
  /// Sends the device's fingers home (microdex.v1.Device/Home); the command's final
  /// update (succeeded, or why not).
  v1::GoalUpdate Home(const v1::HomeRequest& request) const;
  /// Sets up a new scene on the device's simulated stage (microdex.v1.Device/ResetScene);
  /// the command's final update.
  v1::GoalUpdate ResetScene(const v1::ResetSceneRequest& request) const;
  /// Who the device is and what it holds (microdex.v1.Device/Info).
  v1::DeviceInfoReply DeviceInfo() const;

  /// The stub, for calls the helpers above do not cover; `Prepare` sets up a context.
  v1::Planner::Stub& stub() const { return *stub_; }
  /// The Device service's stub, likewise.
  v1::Device::Stub& device_stub() const { return *device_stub_; }
  /// Adds the token and, when `timeout` is given, the deadline.
  void Prepare(grpc::ClientContext& context,
               std::optional<std::chrono::milliseconds> timeout = std::nullopt) const;

 private:
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::Planner::Stub> stub_;
  std::unique_ptr<v1::Device::Stub> device_stub_;
  std::string token_;
};

/// The PlanRequest message of `request` for `object` under `params` (every field
/// sent, so that the server uses exactly these parameters).
v1::PlanRequest PlanRequestMessage(const v1::ObjectRef& object, const ModelParams& params,
                                   const PlanRequest& request);

/// The ExperimentRequest message of `spec` (every object inline with every parameter,
/// so that the server runs exactly `spec`).
v1::ExperimentRequest ExperimentRequestMessage(const ExperimentSpec& spec);

/// A call that failed with a code other than INVALID_ARGUMENT.
class RemoteError : public std::runtime_error {
 public:
  explicit RemoteError(const grpc::Status& status);
  grpc::StatusCode code() const { return code_; }

 private:
  grpc::StatusCode code_;
};

/// Throws for a failed `status` as `RemoteClient` documents; returns when it is OK.
void ThrowIfFailed(const grpc::Status& status);

/// The object of an object spec as the CLI takes it: "builtin:NAME" by name, anything
/// else read locally (ReadObjectFile, with `options` for a drawing) and sent inline.
v1::ObjectRef ObjectRefFor(const std::string& object_spec, const ObjectReadOptions& options = {});

/// The options of the CLI's `--server ADDR [--token-file FILE] [--ca-file FILE]`: the
/// token is the first line of `token_file`, or $MICRODEX_TOKEN when no file is given.
/// @throws std::invalid_argument when the token file cannot be read.
ConnectOptions MakeConnectOptions(const std::string& address, const std::string& token_file,
                                  const std::string& ca_file);

/// The channel credentials of `options`.
std::shared_ptr<grpc::ChannelCredentials> ChannelCredentials(const ConnectOptions& options);

}  // namespace microdex::client
