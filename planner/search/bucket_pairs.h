#pragma once

#include <algorithm>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

namespace microdex::internal {

/// Every unordered pair of items {x, y}, x != y, once, grouped by the buckets of the
/// items: pairs of buckets that lie most opposite on a circle of `buckets` come first
/// (buckets b and b + buckets / 2 are opposite). The best-mode search visits its
/// two-finger starts this way, with buckets of normal direction, since grasps with
/// opposed normals are the likeliest to hold; the order only changes which of the
/// starts of equal key is tried first.
class BucketPairs {
 public:
  BucketPairs() = default;
  /// `bucket_of[i]` in [0, buckets) is item i's bucket.
  BucketPairs(std::span<const int> bucket_of, int buckets) : members_(buckets) {
    for (std::size_t i = 0; i < bucket_of.size(); ++i)
      members_[bucket_of[i]].push_back(static_cast<int>(i));
    for (int p = 0; p < buckets; ++p) {
      for (int q = p; q < buckets; ++q) {
        if (!members_[p].empty() && !members_[q].empty()) order_.emplace_back(p, q);
      }
    }
    const auto opposition = [buckets](const std::pair<int, int>& pq) {
      const int apart = pq.second - pq.first;
      const int circular = apart <= buckets / 2 ? apart : buckets - apart;
      return buckets / 2 - circular;
    };
    std::stable_sort(order_.begin(), order_.end(),
                     [&](const auto& a, const auto& b) { return opposition(a) < opposition(b); });
  }

  /// Skips the remaining pairs of the first item of the last pair given (with the
  /// items of the current bucket pair).
  void SkipFirst() { j_ = members_.empty() ? 0 : ~std::size_t{0} >> 1; }

  /// Writes the next pair; false once every pair was given.
  bool Next(int& x, int& y) {
    while (pair_ < order_.size()) {
      const auto [p, q] = order_[pair_];
      const std::vector<int>& first = members_[p];
      const std::vector<int>& second = members_[q];
      if (p == q && j_ <= i_) j_ = i_ + 1;
      if (j_ >= second.size()) {
        ++i_;
        j_ = 0;
        if (i_ >= first.size()) {
          ++pair_;
          i_ = 0;
        }
        continue;
      }
      x = first[i_];
      y = second[j_++];
      return true;
    }
    return false;
  }

 private:
  std::vector<std::vector<int>> members_;
  std::vector<std::pair<int, int>> order_;
  std::size_t pair_ = 0;
  std::size_t i_ = 0;
  std::size_t j_ = 0;
};

}  // namespace microdex::internal
