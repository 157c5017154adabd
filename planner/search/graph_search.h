#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planner/maps/lazy_maps.h"
#include "planner/search/plan.h"
#include "planner/maps/stop_condition.h"

namespace microdex {

/// The most fingers a plan handles (the map kernels take up to five contacts).
inline constexpr int kMaxPlanFingers = 5;

/// A node of the manipulation graph (docs/model.md section 6): the rotation index `t`,
/// each finger's contact sample (-1 when free) and the finger removed by the step
/// that led here (-1 for none).
struct GraphState {
  int t = 0;
  std::array<int, kMaxPlanFingers> sample{-1, -1, -1, -1, -1};
  int last_removed = -1;

  /// The number of engaged fingers among the first `fingers`.
  int Engaged(int fingers) const;
  friend bool operator==(const GraphState&, const GraphState&) = default;
};

/// The rotation discretization of a request (docs/model.md section 6, goal and bounds):
/// `dtheta = d / r`, goal index `T`, and the node bounds `min(0, T) - W .. max(0, T) + W`
/// with `W = ceil(2 pi / dtheta)`.
struct RotationGrid {
  double dtheta_rad = 0;
  int goal_index = 0;
  int t_min = 0;
  int t_max = 0;
};

/// The largest |T| a request may ask for.
inline constexpr int kMaxGoalIndex = 10'000'000;

/// The grid for rotating by `rotate_deg` with step `step_um` and finger radius
/// `radius_um`; `T = round(Theta pi / 180 / dtheta)`, halves away from zero.
/// @throws std::invalid_argument when `rotate_deg` is not a finite number or asks for
/// more than `kMaxGoalIndex` steps, naming the value.
RotationGrid MakeRotationGrid(double step_um, double radius_um, double rotate_deg);

/// How many steps of each kind a path takes; its cost is
/// `roll d + add C_a + readd C_ar + remove C_r` (docs/model.md section 6).
struct StepCounts {
  int roll = 0;
  int add = 0;    ///< adds of a finger other than the last removed one
  int readd = 0;  ///< adds of the last removed finger
  int remove = 0;
  int gaiting() const { return add + readd + remove; }
  friend bool operator==(const StepCounts&, const StepCounts&) = default;
};

/// One step of a path: what it did and the node it reached.
struct GraphStep {
  StepAction action = StepAction::kStart;
  int finger = -1;  ///< the finger added or removed; -1 for start and roll
  GraphState state;
};

/// What the search asks about the hand and the gaiting paths; an empty member
/// imposes nothing.
struct SearchHooks {
  /// Whether finger `finger`'s centre at sample `sample` lies in its travel region at
  /// rotation index `t`. Empty for the default hand (no travel limits).
  std::function<bool(int finger, int sample, int t)> reaches;
  /// Whether finger `finger`'s detach point at sample `sample` (c + 2 r n, the end of
  /// the normal segment of docs/model.md section 7) lies in its travel region at rotation
  /// index `t`: a cheap necessary condition of `gaiting`, tested with the step. Empty
  /// for the default hand.
  std::function<bool(int finger, int sample, int t)> detach_reaches;
  /// Whether the add or remove of `finger` from `from` to `to` has a gaiting path
  /// (docs/model.md section 7). Asked lazily: for the gaiting steps of each path found, the
  /// search repeating without the edges that fail (see graph_search.cc). Removing
  /// other engaged fingers from `from` and `to` must never turn true into false (they
  /// are obstacles).
  std::function<bool(int finger, const GraphState& from, const GraphState& to)> gaiting;
  /// A necessary condition of `gaiting` that ignores the other fingers: false only when
  /// no add or remove of finger `finger` at `sample` at rotation index `t` has a gaiting
  /// path, whatever the other engaged fingers. Cheaper than `gaiting` per answer but
  /// not free: a search takes it up once `gaiting` fails for a finger alone, then drops
  /// such steps without asking `gaiting`, and its heuristic uses it to prove dead ends.
  /// Empty: no such test.
  std::function<bool(int finger, int sample, int t)> may_gait;
};

/// A search over the manipulation graph.
struct SearchProblem {
  RotationGrid grid;
  int fingers = 3;
  /// The start nodes (at t = 0; the planner has checked them against I_k and the
  /// hand). Empty: every admissible two-finger initial grasp with every finger naming
  /// at once (multi-source), which gives the best start.
  std::vector<GraphState> starts;
  /// Folds nodes that differ only in finger names and prunes by rotation dominance
  /// (see graph_search.cc). Exact when `hooks.reaches` is empty (the default hand) and
  /// the gaiting answer depends on neither the finger nor the rotation; ignored when
  /// `hooks.reaches` is set.
  bool canonical = true;
  SearchHooks hooks;
  std::uint64_t max_expansions = 0;  ///< 0: no limit
  /// The most memory the search may hold (`SearchResult::peak_bytes`); 0: no limit.
  /// A search that would need more stops as kTimeout with stop reason "memory".
  std::uint64_t max_bytes = 0;
};

/// The outcome of a search: an optimal path (least cost, then fewest gaiting steps).
struct SearchResult {
  PlanStatus status = PlanStatus::kNoPath;
  std::string stop_reason;       ///< kTimeout: "time", "expansions" or "memory"
  std::vector<GraphStep> steps;  ///< kFound: the start first, the goal last
  StepCounts counts;
  std::uint64_t expansions = 0;
  /// The most memory the search held at once: its nodes, heap, closed set, memos and
  /// tables (as allocated), not the maps it asked.
  std::uint64_t peak_bytes = 0;
  double seconds = 0;
};

/// A* over the graph of docs/model.md section 6 with the maps of `maps`; polls `stop`.
/// @throws std::invalid_argument for a bad problem (fingers out of range, more than
/// 65534 samples, a grid whose bounds do not hold 0 and T).
SearchResult SearchManipulationGraph(const LazyMaps& maps, const SearchProblem& problem,
                                     const StopCondition& stop);

namespace internal {

/// The search's heuristic (graph_search.cc), for tests that hold it against exact
/// costs-to-go; with SearchHooks::may_gait in use from the start (the search itself
/// takes it up once a step fails alone).
class SearchHeuristic {
 public:
  /// For searches of `problem` over `maps`; both must outlive it.
  SearchHeuristic(const LazyMaps& maps, const SearchProblem& problem);
  ~SearchHeuristic();
  /// At the node `s` (its set in M_k, every finger in its region): a lower bound of
  /// the cost of every path from `s` to the goal, infinity where the search proves
  /// that none exists.
  double operator()(const GraphState& s);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace internal

}  // namespace microdex
