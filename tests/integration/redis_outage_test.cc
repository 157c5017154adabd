// A shared map store that fails: a real redis-server on 127.0.0.1 that is down when
// the server starts, killed while it serves, or stalled with SIGSTOP. The server
// must go on serving from memory and by computing (health SERVING, a metric and a log
// line), never abort, and use Redis again by itself once it is back. Also: a Redis
// value of another problem copied over a key is never served, and is repaired.
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include "client/lib/remote_client.h"
#include "planner/io/config_file.h"
#include "proto/convert.h"
#include "tests/integration/redis_process.h"
#include "tests/integration/server_process.h"
#include "tests/integration/wait_until.h"

namespace microdex {
namespace {

using client::RemoteClient;
using testing::RedisProcess;
using testing::ServerProcess;
using testing::TempDir;
using testing::WaitUntil;

constexpr const char* kMapsPrefix = "microdex:maps:";
// Far above what any answer here needs when Redis is bypassed (a second or two on a
// loaded machine), far below the time a server waiting on a stalled Redis would take.
constexpr auto kCallDeadline = std::chrono::seconds(60);

// The polygon's map request at `step_um`, with its fingers' pull-off force scaled by
// `pull_off_scale` (0: not sticky, other maps from the same samples).
v1::MapsRequest PolygonRequest(double step_um, double pull_off_scale = 1) {
  ModelParams params = DefaultParamsFor("builtin:polygon");
  params.step_um = step_um;
  params.pull_off_uN *= pull_off_scale;
  v1::MapsRequest request;
  request.mutable_object()->set_builtin("polygon");
  *request.mutable_params() = ParamsToProto(params);
  return request;
}

// The summary of `request` through `server`, within kCallDeadline; fails the test on
// an error.
v1::MapsSummary Maps(const ServerProcess& server, const v1::MapsRequest& request) {
  const RemoteClient client(server.connect());
  grpc::ClientContext context;
  client.Prepare(context, std::chrono::duration_cast<std::chrono::milliseconds>(kCallDeadline));
  auto reader = client.stub().ComputeMaps(&context, request);
  v1::MapsEvent event;
  v1::MapsSummary summary;
  while (reader->Read(&event)) {
    if (event.has_summary()) summary = event.summary();
  }
  const grpc::Status status = reader->Finish();
  EXPECT_TRUE(status.ok()) << status.error_code() << " " << status.error_message() << "\n" << server.Log();
  return summary;
}

std::vector<std::string> Replica(const RedisProcess& redis) {
  return {"--redis", redis.address(), "--redis-password-file", redis.password_file(),
          "--redis-timeout-ms", "500"};
}

double StoreAvailable(const ServerProcess& server) {
  return server.Metric("microdex_cache_store_available", {{"tier", "shared"}});
}

// Waits until Redis holds an entry under map key `key` (a server answers before it stores).
bool WaitForEntry(const RedisProcess& redis, const std::string& key) {
  return WaitUntil([&] { return redis.Command({"EXISTS", kMapsPrefix + key}) == "1"; },
                   std::chrono::seconds(30));
}

// Waits until `server` finds its store reachable again (each metrics scrape counts the
// store's entries, so it probes Redis once the retry time has come).
bool WaitForStore(const ServerProcess& server) {
  return WaitUntil([&] { return StoreAvailable(server) == 1; }, std::chrono::seconds(30));
}

// Once Redis answers again, `server` finds it by itself and stores new maps (the
// polygon's at `step_um`, not computed before) there.
void ExpectStoresAgain(const ServerProcess& server, const RedisProcess& redis, double step_um) {
  ASSERT_TRUE(WaitForStore(server)) << server.Log();
  const v1::MapsSummary stored = Maps(server, PolygonRequest(step_um));
  EXPECT_EQ(stored.cache_tier(), "computed");
  EXPECT_TRUE(WaitForEntry(redis, stored.map_key()));
}

std::string Health(const ServerProcess& server) {
  return RemoteClient(server.connect()).HealthStatus(v1::Planner::service_full_name());
}

TEST(SharedCacheOutageTest, ServerStartsWhileRedisIsDownAndUsesItOnceItIsBack) {
  TempDir dir;
  RedisProcess redis;
  redis.Kill();
  ServerProcess server(dir.path() / "cache", Replica(redis));
  EXPECT_EQ(Health(server), "SERVING");
  EXPECT_EQ(Maps(server, PolygonRequest(2.0)).cache_tier(), "computed");
  EXPECT_EQ(StoreAvailable(server), 0);
  EXPECT_GE(server.Metric("microdex_cache_store_read_errors_total"), 1);
  EXPECT_NE(server.Log().find("is unavailable"), std::string::npos) << server.Log();

  redis.Restart();
  ExpectStoresAgain(server, redis, 2.5);
  EXPECT_NE(server.Log().find("is back"), std::string::npos) << server.Log();
}

TEST(SharedCacheOutageTest, RedisKilledWhileServingDegradesToMemoryAndComputing) {
  TempDir dir;
  RedisProcess redis;
  ServerProcess server(dir.path() / "cache", Replica(redis));
  const v1::MapsSummary first = Maps(server, PolygonRequest(2.0));
  ASSERT_TRUE(WaitForEntry(redis, first.map_key()));
  redis.Kill();
  // An uncached map used to abort the server ("cannot connect to Redis").
  EXPECT_EQ(Maps(server, PolygonRequest(3.0)).cache_tier(), "computed");
  EXPECT_EQ(Maps(server, PolygonRequest(2.0)).cache_tier(), "memory");
  EXPECT_EQ(Health(server), "SERVING");
  EXPECT_EQ(StoreAvailable(server), 0);
  EXPECT_GE(server.Metric("microdex_cache_store_read_errors_total") +
                server.Metric("microdex_cache_disk_write_errors_total"),
            1);

  redis.Restart();
  ExpectStoresAgain(server, redis, 4.0);
}

// Verifies the finding "a stalled Redis (SIGSTOP) times out even plans cached in
// memory": with Redis stalled, cached maps come from memory and new ones are computed,
// each within kCallDeadline (a server waiting on Redis would wait for ever).
TEST(SharedCacheOutageTest, StalledRedisIsBypassedAndResumes) {
  TempDir dir;
  RedisProcess redis;
  ServerProcess server(dir.path() / "cache", Replica(redis));
  const v1::MapsSummary cached = Maps(server, PolygonRequest(2.0));
  ASSERT_TRUE(WaitForEntry(redis, cached.map_key()));
  redis.Pause();
  EXPECT_EQ(Maps(server, PolygonRequest(3.0)).cache_tier(), "computed");
  for (int i = 0; i < 4; ++i) EXPECT_EQ(Maps(server, PolygonRequest(2.0)).cache_tier(), "memory");
  EXPECT_EQ(Maps(server, PolygonRequest(4.0)).cache_tier(), "computed");
  EXPECT_EQ(Health(server), "SERVING");
  EXPECT_EQ(StoreAvailable(server), 0);
  redis.Resume();
  ExpectStoresAgain(server, redis, 5.0);
}

// Verifies the finding "a Redis value of another problem with the same sample count is
// served as a hit and never repaired": the entry carries its key.
TEST(SharedCacheOutageTest, ValueOfAnotherProblemCopiedOverAKeyIsRecomputedAndRepaired) {
  TempDir dir;
  RedisProcess redis;
  const v1::MapsRequest wanted = PolygonRequest(2.0);
  const v1::MapsRequest other = PolygonRequest(2.0, 0);  // the same samples, other maps
  std::string wanted_key, wanted_value;
  std::uint64_t wanted_m2 = 0;
  {
    ServerProcess a(dir.path() / "a-cache", Replica(redis));
    const v1::MapsSummary w = Maps(a, wanted);
    const v1::MapsSummary o = Maps(a, other);
    ASSERT_EQ(w.samples(), o.samples());
    ASSERT_NE(w.m().at(2), o.m().at(2));
    wanted_key = kMapsPrefix + w.map_key();
    wanted_m2 = w.m().at(2);
    ASSERT_TRUE(WaitForEntry(redis, o.map_key()));
    ASSERT_TRUE(WaitForEntry(redis, w.map_key()));
    wanted_value = redis.Command({"GET", wanted_key});
    redis.Command({"SET", wanted_key, redis.Command({"GET", kMapsPrefix + o.map_key()})});
  }
  ServerProcess b(dir.path() / "b-cache", Replica(redis));
  const v1::MapsSummary served = Maps(b, wanted);
  EXPECT_EQ(served.cache_tier(), "computed");
  EXPECT_EQ(served.m().at(2), wanted_m2);
  EXPECT_EQ(b.Metric("microdex_cache_corrupt_entries_total"), 1);
  EXPECT_TRUE(WaitUntil([&] { return redis.Command({"GET", wanted_key}) == wanted_value; },
                        std::chrono::seconds(30)))
      << "the recomputed maps must replace the copied value";
}

// Verifies the finding "Redis on loopback needs no password": a shared store needs one
// unless the operator says 'none'; a wrong one is refused at start.
TEST(SharedCacheOutageTest, RedisNeedsAPasswordUnlessTheOperatorOptsOut) {
  TempDir dir;
  RedisProcess redis;
  std::string output;
  EXPECT_EQ(WEXITSTATUS(testing::RunServerToExit({"--redis", redis.address()}, output)), 2);
  EXPECT_NE(output.find("--redis-password-file"), std::string::npos) << output;
  const std::string wrong = (dir.path() / "wrong-password").string();
  std::ofstream(wrong) << "not-the-password\n";
  EXPECT_EQ(WEXITSTATUS(testing::RunServerToExit(
                {"--redis", redis.address(), "--redis-password-file", wrong, "--listen", "127.0.0.1:0",
                 "--metrics", "off", "--cache-dir", (dir.path() / "c").string()},
                output)),
            1);
  EXPECT_NE(output.find("refused the password"), std::string::npos) << output;
  EXPECT_EQ(WEXITSTATUS(testing::RunServerToExit(
                {"--redis", "10.1.2.3:6379", "--redis-password-file", "none"}, output)),
            2);
  // Opting out on loopback starts a server (against a Redis without a password, none
  // is sent).
  ServerProcess opted_out(dir.path() / "o-cache", {"--redis", "127.0.0.1:1", "--redis-password-file", "none"});
  EXPECT_EQ(Health(opted_out), "SERVING");
}

}  // namespace
}  // namespace microdex
