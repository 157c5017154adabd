#pragma once

#include <cstdint>
#include <vector>

namespace microdex {

/// A fixed-size vector of bits, 64 to a word: compact storage of map membership.
class BitVector {
 public:
  BitVector() = default;
  /// `size` bits, all clear.
  explicit BitVector(std::uint64_t size) : size_(size), words_((size + 63) / 64, 0) {}

  std::uint64_t size() const { return size_; }
  bool Get(std::uint64_t i) const { return (words_[i >> 6] >> (i & 63)) & 1u; }
  void Set(std::uint64_t i) { words_[i >> 6] |= std::uint64_t{1} << (i & 63); }
  /// Number of set bits.
  std::uint64_t Count() const;
  /// Bytes of storage.
  std::uint64_t bytes() const { return words_.size() * sizeof(std::uint64_t); }
  std::vector<std::uint64_t>& words() { return words_; }
  const std::vector<std::uint64_t>& words() const { return words_; }

  friend bool operator==(const BitVector&, const BitVector&) = default;

 private:
  std::uint64_t size_ = 0;
  std::vector<std::uint64_t> words_;
};

}  // namespace microdex
