#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

namespace microdex::internal {

/// The coverage bound of the search's heuristic: how far each finger can roll on its
/// own, and from that the least gaiting cost of any path to the goal.
///
/// A finger engaged at sample j at rotation index t stays on one rolling line
/// (j + t is constant modulo S) while it rolls. On its own (ignoring the maps and the
/// other fingers) it can roll toward the goal for as long as every sample it rolls
/// onto is admissible, its centre stays in its travel region and t stays inside the
/// grid: `Steps`, which ends the finger's run at its *end*. Every engaged finger rolls
/// with every roll, so a path must remove a finger before it rolls past the finger's
/// end, a roll needs two engaged fingers, a remove three, and finger f added at
/// rotation t reaches at most `furthest_f(t)`, the end of f's best run through t
/// (non-decreasing toward the goal: a run through t also passes t + 1). `GaitingCost`
/// solves that relaxed problem (ends instead of contact sets, fingers still named, so
/// that a re-add is cheap only for the finger just removed and each finger keeps its
/// own travel region) exactly, least cost first, then fewest gaiting steps; its answer
/// is a lower bound of the (gaiting cost, gaiting steps) of every real path, compared
/// in that order, and it grows by no more than a real step along it (the search's
/// heuristic stays consistent). Without travel regions the fingers are alike but for
/// the last removed one, and the bound folds their names.
///
/// Directions are indexed as in the search: 0 raises t (samples move to lower
/// indices), 1 lowers it.
class CoverageBound {
 public:
  /// The most table entries (fingers x directions x rotations x samples) the bound
  /// keeps per search; a larger request ignores the travel regions (a weaker bound,
  /// still a lower bound).
  static constexpr std::int64_t kMaxTableEntries = std::int64_t{1} << 24;

  /// Finger `finger` at `sample` at rotation index `t` reaches its travel region.
  using ReachesFn = std::function<bool(int finger, int sample, int t)>;
  /// False only when no add or remove of finger `finger` at `sample` at rotation index
  /// `t` has a gaiting path (SearchHooks::may_gait).
  using MayGaitFn = std::function<bool(int finger, int sample, int t)>;

  /// A gaiting cost and a number of gaiting steps, compared in that order (costs
  /// within a relative 1e-9 are equal).
  struct Gaiting {
    double cost_um = 0;
    int steps = 0;
    /// Whether `*this` comes before `other`.
    bool Before(const Gaiting& other) const;
  };

  /// The costs of the gaiting steps (docs/model.md section 6).
  struct StepCosts {
    double add_um = 0;
    double readd_um = 0;
    double remove_um = 0;
  };

  /// `admissible[j]` for each of the S samples; `reaches` empty for a hand without
  /// travel limits; nodes live in `t_min <= t <= t_max`; the search goes to `goal`.
  /// With `may_gait` (used only with `reaches`, within the table limit) the bound
  /// also knows where gaiting steps are impossible: `AddOrder` leaves out the samples
  /// a finger may not be added at, and `Stuck` finds fingers that can never leave.
  CoverageBound(std::span<const std::uint8_t> admissible, int fingers, int t_min, int t_max,
                int goal, StepCosts costs, const ReachesFn& reaches,
                const MayGaitFn& may_gait = {});

  /// Whether finger `finger`, engaged at `sample` at rotation `t` (a valid contact),
  /// is stuck: its run does not reach the goal and no position of the whole run (behind
  /// it too) allows its remove (`may_gait`), so no path from the node reaches the goal.
  /// The finger stays on that run until removed, and every roll moves it, so this
  /// holds for every node along the run (the heuristic stays consistent). False
  /// without `may_gait`.
  bool Stuck(int finger, int sample, int t);

  /// How many roll steps toward direction `di` finger `finger`, engaged at `sample` at
  /// rotation `t` (a valid contact), can make on its own.
  int Steps(int finger, int di, int sample, int t) const;

  /// `GaitingCost`'s entry for a free finger.
  static constexpr int kFree = std::numeric_limits<int>::min();

  /// The least gaiting cost of the relaxed problem from a node at rotation `t`
  /// (!= goal) where finger f ends its run at rotation `ends[f]` (`kFree` when free; at
  /// least two engaged, one entry per finger) and `last_removed` (free, or -1) was
  /// removed by the step that led there; infinity when the goal is unreachable. With
  /// `set_reach`, the node's engaged set as a whole rolls exactly that many steps
  /// toward the goal (fewer than to the goal), so a gaiting step must come by then:
  /// the relaxed path takes its first step there (the first gaiting step of any path,
  /// moved to that stop, leaves a relaxed path no dearer) or, to re-add the last
  /// removed finger at its lower cost, right away; both hold for every node that a roll
  /// or a gaiting step leads to, so the heuristic stays consistent.
  Gaiting GaitingCost(int t, std::span<const int> ends, int last_removed,
                      std::optional<int> set_reach = {});

  /// The samples at which finger `finger` may engage at rotation `t` (admissible, in
  /// its travel region), those that roll furthest toward `di` first. Built on first
  /// use per (finger, direction, rotation) and kept.
  std::span<const int> AddOrder(int finger, int di, int t);

  /// The memory the bound holds (its tables and the orders built so far).
  std::size_t bytes() const { return bytes_; }

 private:
  static constexpr int kMaxEnds = 5;
  // Per finger, its end as a position toward the goal (dir * t) capped at the goal's,
  // or kFree.
  using Ends = std::array<int, kMaxEnds>;

  int Index(int finger, int di, int t) const;
  bool Valid(int finger, int sample, int t) const;
  // Valid, and may be added (or removed) there.
  bool Addable(int finger, int sample, int t) const;

  // The cheapest order, at one rotation, of removing the fingers of mask `removes` and
  // adding those of `adds` from the fingers of mask `engaged` with `last_removed`
  // waiting (or -1): a remove needs three engaged fingers, an add a free finger, and
  // an add of the finger removed by the step just before is a re-add. Memoized.
  double StopCost(unsigned engaged, int last_removed, unsigned removes, unsigned adds);
  // The relaxed cost from position p with `ends`; with `must_step`, at least one
  // gaiting step at p (the engaged set rolls no further).
  Gaiting FromStop(int di, int p, Ends ends, int last_removed, bool must_step);
  // Without travel regions fingers differ only in being the last removed: engaged ends
  // first (ascending), then the last removed, then the other free fingers.
  void Fold(Ends& ends, int& last_removed) const;

  std::vector<std::uint8_t> admissible_;
  int samples_;
  int fingers_;
  int t_min_;
  int t_max_;
  int goal_;
  StepCosts costs_;
  ReachesFn reaches_;
  bool per_finger_;  // the table depends on the finger and t (travel regions kept)
  // Per (finger, di, t) row of S entries: Steps; -1 where the contact is not valid.
  // Without travel regions one row per di holds the admissible runs (capped at S).
  std::vector<std::int32_t> steps_;
  // Per di, finger (one row without travel regions) and t - t_min: the furthest
  // rotation the finger engaged at t reaches.
  std::array<std::vector<std::int32_t>, 2> furthest_;
  std::vector<std::vector<int>> add_order_;  // per Index, built lazily
  MayGaitFn may_gait_;
  // Per (finger, t - t_min) row of S entries, with may_gait: Stuck's answers, built
  // a run at a time.
  static constexpr std::uint8_t kStuckUnknown = 2;
  std::vector<std::uint8_t> stuck_;
  // StopCost's answers by (engaged, last_removed + 1, removes, adds); NaN: unknown.
  std::vector<double> stop_costs_;
  // FromStop's answers, keyed by (direction, must_step, last_removed), p and the ends.
  using MemoKey = std::array<std::int32_t, kMaxEnds + 2>;
  struct MemoHash {
    std::size_t operator()(const MemoKey& key) const;
  };
  std::unordered_map<MemoKey, Gaiting, MemoHash> memo_;
  std::size_t bytes_ = 0;
};

}  // namespace microdex::internal
