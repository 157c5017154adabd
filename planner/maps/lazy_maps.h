#pragma once

#include <memory>
#include <span>

#include "planner/contact/grasp_model.h"
#include "planner/maps/full_maps.h"

namespace microdex {

/// A memoizing, thread-safe evaluator of M_k, D_k and I_k for any k (up to
/// `PolarCone::kMaxCuts / 3` fingers), answering from full maps where they exist and
/// otherwise computing each set once with the kernels of `GraspModel`. This is what
/// the planner queries. Memoized answers are kept for the life of the object (about
/// 20 bytes a set).
class LazyMaps {
 public:
  /// Evaluates over `model`; `full` (optional) answers the k it holds.
  /// @throws std::invalid_argument for a null model or full maps of another size.
  explicit LazyMaps(std::shared_ptr<const GraspModel> model,
                    std::shared_ptr<const FullMaps> full = nullptr);
  ~LazyMaps();
  LazyMaps(const LazyMaps&) = delete;
  LazyMaps& operator=(const LazyMaps&) = delete;

  const GraspModel& model() const { return *model_; }
  /// Membership of a set of distinct samples (any order) in M_k, k = set size.
  /// @throws std::invalid_argument for an empty, too large, repeating or out-of-range
  /// set (or `removed` outside it, for InD).
  bool InM(std::span<const int> set) const;
  /// Whether the member `set[removed]` can be removed: (set, member) in D_k.
  bool InD(std::span<const int> set, int removed) const;
  /// Membership in I_k.
  bool InI(std::span<const int> set) const;
  /// Number of sets evaluated and memoized so far (not counting full-map answers).
  std::uint64_t memoized() const;

 private:
  struct Memo;
  std::shared_ptr<const GraspModel> model_;
  std::shared_ptr<const FullMaps> full_;
  std::unique_ptr<Memo> memo_;
  bool i_equals_m_ = false;
};

}  // namespace microdex
