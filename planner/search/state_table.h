#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace microdex::internal {

/// A search state packed in 128 bits (see `graph_search.cc` for the layout). The
/// all-ones `hi` never occurs in a real key and marks an empty slot.
struct StateKey {
  std::uint64_t lo = 0;
  std::uint64_t hi = 0;
  friend bool operator==(const StateKey&, const StateKey&) = default;
};

/// An open-addressing hash table from `StateKey` to a 32-bit value: the closed set and
/// the rolling-reach memo of the search, where std::unordered_map would dominate the
/// cost of an expansion.
class StateTable {
 public:
  StateTable() { Rehash(1024); }

  /// The value stored for `key`, or nullptr.
  const std::int32_t* Find(const StateKey& key) const {
    for (std::size_t i = Hash(key) & mask_;; i = (i + 1) & mask_) {
      if (keys_[i].hi == kEmpty) return nullptr;
      if (keys_[i] == key) return &values_[i];
    }
  }

  /// The value slot of `key`, inserted with `initial` if absent.
  std::int32_t& FindOrInsert(const StateKey& key, std::int32_t initial) {
    if (2 * (used_ + 1) > keys_.size()) Rehash(2 * keys_.size());
    std::size_t i = Hash(key) & mask_;
    for (;; i = (i + 1) & mask_) {
      if (keys_[i].hi == kEmpty) break;
      if (keys_[i] == key) return values_[i];
    }
    keys_[i] = key;
    values_[i] = initial;
    ++used_;
    return values_[i];
  }

  std::size_t size() const { return used_; }
  /// The memory the table holds.
  std::size_t bytes() const {
    return keys_.capacity() * sizeof(StateKey) + values_.capacity() * sizeof(std::int32_t);
  }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};

  // MurmurHash3's finalizer over both words.
  static std::uint64_t Mix(std::uint64_t h) {
    h ^= h >> 33;
    h *= 0xFF51AFD7ED558CCDull;
    h ^= h >> 33;
    h *= 0xC4CEB9FE1A85EC53ull;
    return h ^ (h >> 33);
  }
  static std::uint64_t Hash(const StateKey& key) { return Mix(key.lo ^ Mix(key.hi)); }

  void Rehash(std::size_t capacity) {
    std::vector<StateKey> old_keys(capacity, StateKey{0, kEmpty});
    std::vector<std::int32_t> old_values(capacity, 0);
    old_keys.swap(keys_);
    old_values.swap(values_);
    mask_ = capacity - 1;
    used_ = 0;
    for (std::size_t i = 0; i < old_keys.size(); ++i) {
      if (old_keys[i].hi != kEmpty) FindOrInsert(old_keys[i], old_values[i]);
    }
  }

  std::vector<StateKey> keys_;
  std::vector<std::int32_t> values_;
  std::size_t mask_ = 0;
  std::size_t used_ = 0;
};

}  // namespace microdex::internal
