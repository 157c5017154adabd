#pragma once

#include <cstdint>
#include <string_view>

namespace microdex {

/// Sebastiano Vigna's SplitMix64 generator (the reference splitmix64.c; also Java's
/// SplittableRandom): a fixed algorithm, so that a study's random draws do not depend
/// on the standard library, the thread count or the shard.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  /// The next 64-bit output.
  std::uint64_t Next();
  /// A uniform draw in [0, n) by rejection (no modulo bias); n must be positive.
  /// @throws std::invalid_argument for n = 0.
  std::uint64_t Below(std::uint64_t n);

 private:
  std::uint64_t state_;
};

/// The seed of one trial's random stream: the first SplitMix64 output of a state built
/// by folding, in order, the 64-bit FNV-1a hash of `object_name`, the IEEE-754 bits of
/// `rotation_deg` and `trial` into `seed` (each step: state = first output of
/// SplitMix64(state XOR part)). It depends on nothing else (not on the condition, so
/// that conditions are paired, nor on the order of objects or amplitudes in a study).
std::uint64_t TrialSeed(std::uint64_t seed, std::string_view object_name, double rotation_deg,
                        int trial);

}  // namespace microdex
