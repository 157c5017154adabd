#pragma once

#include <array>
#include <cstdint>
#include <functional>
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
/// end, a roll needs two engaged fingers, a remove three, and a finger added at
/// rotation t reaches at most `furthest(t)`, the end of the best run through t of any
/// finger (non-decreasing toward the goal: a run through t also passes t + 1).
/// `GaitingCost` solves that relaxed problem (ends instead of contact sets) exactly,
/// least cost first, then fewest gaiting steps; its answer is a lower bound of the
/// (gaiting cost, gaiting steps) of every real path, compared in that order, and it
/// grows by no more than a real step along it (the search's heuristic stays
/// consistent).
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

  /// The least gaiting cost of the relaxed problem from a node at rotation `t`
  /// (!= goal) whose engaged fingers end their runs at the rotations `ends` (at least
  /// two, at most `fingers`), with a last-removed finger waiting or not; infinity when
  /// the goal is unreachable.
  Gaiting GaitingCost(int t, std::span<const int> ends, bool has_last_removed);

  /// The samples at which finger `finger` may engage at rotation `t` (admissible, in
  /// its travel region), those that roll furthest toward `di` first. Built on first
  /// use per (finger, direction, rotation) and kept.
  std::span<const int> AddOrder(int finger, int di, int t);

  /// The memory the bound holds (its tables and the orders built so far).
  std::size_t bytes() const { return bytes_; }

 private:
  static constexpr int kMaxEnds = 5;
  // Ends as positions toward the goal (dir * t), ascending, capped at the goal's.
  using Ends = std::array<int, kMaxEnds>;

  int Index(int finger, int di, int t) const;
  bool Valid(int finger, int sample, int t) const;
  // Valid, and may be added (or removed) there.
  bool Addable(int finger, int sample, int t) const;

  // The cheapest order of `removes` removes and `adds` adds at one rotation from k
  // engaged fingers (a remove needs three, an add a free finger; an add right after a
  // remove, or after a waiting last-removed finger, is a re-add).
  double StopCost(int k, int removes, int adds, bool has_last_removed) const;
  // The relaxed cost from position p with `ends[0..k)`.
  Gaiting FromStop(int di, int p, const Ends& ends, int k, bool has_last_removed);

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
  // Per di and t - t_min: the furthest rotation any finger engaged at t reaches.
  std::array<std::vector<std::int32_t>, 2> furthest_;
  std::vector<std::vector<int>> add_order_;  // per Index, built lazily
  MayGaitFn may_gait_;
  // Per (finger, t - t_min) row of S entries, with may_gait: Stuck's answers, built
  // a run at a time.
  static constexpr std::uint8_t kStuckUnknown = 2;
  std::vector<std::uint8_t> stuck_;
  // FromStop's answers, keyed by (direction, flag, k), p and the ends.
  using MemoKey = std::array<std::int32_t, kMaxEnds + 2>;
  struct MemoHash {
    std::size_t operator()(const MemoKey& key) const;
  };
  std::unordered_map<MemoKey, Gaiting, MemoHash> memo_;
  std::size_t bytes_ = 0;
};

}  // namespace microdex::internal
