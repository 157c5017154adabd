#pragma once

#include <cstdint>
#include <span>

namespace microdex {

/// The binomial coefficient C(n, k), 0 when k > n or k < 0.
std::uint64_t Binomial(int n, int k);

/// The colexicographic rank of a strictly increasing k-set: sum of C(s_i, i + 1).
/// Ranks of the k-subsets of {0..S-1} are exactly 0 .. C(S, k) - 1.
std::uint64_t RankOf(std::span<const int> sorted_set);

/// The k-set of rank `rank` (the inverse of `RankOf`), written to `out` (size k).
void UnrankInto(std::uint64_t rank, std::span<int> out);

}  // namespace microdex
