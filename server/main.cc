// microdex-server: the planning service (docs/architecture.md, issue 5). Serves
// microdex.v1.Planner, the standard health service and server reflection on one
// address (loopback by default), Prometheus metrics on another, optionally the health
// service alone on a plaintext port for probes; drains and exits on SIGTERM or SIGINT.
// `--check-config` checks the configuration and starts nothing; `--health-check ADDR`
// asks a server's health service once.
#include <signal.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>

#include "common/ready_file.h"
#include "common/stop_signals.h"
#include "planner/base/file_io.h"
#include "planner/experiment/experiment_spec.h"
#include "planner/io/check_config.h"
#include "proto/status_code.h"
#include "server/calls.h"
#include "server/device_bridge.h"
#include "server/device_bridge_service.h"
#include "server/disk_store.h"
#include "server/health_check.h"
#include "server/job_registry.h"
#include "server/map_cache.h"
#include "server/planner_service.h"
#include "server/precompute.h"
#include "server/problem.h"
#include "server/redis_store.h"
#include "server/server_config.h"
#include "server/server_metrics.h"
#include "server/shared_jobs.h"
#include "server/token_auth.h"
#include "server/worker_pool.h"

namespace microdex::server {
namespace {

// How long in-flight calls may run on after SIGTERM before they are cancelled.
constexpr auto kDrainGrace = std::chrono::seconds(5);

std::filesystem::path DefaultCacheDir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
    return std::filesystem::path(xdg) / "microdex" / "server";
  }
  const char* home = std::getenv("HOME");
  return std::filesystem::path(home != nullptr ? home : ".") / ".cache" / "microdex" / "server";
}

std::shared_ptr<grpc::ServerCredentials> Credentials(const ServerConfig& config) {
  if (config.tls_cert_file.empty()) return grpc::InsecureServerCredentials();
  grpc::SslServerCredentialsOptions options;
  options.pem_key_cert_pairs.push_back({ReadFile(config.tls_key_file, "TLS key"),
                                        ReadFile(config.tls_cert_file, "TLS certificate")});
  return grpc::SslServerCredentials(options);
}

// The ready file's line: " health=PORT" follows only with --health-listen.
std::string ReadyLine(int grpc_port, int metrics_port, int health_port) {
  std::string line = "grpc=" + std::to_string(grpc_port) + " metrics=" + std::to_string(metrics_port);
  if (health_port != 0) line += " health=" + std::to_string(health_port);
  return line;
}

// The map store of `config`: the shared Redis with --redis, else `disk`.
std::shared_ptr<const MapStore> MapStoreOf(const ServerConfig& config,
                                           std::shared_ptr<const DiskStore> disk) {
  if (config.redis.empty()) return disk;
  RedisStore::Options options;
  options.address = config.redis;
  options.timeout = std::chrono::milliseconds(config.redis_timeout_ms);
  if (config.redis_password_file != kNoRedisPassword) {
    std::istringstream text(ReadFile(config.redis_password_file, "Redis password file"));
    std::getline(text, options.password);
    if (options.password.empty()) {
      throw std::invalid_argument("the first line of Redis password file '" +
                                  config.redis_password_file + "' is empty");
    }
  }
  return std::make_shared<const RedisStore>(std::move(options));
}

// Batch mode: the maps of the precompute list's shard into the store; the exit status.
int RunPrecompute(const ServerConfig& config) {
  const std::vector<PrecomputeJob> jobs = ReadPrecomputeList(config.precompute);
  const Shard shard = ParseShard(config.shard);
  auto disk = std::make_shared<const DiskStore>(
      config.cache_dir.empty() ? DefaultCacheDir() : std::filesystem::path(config.cache_dir));
  const std::shared_ptr<const MapStore> store = MapStoreOf(config, disk);
  if (!store->available()) {
    throw std::runtime_error("the map store is unavailable (see above); nothing to precompute into");
  }
  MapCache::Options cache_options;
  cache_options.memory_budget_bytes = config.cache_memory_bytes;
  cache_options.max_compute_seconds = config.limits.max_map_seconds;
  MapCache cache(cache_options, store);
  ProblemBuilder problems(config.limits, disk);
  const int failed =
      Precompute(jobs, shard.index, shard.count, cache, problems, config.map_threads, std::cout);
  std::cout << "microdex-server: shard " << config.shard << " of " << jobs.size() << " jobs done, "
            << failed << " failed" << std::endl;
  return failed == 0 ? 0 : 1;
}

// The request workers of `config` (0: one per core) and how many of them may compute
// maps at once (0: all but one, so that cached answers never wait behind computations).
struct WorkerCounts {
  int workers = 1;
  int map_workers = 1;
};

WorkerCounts WorkersOf(const ServerConfig& config) {
  WorkerCounts counts;
  counts.workers = config.workers > 0
                       ? config.workers
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  counts.map_workers = config.map_workers > 0 ? config.map_workers : std::max(1, counts.workers - 1);
  return counts;
}

// The gRPC servers of a serving process: the main one, and with --health-listen a
// second, plaintext one whose only service is the default health service (for probes
// that have neither the CA nor a token).
struct GrpcServers {
  std::unique_ptr<grpc::Server> main;
  int port = 0;
  std::unique_ptr<grpc::Server> health;
  int health_port = 0;

  // Starts both; false (the reason on stderr) when an address cannot be bound.
  bool Start(const ServerConfig& config, const std::vector<grpc::Service*>& services) {
    // Before the builders: the default health service is then added to both servers.
    grpc::EnableDefaultHealthCheckService(true);
    grpc::reflection::InitProtoReflectionServerBuilderPlugin();
    grpc::ServerBuilder builder;
    builder.AddListeningPort(config.listen, Credentials(config), &port);
    for (grpc::Service* service : services) builder.RegisterService(service);
    builder.SetMaxReceiveMessageSize(config.limits.max_message_mb << 20);
    main = builder.BuildAndStart();
    if (main == nullptr || port == 0) {
      std::cerr << "microdex-server: error: cannot listen on " << config.listen << "\n";
      return false;
    }
    if (config.health_listen.empty()) return true;
    grpc::ServerBuilder health_builder;
    health_builder.AddListeningPort(config.health_listen, grpc::InsecureServerCredentials(),
                                    &health_port);
    health = health_builder.BuildAndStart();
    if (health == nullptr || health_port == 0) {
      std::cerr << "microdex-server: error: cannot listen on " << config.health_listen << "\n";
      return false;
    }
    return true;
  }

  // What both health services answer, for the server as a whole and for the Planner.
  void SetServing(bool serving) const {
    const std::string service_name = v1::Planner::service_full_name();
    for (grpc::Server* each : {main.get(), health.get()}) {
      if (each == nullptr) continue;
      each->GetHealthCheckService()->SetServingStatus(serving);
      each->GetHealthCheckService()->SetServingStatus(service_name, serving);
    }
  }
};

// The line that says the server is up, with what it serves and what it found on disk.
void PrintServing(const ServerConfig& config, const std::string& host, const GrpcServers& servers,
                  const WorkerCounts& counts, const std::filesystem::path& cache_dir,
                  const DiskStore& disk, const ServerMetrics& metrics, const DeviceBridge* bridge,
                  const JobRegistry& jobs) {
  std::cout << "microdex-server: serving on " << host << ":" << servers.port << " (" << counts.workers
            << " workers, " << counts.map_workers << " of them for map computations, cache " << cache_dir.string() << ", "
            << disk.List().size() << " entries on disk, " << disk.removed_temporaries()
            << " stale temporaries removed";
  if (!config.redis.empty()) std::cout << ", shared map store in Redis at " << config.redis;
  std::cout << ")";
  if (metrics.port() != 0) std::cout << ", metrics on port " << metrics.port();
  if (servers.health_port != 0) std::cout << ", health only on port " << servers.health_port;
  if (bridge != nullptr) std::cout << ", device on DDS domain " << bridge->domain_id();
  std::cout << ", " << jobs.loaded() << " jobs kept";
  for (const std::string& path : jobs.discarded()) std::cout << ", discarded corrupt job file " << path;
  std::cout << std::endl;
}

// Serves until a signal, then drains: the main server stops taking calls and cancels
// those still running after kDrainGrace; the order below lets every call finish.
int Serve(const ServerConfig& config) {
  const std::filesystem::path cache_dir =
      config.cache_dir.empty() ? DefaultCacheDir() : std::filesystem::path(config.cache_dir);
  TokenAuth auth = config.tokens_file.empty() ? TokenAuth() : TokenAuth::FromFile(config.tokens_file);
  auto disk = std::make_shared<const DiskStore>(
      cache_dir, std::chrono::milliseconds(config.test_write_pause_ms), config.cache_disk_bytes);
  const std::shared_ptr<const MapStore> store = MapStoreOf(config, disk);
  const WorkerCounts counts = WorkersOf(config);
  auto pool = std::make_unique<WorkerPool>(counts.workers, config.queue_capacity, counts.map_workers);
  MapCache::Options cache_options;
  cache_options.memory_budget_bytes = config.cache_memory_bytes;
  cache_options.max_compute_seconds = config.limits.max_map_seconds;
  // Computations run as background tasks, on at most `map_workers` workers at once.
  cache_options.run_computation = [pool = pool.get()](std::function<void()> task) {
    pool->SubmitBackground(std::move(task));
  };
  MapCache cache(cache_options, store);
  ProblemBuilder problems(config.limits, disk);
  ServerMetrics metrics(config.metrics, cache, *pool);
  // With --redis the jobs of every replica are shared there too.
  const auto redis = std::dynamic_pointer_cast<const RedisStore>(store);
  JobRegistry jobs(config.jobs_dir.empty() ? cache_dir / "jobs" : std::filesystem::path(config.jobs_dir),
                   {config.jobs_keep, config.jobs_max_age_hours},
                   redis ? std::make_shared<const SharedJobs>(redis) : nullptr);
  const ServiceDeps deps{pool.get(), &cache, &problems,
                         [&metrics](const std::string& method, grpc::StatusCode code, double s) {
                           metrics.RecordRequest(method, StatusCodeName(code), s);
                         },
                         &jobs};
  PlannerService service(config, std::move(auth), deps);
  std::vector<grpc::Service*> services{&service};
  // With --device-domain: the DDS bridge to microdex-device and the Device service.
  std::unique_ptr<DeviceBridge> bridge;
  std::unique_ptr<DeviceService> device;
  if (config.device_domain >= 0) {
    bridge = std::make_unique<DeviceBridge>(config.device_domain);
    device = std::make_unique<DeviceService>(service, *bridge, deps);
    services.push_back(device.get());
  }

  GrpcServers servers;
  if (!servers.Start(config, services)) return 1;
  servers.SetServing(false);  // starting
  const std::string host = config.listen.substr(0, config.listen.rfind(':'));
  jobs.SetReplica(!config.replica.empty() ? config.replica : host + ":" + std::to_string(servers.port));
  problems.PreloadBuiltins();
  if (!config.ready_file.empty()) {
    WriteReadyFile(config.ready_file, ReadyLine(servers.port, metrics.port(), servers.health_port));
  }
  servers.SetServing(true);
  PrintServing(config, host, servers, counts, cache_dir, *disk, metrics, bridge.get(), jobs);

  const int received = WaitForStopSignal();
  std::cout << "microdex-server: draining (signal " << received << ")" << std::endl;
  servers.SetServing(false);
  servers.main->Shutdown(std::chrono::system_clock::now() + kDrainGrace);
  jobs.Shutdown();  // jobs still running stop and are kept as interrupted
  cache.Shutdown();
  pool.reset();  // runs what is queued (every call is finished by now), joins the workers
  servers.main->Wait();
  if (servers.health != nullptr) servers.health->Shutdown(std::chrono::system_clock::now() + kDrainGrace);
  std::cout << "microdex-server: stopped" << std::endl;
  return 0;
}

}  // namespace
}  // namespace microdex::server

int main(int argc, char** argv) {
  using namespace microdex::server;
  microdex::BlockStopSignals();
  signal(SIGPIPE, SIG_IGN);

  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << ServerUsage();
    return 0;
  }
  try {
    const std::optional<microdex::SecretFiles> check = microdex::TakeCheckConfigFlag(args);
    if (IsHealthCheck(args)) {
      const HealthCheckArgs health = ParseHealthCheckArgs(args);
      if (!check) {
        const int rc = RunHealthCheck(health, std::cout);
        std::cout.flush();
        std::_Exit(rc);  // as below: a probe should not wait for gRPC's teardown
      }
      microdex::CheckNamedFiles({{"CA file", health.ca_file, true}}, *check);
      std::cout << "microdex-server: health check of " << health.address << ": config OK" << std::endl;
      return 0;
    }
    const ServerConfig config = ParseServerArgs(args);
    ValidateServerConfig(config);
    if (check) {
      microdex::CheckNamedFiles(ServerConfigFiles(config), *check);
      microdex::CheckParentDirectory("the ready file", config.ready_file);
      std::cout << "microdex-server: config OK ("
                << (config.precompute.empty() ? "serve on " + config.listen : "precompute shard " + config.shard)
                << (*check == microdex::SecretFiles::kMountedLater ? "; secret files not checked" : "")
                << ")" << std::endl;
      return 0;
    }
    const int rc = config.precompute.empty() ? Serve(config) : RunPrecompute(config);
    // Everything is durable and every thread of ours joined: skip the library
    // teardown at exit, which in gRPC 1.51 waits a second or more for its own threads.
    std::cout.flush();
    std::_Exit(rc);
  } catch (const std::invalid_argument& e) {
    std::cerr << "microdex-server: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "microdex-server: error: " << e.what() << "\n";
    return 1;
  }
}
