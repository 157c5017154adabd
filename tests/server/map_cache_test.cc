#include "server/map_cache.h"

#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <random>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "server/disk_store.h"

namespace microdex::server {
namespace {

namespace fs = std::filesystem;

// Maps of `samples` samples (M_1 only) whose bits depend on `seed`.
FullMaps FakeMaps(int samples, int seed) {
  FullMaps maps;
  maps.samples = samples;
  maps.step_um = 1;
  maps.max_k = 1;
  maps.M[1] = BitVector(samples);
  maps.I[1] = BitVector(samples);
  for (int j = seed % 2; j < samples; j += 2) maps.M[1].Set(j);
  return maps;
}

MapCache::ComputeFn Instant(int samples, int seed, std::atomic<int>* calls) {
  return [=](const StopCondition&, const ProgressFn&, FullMaps& out) {
    ++*calls;
    out = FakeMaps(samples, seed);
    return MapStatus::kComplete;
  };
}

// A computation that runs until `release` or its stop condition fires.
MapCache::ComputeFn Blocking(std::atomic<bool>* release, std::atomic<int>* calls,
                             std::atomic<bool>* stopped) {
  return [=](const StopCondition& stop, const ProgressFn& progress, FullMaps& out) {
    ++*calls;
    progress(0.5);
    while (!release->load()) {
      if (stop.ShouldStop()) {
        *stopped = true;
        return MapStatus::kStopped;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    out = FakeMaps(64, 0);
    return MapStatus::kComplete;
  };
}

struct Received {
  std::promise<MapOutcome> promise;
  std::future<MapOutcome> future = promise.get_future();
};

MapCache::Ticket Request(MapCache& cache, const std::string& key, const MapCache::ComputeFn& compute,
                         Received& received, int samples = 64) {
  MapCache::Ticket ticket = MapCache::MakeTicket(
      key, nullptr, [&received](const MapOutcome& outcome) { received.promise.set_value(outcome); });
  cache.Get(ticket, {"object", samples}, compute);
  return ticket;
}

const std::string kKey = std::string(64, 'a');

TEST(MapCacheTest, SecondRequestIsServedFromMemory) {
  MapCache cache({}, nullptr);
  std::atomic<int> calls{0};
  Received first, second;
  Request(cache, kKey, Instant(64, 0, &calls), first);
  Request(cache, kKey, Instant(64, 0, &calls), second);
  EXPECT_EQ(first.future.get().source, MapSource::kComputed);
  const MapOutcome hit = second.future.get();
  EXPECT_EQ(hit.source, MapSource::kMemory);
  EXPECT_TRUE(*hit.maps == FakeMaps(64, 0));
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(cache.stats().memory_hits, 1u);
  EXPECT_EQ(cache.stats().misses, 1u);
}

TEST(MapCacheTest, ConcurrentIdenticalRequestsComputeOnce) {
  MapCache cache({}, nullptr);
  std::atomic<bool> release{false}, stopped{false};
  std::atomic<int> calls{0};
  constexpr int kRequests = 8;
  std::vector<Received> received(kRequests);
  std::vector<std::thread> threads;
  for (int i = 0; i < kRequests; ++i) {
    threads.emplace_back([&, i] { Request(cache, kKey, Blocking(&release, &calls, &stopped), received[i]); });
  }
  while (cache.stats().coalesced < kRequests - 1) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  release = true;
  for (std::thread& t : threads) t.join();
  int computed = 0;
  for (Received& r : received) {
    const MapOutcome outcome = r.future.get();
    ASSERT_NE(outcome.maps, nullptr);
    computed += outcome.source == MapSource::kComputed;
  }
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(computed, 1);
  EXPECT_EQ(cache.stats().computations, 1u);
}

TEST(MapCacheTest, ComputationStopsWhenEveryWaiterHasCancelled) {
  MapCache cache({}, nullptr);
  std::atomic<bool> release{false}, stopped{false};
  std::atomic<int> calls{0};
  std::atomic<bool> delivered{false};
  MapCache::Ticket owner = MapCache::MakeTicket(kKey, nullptr, [&](const MapOutcome&) { delivered = true; });
  MapCache::Ticket joiner = MapCache::MakeTicket(kKey, nullptr, [&](const MapOutcome&) { delivered = true; });
  std::thread computing([&] { cache.Get(owner, {"object", 64}, Blocking(&release, &calls, &stopped)); });
  while (calls == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  cache.Get(joiner, {"object", 64}, Blocking(&release, &calls, &stopped));
  cache.Cancel(owner);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(stopped) << "one request still waits";
  cache.Cancel(joiner);
  computing.join();
  EXPECT_TRUE(stopped);
  EXPECT_FALSE(delivered);
  EXPECT_EQ(cache.stats().stopped_computations, 1u);
  EXPECT_EQ(cache.stats().memory_entries, 0u);
}

TEST(MapCacheTest, TimeLimitFailsTheWaitersWithLimitExceeded) {
  MapCache cache({.memory_budget_bytes = 1 << 20, .max_compute_seconds = 0.05}, nullptr);
  std::atomic<bool> release{false}, stopped{false};
  std::atomic<int> calls{0};
  Received received;
  Request(cache, kKey, Blocking(&release, &calls, &stopped), received);
  const MapOutcome outcome = received.future.get();
  EXPECT_EQ(outcome.maps, nullptr);
  EXPECT_TRUE(outcome.limit_exceeded);
  // The limit as other numbers print, not std::to_string's "0.050000".
  EXPECT_EQ(outcome.error, "the map computation exceeded the server's limit of 0.05 s");
}

TEST(MapCacheTest, EvictsTheLeastRecentlyUsedEntryOverTheByteBudget) {
  const std::uint64_t entry_bytes = FakeMaps(6400, 0).bytes();
  MapCache cache({.memory_budget_bytes = 2 * entry_bytes + entry_bytes / 2}, nullptr);
  std::atomic<int> calls{0};
  const std::string a(64, 'a'), b(64, 'b'), c(64, 'c');
  for (const std::string& key : {a, b, a, c}) {  // a is used again before c comes
    Received r;
    Request(cache, key, Instant(6400, 0, &calls), r, 6400);
    r.future.get();
  }
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(cache.stats().memory_entries, 2u);
  EXPECT_LE(cache.stats().memory_bytes, cache.memory_budget_bytes());
  Received again_a, again_b;
  Request(cache, a, Instant(6400, 0, &calls), again_a, 6400);
  EXPECT_EQ(again_a.future.get().source, MapSource::kMemory);
  Request(cache, b, Instant(6400, 0, &calls), again_b, 6400);
  EXPECT_EQ(again_b.future.get().source, MapSource::kComputed) << "b was the least recently used";
}

// With computations handed to their own runner, a miss returns to the caller before
// computing, and a memory hit is answered while the computation waits.
TEST(MapCacheTest, AComputationRunsWhereTheOptionsPutIt) {
  std::vector<std::function<void()>> deferred;
  MapCache::Options options;
  options.run_computation = [&deferred](std::function<void()> task) { deferred.push_back(std::move(task)); };
  MapCache cache(options, nullptr);
  std::atomic<int> calls{0};
  {
    Received cached;
    Request(cache, kKey, Instant(64, 0, &calls), cached);
    ASSERT_EQ(deferred.size(), 1u);
    deferred.back()();
    EXPECT_EQ(cached.future.get().source, MapSource::kComputed);
  }
  Received miss;
  Request(cache, std::string(64, 'e'), Instant(64, 1, &calls), miss);
  ASSERT_EQ(deferred.size(), 2u);
  EXPECT_EQ(calls, 1) << "the miss must not compute on the caller's thread";
  Received hit;
  Request(cache, kKey, Instant(64, 0, &calls), hit);
  EXPECT_EQ(hit.future.get().source, MapSource::kMemory);
  deferred.back()();
  EXPECT_EQ(miss.future.get().source, MapSource::kComputed);
  EXPECT_EQ(calls, 2);
}

class MapCacheDiskTest : public ::testing::Test {
 protected:
  MapCacheDiskTest()
      : root_(fs::temp_directory_path() / ("map-cache-test-" + std::to_string(std::random_device()()))) {}
  ~MapCacheDiskTest() override { fs::remove_all(root_); }
  const fs::path root_;
};

TEST_F(MapCacheDiskTest, ANewCacheLoadsWhatAnEarlierOneStored) {
  std::atomic<int> calls{0};
  {
    MapCache cache({}, std::make_shared<const DiskStore>(root_));
    Received r;
    Request(cache, kKey, Instant(64, 1, &calls), r);
    r.future.get();
  }
  MapCache cache({}, std::make_shared<const DiskStore>(root_));
  Received r;
  Request(cache, kKey, Instant(64, 1, &calls), r);
  const MapOutcome outcome = r.future.get();
  EXPECT_EQ(outcome.source, MapSource::kDisk);
  EXPECT_TRUE(*outcome.maps == FakeMaps(64, 1));
  EXPECT_EQ(calls, 1);
}

TEST_F(MapCacheDiskTest, ACorruptEntryIsRecomputedAndReplaced) {
  auto disk = std::make_shared<const DiskStore>(root_);
  std::atomic<int> calls{0};
  fs::create_directories(disk->MapPath(kKey).parent_path());
  std::ofstream(disk->MapPath(kKey), std::ios::binary) << "not a map file";
  MapCache cache({}, disk);
  Received r;
  Request(cache, kKey, Instant(64, 1, &calls), r);
  EXPECT_EQ(r.future.get().source, MapSource::kComputed);
  EXPECT_EQ(cache.stats().corrupt_entries, 1u);
  EXPECT_EQ(disk->Load(kKey).status, DiskStore::LoadStatus::kLoaded);
}

TEST_F(MapCacheDiskTest, AnEntryOfTheWrongSampleCountIsNotServed) {
  auto disk = std::make_shared<const DiskStore>(root_);
  disk->Store(kKey, FakeMaps(32, 0));
  MapCache cache({}, disk);
  std::atomic<int> calls{0};
  Received r;
  Request(cache, kKey, Instant(64, 0, &calls), r, 64);
  const MapOutcome outcome = r.future.get();
  EXPECT_EQ(outcome.source, MapSource::kComputed);
  EXPECT_EQ(outcome.maps->samples, 64);
}

// Verifies the finding "a valid entry of another problem with the same sample count
// is served as a hit and never repaired": the entry names its key.
TEST_F(MapCacheDiskTest, AValidEntryOfAnotherKeyCopiedOverIsRecomputedAndRepaired) {
  auto disk = std::make_shared<const DiskStore>(root_);
  const std::string other = std::string(64, 'b');
  disk->Store(other, FakeMaps(64, 0));
  fs::create_directories(disk->MapPath(kKey).parent_path());
  fs::copy_file(disk->MapPath(other), disk->MapPath(kKey));
  MapCache cache({}, disk);
  std::atomic<int> calls{0};
  Received r;
  Request(cache, kKey, Instant(64, 1, &calls), r);
  const MapOutcome outcome = r.future.get();
  EXPECT_EQ(outcome.source, MapSource::kComputed);
  EXPECT_TRUE(*outcome.maps == FakeMaps(64, 1));
  EXPECT_EQ(cache.stats().corrupt_entries, 1u);
  const MapStore::LoadResult repaired = disk->Load(kKey);
  ASSERT_EQ(repaired.status, MapStore::LoadStatus::kLoaded);
  EXPECT_TRUE(repaired.maps == FakeMaps(64, 1));
}

// An entry written before entries named their key (store format 1: SerializeMaps'
// bytes alone) is recomputed, never read.
TEST_F(MapCacheDiskTest, AnEntryOfTheOlderStoreFormatIsRecomputed) {
  auto disk = std::make_shared<const DiskStore>(root_);
  fs::create_directories(disk->MapPath(kKey).parent_path());
  std::ofstream(disk->MapPath(kKey), std::ios::binary) << SerializeMaps(FakeMaps(64, 1));
  MapCache cache({}, disk);
  std::atomic<int> calls{0};
  Received r;
  Request(cache, kKey, Instant(64, 1, &calls), r);
  EXPECT_EQ(r.future.get().source, MapSource::kComputed);
  EXPECT_EQ(cache.stats().outdated_entries, 1u);
  EXPECT_EQ(cache.stats().corrupt_entries, 0u);
  EXPECT_EQ(disk->Load(kKey).status, MapStore::LoadStatus::kLoaded);
}

TEST_F(MapCacheDiskTest, EvictRemovesFromMemoryAndDisk) {
  auto disk = std::make_shared<const DiskStore>(root_);
  MapCache cache({}, disk);
  std::atomic<int> calls{0};
  Received r;
  Request(cache, kKey, Instant(64, 0, &calls), r);
  r.future.get();
  ASSERT_EQ(cache.List().size(), 1u);
  EXPECT_TRUE(cache.List()[0].in_memory && cache.List()[0].on_disk);
  EXPECT_EQ(cache.Evict("", true), 1);
  EXPECT_TRUE(cache.List().empty());
}

}  // namespace
}  // namespace microdex::server
