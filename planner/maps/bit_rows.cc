#include "planner/maps/bit_rows.h"

#include <atomic>

namespace microdex::internal {

void ExtractBits(std::span<const std::uint64_t> words, std::uint64_t offset, std::uint64_t count,
                 std::span<std::uint64_t> out) {
  const std::uint64_t out_words = (count + 63) / 64;
  for (std::uint64_t i = 0; i < out_words; ++i) {
    const std::uint64_t pos = offset + 64 * i;
    const std::uint64_t w = pos >> 6, shift = pos & 63;
    std::uint64_t v = words[w] >> shift;
    if (shift != 0 && w + 1 < words.size()) v |= words[w + 1] << (64 - shift);
    out[i] = v;
  }
  if (count % 64 != 0) out[out_words - 1] &= (std::uint64_t{1} << (count % 64)) - 1;
}

void OrBitsAtomic(std::span<std::uint64_t> words, std::uint64_t offset,
                  std::span<const std::uint64_t> bits, std::uint64_t count) {
  const std::uint64_t in_words = (count + 63) / 64;
  for (std::uint64_t i = 0; i < in_words; ++i) {
    std::uint64_t v = bits[i];
    if (i + 1 == in_words && count % 64 != 0) v &= (std::uint64_t{1} << (count % 64)) - 1;
    if (v == 0) continue;
    const std::uint64_t pos = offset + 64 * i;
    const std::uint64_t w = pos >> 6, shift = pos & 63;
    std::atomic_ref<std::uint64_t>(words[w]).fetch_or(v << shift, std::memory_order_relaxed);
    if (shift != 0 && (v >> (64 - shift)) != 0) {
      std::atomic_ref<std::uint64_t>(words[w + 1])
          .fetch_or(v >> (64 - shift), std::memory_order_relaxed);
    }
  }
}

void SetBitAtomic(std::span<std::uint64_t> words, std::uint64_t i) {
  std::atomic_ref<std::uint64_t>(words[i >> 6])
      .fetch_or(std::uint64_t{1} << (i & 63), std::memory_order_relaxed);
}

}  // namespace microdex::internal
