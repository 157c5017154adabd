#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "planner/io/check_config.h"

namespace microdex::server {

/// The largest request the server accepts (issue 5: per-request limits); a request
/// over one gets RESOURCE_EXHAUSTED.
struct ServerLimits {
  int max_points = 100000;           ///< contour points
  double max_perimeter_um = 100000;  ///< contour perimeter
  int max_samples = 4000;            ///< samples that the step gives
  std::uint64_t max_expansions = 20000000;  ///< A* expansions of one plan
  double max_plan_seconds = 60;      ///< one plan's search
  double max_map_seconds = 900;      ///< one map computation
  std::uint64_t max_map_bytes = std::uint64_t{1} << 30;  ///< the full maps of one problem
  std::uint64_t max_experiment_plans = 1000000;  ///< objects x amplitudes x trials x conditions
  double max_experiment_seconds = 3600;          ///< one experiment, maps and plans
  /// The largest request message gRPC reads, MiB. gRPC reads the whole message before
  /// a call's token is checked, so this also bounds what an unauthenticated client
  /// can make the server read (100,000 points take about 2 MiB).
  int max_message_mb = 16;
  std::int64_t max_registered_objects = 1000;     ///< objects RegisterObject keeps
  std::int64_t max_registered_points = 10000000;   ///< their points together
};

/// The `redis_password_file` that runs a Redis without a password (loopback only).
inline constexpr std::string_view kNoRedisPassword = "none";

/// Everything `microdex-server` is configured with: flags, or the same keys in a JSON
/// file given by `--config` (flags given after it win).
struct ServerConfig {
  std::string listen = "127.0.0.1:50051";
  std::string metrics = "127.0.0.1:9464";  ///< "" or "off": no metrics endpoint
  std::string cache_dir;                   ///< "" : $XDG_CACHE_HOME/microdex or ~/.cache/microdex
  /// "HOST:PORT" of a Redis that replicas share as their map store (instead of the
  /// disk's); "" : the embedded disk store.
  std::string redis;
  /// First line: the Redis AUTH password. Required with `redis`; kNoRedisPassword
  /// opts out, on loopback only.
  std::string redis_password_file;
  int redis_timeout_ms = 2000;  ///< longest wait for one Redis command
  /// A precompute list (JSON): compute its maps into the store, then exit (batch mode).
  std::string precompute;
  std::string shard = "0/1";  ///< with `precompute`: compute only part i of N ("i/N")
  std::uint64_t cache_memory_bytes = std::uint64_t{1} << 30;
  /// The on-disk map entries' byte budget (least recently used deleted first).
  std::uint64_t cache_disk_bytes = std::uint64_t{10} << 30;
  int workers = 0;         ///< 0: one per core
  int queue_capacity = 64;
  int map_threads = 1;     ///< threads of one map computation
  /// Workers that may compute maps at once; 0: all but one (at least one), so that
  /// cached answers never wait behind computations.
  int map_workers = 0;
  std::string tokens_file;    ///< one token a line; empty: no authentication
  std::string tls_cert_file;  ///< PEM; with tls_key_file, serve TLS
  std::string tls_key_file;
  std::string ready_file;  ///< written once serving: "grpc=PORT metrics=PORT"
  int test_write_pause_ms = 0;  ///< fault-injection tests only: pause inside cache writes
  int device_domain = -1;  ///< DDS domain of the device (serve microdex.v1.Device); -1: none
  /// "HOST:PORT" of a plaintext gRPC server that serves only the health service (for
  /// probes that have neither the CA nor a token); "": none.
  std::string health_listen;
  /// Lets `metrics` bind a non-loopback address (a scraper on the pod network); the
  /// endpoint has no authentication and no TLS, so this is an explicit choice.
  bool expose_metrics = false;
  ServerLimits limits;
  std::string jobs_dir;  ///< finished jobs on disk; "" : <cache_dir>/jobs (the cache never evicts it)
  int jobs_keep = 100;   ///< the newest finished jobs kept
  double jobs_max_age_hours = 24 * 7;  ///< finished jobs older than this are deleted
  std::string replica;   ///< this replica's name in job ids; "" : the gRPC address it listens on
};

/// Parses the server's arguments (without the program name).
/// @throws std::invalid_argument naming an unknown flag or key, or a bad value.
ServerConfig ParseServerArgs(std::span<const std::string> args);

/// The usage text of `microdex-server`.
std::string ServerUsage();

/// Checks `config` for starting, where its values meet one another (each value was
/// checked by its flag): TLS given as a certificate and key pair, any non-loopback
/// address (gRPC or metrics) only with both token authentication and TLS, the shard
/// only with a precompute list, Redis only with a password file.
/// @throws std::invalid_argument naming the value.
void ValidateServerConfig(const ServerConfig& config);

/// The files that `config` names, for `--check-config`: the tokens file, the TLS
/// certificate and key and the Redis password file (secrets), the precompute list.
std::vector<NamedFile> ServerConfigFiles(const ServerConfig& config);

}  // namespace microdex::server
