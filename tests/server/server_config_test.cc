#include "server/loopback_address.h"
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

// The message of the error that parsing `args` throws, or "".
std::string ParseError(std::vector<std::string> args) {
  try {
    Parse(std::move(args));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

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

// A config file's values go through the flags' own rules.
TEST(ServerConfigTest, ConfigFileValuesMeetTheFlagsRules) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("server-config-rules-" + std::to_string(getpid()) + ".json");
  std::ofstream(file) << R"({"queue_capacity": 0})";
  const std::string error = ParseError({"--config", file.string()});
  std::filesystem::remove(file);
  EXPECT_EQ(error, "--queue-capacity must be positive, got '0' (key 'queue_capacity' of server config '" +
                       file.string() + "')");
}

TEST(ServerConfigTest, RejectsUnknownFlagsAndBadNumbers) {
  EXPECT_EQ(ParseError({"--colour", "red"}), "unknown flag --colour");
  EXPECT_EQ(ParseError({"--worker", "2"}), "unknown flag --worker (did you mean --workers?)");
  EXPECT_EQ(ParseError({"--workers", "two"}), "--workers expects an integer, got 'two'");
  EXPECT_EQ(ParseError({"--workers", "1.5"}), "--workers expects an integer, got '1.5'");
  // The CLI's rule: an integer is digits, so 1e3 is refused here too (issue 14).
  EXPECT_EQ(ParseError({"--workers", "1e3"}), "--workers expects an integer, got '1e3'");
  EXPECT_EQ(ParseError({"--workers", "4294967297"}),
            "--workers expects an integer in -2147483648..2147483647, got '4294967297'");
  EXPECT_EQ(ParseError({"--listen"}), "flag --listen needs a value (HOST:PORT)");
  EXPECT_EQ(ParseError({"serve"}), "unexpected argument 'serve'");
  EXPECT_EQ(ParseError({"--max-samples", "0"}), "--max-samples must be positive, got '0'");
  EXPECT_EQ(ParseError({"--workers", "-1"}), "--workers must not be negative, got '-1'");
  EXPECT_EQ(ParseError({"--max-map-mb", "17592186044416"}), "--max-map-mb must be in 1..17592186044415, got '17592186044416'");
  EXPECT_EQ(ParseError({"--cache-disk-mb", "0"}), "--cache-disk-mb must be in 1..17592186044415, got '0'");
  EXPECT_EQ(ParseError({"--replica", "a@b"}), "--replica must not contain '@', got 'a@b'");
  EXPECT_EQ(ParseError({"--device-domain", "231"}), "--device-domain must be in -1..230, got '231'");
  EXPECT_EQ(Parse({"--max-expansions", "18446744073709551615"}).limits.max_expansions, UINT64_MAX);
  EXPECT_EQ(Parse({"--max-map-mb", "17592186044415"}).limits.max_map_bytes, UINT64_MAX - 0xFFFFF);
}

// Verifies the finding "Redis on loopback needs no password": --redis needs a password
// file, or 'none' (loopback only); and the new bounds are checked with their values.
TEST(ServerConfigTest, RedisNeedsAPasswordFileAndBoundsAreChecked) {
  EXPECT_NE(ValidationError(Parse({"--redis", "127.0.0.1:6379"})).find("needs --redis-password-file"),
            std::string::npos);
  EXPECT_EQ(ValidationError(Parse({"--redis", "127.0.0.1:6379", "--redis-password-file", "none"})), "");
  EXPECT_EQ(ValidationError(Parse({"--redis", "10.0.0.1:6379", "--redis-password-file", "none"})),
            "refusing a non-loopback Redis '10.0.0.1:6379' without a password (--redis-password-file)");
  EXPECT_EQ(ParseError({"--redis-timeout-ms", "0"}), "--redis-timeout-ms must be in 1..600000, got '0'");
  EXPECT_EQ(ParseError({"--max-message-mb", "4096"}), "--max-message-mb must be in 1..1024, got '4096'");
  EXPECT_EQ(ParseError({"--map-workers", "-1"}), "--map-workers must not be negative, got '-1'");
  EXPECT_EQ(ParseError({"--max-registered-objects", "0"}), "--max-registered-objects must be positive, got '0'");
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
