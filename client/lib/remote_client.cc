#include "client/lib/remote_client.h"

#include <cctype>
#include <condition_variable>
#include <cstdlib>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "grpc/health/v1/health.grpc.pb.h"
#include "planner/base/file_io.h"
#include "planner/io/builtin_objects.h"
#include "planner/io/object_file.h"
#include "proto/convert.h"
#include "proto/status_code.h"

namespace microdex::client {
namespace {

}  // namespace

RemoteError::RemoteError(const grpc::Status& status)
    : std::runtime_error("server answered " + StatusCodeName(status.error_code()) + ": " +
                         status.error_message()),
      code_(status.error_code()) {}

void ThrowIfFailed(const grpc::Status& status) {
  if (status.ok()) return;
  if (status.error_code() == grpc::StatusCode::INVALID_ARGUMENT) {
    throw std::invalid_argument(status.error_message());
  }
  throw RemoteError(status);
}

std::shared_ptr<grpc::ChannelCredentials> ChannelCredentials(const ConnectOptions& options) {
  if (options.ca_file.empty()) return grpc::InsecureChannelCredentials();
  grpc::SslCredentialsOptions ssl;
  ssl.pem_root_certs = ReadFile(options.ca_file, "CA file");
  return grpc::SslCredentials(ssl);
}

RemoteClient::RemoteClient(const ConnectOptions& options) : token_(options.token) {
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(64 << 20);
  if (!options.tls_server_name.empty()) {
    args.SetSslTargetNameOverride(options.tls_server_name);
  }
  channel_ = grpc::CreateCustomChannel(options.address, ChannelCredentials(options), args);
  stub_ = v1::Planner::NewStub(channel_);
  device_stub_ = v1::Device::NewStub(channel_);
}

void RemoteClient::Prepare(grpc::ClientContext& context,
                           std::optional<std::chrono::milliseconds> timeout) const {
  if (!token_.empty()) context.AddMetadata("authorization", "Bearer " + token_);
  if (timeout) context.set_deadline(std::chrono::system_clock::now() + *timeout);
}

std::string RemoteClient::HealthStatus(const std::string& service) const {
  auto health = grpc::health::v1::Health::NewStub(channel_);
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(2));
  grpc::health::v1::HealthCheckRequest request;
  request.set_service(service);
  grpc::health::v1::HealthCheckResponse response;
  const grpc::Status status = health->Check(&context, request, &response);
  if (!status.ok()) return "UNREACHABLE: " + status.error_message();
  return grpc::health::v1::HealthCheckResponse::ServingStatus_Name(response.status());
}

bool RemoteClient::WaitUntilServing(std::chrono::milliseconds timeout) const {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (HealthStatus() == "SERVING") return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

v1::PlanRequest PlanRequestMessage(const v1::ObjectRef& object, const ModelParams& params,
                                   const PlanRequest& request) {
  v1::PlanRequest message;
  *message.mutable_object() = object;
  *message.mutable_params() = ParamsToProto(params);
  message.set_rotation_deg(request.rotate_deg);
  *message.mutable_start() = StartToProto(request.start);
  if (request.max_expansions > 0) message.set_max_expansions(request.max_expansions);
  message.set_check_gaiting(request.check_gaiting);
  message.set_gaiting_clearance_um(request.gaiting_clearance_um);
  return message;
}

Plan RemoteClient::PlanRotation(const v1::ObjectRef& object, const ModelParams& params,
                                const PlanRequest& request,
                                std::vector<std::string>* warnings) const {
  const v1::PlanRequest message = PlanRequestMessage(object, params, request);
  grpc::ClientContext context;
  Prepare(context);
  v1::PlanReply reply;
  ThrowIfFailed(stub_->Plan(&context, message, &reply));
  if (warnings) warnings->assign(reply.warnings().begin(), reply.warnings().end());
  return PlanFromProto(reply.plan());
}

RemoteMaps RemoteClient::ComputeMaps(const v1::ObjectRef& object, const ModelParams& params,
                                     bool include_maps,
                                     const std::function<void(double)>& progress) const {
  v1::MapsRequest message;
  *message.mutable_object() = object;
  *message.mutable_params() = ParamsToProto(params);
  message.set_include_maps(include_maps);
  grpc::ClientContext context;
  Prepare(context);
  std::unique_ptr<grpc::ClientReader<v1::MapsEvent>> reader = stub_->ComputeMaps(&context, message);
  RemoteMaps result;
  std::string bytes;
  v1::MapsEvent event;
  while (reader->Read(&event)) {
    if (event.has_progress() && progress) progress(event.progress().fraction_done());
    if (event.has_maps_chunk()) bytes += event.maps_chunk();
    if (event.has_summary()) result.summary = event.summary();
  }
  ThrowIfFailed(reader->Finish());
  if (include_maps) result.maps = DeserializeMaps(bytes);
  return result;
}

v1::ExperimentRequest ExperimentRequestMessage(const ExperimentSpec& spec) {
  v1::ExperimentRequest message;
  for (const ExperimentObject& object : spec.objects) {
    v1::StudyObject* study = message.add_objects();
    *study->mutable_object()->mutable_shape() = ShapeToProto(object.shape);
    *study->mutable_params() = ParamsToProto(object.params);
    study->set_source(object.source);
  }
  for (const double rotation : spec.rotations_deg) message.add_rotations_deg(rotation);
  message.set_trials(spec.trials);
  message.set_seed(spec.seed);
  for (const Condition condition : spec.conditions) message.add_conditions(ToString(condition));
  message.set_max_expansions(spec.max_expansions);
  message.set_shard_index(spec.shard.index);
  message.set_shard_count(spec.shard.count);
  return message;
}

RemoteExperiment RemoteClient::RunExperiment(const ExperimentSpec& spec,
                                             const std::function<void(double)>& progress) const {
  grpc::ClientContext context;
  Prepare(context);
  std::unique_ptr<grpc::ClientReader<v1::ExperimentEvent>> reader =
      stub_->RunExperiment(&context, ExperimentRequestMessage(spec));
  RemoteExperiment result;
  v1::ExperimentEvent event;
  while (reader->Read(&event)) {
    if (event.has_progress() && progress) progress(event.progress().fraction_done());
    if (event.has_result()) result.results.push_back(event.result());
    if (event.has_figure()) result.figures.push_back(event.figure());
    if (event.has_report_json()) result.report_json = event.report_json();
    if (event.has_warning()) result.warnings.push_back(event.warning());
  }
  ThrowIfFailed(reader->Finish());
  return result;
}

std::string RemoteClient::RegisterObject(const ObjectShape& shape) const {
  v1::RegisterObjectRequest request;
  *request.mutable_shape() = ShapeToProto(shape);
  grpc::ClientContext context;
  Prepare(context);
  v1::RegisterObjectReply reply;
  ThrowIfFailed(stub_->RegisterObject(&context, request, &reply));
  return reply.object_id();
}

v1::ServerInfo RemoteClient::ServerInfo() const {
  grpc::ClientContext context;
  Prepare(context);
  v1::ServerInfo info;
  ThrowIfFailed(stub_->GetServerInfo(&context, v1::ServerInfoRequest(), &info));
  return info;
}

v1::ExecuteResult RemoteClient::Execute(
    const v1::ExecuteRequest& request,
    const std::function<void(const v1::ExecuteEvent&)>& on_event) const {
  grpc::ClientContext context;
  Prepare(context);
  std::unique_ptr<grpc::ClientReader<v1::ExecuteEvent>> reader = device_stub_->Execute(&context, request);
  v1::ExecuteResult result;
  bool have_result = false;
  v1::ExecuteEvent event;
  while (reader->Read(&event)) {
    if (on_event) on_event(event);
    if (event.has_result()) {
      result = event.result();
      have_result = true;
    }
  }
  ThrowIfFailed(reader->Finish());
  if (!have_result) throw std::runtime_error("the server's Execute stream ended without a result");
  return result;
}

bool RemoteClient::Watch(const std::function<bool(const v1::WatchEvent&)>& on_event,
                         std::optional<std::chrono::milliseconds> idle_timeout) const {
  grpc::ClientContext context;
  Prepare(context);
  // The watchdog cancels the call when no event came for `idle_timeout`.
  std::mutex mutex;
  std::condition_variable wake;
  auto last_event = std::chrono::steady_clock::now();
  bool done = false, idle = false;
  std::thread watchdog;
  if (idle_timeout) {
    watchdog = std::thread([&] {
      std::unique_lock<std::mutex> lock(mutex);
      while (!wake.wait_until(lock, last_event + *idle_timeout, [&] { return done; })) {
        if (std::chrono::steady_clock::now() >= last_event + *idle_timeout) {
          idle = true;
          context.TryCancel();
          return;
        }
      }
    });
  }
  const auto stop_watchdog = [&] {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      done = true;
    }
    wake.notify_all();
    if (watchdog.joinable()) watchdog.join();
  };
  std::unique_ptr<grpc::ClientReader<v1::WatchEvent>> reader =
      device_stub_->Watch(&context, v1::WatchRequest());
  v1::WatchEvent event;
  while (reader->Read(&event)) {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      last_event = std::chrono::steady_clock::now();
    }
    if (!on_event(event)) {
      stop_watchdog();
      context.TryCancel();
      reader->Finish();
      return true;
    }
  }
  stop_watchdog();
  const grpc::Status status = reader->Finish();
  if (idle && status.error_code() == grpc::StatusCode::CANCELLED) return false;
  ThrowIfFailed(status);
  return true;
}

void RemoteClient::EmergencyStop(const std::string& reason, bool release) const {
  v1::EmergencyStopRequest request;
  request.set_reason(reason);
  request.set_release(release);
  grpc::ClientContext context;
  Prepare(context, std::chrono::seconds(10));
  v1::EmergencyStopReply reply;
  ThrowIfFailed(device_stub_->EmergencyStop(&context, request, &reply));
}

v1::GoalUpdate RemoteClient::Home(const v1::HomeRequest& request) const {
  grpc::ClientContext context;
  Prepare(context, std::chrono::seconds(120));
  v1::CommandReply reply;
  ThrowIfFailed(device_stub_->Home(&context, request, &reply));
  return reply.goal();
}

v1::GoalUpdate RemoteClient::ResetScene(const v1::ResetSceneRequest& request) const {
  grpc::ClientContext context;
  Prepare(context, std::chrono::seconds(120));
  v1::CommandReply reply;
  ThrowIfFailed(device_stub_->ResetScene(&context, request, &reply));
  return reply.goal();
}

v1::DeviceInfoReply RemoteClient::DeviceInfo() const {
  grpc::ClientContext context;
  Prepare(context, std::chrono::seconds(10));
  v1::DeviceInfoReply reply;
  ThrowIfFailed(device_stub_->Info(&context, v1::DeviceInfoRequest(), &reply));
  return reply;
}

ConnectOptions MakeConnectOptions(const std::string& address, const std::string& token_file,
                                  const std::string& ca_file) {
  ConnectOptions options;
  options.address = address;
  options.ca_file = ca_file;
  if (!token_file.empty()) {
    std::istringstream text(ReadFile(token_file, "token file"));
    if (!std::getline(text, options.token)) {
      throw std::invalid_argument("token file '" + token_file + "' is empty");
    }
    while (!options.token.empty() && std::isspace(static_cast<unsigned char>(options.token.back()))) {
      options.token.pop_back();
    }
  } else if (const char* token = std::getenv("MICRODEX_TOKEN"); token != nullptr) {
    options.token = token;
  }
  return options;
}

v1::ObjectRef ObjectRefFor(const std::string& object_spec, const ObjectReadOptions& options) {
  v1::ObjectRef object;
  if (object_spec.starts_with(kBuiltinPrefix)) {
    object.set_builtin(object_spec.substr(kBuiltinPrefix.size()));
  } else {
    *object.mutable_shape() = ShapeToProto(ReadObjectFile(object_spec, options));
  }
  return object;
}

}  // namespace microdex::client
