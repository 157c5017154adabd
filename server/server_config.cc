#include "server/server_config.h"

#include <arpa/inet.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "planner/base/number_text.h"
#include "planner/experiment/experiment_spec.h"
#include "planner/io/flag_value.h"
#include "planner/io/json_values.h"

namespace microdex::server {
namespace {

struct Option {
  std::string name;  // the flag without "--"; the config key is the same with '_' for '-'
  std::string value_name;
  std::string help;
  std::function<void(ServerConfig&, const std::string&)> set;
};

const std::vector<Option>& Options() {
  static const std::vector<Option> options = {
      {"listen", "HOST:PORT", "gRPC address (default 127.0.0.1:50051; port 0 picks one)",
       [](ServerConfig& c, const std::string& v) { c.listen = v; }},
      {"metrics", "HOST:PORT", "Prometheus endpoint, loopback only, or 'off' (default 127.0.0.1:9464)",
       [](ServerConfig& c, const std::string& v) { c.metrics = v == "off" ? "" : v; }},
      {"cache-dir", "DIR", "on-disk map cache (default $XDG_CACHE_HOME/microdex)",
       [](ServerConfig& c, const std::string& v) { c.cache_dir = v; }},
      {"redis", "HOST:PORT", "share the map store of replicas in this Redis (default: the disk's)",
       [](ServerConfig& c, const std::string& v) { c.redis = v; }},
      {"redis-password-file", "FILE", "Redis AUTH password, first line; 'none': no password (loopback only)",
       [](ServerConfig& c, const std::string& v) { c.redis_password_file = v; }},
      {"redis-timeout-ms", "N", "longest wait for one Redis command before serving without it (default 2000)",
       [](ServerConfig& c, const std::string& v) { c.redis_timeout_ms = ParseIntegerFlag("redis-timeout-ms", v); }},
      {"precompute", "FILE", "batch mode: compute the maps of this JSON list into the store, exit",
       [](ServerConfig& c, const std::string& v) { c.precompute = v; }},
      {"shard", "i/N", "with --precompute: only the jobs j with j mod N == i (default 0/1)",
       [](ServerConfig& c, const std::string& v) { c.shard = v; }},
      {"cache-memory-mb", "N", "byte budget of the in-memory map cache, MiB (default 1024)",
       [](ServerConfig& c, const std::string& v) {
         c.cache_memory_bytes = static_cast<std::uint64_t>(ParseIntegerFlag("cache-memory-mb", v)) << 20;
       }},
      {"cache-disk-mb", "N", "byte budget of the on-disk map cache, MiB, least recently used out first (default 10240)",
       [](ServerConfig& c, const std::string& v) {
         const long long mb = ParseIntegerFlag("cache-disk-mb", v);
         if (mb < 1) throw std::invalid_argument("--cache-disk-mb must be positive, got '" + v + "'");
         c.cache_disk_bytes = static_cast<std::uint64_t>(mb) << 20;
       }},
      {"workers", "N", "worker threads (default: one per core)",
       [](ServerConfig& c, const std::string& v) { c.workers = ParseIntegerFlag("workers", v); }},
      {"queue-capacity", "N", "requests waiting for a worker before RESOURCE_EXHAUSTED (default 64)",
       [](ServerConfig& c, const std::string& v) { c.queue_capacity = ParseIntegerFlag("queue-capacity", v); }},
      {"map-workers", "N", "workers that may compute maps at once (default: all but one)",
       [](ServerConfig& c, const std::string& v) { c.map_workers = ParseIntegerFlag("map-workers", v); }},
      {"map-threads", "N", "threads of one map computation (default 1)",
       [](ServerConfig& c, const std::string& v) { c.map_threads = ParseIntegerFlag("map-threads", v); }},
      {"tokens-file", "FILE", "accepted bearer tokens, one a line (default: no authentication)",
       [](ServerConfig& c, const std::string& v) { c.tokens_file = v; }},
      {"tls-cert", "FILE", "PEM certificate chain (with --tls-key: serve TLS)",
       [](ServerConfig& c, const std::string& v) { c.tls_cert_file = v; }},
      {"tls-key", "FILE", "PEM private key",
       [](ServerConfig& c, const std::string& v) { c.tls_key_file = v; }},
      {"ready-file", "FILE", "written once serving: 'grpc=PORT metrics=PORT'",
       [](ServerConfig& c, const std::string& v) { c.ready_file = v; }},
      {"max-points", "N", "largest contour, points",
       [](ServerConfig& c, const std::string& v) { c.limits.max_points = ParseIntegerFlag("max-points", v); }},
      {"max-perimeter-um", "X", "longest contour perimeter",
       [](ServerConfig& c, const std::string& v) { c.limits.max_perimeter_um = ParseNumberFlag("max-perimeter-um", v); }},
      {"max-samples", "N", "most samples a step may give",
       [](ServerConfig& c, const std::string& v) { c.limits.max_samples = ParseIntegerFlag("max-samples", v); }},
      {"max-expansions", "N", "most A* expansions of one plan",
       [](ServerConfig& c, const std::string& v) { c.limits.max_expansions = ParseIntegerFlag("max-expansions", v); }},
      {"max-plan-seconds", "X", "longest search of one plan",
       [](ServerConfig& c, const std::string& v) { c.limits.max_plan_seconds = ParseNumberFlag("max-plan-seconds", v); }},
      {"max-map-seconds", "X", "longest map computation",
       [](ServerConfig& c, const std::string& v) { c.limits.max_map_seconds = ParseNumberFlag("max-map-seconds", v); }},
      {"max-map-mb", "N", "largest full maps of one problem, MiB",
       [](ServerConfig& c, const std::string& v) {
         c.limits.max_map_bytes = static_cast<std::uint64_t>(ParseIntegerFlag("max-map-mb", v)) << 20;
       }},
      {"max-experiment-plans", "N", "most plans of one experiment",
       [](ServerConfig& c, const std::string& v) {
         c.limits.max_experiment_plans = ParseIntegerFlag("max-experiment-plans", v);
       }},
      {"max-experiment-seconds", "X", "longest experiment",
       [](ServerConfig& c, const std::string& v) {
         c.limits.max_experiment_seconds = ParseNumberFlag("max-experiment-seconds", v);
       }},
      {"max-message-mb", "N", "largest request message, MiB, read before the token is checked (default 16)",
       [](ServerConfig& c, const std::string& v) { c.limits.max_message_mb = ParseIntegerFlag("max-message-mb", v); }},
      {"max-registered-objects", "N", "most registered objects kept (default 1000)",
       [](ServerConfig& c, const std::string& v) {
         c.limits.max_registered_objects = ParseIntegerFlag("max-registered-objects", v);
       }},
      {"max-registered-points", "N", "most points of the registered objects together (default 10000000)",
       [](ServerConfig& c, const std::string& v) {
         c.limits.max_registered_points = ParseIntegerFlag("max-registered-points", v);
       }},
      {"device-domain", "N", "join this DDS domain and serve the Device service (CYCLONEDDS_URI: config)",
       [](ServerConfig& c, const std::string& v) { c.device_domain = ParseIntegerFlag("device-domain", v); }},
      {"health-listen", "HOST:PORT", "plaintext gRPC server of the health service only, for probes (default: none)",
       [](ServerConfig& c, const std::string& v) { c.health_listen = v; }},
      {"expose-metrics", "yes|no", "let --metrics bind a non-loopback address: no auth, no TLS (default no)",
       [](ServerConfig& c, const std::string& v) {
         if (v != "yes" && v != "no") throw std::invalid_argument("--expose-metrics must be 'yes' or 'no', got '" + v + "'");
         c.expose_metrics = v == "yes";
       }},
      {"jobs-dir", "DIR", "finished jobs, kept apart from the map cache (default: <cache-dir>/jobs)",
       [](ServerConfig& c, const std::string& v) { c.jobs_dir = v; }},
      {"jobs-keep", "N", "the newest finished jobs kept (default 100)",
       [](ServerConfig& c, const std::string& v) { c.jobs_keep = ParseIntegerFlag("jobs-keep", v); }},
      {"jobs-max-age-hours", "X", "finished jobs older than this are deleted (default 168)",
       [](ServerConfig& c, const std::string& v) {
         c.jobs_max_age_hours = ParseNumberFlag("jobs-max-age-hours", v);
       }},
      {"replica", "NAME", "this replica's name in job ids (default: its gRPC address)",
       [](ServerConfig& c, const std::string& v) { c.replica = v; }},
      {"test-write-pause-ms", "N", "fault-injection tests only: pause inside each cache write",
       [](ServerConfig& c, const std::string& v) { c.test_write_pause_ms = ParseIntegerFlag("test-write-pause-ms", v); }},
  };
  return options;
}

const Option* FindOption(const std::string& name) {
  for (const Option& option : Options()) {
    if (option.name == name) return &option;
  }
  return nullptr;
}

void ApplyConfigFile(ServerConfig& config, const std::string& path) {
  const nlohmann::json document = internal::ReadJsonFile(path, "server config");
  if (!document.is_object()) {
    throw std::invalid_argument("server config '" + path + "' must be a JSON object");
  }
  for (const auto& [key, value] : document.items()) {
    std::string name = key;
    std::replace(name.begin(), name.end(), '_', '-');
    const Option* option = FindOption(name);
    if (option == nullptr) {
      throw std::invalid_argument("unknown key '" + key + "' in server config '" + path + "'");
    }
    if (!value.is_string() && !value.is_number()) {
      throw std::invalid_argument("server config key '" + key + "' must be a string or number, got " +
                                  value.dump());
    }
    option->set(config, value.is_string() ? value.get<std::string>() : value.dump());
  }
}

}  // namespace

ServerConfig ParseServerArgs(std::span<const std::string> args) {
  ServerConfig config;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.rfind("--", 0) != 0) throw std::invalid_argument("unexpected argument '" + arg + "'");
    std::string name = arg.substr(2);
    std::optional<std::string> value;
    if (const size_t eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const Option* option = FindOption(name);
    if (option == nullptr && name != "config") {
      throw std::invalid_argument("unknown flag '--" + name + "' (see --help)");
    }
    if (!value) {
      if (i + 1 >= args.size()) throw std::invalid_argument("--" + name + " needs a value");
      value = args[++i];
    }
    if (option == nullptr) {
      ApplyConfigFile(config, *value);
    } else {
      option->set(config, *value);
    }
  }
  return config;
}

std::string ServerUsage() {
  std::string out =
      "usage: microdex-server [--config FILE] [flags]\n"
      "       microdex-server --health-check ADDR [--ca-file FILE] [--tls-server-name NAME] [--service NAME]\n"
      "  --config FILE  JSON with the flags' names as keys (dashes as underscores)\n"
      "  --check-config[=secrets-later]  check the flags, config and the files they name\n"
      "      (secrets-later: not the tokens, TLS and password files), start nothing\n"
      "  --health-check ADDR  ask the health service at ADDR once: exit 0 when SERVING, else 1\n";
  for (const Option& option : Options()) {
    out += "  --" + option.name + " " + option.value_name + "  " + option.help + "\n";
  }
  return out;
}

bool IsLoopbackAddress(std::string_view address) {
  std::string host(address);
  if (const size_t colon = host.rfind(':'); colon != std::string::npos) host.resize(colon);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') {
    host = host.substr(1, host.size() - 2);
  }
  if (host == "localhost") return true;
  in_addr v4{};
  if (inet_pton(AF_INET, host.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  in6_addr v6{};
  return inet_pton(AF_INET6, host.c_str(), &v6) == 1 && IN6_IS_ADDR_LOOPBACK(&v6);
}

void ValidateServerConfig(const ServerConfig& config) {
  auto positive = [](const std::string& name, double value) {
    if (!(value > 0)) {
      throw std::invalid_argument(name + " must be positive, got " + NumberText(value));
    }
  };
  if (config.workers < 0) {
    throw std::invalid_argument("workers must be positive, got " + std::to_string(config.workers));
  }
  positive("queue_capacity", config.queue_capacity);
  positive("map_threads", config.map_threads);
  if (config.map_workers < 0) {
    throw std::invalid_argument("map_workers must not be negative, got " + std::to_string(config.map_workers));
  }
  positive("max_points", config.limits.max_points);
  positive("max_perimeter_um", config.limits.max_perimeter_um);
  positive("max_samples", config.limits.max_samples);
  positive("max_expansions", static_cast<double>(config.limits.max_expansions));
  positive("max_plan_seconds", config.limits.max_plan_seconds);
  positive("max_map_seconds", config.limits.max_map_seconds);
  positive("max_map_mb", static_cast<double>(config.limits.max_map_bytes));
  positive("max_experiment_plans", static_cast<double>(config.limits.max_experiment_plans));
  positive("max_experiment_seconds", config.limits.max_experiment_seconds);
  positive("jobs_keep", config.jobs_keep);
  positive("jobs_max_age_hours", config.jobs_max_age_hours);
  if (config.replica.find('@') != std::string::npos) {
    throw std::invalid_argument("replica must not contain '@', got '" + config.replica + "'");
  }
  if (config.limits.max_message_mb < 1 || config.limits.max_message_mb > 1024) {
    throw std::invalid_argument("max_message_mb must be in 1..1024, got " +
                                std::to_string(config.limits.max_message_mb));
  }
  positive("max_registered_objects", static_cast<double>(config.limits.max_registered_objects));
  positive("max_registered_points", static_cast<double>(config.limits.max_registered_points));
  if (config.device_domain < -1 || config.device_domain > 230) {
    throw std::invalid_argument("device_domain must be a DDS domain id in 0..230, got " +
                                std::to_string(config.device_domain));
  }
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
  if (config.redis_timeout_ms < 1 || config.redis_timeout_ms > 600000) {
    throw std::invalid_argument("redis_timeout_ms must be in 1..600000, got " +
                                std::to_string(config.redis_timeout_ms));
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
