#include "server/server_config.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace microdex::server {
namespace {

std::string ValidationError(const ServerConfig& config) {
  try {
    ValidateServerConfig(config);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

ServerConfig Parse(std::vector<std::string> args) { return ParseServerArgs(args); }

TEST(ServerConfigTest, RecognizesLoopbackAddresses) {
  for (const char* address : {"127.0.0.1:50051", "127.1.2.3:1", "localhost:9464", "[::1]:50051"}) {
    EXPECT_TRUE(IsLoopbackAddress(address)) << address;
  }
  for (const char* address : {"0.0.0.0:50051", "10.0.0.1:1", "[::]:50051", "example.org:1", "128.0.0.1:1"}) {
    EXPECT_FALSE(IsLoopbackAddress(address)) << address;
  }
}

TEST(ServerConfigTest, DefaultsAreValidAndOnLoopback) {
  const ServerConfig config;
  EXPECT_EQ(ValidationError(config), "");
  EXPECT_EQ(config.listen, "127.0.0.1:50051");
  EXPECT_EQ(config.metrics, "127.0.0.1:9464");
}

TEST(ServerConfigTest, RefusesNonLoopbackWithoutTokensAndTls) {
  ServerConfig config = Parse({"--listen", "0.0.0.0:50051"});
  const std::string refused =
      "refusing to listen on non-loopback address '0.0.0.0:50051' without both token "
      "authentication (--tokens-file) and TLS (--tls-cert, --tls-key)";
  EXPECT_EQ(ValidationError(config), refused);
  config.tokens_file = "tokens";
  EXPECT_EQ(ValidationError(config), refused);
  config.tls_cert_file = "cert.pem";
  EXPECT_EQ(ValidationError(config), "TLS needs both --tls-cert and --tls-key");
  config.tls_key_file = "key.pem";
  EXPECT_EQ(ValidationError(config), "");
}

TEST(ServerConfigTest, MetricsStayOnLoopback) {
  EXPECT_EQ(ValidationError(Parse({"--metrics", "0.0.0.0:9464"})),
            "the metrics endpoint has no authentication and must be on loopback, got '0.0.0.0:9464'");
  EXPECT_EQ(Parse({"--metrics", "off"}).metrics, "");
}

TEST(ServerConfigTest, ReadsFlagsAndConfigFileKeys) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("server-config-test-" + std::to_string(getpid()) + ".json");
  std::ofstream(file) << R"({"workers": 3, "max_samples": 900, "cache_dir": "/var/cache/x"})";
  const ServerConfig config = Parse({"--config", file.string(), "--workers=5", "--queue-capacity", "7"});
  std::filesystem::remove(file);
  EXPECT_EQ(config.workers, 5);  // the flag after --config wins
  EXPECT_EQ(config.queue_capacity, 7);
  EXPECT_EQ(config.limits.max_samples, 900);
  EXPECT_EQ(config.cache_dir, "/var/cache/x");
}

TEST(ServerConfigTest, RejectsUnknownFlagsAndBadNumbers) {
  auto error = [](std::vector<std::string> args) {
    try {
      Parse(std::move(args));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error({"--colour", "red"}), "unknown flag '--colour' (see --help)");
  EXPECT_EQ(error({"--workers", "two"}), "--workers expects a number, got 'two'");
  EXPECT_EQ(error({"--workers", "1.5"}), "--workers expects an integer, got '1.5'");
  EXPECT_EQ(error({"--listen"}), "--listen needs a value");
  EXPECT_EQ(ValidationError(Parse({"--max-samples", "0"})), "max_samples must be positive, got 0");
}

// Verifies the finding "Redis on loopback needs no password": --redis needs a password
// file, or 'none' (loopback only); and the new bounds are checked with their values.
TEST(ServerConfigTest, RedisNeedsAPasswordFileAndBoundsAreChecked) {
  EXPECT_NE(ValidationError(Parse({"--redis", "127.0.0.1:6379"})).find("needs --redis-password-file"),
            std::string::npos);
  EXPECT_EQ(ValidationError(Parse({"--redis", "127.0.0.1:6379", "--redis-password-file", "none"})), "");
  EXPECT_EQ(ValidationError(Parse({"--redis", "10.0.0.1:6379", "--redis-password-file", "none"})),
            "refusing a non-loopback Redis '10.0.0.1:6379' without a password (--redis-password-file)");
  EXPECT_EQ(ValidationError(Parse({"--redis-timeout-ms", "0"})), "redis_timeout_ms must be in 1..600000, got 0");
  EXPECT_EQ(ValidationError(Parse({"--max-message-mb", "4096"})), "max_message_mb must be in 1..1024, got 4096");
  EXPECT_EQ(ValidationError(Parse({"--map-workers", "-1"})), "map_workers must not be negative, got -1");
  EXPECT_EQ(ValidationError(Parse({"--max-registered-objects", "0"})),
            "max_registered_objects must be positive, got 0");
}

// Verifies the finding "deeply nested JSON in the server's --config crashes".
TEST(ServerConfigTest, RefusesDeeplyNestedConfigFile) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("server-config-deep-" + std::to_string(getpid()) + ".json");
  std::ofstream(file) << R"({"workers": )" << std::string(1'000'000, '[') << std::string(1'000'000, ']') << "}";
  std::string error;
  try {
    Parse({"--config", file.string()});
  } catch (const std::invalid_argument& e) {
    error = e.what();
  }
  std::filesystem::remove(file);
  EXPECT_EQ(error, "server config '" + file.string() + "' nests deeper than 64 levels");
}

}  // namespace
}  // namespace microdex::server
