#include "planner/search/state_table.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <random>
#include <utility>

namespace microdex::internal {
namespace {

// Keys shaped like the search's (small 16-bit fields in lo, a t field in the top half of
// hi, negative t making its high word mostly ones), few enough to repeat.
StateKey RandomKey(std::mt19937_64& rng) {
  std::uniform_int_distribution<std::uint64_t> field(0, 3);  // so that keys repeat
  std::uniform_int_distribution<int> t(-30, 30);
  const std::uint64_t lo = field(rng) | field(rng) << 16 | field(rng) << 32 | field(rng) << 48;
  const std::uint64_t hi = field(rng) | field(rng) << 16 |
                           static_cast<std::uint64_t>(static_cast<std::uint32_t>(t(rng))) << 32;
  return {lo, hi};
}

// Every insert and lookup against std::map, through several rehashes (the table starts
// with 1024 slots and grows at half load).
TEST(StateTableTest, AgreesWithAnOrderedMapThroughRehashes) {
  std::mt19937_64 rng(7);
  StateTable table;
  std::map<std::pair<std::uint64_t, std::uint64_t>, std::int32_t> oracle;
  for (int i = 0; i < 20000; ++i) {
    const StateKey key = RandomKey(rng);
    const auto id = std::make_pair(key.lo, key.hi);
    const std::int32_t* found = table.Find(key);
    const auto it = oracle.find(id);
    ASSERT_EQ(found != nullptr, it != oracle.end()) << "lookup " << i;
    if (found != nullptr) {
      ASSERT_EQ(*found, it->second) << "lookup " << i;
    }
    std::int32_t& slot = table.FindOrInsert(key, i);
    const auto [entry, inserted] = oracle.try_emplace(id, i);
    ASSERT_EQ(slot, entry->second) << "insert " << i;
    if (i % 3 == 0) slot = entry->second = -i;  // values are written through the slot
  }
  EXPECT_EQ(table.size(), oracle.size());
  EXPECT_GT(oracle.size(), 4096u);  // at least three rehashes
  for (const auto& [id, value] : oracle) {
    const std::int32_t* found = table.Find({id.first, id.second});
    ASSERT_NE(found, nullptr);
    EXPECT_EQ(*found, value);
  }
}

// A key whose lo is all ones is an ordinary key; only an all-ones hi marks an empty slot.
TEST(StateTableTest, AllOnesLowWordIsAKey) {
  StateTable table;
  const StateKey key{~std::uint64_t{0}, 5};
  EXPECT_EQ(table.Find(key), nullptr);
  table.FindOrInsert(key, 42);
  ASSERT_NE(table.Find(key), nullptr);
  EXPECT_EQ(*table.Find(key), 42);
  EXPECT_EQ(table.Find({~std::uint64_t{0}, 6}), nullptr);
}

}  // namespace
}  // namespace microdex::internal
