#include "planner/maps/bit_vector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <thread>
#include <vector>

#include "planner/maps/bit_rows.h"

namespace microdex {
namespace {

TEST(BitVectorTest, StartsClearWithTheRequestedSize) {
  const BitVector bits(130);
  EXPECT_EQ(bits.size(), 130u);
  EXPECT_EQ(bits.bytes(), 3u * 8u);
  EXPECT_EQ(bits.Count(), 0u);
  for (std::uint64_t i = 0; i < bits.size(); ++i) EXPECT_FALSE(bits.Get(i));
}

TEST(BitVectorTest, SetBitsAreReadBackAndCounted) {
  BitVector bits(200);
  const std::vector<std::uint64_t> set = {0, 1, 63, 64, 65, 127, 128, 199};
  for (std::uint64_t i : set) bits.Set(i);
  bits.Set(64);  // twice
  EXPECT_EQ(bits.Count(), set.size());
  for (std::uint64_t i = 0; i < bits.size(); ++i) {
    EXPECT_EQ(bits.Get(i), std::find(set.begin(), set.end(), i) != set.end()) << i;
  }
}

TEST(BitVectorTest, EqualityComparesSizeAndBits) {
  BitVector a(70), b(70), c(71);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  a.Set(69);
  EXPECT_NE(a, b);
  b.Set(69);
  EXPECT_EQ(a, b);
}

// Random bits with a per-bit reference.
std::vector<std::uint64_t> RandomWords(std::size_t count, std::mt19937_64& rng) {
  std::vector<std::uint64_t> words(count);
  for (auto& w : words) w = rng();
  return words;
}

bool BitOf(const std::vector<std::uint64_t>& words, std::uint64_t i) {
  return (words[i / 64] >> (i % 64)) & 1;
}

TEST(BitRowsTest, ExtractCopiesAnyUnalignedRange) {
  std::mt19937_64 rng(1);
  const auto words = RandomWords(8, rng);
  for (std::uint64_t offset : {0u, 1u, 37u, 63u, 64u, 100u}) {
    for (std::uint64_t count : {0u, 1u, 5u, 64u, 65u, 130u}) {
      if (offset + count > 8 * 64) continue;
      std::vector<std::uint64_t> out(4, ~std::uint64_t{0});
      internal::ExtractBits(words, offset, count, out);
      for (std::uint64_t i = 0; i < (count + 63) / 64 * 64; ++i) {
        EXPECT_EQ(BitOf(out, i), i < count && BitOf(words, offset + i))
            << "offset " << offset << " count " << count << " bit " << i;
      }
    }
  }
}

TEST(BitRowsTest, OrIntoAnyUnalignedRangeKeepsTheOtherBits) {
  std::mt19937_64 rng(2);
  for (std::uint64_t offset : {0u, 3u, 63u, 64u, 129u}) {
    for (std::uint64_t count : {1u, 60u, 64u, 70u, 128u}) {
      auto target = RandomWords(6, rng);
      const auto before = target;
      const auto bits = RandomWords(3, rng);
      internal::OrBitsAtomic(target, offset, bits, count);
      for (std::uint64_t i = 0; i < 6 * 64; ++i) {
        const bool added = i >= offset && i < offset + count && BitOf(bits, i - offset);
        EXPECT_EQ(BitOf(target, i), BitOf(before, i) || added)
            << offset << " " << count << " " << i;
      }
    }
  }
}

// Verifies that threads filling interleaved ranges that share words lose no bit.
TEST(BitRowsTest, ConcurrentOrsOfNeighbouringRangesLoseNoBit) {
  std::vector<std::uint64_t> target(1000, 0);
  const std::vector<std::uint64_t> ones(2, ~std::uint64_t{0});
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (std::uint64_t row = t; row < 600; row += 4)
        internal::OrBitsAtomic(target, row * 100, ones, 100);
    });
  }
  for (auto& thread : threads) thread.join();
  for (std::uint64_t i = 0; i < 60000; ++i) ASSERT_TRUE(BitOf(target, i)) << i;
  EXPECT_FALSE(BitOf(target, 60000));
}

TEST(BitRowsTest, ForEachSetBitVisitsSetBitsInOrder) {
  const std::vector<std::uint64_t> words = {0x8000000000000001ull, 0, 0x10};
  std::vector<int> seen;
  internal::ForEachSetBit(words.data(), words.size(), [&](int i) { seen.push_back(i); });
  EXPECT_EQ(seen, (std::vector<int>{0, 63, 132}));
}

}  // namespace
}  // namespace microdex
