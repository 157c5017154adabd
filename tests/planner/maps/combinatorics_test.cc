#include "planner/maps/combinatorics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>
#include <vector>

namespace microdex {
namespace {

// Every k-subset of {0 .. n-1}, sorted, in colexicographic order (by the largest
// element, then the next largest, ...), enumerated from bit masks.
std::vector<std::vector<int>> ColexSubsets(int n, int k) {
  std::vector<std::vector<int>> subsets;
  for (unsigned mask = 0; mask < (1u << n); ++mask) {
    if (__builtin_popcount(mask) != k) continue;
    std::vector<int> set;
    for (int i = 0; i < n; ++i) {
      if (mask & (1u << i)) set.push_back(i);
    }
    subsets.push_back(set);
  }
  std::sort(subsets.begin(), subsets.end(), [](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.rbegin(), a.rend(), b.rbegin(), b.rend());
  });
  return subsets;
}

TEST(BinomialTest, MatchesPascalsTriangle) {
  std::vector<std::vector<std::uint64_t>> pascal(61, std::vector<std::uint64_t>(61, 0));
  for (int n = 0; n <= 60; ++n) {
    pascal[n][0] = 1;
    for (int k = 1; k <= n; ++k) pascal[n][k] = pascal[n - 1][k - 1] + pascal[n - 1][k];
  }
  for (int n = 0; n <= 60; ++n) {
    for (int k = 0; k <= n; ++k) EXPECT_EQ(Binomial(n, k), pascal[n][k]) << n << " " << k;
  }
}

TEST(BinomialTest, IsZeroOutsideTheTriangle) {
  EXPECT_EQ(Binomial(3, 4), 0u);
  EXPECT_EQ(Binomial(5, -1), 0u);
  EXPECT_EQ(Binomial(-2, 1), 0u);
}

// Verifies the closed forms used for large n against the product formula.
TEST(BinomialTest, LargeSampleCountsUseExactClosedForms) {
  EXPECT_EQ(Binomial(20000, 2), 199990000u);
  EXPECT_EQ(Binomial(20000, 3), 1333133340000u);
  EXPECT_EQ(Binomial(3000000, 3), 4499995500001000000u);
}

TEST(BinomialTest, ThrowsWhenTheResultDoesNotFit) {
  try {
    Binomial(100, 50);
    FAIL() << "expected an overflow";
  } catch (const std::overflow_error& e) {
    EXPECT_STREQ(e.what(), "Binomial(100, 50) does not fit in 64 bits");
  }
}

TEST(RankTest, RanksAreTheColexPositionsOfEverySubset) {
  for (int k = 1; k <= 5; ++k) {
    const auto subsets = ColexSubsets(12, k);
    ASSERT_EQ(subsets.size(), Binomial(12, k));
    for (std::size_t i = 0; i < subsets.size(); ++i) EXPECT_EQ(RankOf(subsets[i]), i);
  }
}

TEST(RankTest, UnrankInvertsRankOnEverySubset) {
  for (int k = 1; k <= 5; ++k) {
    const auto subsets = ColexSubsets(12, k);
    std::vector<int> out(k);
    for (std::size_t i = 0; i < subsets.size(); ++i) {
      UnrankInto(i, out);
      EXPECT_EQ(out, subsets[i]) << "k = " << k << ", rank " << i;
    }
  }
}

// 20000 samples (10000 for k = 5, where C(20000, 5) exceeds 64 bits).
TEST(RankTest, UnrankInvertsRankForLargeSampleCounts) {
  std::mt19937_64 rng(7);
  for (int k = 1; k <= 5; ++k) {
    std::uniform_int_distribution<int> pick(0, k == 5 ? 9999 : 19999);
    for (int trial = 0; trial < 2000; ++trial) {
      std::vector<int> set;
      while (static_cast<int>(set.size()) < k) {
        const int s = pick(rng);
        if (std::find(set.begin(), set.end(), s) == set.end()) set.push_back(s);
      }
      std::sort(set.begin(), set.end());
      std::vector<int> out(k);
      UnrankInto(RankOf(set), out);
      EXPECT_EQ(out, set);
    }
  }
}

TEST(RankTest, LastRankIsOneLessThanTheSetCount) {
  const std::vector<int> last = {997, 998, 999};
  EXPECT_EQ(RankOf(last), Binomial(1000, 3) - 1);
}

}  // namespace
}  // namespace microdex
