#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "planner/search/huge_page_allocator.h"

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
      const Slot& slot = slots_[i];
      if (slot.Empty()) return nullptr;
      if (slot.Holds(key)) return &slot.value;
    }
  }

  /// The value slot of `key`, inserted with `initial` if absent.
  std::int32_t& FindOrInsert(const StateKey& key, std::int32_t initial) {
    if (2 * (used_ + 1) > slots_.size()) Rehash(2 * slots_.size());
    std::size_t i = Hash(key) & mask_;
    for (;; i = (i + 1) & mask_) {
      if (slots_[i].Empty()) break;
      if (slots_[i].Holds(key)) return slots_[i].value;
    }
    slots_[i] = Slot(key, initial);
    ++used_;
    return slots_[i].value;
  }

  std::size_t size() const { return used_; }
  /// The memory the table holds.
  std::size_t bytes() const { return HugePageAllocatedBytes(slots_.capacity() * sizeof(Slot)); }

 private:
  // MurmurHash3's finalizer over both words.
  static std::uint64_t Mix(std::uint64_t h) {
    h ^= h >> 33;
    h *= 0xFF51AFD7ED558CCDull;
    h ^= h >> 33;
    h *= 0xC4CEB9FE1A85EC53ull;
    return h ^ (h >> 33);
  }
  static std::uint64_t Hash(const StateKey& key) { return Mix(key.lo ^ Mix(key.hi)); }

  // A key and its value side by side, in 32-bit words so that a slot takes 20 bytes:
  // a lookup that finds its key reads its value from the same cache line (as a rule),
  // where separate key and value arrays cost the closed set and the reach memo a
  // second cache miss per hit.
  struct Slot {
    std::uint32_t word[4] = {0, 0, kEmptyWord, kEmptyWord};  // lo, hi (low half first)
    std::int32_t value = 0;

    Slot() = default;
    Slot(const StateKey& key, std::int32_t v)
        : word{Low(key.lo), High(key.lo), Low(key.hi), High(key.hi)}, value(v) {}
    bool Empty() const { return word[2] == kEmptyWord && word[3] == kEmptyWord; }
    bool Holds(const StateKey& key) const {
      return word[0] == Low(key.lo) && word[1] == High(key.lo) && word[2] == Low(key.hi) &&
             word[3] == High(key.hi);
    }
    StateKey Key() const {
      return {word[0] | std::uint64_t{word[1]} << 32, word[2] | std::uint64_t{word[3]} << 32};
    }
    static std::uint32_t Low(std::uint64_t x) { return static_cast<std::uint32_t>(x); }
    static std::uint32_t High(std::uint64_t x) { return static_cast<std::uint32_t>(x >> 32); }
  };
  static constexpr std::uint32_t kEmptyWord = ~std::uint32_t{0};
  static_assert(sizeof(Slot) == 20);

  void Rehash(std::size_t capacity) {
    HugePageVector<Slot> old_slots(capacity);
    old_slots.swap(slots_);
    mask_ = capacity - 1;
    used_ = 0;
    for (const Slot& slot : old_slots) {
      if (!slot.Empty()) FindOrInsert(slot.Key(), slot.value);
    }
  }

  HugePageVector<Slot> slots_;
  std::size_t mask_ = 0;
  std::size_t used_ = 0;
};

}  // namespace microdex::internal
