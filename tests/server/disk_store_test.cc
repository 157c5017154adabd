#include "server/disk_store.h"

#include <fstream>
#include <random>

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
