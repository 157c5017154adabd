#include "server/server_config.h"

#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "flags/flag_parser.h"
#include "planner/experiment/experiment_spec.h"
#include "planner/io/json_values.h"
#include "server/loopback_address.h"

namespace microdex::server {
namespace {

using flags::FlagParser;
using flags::InRange;
using flags::NonNegative;
using flags::Positive;

// The most MiB whose bytes fit 64 bits.
constexpr long long kMaxMebibytes = static_cast<long long>(std::numeric_limits<std::uint64_t>::max() >> 20);

// `--NAME N`, a size in MiB, at least `least`, kept in `*bytes` as bytes.
void AddMebibytes(FlagParser& parser, const std::string& name, std::uint64_t* bytes, long long least,
                  std::string help) {
  parser.AddCustom(name, "N", std::move(help), [name, bytes, least](const std::string& text) {
    const std::uint64_t mb = flags::ParseIntegerFlag<std::uint64_t>(name, text);
    flags::CheckRule(name, text, InRange(least, kMaxMebibytes), static_cast<long double>(mb));
    *bytes = mb << 20;
  });
}

// Every flag of microdex-server, each writing into `c`; a config file's keys are the
// same names with '_' for '-'.
void AddServerFlags(FlagParser& p, ServerConfig& c) {
  p.AddConfigFile("config", "JSON with the flags' names as keys (dashes as underscores)", "server config",
                  [](const std::string& path) { return internal::ReadJsonFile(path, "server config"); });
  p.AddString("listen", &c.listen, "HOST:PORT", "gRPC address (default 127.0.0.1:50051; port 0 picks one)");
  p.AddCustom("metrics", "HOST:PORT", "Prometheus endpoint, loopback only, or 'off' (default 127.0.0.1:9464)",
              [&c](const std::string& v) { c.metrics = v == "off" ? "" : v; });
  p.AddString("cache-dir", &c.cache_dir, "DIR", "on-disk map cache (default $XDG_CACHE_HOME/microdex)");
  p.AddString("redis", &c.redis, "HOST:PORT", "share the map store of replicas in this Redis (default: the disk's)");
  p.AddString("redis-password-file", &c.redis_password_file, "FILE",
              "Redis AUTH password, first line; 'none': no password (loopback only)");
  p.AddInt("redis-timeout-ms", &c.redis_timeout_ms, "N",
           "longest wait for one Redis command before serving without it (default 2000)", InRange(1, 600000));
  p.AddString("precompute", &c.precompute, "FILE", "batch mode: compute the maps of this JSON list into the store, exit");
  p.AddString("shard", &c.shard, "i/N", "with --precompute: only the jobs j with j mod N == i (default 0/1)");
  AddMebibytes(p, "cache-memory-mb", &c.cache_memory_bytes, 0, "byte budget of the in-memory map cache, MiB (default 1024)");
  AddMebibytes(p, "cache-disk-mb", &c.cache_disk_bytes, 1,
               "byte budget of the on-disk map cache, MiB, least recently used out first (default 10240)");
  p.AddInt("workers", &c.workers, "N", "worker threads (default: one per core)", NonNegative());
  p.AddInt("queue-capacity", &c.queue_capacity, "N", "requests waiting for a worker before RESOURCE_EXHAUSTED (default 64)",
           Positive());
  p.AddInt("map-workers", &c.map_workers, "N", "workers that may compute maps at once (default: all but one)",
           NonNegative());
  p.AddInt("map-threads", &c.map_threads, "N", "threads of one map computation (default 1)", Positive());
  p.AddString("tokens-file", &c.tokens_file, "FILE", "accepted bearer tokens, one a line (default: no authentication)");
  p.AddString("tls-cert", &c.tls_cert_file, "FILE", "PEM certificate chain (with --tls-key: serve TLS)");
  p.AddString("tls-key", &c.tls_key_file, "FILE", "PEM private key");
  p.AddString("ready-file", &c.ready_file, "FILE", "written once serving: 'grpc=PORT metrics=PORT'");
  ServerLimits& l = c.limits;
  p.AddInt("max-points", &l.max_points, "N", "largest contour, points", Positive());
  p.AddDouble("max-perimeter-um", &l.max_perimeter_um, "X", "longest contour perimeter", Positive());
  p.AddInt("max-samples", &l.max_samples, "N", "most samples a step may give", Positive());
  p.AddInt("max-expansions", &l.max_expansions, "N", "most A* expansions of one plan", Positive());
  p.AddDouble("max-plan-seconds", &l.max_plan_seconds, "X", "longest search of one plan", Positive());
  p.AddDouble("max-map-seconds", &l.max_map_seconds, "X", "longest map computation", Positive());
  AddMebibytes(p, "max-map-mb", &l.max_map_bytes, 1, "largest full maps of one problem, MiB");
  p.AddInt("max-experiment-plans", &l.max_experiment_plans, "N", "most plans of one experiment", Positive());
  p.AddDouble("max-experiment-seconds", &l.max_experiment_seconds, "X", "longest experiment", Positive());
  p.AddInt("max-message-mb", &l.max_message_mb, "N",
           "largest request message, MiB, read before the token is checked (default 16)", InRange(1, 1024));
  p.AddInt("max-registered-objects", &l.max_registered_objects, "N", "most registered objects kept (default 1000)",
           Positive());
  p.AddInt("max-registered-points", &l.max_registered_points, "N",
           "most points of the registered objects together (default 10000000)", Positive());
  p.AddInt("device-domain", &c.device_domain, "N",
           "join this DDS domain and serve the Device service (CYCLONEDDS_URI: config)", InRange(-1, 230));
  p.AddString("health-listen", &c.health_listen, "HOST:PORT",
              "plaintext gRPC server of the health service only, for probes (default: none)");
  p.AddCustom("expose-metrics", "yes|no", "let --metrics bind a non-loopback address: no auth, no TLS (default no)",
              [&c](const std::string& v) {
                if (v != "yes" && v != "no") throw flags::UsageError("--expose-metrics must be 'yes' or 'no', got '" + v + "'");
                c.expose_metrics = v == "yes";
              });
  p.AddString("jobs-dir", &c.jobs_dir, "DIR", "finished jobs, kept apart from the map cache (default: <cache-dir>/jobs)");
  p.AddInt("jobs-keep", &c.jobs_keep, "N", "the newest finished jobs kept (default 100)", Positive());
  p.AddDouble("jobs-max-age-hours", &c.jobs_max_age_hours, "X", "finished jobs older than this are deleted (default 168)",
              Positive());
  p.AddCustom("replica", "NAME", "this replica's name in job ids (default: its gRPC address)",
              [&c](const std::string& v) {
                if (v.find('@') != std::string::npos) throw flags::UsageError("--replica must not contain '@', got '" + v + "'");
                c.replica = v;
              });
  p.AddInt("test-write-pause-ms", &c.test_write_pause_ms, "N", "fault-injection tests only: pause inside each cache write");
}

}  // namespace

ServerConfig ParseServerArgs(std::span<const std::string> args) {
  ServerConfig config;
  FlagParser parser;
  AddServerFlags(parser, config);
  const std::vector<std::string> positional = parser.Parse(args);
  if (!positional.empty()) throw flags::UsageError("unexpected argument '" + positional[0] + "'");
  return config;
}

std::string ServerUsage() {
  ServerConfig unused;
  FlagParser parser;
  AddServerFlags(parser, unused);
  return "usage: microdex-server [--config FILE] [flags]\n"
         "       microdex-server --health-check ADDR [--ca-file FILE] [--tls-server-name NAME] [--service NAME]\n"
         "  --check-config[=secrets-later]  check the flags, config and the files they name\n"
         "      (secrets-later: not the tokens, TLS and password files), start nothing\n"
         "  --health-check ADDR  ask the health service at ADDR once: exit 0 when SERVING, else 1\n" +
         parser.Help();
}

void ValidateServerConfig(const ServerConfig& config) {
  if (config.tls_cert_file.empty() != config.tls_key_file.empty()) {
    throw std::invalid_argument("TLS needs both --tls-cert and --tls-key");
  }
  if (!IsLoopbackAddress(config.listen) &&
      (config.tokens_file.empty() || config.tls_cert_file.empty())) {
    throw std::invalid_argument("refusing to listen on non-loopback address '" + config.listen +
                                "' without both token authentication (--tokens-file) and TLS "
                                "(--tls-cert, --tls-key)");
  }
  ParseShard(config.shard);
  if (config.shard != "0/1" && config.precompute.empty()) {
    throw std::invalid_argument("--shard " + config.shard + " needs --precompute");
  }
  if (!config.redis.empty() && config.redis_password_file.empty()) {
    throw std::invalid_argument(
        "--redis " + config.redis + " needs --redis-password-file (any process that reaches an "
        "unprotected Redis can write maps that every replica serves); '--redis-password-file "
        "none' runs without a password, on loopback only");
  }
  if (!config.redis.empty() && !IsLoopbackAddress(config.redis) &&
      config.redis_password_file == kNoRedisPassword) {
    throw std::invalid_argument("refusing a non-loopback Redis '" + config.redis +
                                "' without a password (--redis-password-file)");
  }
  if (!config.metrics.empty() && !IsLoopbackAddress(config.metrics) && !config.expose_metrics) {
    throw std::invalid_argument("the metrics endpoint has no authentication and must be on "
                                "loopback, got '" + config.metrics + "'");
  }
}

std::vector<NamedFile> ServerConfigFiles(const ServerConfig& config) {
  return {{"tokens file", config.tokens_file, true},
          {"TLS certificate", config.tls_cert_file, true},
          {"TLS key", config.tls_key_file, true},
          {"Redis password file", config.redis_password_file, true},
          {"precompute list", config.precompute, false}};
}

}  // namespace microdex::server
