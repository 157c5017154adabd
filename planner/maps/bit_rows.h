#pragma once

#include <cstdint>
#include <span>

namespace microdex::internal {

/// Copies bits [offset, offset + count) of `words` into `out` (at least
/// ceil(count / 64) words; bits of the last word past `count` are cleared).
void ExtractBits(std::span<const std::uint64_t> words, std::uint64_t offset, std::uint64_t count,
                 std::span<std::uint64_t> out);

/// ORs the first `count` bits of `bits` into `words` starting at bit `offset`, each
/// word with an atomic fetch_or, so that threads may fill neighbouring ranges.
void OrBitsAtomic(std::span<std::uint64_t> words, std::uint64_t offset,
                  std::span<const std::uint64_t> bits, std::uint64_t count);

/// Sets bit `i` of `words` with an atomic fetch_or.
void SetBitAtomic(std::span<std::uint64_t> words, std::uint64_t i);

/// Calls `f(i)` for each set bit i of the `word_count` words of `bits`, in order.
template <typename F>
void ForEachSetBit(const std::uint64_t* bits, std::size_t word_count, F&& f) {
  for (std::size_t w = 0; w < word_count; ++w) {
    for (std::uint64_t v = bits[w]; v != 0; v &= v - 1) {
      f(static_cast<int>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(v))));
    }
  }
}

}  // namespace microdex::internal
