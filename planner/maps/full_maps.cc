#include "planner/maps/full_maps.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "planner/maps/bit_rows.h"
#include "planner/maps/combinatorics.h"
#include "planner/maps/map_passes.h"
#include "planner/maps/map_rules.h"
#include "planner/maps/parallel_tasks.h"

namespace microdex {
namespace {

constexpr int kMaxThreads = 256;

std::uint64_t CheckedRank(const FullMaps& maps, std::span<const int> sorted_set) {
  const int k = static_cast<int>(sorted_set.size());
  if (k < 1 || k > maps.max_k) {
    throw std::invalid_argument("full maps hold sets of 1 to " + std::to_string(maps.max_k) +
                                " samples, got " + std::to_string(k));
  }
  for (int i = 0; i < k; ++i) {
    const int s = sorted_set[i];
    if (s < 0 || s >= maps.samples || (i > 0 && s <= sorted_set[i - 1])) {
      throw std::invalid_argument("sample " + std::to_string(s) + " at position " +
                                  std::to_string(i) +
                                  " breaks a strictly increasing set of samples in [0, " +
                                  std::to_string(maps.samples) + ")");
    }
  }
  return RankOf(sorted_set);
}

}  // namespace

bool FullMaps::InM(std::span<const int> sorted_set) const {
  return M[sorted_set.size()].Get(CheckedRank(*this, sorted_set));
}

bool FullMaps::InD(std::span<const int> sorted_set, int removed) const {
  const std::uint64_t rank = CheckedRank(*this, sorted_set);
  const int k = static_cast<int>(sorted_set.size());
  if (removed < 0 || removed >= k) {
    throw std::invalid_argument("removed member " + std::to_string(removed) +
                                " is outside a set of " + std::to_string(k));
  }
  return k >= 2 && D[k].Get(rank * k + removed);
}

bool FullMaps::InI(std::span<const int> sorted_set) const {
  const std::uint64_t rank = CheckedRank(*this, sorted_set);
  return (i_equals_m ? M : I)[sorted_set.size()].Get(rank);
}

std::uint64_t FullMaps::bytes() const {
  std::uint64_t total = 0;
  for (int k = 0; k <= kMaxFullK; ++k) total += M[k].bytes() + D[k].bytes() + I[k].bytes();
  return total;
}

MapStatus ComputeFullMaps(const GraspModel& model, int max_k, int threads,
                          const StopCondition& stop, const ProgressFn& progress, FullMaps& out) {
  internal::CheckMaxK(max_k);
  if (threads < 1 || threads > kMaxThreads) {
    throw std::invalid_argument("threads must be in 1.." + std::to_string(kMaxThreads) + ", got " +
                                std::to_string(threads));
  }
  const int samples = model.samples();
  out = FullMaps{};
  out.samples = samples;
  out.step_um = model.sampled().step_um();
  out.max_k = max_k;
  out.i_equals_m = internal::IEqualsM(model);
  for (int k = 1; k <= max_k; ++k) {
    const std::uint64_t sets = Binomial(samples, k);
    out.M[k] = BitVector(sets);
    if (k >= 2) out.D[k] = BitVector(k * sets);
    if (!out.i_equals_m) out.I[k] = BitVector(sets);
  }
  internal::MapPassInput input(model, out);

  // Progress counts pairs, then triples (twice with adhesion: RemoveMiddle).
  const double s = samples;
  const double pair_work = max_k >= 2 ? s * (s + 1) / 2 : s;
  const double triple_work = max_k >= 3 ? s * (s - 1) * (s - 2) / 6 * (input.sticky ? 2 : 1) : 0;
  internal::ProgressMeter meter(progress, pair_work + triple_work);

  const bool pairs_done = internal::RunTasks(samples, threads, stop, [&] {
    return [&, pass = internal::PairPass(input)](int b) mutable {
      pass(b);
      meter.Add(max_k >= 2 ? b + 1 : 1);
    };
  });
  if (!pairs_done) return MapStatus::kStopped;

  // D_2 needs C \ {i} in M_1, empty by docs/model.md section 5; evaluated for any the
  // model admits.
  if (max_k >= 2) {
    internal::ForEachSetBit(out.M[1].words().data(), out.M[1].words().size(), [&](int j) {
      for (int x = 0; x < samples; ++x) {
        if (x == j) continue;
        const int pair[] = {std::min(j, x), std::max(j, x)};
        const std::uint64_t rank = RankOf(pair);
        const int removed = x < j ? 0 : 1;
        if (out.M[2].Get(rank) && model.InD(pair, removed)) out.D[2].Set(2 * rank + removed);
      }
    });
  }

  if (max_k >= 3) {
    // Heaviest tasks (largest middle member) first, for an even end across threads.
    const bool triples_done = internal::RunTasks(samples, threads, stop, [&] {
      return [&, pass = internal::TriplePass(input)](int task) mutable {
        const int x = samples - 1 - task;
        pass(x);
        meter.Add(static_cast<double>(x) * (samples - 1 - x) +
                  (input.sticky ? 0.5 * x * (x - 1) : 0.0));
      };
    });
    if (!triples_done) return MapStatus::kStopped;
  }
  if (progress) progress(1.0);
  return MapStatus::kComplete;
}

}  // namespace microdex
