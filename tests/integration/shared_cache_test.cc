// Shared deployments (ARCHITECTURE.md): server replicas sharing one map store in a real
// redis-server on 127.0.0.1, and sharded batch precomputation into it. Metrics and the
// replies' cache tier prove where maps came from; map sizes are checked against maps
// computed in this process.
#include <chrono>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "client/lib/remote_client.h"
#include "planner/contact/grasp_model.h"
#include "planner/geometry/sampling.h"
#include "planner/io/builtin_objects.h"
#include "planner/io/config_file.h"
#include "planner/maps/full_maps.h"
#include "planner/maps/map_sizes.h"
#include "tests/integration/redis_process.h"
#include "tests/integration/server_process.h"
#include "tests/integration/wait_until.h"

namespace microdex {
namespace {

namespace fs = std::filesystem;
using client::RemoteClient;
using testing::RedisProcess;
using testing::ServerProcess;
using testing::TempDir;

constexpr const char* kMapsPrefix = "microdex:maps:";

// The polygon's maps at `step_um` computed through `server`.
v1::MapsSummary PolygonMaps(const ServerProcess& server, double step_um) {
  const RemoteClient client(server.connect());
  ModelParams params = DefaultParamsFor("builtin:polygon");
  params.step_um = step_um;
  v1::ObjectRef object;
  object.set_builtin("polygon");
  return client.ComputeMaps(object, params, false, nullptr).summary;
}

// |M_2| of the polygon's maps at `step_um`, computed in this process.
std::uint64_t OfflineM2(double step_um) {
  ModelParams params = DefaultParamsFor("builtin:polygon");
  params.step_um = step_um;
  auto sampled = std::make_shared<const SampledContour>(Contour::Make(BuiltinObject("polygon")), params);
  FullMaps maps;
  ComputeFullMaps(GraspModel(sampled, params), kMaxFullK, 2, StopCondition(), nullptr, maps);
  return CountSizes(maps).M[2];
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

// Waits until `redis` holds the maps of `key` (a replica answers before it stores).
bool WaitForEntry(const RedisProcess& redis, const std::string& key) {
  return testing::WaitUntil([&] { return redis.Command({"EXISTS", kMapsPrefix + key}) == "1"; },
                            std::chrono::seconds(30));
}

std::vector<std::string> Replica(const RedisProcess& redis) {
  return {"--redis", redis.address(), "--redis-password-file", redis.password_file()};
}

TEST(SharedCacheTest, MapComputedByOneReplicaIsASharedHitOnAnother) {
  TempDir dir;
  RedisProcess redis;
  ServerProcess a(dir.path() / "a-cache", Replica(redis));
  ServerProcess b(dir.path() / "b-cache", Replica(redis));
  const v1::MapsSummary first = PolygonMaps(a, 2.0);
  EXPECT_EQ(first.cache_tier(), "computed");
  ASSERT_TRUE(WaitForEntry(redis, first.map_key()));
  const v1::MapsSummary second = PolygonMaps(b, 2.0);
  EXPECT_EQ(second.cache_tier(), "shared");
  EXPECT_EQ(second.map_key(), first.map_key());
  EXPECT_EQ(second.m().at(2), OfflineM2(2.0));
  EXPECT_EQ(a.Metric("microdex_map_computations_total"), 1);
  EXPECT_EQ(b.Metric("microdex_map_computations_total"), 0);
  EXPECT_EQ(b.Metric("microdex_cache_misses_total"), 0);
  EXPECT_EQ(b.Metric("microdex_cache_hits_total", {{"tier", "shared"}}), 1);
  // The store's size as both replicas report it is what Redis holds.
  const double bytes = std::stod(redis.Command({"STRLEN", kMapsPrefix + first.map_key()}));
  EXPECT_GT(bytes, 0);
  EXPECT_EQ(a.Metric("microdex_cache_store_bytes", {{"tier", "shared"}}), bytes);
  EXPECT_EQ(b.Metric("microdex_cache_store_entries", {{"tier", "shared"}}), 1);
  // A second request on B is served from its memory.
  EXPECT_EQ(PolygonMaps(b, 2.0).cache_tier(), "memory");
}

TEST(SharedCacheTest, ShardsTogetherFillTheStoreAndLaterRequestsAreHits) {
  TempDir dir;
  RedisProcess redis;
  const std::vector<double> steps = {1.5, 2.0, 2.5, 3.0, 4.0};
  const fs::path list = dir.path() / "precompute.json";
  {
    std::ofstream file(list);
    file << "[";
    for (size_t j = 0; j < steps.size(); ++j) {
      file << (j ? ", " : "") << R"({"object": "builtin:polygon", "config": {"step_um": )"
           << steps[j] << "}}";
    }
    file << "]";
  }
  std::set<std::string> keys;
  for (const char* shard : {"0/2", "1/2"}) {
    std::string output;
    const int status = testing::RunServerToExit({"--precompute", list.string(), "--shard", shard,
                                                 "--redis", redis.address(), "--redis-password-file",
                                                 redis.password_file(), "--cache-dir",
                                                 (dir.path() / "batch").string()},
                                                output);
    EXPECT_EQ(status, 0) << output;
    int jobs = 0;
    for (const std::string& line : Lines(output)) {
      if (!line.starts_with("job ")) continue;
      ++jobs;
      std::istringstream words(line);
      std::string job, index, object, key, tier;
      words >> job >> index >> object >> key >> tier;
      EXPECT_EQ(std::stoi(index) % 2, shard[0] - '0') << line;
      EXPECT_EQ(tier, "computed") << line;
      keys.insert(key);
    }
    EXPECT_EQ(jobs, shard[0] == '0' ? 3 : 2) << output;
  }
  EXPECT_EQ(keys.size(), steps.size());
  EXPECT_EQ(Lines(redis.Command({"KEYS", std::string(kMapsPrefix) + "*"})).size(), steps.size());
  // A replica that never computed anything serves every one of them from the store.
  ServerProcess replica(dir.path() / "replica-cache", Replica(redis));
  for (const double step : steps) {
    const v1::MapsSummary summary = PolygonMaps(replica, step);
    EXPECT_EQ(summary.cache_tier(), "shared") << step;
    EXPECT_EQ(keys.count(summary.map_key()), 1u) << step;
  }
  EXPECT_EQ(replica.Metric("microdex_map_computations_total"), 0);
  EXPECT_EQ(replica.Metric("microdex_cache_hits_total", {{"tier", "shared"}}), steps.size());
}

TEST(SharedCacheTest, CorruptOrTruncatedValueIsDiscardedAndRecomputed) {
  TempDir dir;
  RedisProcess redis;
  ServerProcess a(dir.path() / "a-cache", Replica(redis));
  const std::string key = PolygonMaps(a, 2.0).map_key();
  const std::string redis_key = kMapsPrefix + key;
  ASSERT_TRUE(WaitForEntry(redis, key));
  const std::string intact = redis.Command({"GET", redis_key});
  ASSERT_GT(intact.size(), 100u);
  std::string flipped = intact;
  flipped[flipped.size() / 2] ^= 0x01;
  int replica = 0;
  for (const std::string& bad : {flipped, intact.substr(0, intact.size() / 2)}) {
    redis.Command({"SET", redis_key, bad});
    ServerProcess b(dir.path() / ("b" + std::to_string(replica++) + "-cache"), Replica(redis));
    const v1::MapsSummary summary = PolygonMaps(b, 2.0);
    EXPECT_EQ(summary.cache_tier(), "computed");
    EXPECT_EQ(summary.m().at(2), OfflineM2(2.0));
    EXPECT_EQ(b.Metric("microdex_cache_corrupt_entries_total"), 1);
    EXPECT_EQ(b.Metric("microdex_map_computations_total"), 1);
    // The recomputed maps replaced the bad value.
    ASSERT_TRUE(WaitForEntry(redis, key));
    EXPECT_EQ(redis.Command({"GET", redis_key}), intact);
  }
}

TEST(SharedCacheTest, RefusesABadRedisAddress) {
  std::string output;
  EXPECT_EQ(WEXITSTATUS(testing::RunServerToExit(
                {"--redis", "127.0.0.1:notaport", "--redis-password-file", "none"}, output)),
            2);
  EXPECT_NE(output.find("127.0.0.1:notaport"), std::string::npos) << output;
  EXPECT_EQ(WEXITSTATUS(testing::RunServerToExit({"--redis", "10.1.2.3:6379"}, output)), 2);
  EXPECT_NE(output.find("--redis-password-file"), std::string::npos) << output;
}

}  // namespace
}  // namespace microdex
