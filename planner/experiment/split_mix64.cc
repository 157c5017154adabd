#include "planner/experiment/split_mix64.h"

#include <bit>
#include <limits>
#include <stdexcept>

namespace microdex {
namespace {

std::uint64_t Fnv1a(std::string_view text) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ull;
  }
  return hash;
}

std::uint64_t Fold(std::uint64_t state, std::uint64_t part) { return SplitMix64(state ^ part).Next(); }

}  // namespace

std::uint64_t SplitMix64::Next() {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

std::uint64_t SplitMix64::Below(std::uint64_t n) {
  if (n == 0) throw std::invalid_argument("SplitMix64::Below needs a positive bound, got 0");
  // Draws at or above the largest multiple of n below 2^64 are rejected; `excess` is
  // 2^64 mod n.
  const std::uint64_t excess = (std::numeric_limits<std::uint64_t>::max() % n + 1) % n;
  std::uint64_t x = Next();
  while (excess != 0 && x >= std::uint64_t{0} - excess) x = Next();
  return x % n;
}

std::uint64_t TrialSeed(std::uint64_t seed, std::string_view object_name, double rotation_deg,
                        int trial) {
  std::uint64_t state = Fold(seed, Fnv1a(object_name));
  state = Fold(state, std::bit_cast<std::uint64_t>(rotation_deg));
  return Fold(state, static_cast<std::uint64_t>(static_cast<std::int64_t>(trial)));
}

}  // namespace microdex
