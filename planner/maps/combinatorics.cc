#include "planner/maps/combinatorics.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace microdex {
namespace {

constexpr std::uint64_t kOverflow = std::numeric_limits<std::uint64_t>::max();

// C(n, k), or kOverflow when it does not fit in 64 bits.
std::uint64_t BinomialOrOverflow(int n, int k) {
  if (k < 0 || n < 0 || k > n) return 0;
  // The closed forms of the small k that the maps rank with (no overflow below 2^21).
  const std::uint64_t m = static_cast<std::uint64_t>(n);
  if (n < (1 << 21)) {
    if (k == 1) return m;
    if (k == 2) return m * (m - 1) / 2;
    if (k == 3) return m * (m - 1) / 2 * (m - 2) / 3;
  }
  if (k > n - k) k = n - k;
  unsigned __int128 result = 1;
  for (int i = 1; i <= k; ++i) {
    // result = C(n - k + i - 1, i - 1) here, so the division is exact.
    result = result * static_cast<unsigned>(n - k + i) / static_cast<unsigned>(i);
    if (result >= kOverflow) return kOverflow;
  }
  return static_cast<std::uint64_t>(result);
}

}  // namespace

std::uint64_t Binomial(int n, int k) {
  const std::uint64_t result = BinomialOrOverflow(n, k);
  if (result == kOverflow) {
    throw std::overflow_error("Binomial(" + std::to_string(n) + ", " + std::to_string(k) +
                              ") does not fit in 64 bits");
  }
  return result;
}

std::uint64_t RankOf(std::span<const int> sorted_set) {
  std::uint64_t rank = 0;
  for (std::size_t i = 0; i < sorted_set.size(); ++i) {
    rank += Binomial(sorted_set[i], static_cast<int>(i) + 1);
  }
  return rank;
}

void UnrankInto(std::uint64_t rank, std::span<int> out) {
  // Colex order: the largest element s is the largest with C(s, k) <= rank.
  for (int i = static_cast<int>(out.size()) - 1; i >= 0; --i) {
    const int k = i + 1;
    double factorial = 1;
    for (int f = 2; f <= k; ++f) factorial *= f;
    // C(s, k) ~ (s - (k - 1) / 2)^k / k!, a start within a few steps of the answer.
    const double guess = std::pow(static_cast<double>(rank) * factorial, 1.0 / k) + (k - 1) / 2.0;
    if (!(guess < std::numeric_limits<int>::max() - 8.0)) {
      throw std::out_of_range("UnrankInto: rank " + std::to_string(rank) + " of a " +
                              std::to_string(out.size()) + "-set exceeds int samples");
    }
    int s = std::max(i, static_cast<int>(guess));
    while (s > i && BinomialOrOverflow(s, k) > rank) --s;
    while (BinomialOrOverflow(s + 1, k) <= rank) ++s;
    out[i] = s;
    rank -= BinomialOrOverflow(s, k);
  }
}

}  // namespace microdex
