#include "planner/maps/lazy_maps.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/maps/map_rules.h"

namespace microdex {
namespace {

constexpr int kMaxSetSize = PolarCone::kMaxCuts / 3;
constexpr int kSampleBits = 21;
constexpr int kMaxSamples = 1 << kSampleBits;

// Which memoized answer: bit 0 M, bit 1 I, bit 2 + p D for the member at sorted
// position p.
constexpr int kBitM = 0, kBitI = 1, kBitD = 2;

// A canonical set: up to five samples, sorted.
struct SortedSet {
  std::array<int, kMaxSetSize> s{};
  int k = 0;
  std::span<const int> span() const { return {s.data(), static_cast<std::size_t>(k)}; }
};

// Sorts and checks `set`; `removed` (if not null) is translated to its sorted position.
SortedSet Canonical(std::span<const int> set, int samples, int* removed) {
  if (set.empty() || set.size() > kMaxSetSize) {
    throw std::invalid_argument("a contact set needs 1 to " + std::to_string(kMaxSetSize) +
                                " samples, got " + std::to_string(set.size()));
  }
  SortedSet sorted;
  sorted.k = static_cast<int>(set.size());
  for (int i = 0; i < sorted.k; ++i) {
    const int sample = set[i];
    if (sample < 0 || sample >= samples) {
      throw std::invalid_argument("sample " + std::to_string(sample) + " is outside [0, " +
                                  std::to_string(samples) + ")");
    }
    int j = i;  // insertion sort: at most five samples
    for (; j > 0 && sorted.s[j - 1] > sample; --j) sorted.s[j] = sorted.s[j - 1];
    if (j > 0 && sorted.s[j - 1] == sample) {
      throw std::invalid_argument("sample " + std::to_string(sample) +
                                  " appears twice in a contact set");
    }
    sorted.s[j] = sample;
  }
  if (removed != nullptr) {
    if (*removed < 0 || *removed >= sorted.k) {
      throw std::invalid_argument("removed member " + std::to_string(*removed) +
                                  " is outside a set of " + std::to_string(sorted.k));
    }
    const int sample = set[*removed];
    *removed = static_cast<int>(std::find(sorted.s.begin(), sorted.s.begin() + sorted.k, sample) -
                                sorted.s.begin());
  }
  return sorted;
}

// The set packed in two words: five samples of 21 bits and k in 3 bits; the high 16
// bits of `hi` are free for the memoized answers.
struct Key {
  std::uint64_t lo = 0, hi = 0;
};

Key KeyOf(const SortedSet& set) {
  std::array<std::uint64_t, kMaxSetSize> s{};
  for (int i = 0; i < set.k; ++i) s[i] = static_cast<std::uint64_t>(set.s[i]);
  return {s[0] | s[1] << 21 | s[2] << 42, s[3] | s[4] << 21 | std::uint64_t(set.k) << 42};
}

std::uint64_t Mix(Key key) {
  std::uint64_t h = key.lo * 0x9E3779B97F4A7C15ull ^ key.hi;
  h ^= h >> 31;
  h *= 0xBF58476D1CE4E5B9ull;
  return h ^ (h >> 29);
}

constexpr std::uint64_t kKeyMask = (std::uint64_t{1} << 45) - 1;
constexpr int kKnownShift = 48;  // 8 bits: which answers are known
constexpr int kValueShift = 56;  // 8 bits: their values

// The memoized answer `bit` of `set`, computed by `compute` (outside any lock, so
// that it may query the memo itself) the first time.
template <typename Memo, typename Compute>
bool Memoized(Memo& memo, const SortedSet& set, int bit, Compute compute) {
  const Key key = KeyOf(set);
  if (const int known = memo.Lookup(key, bit); known >= 0) return known == 1;
  const bool value = compute();
  memo.Store(key, bit, value);
  return value;
}

}  // namespace

// Sharded open-addressing tables of (key, answers), one mutex per shard.
struct LazyMaps::Memo {
  static constexpr int kShards = 64;

  struct Shard {
    std::mutex mutex;
    std::vector<Key> slots;  // hi == 0 marks an empty slot (k >= 1 in every key)
    std::size_t used = 0;

    Key* Find(Key key, std::uint64_t hash) {
      if (slots.empty()) return nullptr;
      const std::size_t mask = slots.size() - 1;
      for (std::size_t i = hash & mask;; i = (i + 1) & mask) {
        if (slots[i].hi == 0) return nullptr;
        if (slots[i].lo == key.lo && (slots[i].hi & kKeyMask) == key.hi) return &slots[i];
      }
    }
    // Inserts `key` (absent) with no answers known; returns its slot.
    Key* Insert(Key key, std::uint64_t hash) {
      if (4 * (used + 1) > 3 * slots.size()) Grow();
      const std::size_t mask = slots.size() - 1;
      std::size_t i = hash & mask;
      while (slots[i].hi != 0) i = (i + 1) & mask;
      slots[i] = key;
      ++used;
      return &slots[i];
    }
    void Grow() {
      std::vector<Key> old = std::move(slots);
      slots.assign(std::max<std::size_t>(64, 2 * old.size()), Key{});
      const std::size_t mask = slots.size() - 1;
      for (const Key& key : old) {
        if (key.hi == 0) continue;
        std::size_t i = Mix({key.lo, key.hi & kKeyMask}) & mask;
        while (slots[i].hi != 0) i = (i + 1) & mask;
        slots[i] = key;
      }
    }
  };

  std::array<Shard, kShards> shards;
  std::atomic<std::uint64_t> count{0};

  // The memoized answer `bit` of `key`, or -1 when it is not known yet.
  int Lookup(Key key, int bit) {
    const std::uint64_t hash = Mix(key);
    Shard& shard = shards[hash >> 58];
    std::lock_guard lock(shard.mutex);
    const Key* slot = shard.Find(key, hash);
    if (slot == nullptr || ((slot->hi >> (kKnownShift + bit)) & 1) == 0) return -1;
    return static_cast<int>((slot->hi >> (kValueShift + bit)) & 1);
  }

  void Store(Key key, int bit, bool value) {
    const std::uint64_t hash = Mix(key);
    Shard& shard = shards[hash >> 58];
    std::lock_guard lock(shard.mutex);
    Key* slot = shard.Find(key, hash);
    if (slot == nullptr) {
      slot = shard.Insert(key, hash);
      count.fetch_add(1, std::memory_order_relaxed);
    }
    slot->hi |= std::uint64_t{1} << (kKnownShift + bit);
    if (value) slot->hi |= std::uint64_t{1} << (kValueShift + bit);
  }
};

LazyMaps::LazyMaps(std::shared_ptr<const GraspModel> model, std::shared_ptr<const FullMaps> full)
    : model_(std::move(model)), full_(std::move(full)), memo_(std::make_unique<Memo>()) {
  if (model_ == nullptr) throw std::invalid_argument("LazyMaps needs a model, got null");
  if (model_->samples() > kMaxSamples) {
    throw std::invalid_argument("LazyMaps holds at most " + std::to_string(kMaxSamples) +
                                " samples, got " + std::to_string(model_->samples()));
  }
  if (full_ != nullptr && full_->samples != model_->samples()) {
    throw std::invalid_argument("full maps of " + std::to_string(full_->samples) +
                                " samples do not match a model of " +
                                std::to_string(model_->samples()));
  }
  i_equals_m_ = internal::IEqualsM(*model_);
}

LazyMaps::~LazyMaps() = default;

bool LazyMaps::InM(std::span<const int> set) const {
  const SortedSet sorted = Canonical(set, model_->samples(), nullptr);
  if (full_ != nullptr && sorted.k <= full_->max_k) return full_->InM(sorted.span());
  return Memoized(*memo_, sorted, kBitM, [&] { return model_->InM(sorted.span()); });
}

bool LazyMaps::InD(std::span<const int> set, int removed) const {
  const SortedSet sorted = Canonical(set, model_->samples(), &removed);
  if (full_ != nullptr && sorted.k <= full_->max_k) return full_->InD(sorted.span(), removed);
  return Memoized(*memo_, sorted, kBitD + removed, [&] {
    // docs/model.md section 5, D_k: C \ {i} in M_(k-1), answered from the maps first.
    if (sorted.k < 2) return false;
    std::array<int, kMaxSetSize> rest{};
    std::copy(sorted.s.begin(), sorted.s.begin() + removed, rest.begin());
    std::copy(sorted.s.begin() + removed + 1, sorted.s.begin() + sorted.k, rest.begin() + removed);
    if (!InM(std::span<const int>(rest.data(), sorted.k - 1))) return false;
    return model_->InD(sorted.span(), removed);
  });
}

bool LazyMaps::InI(std::span<const int> set) const {
  const SortedSet sorted = Canonical(set, model_->samples(), nullptr);
  if (full_ != nullptr && sorted.k <= full_->max_k) return full_->InI(sorted.span());
  if (i_equals_m_) return InM(sorted.span());
  return Memoized(*memo_, sorted, kBitI,
                  [&] { return InM(sorted.span()) && model_->InI(sorted.span()); });
}

std::uint64_t LazyMaps::memoized() const { return memo_->count.load(std::memory_order_relaxed); }

}  // namespace microdex
