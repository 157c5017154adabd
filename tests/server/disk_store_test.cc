#include "server/disk_store.h"

#include <chrono>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace microdex::server {
namespace {

namespace fs = std::filesystem;

class DiskStoreTest : public ::testing::Test {
 protected:
  DiskStoreTest()
      : root_(fs::temp_directory_path() / ("disk-store-test-" + std::to_string(std::random_device()()))) {}
  ~DiskStoreTest() override { fs::remove_all(root_); }

  static FullMaps Maps() {
    FullMaps maps;
    maps.samples = 70;
    maps.step_um = 0.5;
    maps.max_k = 1;
    maps.M[1] = BitVector(70);
    maps.I[1] = BitVector(70);
    for (int j = 0; j < 70; j += 3) maps.M[1].Set(j);
    for (int j = 0; j < 70; j += 6) maps.I[1].Set(j);
    return maps;
  }

  const fs::path root_;
  const std::string key_ = std::string(63, 'a') + "b";
};

TEST_F(DiskStoreTest, LoadsWhatItStored) {
  const DiskStore store(root_);
  EXPECT_EQ(store.Load(key_).status, DiskStore::LoadStatus::kMissing);
  store.Store(key_, Maps());
  const DiskStore::LoadResult loaded = store.Load(key_);
  ASSERT_EQ(loaded.status, DiskStore::LoadStatus::kLoaded);
  EXPECT_TRUE(loaded.maps == Maps());
  ASSERT_EQ(store.List().size(), 1u);
  EXPECT_EQ(store.List()[0].key, key_);
}

TEST_F(DiskStoreTest, DiscardsAnEntryWithAFlippedByte) {
  const DiskStore store(root_);
  store.Store(key_, Maps());
  const fs::path path = store.MapPath(key_);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  for (size_t at : {size_t{0}, bytes.size() / 2, bytes.size() - 1}) {
    std::string corrupt = bytes;
    corrupt[at] = static_cast<char>(corrupt[at] ^ 1);
    std::ofstream(path, std::ios::binary) << corrupt;
    const DiskStore::LoadResult loaded = store.Load(key_);
    EXPECT_EQ(loaded.status, DiskStore::LoadStatus::kCorrupt) << "byte " << at;
    EXPECT_FALSE(loaded.error.empty());
    EXPECT_FALSE(fs::exists(path)) << "a corrupt entry must be deleted";
  }
}

TEST_F(DiskStoreTest, DiscardsATruncatedEntry) {
  const DiskStore store(root_);
  store.Store(key_, Maps());
  fs::resize_file(store.MapPath(key_), fs::file_size(store.MapPath(key_)) - 1);
  EXPECT_EQ(store.Load(key_).status, DiskStore::LoadStatus::kCorrupt);
}

TEST_F(DiskStoreTest, DiscardsTheEntryOfAnotherKey) {
  const DiskStore store(root_);
  const std::string other = std::string(64, 'c');
  store.Store(other, Maps());
  fs::create_directories(store.MapPath(key_).parent_path());
  fs::copy_file(store.MapPath(other), store.MapPath(key_));
  const DiskStore::LoadResult loaded = store.Load(key_);
  EXPECT_EQ(loaded.status, DiskStore::LoadStatus::kCorrupt);
  EXPECT_EQ(loaded.error, "the entry holds the maps of another key");
  EXPECT_FALSE(fs::exists(store.MapPath(key_)));
  EXPECT_EQ(store.Load(other).status, DiskStore::LoadStatus::kLoaded);
}

TEST_F(DiskStoreTest, DiscardsAnEntryOfAnOlderOrUnknownFormat) {
  const DiskStore store(root_);
  fs::create_directories(store.MapPath(key_).parent_path());
  std::ofstream(store.MapPath(key_), std::ios::binary) << SerializeMaps(Maps());
  const DiskStore::LoadResult outdated = store.Load(key_);
  EXPECT_EQ(outdated.status, DiskStore::LoadStatus::kOutdated);
  EXPECT_EQ(outdated.error, "an entry of store format 1 (this server writes 2)");
  EXPECT_FALSE(fs::exists(store.MapPath(key_)));
  std::string future = EncodeMapEntry(key_, Maps());
  future[8] = 3;  // the format version's low byte
  std::ofstream(store.MapPath(key_), std::ios::binary) << future;
  EXPECT_EQ(store.Load(key_).status, DiskStore::LoadStatus::kCorrupt);
}

// Verifies the finding "the disk cache is unbounded (487 MB after a minute)": past its
// budget, the store deletes the least recently used entries, a read counting as a use.
TEST_F(DiskStoreTest, KeepsItsBudgetByDeletingTheLeastRecentlyUsed) {
  const std::string a(64, '1'), b(64, '2'), c(64, '3'), d(64, '4');
  std::uint64_t entry_bytes = 0;
  {
    const DiskStore probe(root_ / "probe");
    probe.Store(a, Maps());
    entry_bytes = fs::file_size(probe.MapPath(a));
  }
  const DiskStore store(root_ / "store", std::chrono::milliseconds(0), 3 * entry_bytes + entry_bytes / 2);
  store.Store(a, Maps());
  store.Store(b, Maps());
  store.Store(c, Maps());
  // Distinct ages, older than any use from now on: a, then b, then c.
  const auto now = fs::file_time_type::clock::now();
  fs::last_write_time(store.MapPath(a), now - std::chrono::hours(3));
  fs::last_write_time(store.MapPath(b), now - std::chrono::hours(2));
  fs::last_write_time(store.MapPath(c), now - std::chrono::hours(1));
  ASSERT_EQ(store.List().size(), 3u);
  ASSERT_EQ(store.Load(a).status, DiskStore::LoadStatus::kLoaded);  // a is used now
  store.Store(d, Maps());
  std::vector<std::string> kept;
  for (const DiskStore::Entry& e : store.List()) kept.push_back(e.key);
  EXPECT_EQ(kept, (std::vector<std::string>{a, c, d}));
}

TEST_F(DiskStoreTest, DeletesTemporariesLeftByACrash) {
  { const DiskStore store(root_); }
  std::ofstream(root_ / "tmp" / "half-written.tmp") << "partial";
  const DiskStore store(root_);
  EXPECT_EQ(store.removed_temporaries(), 1);
  EXPECT_TRUE(fs::is_empty(root_ / "tmp"));
}

TEST_F(DiskStoreTest, RejectsKeysThatAreNotContentKeys) {
  const DiskStore store(root_);
  EXPECT_THROW(store.MapPath("../../etc/passwd"), std::invalid_argument);
  EXPECT_FALSE(IsContentKey(std::string(64, 'A')));
  EXPECT_TRUE(IsContentKey(key_));
}

TEST_F(DiskStoreTest, KeepsRegisteredObjects) {
  const DiskStore store(root_);
  store.StoreObject(key_, "{\"kind\": \"polygon\"}");
  EXPECT_EQ(store.LoadObject(key_), "{\"kind\": \"polygon\"}");
  EXPECT_EQ(store.LoadObject(std::string(64, 'c')), std::nullopt);
}

}  // namespace
}  // namespace microdex::server
