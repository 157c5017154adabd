#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "planner/contact/grasp_model.h"
#include "planner/maps/bit_vector.h"
#include "planner/maps/stop_condition.h"

namespace microdex {

/// The largest k for which maps are computed in full (docs/model.md section 5; larger k
/// are evaluated lazily by `LazyMaps`).
inline constexpr int kMaxFullK = 3;

/// The maps M_k, I_k (one bit per k-set, indexed by colex rank) and D_k (k bits per
/// k-set: bit rank * k + position of the removed member in the sorted set) for
/// k = 1 .. max_k, over the samples of one object under one set of parameters.
struct FullMaps {
  int samples = 0;
  double step_um = 0;
  int max_k = 0;
  std::array<BitVector, kMaxFullK + 1> M;  ///< M[k]; index 0 unused
  std::array<BitVector, kMaxFullK + 1> D;  ///< D[k]; index 0 and 1 unused (empty)
  std::array<BitVector, kMaxFullK + 1> I;  ///< I[k]; index 0 unused; empty if i_equals_m
  /// True when I_k = M_k for every k (w_sub = 0 or w_ext + w_sub = 0, docs/model.md
  /// section 5): then `I` holds no bits (saving a third of the memory at k = 3) and
  /// `InI` answers from `M`.
  bool i_equals_m = false;

  /// Whether sorted set `set` (size k <= max_k) is in M_k.
  /// @throws std::invalid_argument unless the set is strictly increasing, within
  /// [0, samples) and of size 1 .. max_k (or `removed` outside it, for InD).
  bool InM(std::span<const int> sorted_set) const;
  /// Whether (sorted set, member at `removed`) is in D_k.
  bool InD(std::span<const int> sorted_set, int removed) const;
  /// Whether sorted set `set` is in I_k.
  bool InI(std::span<const int> sorted_set) const;
  /// Bytes held by the bit vectors.
  std::uint64_t bytes() const;

  friend bool operator==(const FullMaps&, const FullMaps&) = default;
};

/// Outcome of a long map computation.
enum class MapStatus { kComplete, kStopped };

/// Computes M_k, D_k, I_k for k = 1 .. max_k (max_k <= kMaxFullK) on `threads`
/// threads with the fast kernels, pruning by monotonicity. Polls `stop` and reports
/// progress. On kStopped the maps are incomplete and must not be used.
/// @throws std::invalid_argument for max_k or threads out of range.
MapStatus ComputeFullMaps(const GraspModel& model, int max_k, int threads,
                          const StopCondition& stop, const ProgressFn& progress,
                          FullMaps& out);

/// The versioned binary encoding of `maps`, ending with a checksum.
std::string SerializeMaps(const FullMaps& maps);
/// Decodes `bytes` written by `SerializeMaps`.
/// @throws std::runtime_error on a wrong magic, version, size or checksum.
FullMaps DeserializeMaps(std::string_view bytes);

}  // namespace microdex
