#include "planner/search/graph_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <numbers>
#include <stdexcept>
#include <string>

#include "planner/base/number_text.h"
#include "planner/search/bucket_pairs.h"
#include "planner/search/coverage_bound.h"
#include "planner/search/huge_page_allocator.h"
#include "planner/search/state_table.h"

// docs/model.md section 6: A* over (t, finger samples, last_removed) with costs d, C_a,
// C_ar, C_r, the heuristic d |T - t| sharpened below, keys compared as (cost within a
// relative 1e-9, then fewer gaiting steps), and deeper nodes first among ties.
//
// Heuristic. A node whose engaged fingers cannot roll all the way to T (in M_k and,
// with a hand, in the travel regions) must take a gaiting step before the goal; after
// any roll last_removed is none, so that step costs at least the cheapest of C_r
// (k >= 3), C_a (k < N) and C_ar (now, if last_removed is set). So
// h = d |T - t| + (blocked ? cheapest : 0) is admissible, and consistent: a roll keeps
// the node on the same rolling run (same blocked state) and gaiting steps cost at
// least `cheapest`. A blocked node with no gaiting step available is a dead end.
//
// Laziness. Children are pushed with a lower-bound key and checked when popped: the
// map and hand tests, then the exact key (re-pushed if it grew). A roll's child gets
// its exact key at once, since it stays on the parent's rolling run. Adds (S per node)
// and best-mode starts (every grasp of I_2) come from iterator entries that check
// their candidates as they yield them (the child would be popped next anyway): phase
// one yields, at the parent's key, the candidates that roll straight to the goal,
// trying first those whose contacts all have |T - t| admissible samples ahead; phase
// two yields every candidate again at the key of a blocked child. Gaiting paths are
// checked on the paths found (see Run).
//
// Canonical mode (default hand). With no travel limits, finger identity matters only
// through last_removed (docs/model.md section 6): the cost of every step and every map test
// depend on the set of engaged samples and on whether a removed finger is waiting to
// be re-added. Nodes are therefore keyed by (sorted engaged samples, last_removed is
// set, side of T); the node keeps one concrete naming for the output. Because maps do
// not depend on t, a path from (J, t1) shifted by t2 - t1 starts at (J, t2); when t2
// lies between t1 and T, the shifted path crosses T (by a roll, so with >= 2 fingers)
// and its prefix up to there is a path to the goal with no more cost and gaiting
// steps, staying inside the t bounds. Hence (J, t2) with key <= that of (J, t1)
// dominates it, and a popped node is skipped when a node of the same key on the same
// side of T and at most as far from T has been expanded. The gaiting hook is assumed
// to depend on neither the finger nor the rotation (true for the default hand, whose
// homes lie outside the object, up to the gaiting grid's resolution).
namespace microdex {

int GraphState::Engaged(int fingers) const {
  int k = 0;
  for (int f = 0; f < fingers; ++f) k += sample[f] >= 0;
  return k;
}

RotationGrid MakeRotationGrid(double step_um, double radius_um, double rotate_deg) {
  if (!std::isfinite(rotate_deg)) {
    throw std::invalid_argument("rotate_deg must be a finite number, got " + NumberText(rotate_deg));
  }
  if (!(step_um > 0) || !(radius_um > 0)) {
    throw std::invalid_argument("step_um and radius_um must be positive, got " + NumberText(step_um) +
                                " and " + NumberText(radius_um));
  }
  RotationGrid grid;
  grid.dtheta_rad = step_um / radius_um;
  const double steps = rotate_deg * std::numbers::pi / 180.0 / grid.dtheta_rad;
  if (std::abs(steps) > kMaxGoalIndex) {
    throw std::invalid_argument("rotate_deg " + NumberText(rotate_deg) + " needs " +
                                std::to_string(std::llround(steps)) +
                                " rotation steps, more than " + std::to_string(kMaxGoalIndex));
  }
  grid.goal_index = static_cast<int>(std::round(steps));
  const int w = static_cast<int>(std::ceil(2 * std::numbers::pi / grid.dtheta_rad));
  grid.t_min = std::min(0, grid.goal_index) - w;
  grid.t_max = std::max(0, grid.goal_index) + w;
  return grid;
}

namespace {

using internal::StateKey;
using Gaiting = internal::CoverageBound::Gaiting;
using internal::StateTable;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kCostTolerance = 1e-9;  // docs/model.md section 6
constexpr int kPollEvery = 64;

// a < b by more than the relative tolerance.
bool CostLess(double a, double b) {
  return a < b && (b - a) > kCostTolerance * std::max(std::abs(a), std::abs(b));
}

enum class Kind : std::uint8_t { kChild, kAdds, kSources };

// Entry flags.
constexpr std::uint8_t kValidated = 1;  // the child passed the map and hand tests
constexpr std::uint8_t kExactKey = 2;   // f includes the blocked term
constexpr std::uint8_t kPhaseOne = 4;   // an iterator in phase one
constexpr std::uint8_t kBlocked = 8;    // the exact key includes a blocked term
// Candidates an iterator examines per pop, so that the stop condition is polled.
constexpr int kYieldBatch = 256;
// Directions of the contact normal that best-mode starts are grouped by.
constexpr int kNormalBuckets = 32;
// Searches whose found path is checked for gaiting paths before the search checks
// every gaiting edge when it is popped.
constexpr int kPathValidationRounds = 3;
// A search with SearchHooks::may_gait starts using it once a gaiting step turned out to
// have no path even alone (its class, see CheckGaiting), at the next round or, when
// the rounds check gaiting edges as they are popped, at once (a restart). Its answers
// cost a flood fill of the gaiting grid per finger and rotation (about a millisecond
// each), more than most plans take in all, and they only help where steps fail alone;
// there they turn long searches and proofs of no path into short ones. Every round is
// a complete A* with a consistent heuristic, so the switch leaves the result exact.
// Loop's answer when it stops to start again with may_gait.
constexpr int kRestartWithMayGait = -2;

// A heap entry: a child (parent node + step) or an iterator over adds or starts.
struct Entry {
  double f = 0;              // lower bound of the cost of a path through it
  double g = 0;              // cost so far (ties: deeper first)
  std::int32_t gait = 0;     // gaiting steps so far plus a lower bound of those to come
  std::int32_t parent = -1;  // node index; -1 for a start
  // What the step is, one field per kind of entry (kind and action tell which holds).
  union {
    std::int32_t roll_direction = 0;  // roll child: +1 or -1
    std::int32_t added_sample;        // add child
    std::int32_t start;               // start child: a source index, or -1 - i for starts[i]
    std::int32_t next_candidate;      // add iterator: its position in the add order
  };
  std::int32_t start_partner = 0;  // best-mode start child: the other finger's source index
  std::int8_t finger = -1;  // child: added or removed finger; add iterator: the finger
  StepAction action = StepAction::kStart;
  Kind kind = Kind::kChild;
  std::uint8_t flags = 0;
};

// Heap order: smaller f (with tolerance), fewer gaiting steps, larger g, children first.
struct Worse {
  bool operator()(const Entry& x, const Entry& y) const {
    if (CostLess(y.f, x.f)) return true;
    if (CostLess(x.f, y.f)) return false;
    if (x.gait != y.gait) return x.gait > y.gait;
    if (x.g != y.g) return x.g < y.g;
    return x.kind > y.kind;
  }
};

struct Node {
  GraphState state;
  StepCounts counts;
  std::int32_t parent = -1;
  StepAction action = StepAction::kStart;
  std::int8_t finger = -1;
  bool blocked = false;  // cannot roll straight to T
};

// A candidate finger of a best-mode start: `finger` is -1 in canonical mode.
struct SourceEntry {
  int finger;
  int sample;
};

class Search {
 public:
  Search(const LazyMaps& maps, const SearchProblem& problem, const StopCondition& stop)
      : maps_(maps),
        model_(maps.model()),
        problem_(problem),
        stop_(stop),
        samples_(model_.samples()),
        fingers_(problem.fingers),
        goal_(problem.grid.goal_index),
        canonical_(problem.canonical && !problem.hooks.reaches),
        roll_um_(model_.sampled().step_um()),
        add_um_(model_.params().cost_add_um),
        readd_um_(model_.params().cost_readd_um),
        remove_um_(model_.params().cost_remove_um) {
    if (fingers_ < 2 || fingers_ > kMaxPlanFingers) {
      throw std::invalid_argument("fingers must be in [2, " + std::to_string(kMaxPlanFingers) + "], got " +
                                  std::to_string(fingers_));
    }
    if (samples_ > 65534) {
      throw std::invalid_argument("the search handles at most 65534 samples, got " +
                                  std::to_string(samples_));
    }
    const RotationGrid& grid = problem.grid;
    if (grid.t_min > std::min(0, goal_) || grid.t_max < std::max(0, goal_)) {
      throw std::invalid_argument("rotation bounds [" + std::to_string(grid.t_min) + ", " +
                                  std::to_string(grid.t_max) +
                                  "] must hold 0 and T = " + std::to_string(goal_));
    }
    BuildRollingRuns();
  }

  // Gaiting paths are validated lazily along found paths (LazySP): search with the
  // unchecked gaiting edges taken as valid, check the gaiting steps of the path found,
  // and search again without the invalid ones until a path checks out. Only edges with
  // a gaiting path end on the returned path, and it is optimal because every search
  // ran over a supergraph of the true graph. Each round usually costs far less than
  // asking about every popped gaiting edge (a grid search each), but when many edges
  // fail (or no path exists) rounds multiply, so after `kPathValidationRounds` the
  // search asks about each gaiting edge when it is popped (plain lazy A*).
  // From now on, asks SearchHooks::may_gait (the steps it rules out are dropped, the
  // coverage bound knows them); see kRestartWithMayGait.
  void UseMayGait() {
    use_may_gait_ = true;
    coverage_.reset();
  }

  // The heuristic of the node `s` (see the top of this file).
  double Heuristic(const GraphState& s) { return roll_um_ * Delta(s.t) + GaitTerm(s).cost_um; }

  SearchResult Run() {
    const auto started = std::chrono::steady_clock::now();
    SearchResult result;
    for (int round = 1;; ++round) {
      validate_at_pop_ = round > kPathValidationRounds;
      if (failed_alone_ && !use_may_gait_ && problem_.hooks.may_gait) UseMayGait();
      const int goal_node = Loop(result);
      if (goal_node == kRestartWithMayGait) {
        --round;  // not a validation round
        continue;
      }
      if (goal_node < 0) break;
      Reconstruct(goal_node, result);
      if (PathGaitingValid(result)) {
        result.status = PlanStatus::kFound;
        break;
      }
      result.steps.clear();
    }
    result.expansions = expansions_;
    WithinMemoryBound();
    result.peak_bytes = peak_bytes_;
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return result;
  }

 private:
  // --- keys, costs, states -------------------------------------------------------

  double Cost(const StepCounts& c) const {
    return roll_um_ * c.roll + add_um_ * c.add + readd_um_ * c.readd + remove_um_ * c.remove;
  }
  int Delta(int t) const { return std::abs(goal_ - t); }
  // Roll direction toward the goal: +1 raises t (samples move to lower indices).
  int TowardGoal(int t) const { return goal_ >= t ? 1 : -1; }
  static int DirIndex(int dir) { return dir > 0 ? 0 : 1; }
  int Wrap(int j) const { return j < 0 ? j + samples_ : (j >= samples_ ? j - samples_ : j); }

  int EngagedSet(const GraphState& s, std::array<int, kMaxPlanFingers>& set) const {
    int k = 0;
    for (int f = 0; f < fingers_; ++f) {
      if (s.sample[f] >= 0) set[k++] = s.sample[f];
    }
    return k;
  }

  // The cheapest gaiting step a node with k engaged fingers may take next.
  double Cheapest(int k, bool has_last_removed) const {
    double best = kInfinity;
    if (k >= 3) best = std::min(best, remove_um_);
    if (k < fingers_) best = std::min(best, add_um_);
    if (k < fingers_ && has_last_removed) best = std::min(best, readd_um_);
    return best;
  }

  // A sample index or finger, -1 for none, as a key field: itself plus 1 (0 for none).
  static std::uint64_t FieldOf(int index) {
    const int field = index + 1;
    return static_cast<std::uint64_t>(field);
  }

  // Layout: lo = four 16-bit fields (sample + 1, 0 when empty); hi = the fifth field,
  // the last-removed field (8 bits) and a 32-bit t field. Canonical: sorted engaged
  // samples, last_removed set or not, and the side of T (0 at T, 1 below, 2 above).
  StateKey Pack(const std::array<std::uint64_t, kMaxPlanFingers>& fields, std::uint64_t lr,
                std::uint32_t t_field) const {
    return {fields[0] | fields[1] << 16 | fields[2] << 32 | fields[3] << 48,
            fields[4] | lr << 16 | static_cast<std::uint64_t>(t_field) << 32};
  }

  std::array<std::uint64_t, kMaxPlanFingers> Fields(const GraphState& s) const {
    std::array<std::uint64_t, kMaxPlanFingers> fields{};
    if (canonical_) {
      std::array<int, kMaxPlanFingers> set{};
      const int k = EngagedSet(s, set);
      for (int i = 1; i < k; ++i) {  // insertion sort of at most five samples
        for (int j = i; j > 0 && set[j - 1] > set[j]; --j) std::swap(set[j - 1], set[j]);
      }
      for (int i = 0; i < k; ++i) fields[i] = FieldOf(set[i]);
    } else {
      for (int f = 0; f < fingers_; ++f) fields[f] = FieldOf(s.sample[f]);
    }
    return fields;
  }

  StateKey KeyOf(const GraphState& s) const {
    if (canonical_) {
      const std::uint32_t side = s.t == goal_ ? 0 : (s.t < goal_ ? 1 : 2);
      return Pack(Fields(s), s.last_removed >= 0 ? 1 : 0, side);
    }
    return Pack(Fields(s), FieldOf(s.last_removed),
                static_cast<std::uint32_t>(s.t));
  }

  // The reach memo ignores last_removed; canonical keys ignore t.
  StateKey ReachKey(const GraphState& s, int dir) const {
    const std::uint32_t t_field = canonical_ ? 0u : static_cast<std::uint32_t>(s.t) * 2u;
    return Pack(Fields(s), 0, t_field + (dir > 0 ? 1u : 0u));
  }

  GraphState Rolled(GraphState s, int dir) const {
    s.t += dir;
    for (int f = 0; f < fingers_; ++f) {
      if (s.sample[f] >= 0) s.sample[f] = Wrap(s.sample[f] - dir);
    }
    s.last_removed = -1;
    return s;
  }

  bool Reaches(int finger, int sample, int t) const {
    return !problem_.hooks.reaches || problem_.hooks.reaches(finger, sample, t);
  }

  bool DetachReaches(int finger, int sample, int t) const {
    return !problem_.hooks.detach_reaches || problem_.hooks.detach_reaches(finger, sample, t);
  }

  bool AllReach(const GraphState& s) const {
    if (!problem_.hooks.reaches) return true;
    for (int f = 0; f < fingers_; ++f) {
      if (s.sample[f] >= 0 && !problem_.hooks.reaches(f, s.sample[f], s.t)) return false;
    }
    return true;
  }

  // A rolled state is a node: its set is in M_k and every finger reaches.
  bool RollValid(const GraphState& s) const {
    std::array<int, kMaxPlanFingers> set{};
    const int k = EngagedSet(s, set);
    return maps_.InM(std::span<const int>(set.data(), k)) && AllReach(s);
  }

  bool DiscsClearOfEngaged(const GraphState& s, int x) const {
    for (int f = 0; f < fingers_; ++f) {
      if (s.sample[f] == x || (s.sample[f] >= 0 && !model_.DiscsClear(s.sample[f], x))) {
        return false;
      }
    }
    return true;
  }

  // --- rolling reach (the blocked term of the heuristic) ----------------------------

  // Per sample and direction, how many admissible samples follow it in the rolling
  // direction (capped at S): a bound on how far a contact there can roll.
  void BuildRollingRuns() {
    for (int di = 0; di < 2; ++di) {
      const int step = di == 0 ? -1 : 1;  // the sample a contact rolls onto
      std::vector<int>& run = run_[di];
      run.assign(samples_, samples_);
      int blocked = -1;
      for (int j = 0; j < samples_; ++j) {
        if (!model_.sampled().sample(j).admissible) blocked = j;
      }
      if (blocked >= 0) {
        // Walk against the rolling direction from a blocked sample.
        for (int i = 1; i <= samples_; ++i) {
          const int j = Wrap(blocked - step * i);
          const int next = Wrap(j + step);
          run[j] = model_.sampled().sample(next).admissible ? run[next] + 1 : 0;
        }
      }
      std::vector<int>& order = order_[di];
      order.clear();
      for (int j = 0; j < samples_; ++j) {
        if (model_.sampled().sample(j).admissible) order.push_back(j);
      }
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return run[a] > run[b]; });
    }
  }

  // Memo values: (steps << 1) | 1 for "at least steps", (steps << 1) for exact.
  static std::int32_t Encode(int steps, bool exact) { return (steps << 1) | (exact ? 0 : 1); }

  // How far the valid node `s` rolls in direction `dir`: exact, or at least `need`.
  int Reach(const GraphState& s, int dir, int need) {
    const StateKey start_key = ReachKey(s, dir);
    if (const std::int32_t* v = reach_memo_.Find(start_key)) {
      if ((*v & 1) == 0 || (*v >> 1) >= need) return *v >> 1;
    }
    walk_.clear();
    GraphState cur = s;
    int reach = need;
    bool exact = false;
    for (int i = 1; i <= need; ++i) {
      cur = Rolled(cur, dir);
      const StateKey key = ReachKey(cur, dir);
      if (const std::int32_t* v = reach_memo_.Find(key)) {
        if ((*v & 1) == 0 || (*v >> 1) >= need - i) {
          reach = i + (*v >> 1);
          exact = (*v & 1) == 0;
          break;
        }
      }
      if (!RollValid(cur)) {
        reach = i - 1;
        exact = true;
        break;
      }
      walk_.push_back(key);
    }
    // Keep the better answer: an exact reach, else the larger lower bound.
    const auto store = [&](const StateKey& key, int steps) {
      const std::int32_t value = Encode(steps, exact);
      std::int32_t& slot = reach_memo_.FindOrInsert(key, value);
      if ((slot & 1) == 1 && (exact || (slot >> 1) < steps)) slot = value;
    };
    store(start_key, reach);
    for (std::size_t i = 0; i < walk_.size(); ++i) store(walk_[i], reach - static_cast<int>(i) - 1);
    return reach;
  }

  // The coverage bound, built on first use (plans that roll straight to the goal
  // never need it).
  internal::CoverageBound& Coverage() {
    if (!coverage_) {
      std::vector<std::uint8_t> admissible(samples_);
      for (int j = 0; j < samples_; ++j) admissible[j] = model_.sampled().sample(j).admissible;
      coverage_.emplace(admissible, fingers_, problem_.grid.t_min, problem_.grid.t_max, goal_,
                        internal::CoverageBound::StepCosts{add_um_, readd_um_, remove_um_},
                        problem_.hooks.reaches,
                        use_may_gait_ ? problem_.hooks.may_gait : internal::CoverageBound::MayGaitFn{});
    }
    return *coverage_;
  }

  // The coverage bound's least gaiting from `s` with `last_removed` waiting (or -1),
  // when its set rolls exactly `set_reach` steps toward T (if known) and, when `added`
  // is a finger, with that finger about to be added with its run ending at rotation
  // `added_end`.
  Gaiting CoverageCost(const GraphState& s, int last_removed, std::optional<int> set_reach,
                       int added = -1, int added_end = 0) {
    const int dir = TowardGoal(s.t);
    const int di = DirIndex(dir);
    std::array<int, kMaxPlanFingers> ends;
    ends.fill(internal::CoverageBound::kFree);
    for (int f = 0; f < fingers_; ++f) {
      if (s.sample[f] < 0) continue;
      if (Coverage().Stuck(f, s.sample[f], s.t)) return {kInfinity, 0};
      ends[f] = s.t + dir * Coverage().Steps(f, di, s.sample[f], s.t);
    }
    if (added >= 0) ends[added] = added_end;
    return Coverage().GaitingCost(s.t, std::span<const int>(ends.data(), fingers_), last_removed,
                                  set_reach);
  }

  // How far the engaged set of the valid node `s` rolls toward T when it cannot reach
  // T; none when it can.
  std::optional<int> BlockedReach(const GraphState& s) {
    const int need = Delta(s.t);
    if (need == 0) return {};
    const int reach = Reach(s, TowardGoal(s.t), need);
    if (reach >= need) return {};
    return reach;
  }

  // The gaiting part of the heuristic of the valid node `s`; infinite cost for a dead
  // end. None when the engaged set rolls straight to T; else at least one step of the
  // cheapest kind, and at least the coverage bound (both compared as (cost, steps)).
  Gaiting GaitTerm(const GraphState& s) {
    const std::optional<int> reach = BlockedReach(s);
    if (!reach) return {};
    return Later(Gaiting{Cheapest(s.Engaged(fingers_), s.last_removed >= 0), 1},
                 CoverageCost(s, s.last_removed, reach));
  }

  static Gaiting Later(const Gaiting& a, const Gaiting& b) { return a.Before(b) ? b : a; }

  // --- the heap ------------------------------------------------------------------

  void Push(const Entry& e) {
    heap_.push_back(e);
    std::push_heap(heap_.begin(), heap_.end(), Worse{});
  }

  Entry Pop() {
    std::pop_heap(heap_.begin(), heap_.end(), Worse{});
    Entry e = heap_.back();
    heap_.pop_back();
    return e;
  }

  Entry ChildOf(int parent, const StepCounts& counts, int t, StepAction action) const {
    Entry e;
    e.parent = parent;
    e.g = Cost(counts);
    e.f = e.g + roll_um_ * Delta(t);
    e.gait = counts.gaiting();
    e.action = action;
    return e;
  }

  // --- starts ----------------------------------------------------------------------

  void PushStarts() {
    if (!problem_.starts.empty()) {
      for (std::size_t i = 0; i < problem_.starts.size(); ++i) {
        Entry e = ChildOf(-1, {}, problem_.starts[i].t, StepAction::kStart);
        e.start = -1 - static_cast<int>(i);
        Push(e);
      }
      return;
    }
    // Best mode: every (finger, sample) that may start, by rolling run toward T.
    const int di = DirIndex(TowardGoal(0));
    for (int j : order_[di]) {
      if (canonical_) {
        sources_.push_back({-1, j});
        continue;
      }
      for (int f = 0; f < fingers_; ++f) {
        if (Reaches(f, j, 0)) sources_.push_back({f, j});
      }
    }
    std::vector<int> buckets;
    int phase_one = 0;
    std::vector<int> bucket_of_sample(samples_, -1);
    for (const SourceEntry& e : sources_) {
      int& bucket = bucket_of_sample[e.sample];
      if (bucket < 0) {
        const Vec2 n = model_.sampled().sample(e.sample).normal;
        const double turns = std::atan2(n.y, n.x) / (2 * std::numbers::pi) + 1;
        bucket = static_cast<int>(turns * kNormalBuckets) % kNormalBuckets;
      }
      buckets.push_back(bucket);
      phase_one += run_[di][e.sample] >= Delta(0);
    }
    source_pairs_[0] =
        internal::BucketPairs(std::span<const int>(buckets.data(), phase_one), kNormalBuckets);
    source_pairs_[1] = internal::BucketPairs(buckets, kNormalBuckets);
    source_in_region_.assign(sources_.size(), -1);
    Entry it = ChildOf(-1, {}, 0, StepAction::kStart);
    it.kind = Kind::kSources;
    if (phase_one >= 2) {
      it.flags = kPhaseOne;
      Push(it);
    } else {
      PushSourcesPhaseTwo(it);
    }
  }

  void PushSourcesPhaseTwo(Entry it) {
    const double extra = Cheapest(2, false);
    if (extra == kInfinity) return;
    it.f = roll_um_ * Delta(0) + extra;
    it.flags = 0;
    Push(it);
  }

  // Whether source entry i's finger stays in its travel region while it rolls from
  // t = 0 to T (a necessary condition for an unblocked start), memoized.
  bool SourceRollsInRegion(int i) {
    std::int8_t& known = source_in_region_[i];
    if (known < 0) {
      const int dir = TowardGoal(0);
      known = 1;
      for (int m = 1; m <= Delta(0) && known == 1; ++m) {
        known = Reaches(sources_[i].finger, Wrap(sources_[i].sample - dir * m), dir * m);
      }
    }
    return known == 1;
  }

  // Phase one visits the pairs of entries that both roll far enough, phase two all.
  void YieldSource(Entry it) {
    const bool phase_one = (it.flags & kPhaseOne) != 0;
    internal::BucketPairs& pairs = source_pairs_[phase_one ? 0 : 1];
    int i = 0, j = 0;
    for (int budget = kYieldBatch; pairs.Next(i, j);) {
      const SourceEntry& x = sources_[i];
      const SourceEntry& y = sources_[j];
      Entry child = ChildOf(-1, {}, 0, StepAction::kStart);
      child.start = i;
      child.start_partner = j;
      if (phase_one && !canonical_ && !SourceRollsInRegion(i)) {
        pairs.SkipFirst();
        continue;
      }
      const bool may_roll = !phase_one || canonical_ || SourceRollsInRegion(j);
      if ((x.sample != y.sample && (canonical_ || x.finger != y.finger) && may_roll &&
           model_.DiscsClear(x.sample, y.sample) && Offer(child, phase_one)) ||
          --budget == 0) {
        Push(it);
        return;
      }
    }
    if (phase_one) PushSourcesPhaseTwo(it);
  }

  // --- adds --------------------------------------------------------------------------

  // Iterators over the adds of node `parent`, one per finger: canonical mode adds one
  // finger (the last removed one when that is cheaper); otherwise the last removed
  // finger and each other free finger.
  void PushAdds(int parent) {
    const GraphState s = nodes_[parent].state;
    const int lr = s.last_removed;
    int other = -1;
    for (int f = 0; f < fingers_; ++f) {
      if (s.sample[f] < 0 && f != lr) {
        other = f;
        break;
      }
    }
    if (canonical_) {
      const bool readd = lr >= 0 && (other < 0 || readd_um_ <= add_um_);
      PushAddIterator(parent, readd ? lr : other);
      return;
    }
    for (int f = 0; f < fingers_; ++f) {
      if (s.sample[f] < 0) PushAddIterator(parent, f);
    }
  }

  // Pushed at the parent's key: the candidates are ordered (and the key raised to the
  // next candidate's bound) when the iterator is first popped.
  void PushAddIterator(int parent, int finger) {
    const Node& node = nodes_[parent];
    StepCounts counts = node.counts;
    ++(finger == node.state.last_removed ? counts.readd : counts.add);
    Entry it = ChildOf(parent, counts, node.state.t, StepAction::kAdd);
    it.kind = Kind::kAdds;
    it.finger = static_cast<std::int8_t>(finger);
    it.next_candidate = 0;
    Push(it);
  }

  // Yields the adds of one finger in the coverage bound's order (those that roll
  // furthest toward T first), so that the bound of the next candidate, which only
  // grows along the order, keys the iterator: a child is checked only once the
  // search reaches its bound.
  void YieldAdd(Entry it) {
    const GraphState& s = nodes_[it.parent].state;
    const int f = it.finger;
    const int dir = TowardGoal(s.t);
    const int di = DirIndex(dir);
    const std::span<const int> order = Coverage().AddOrder(f, di, s.t);
    const double base = it.g + roll_um_ * Delta(s.t);
    const int gait_so_far = nodes_[it.parent].counts.gaiting() + 1;
    int budget = kYieldBatch;
    for (int pos = it.next_candidate; pos < static_cast<int>(order.size()); ++pos) {
      const int x = order[pos];
      // The child's set may roll further than the parent's: its reach is not known yet.
      const Gaiting rest =
          CoverageCost(s, -1, std::nullopt, f, s.t + dir * Coverage().Steps(f, di, x, s.t));
      if (rest.cost_um == kInfinity) return;  // so is every later candidate's
      const double bound = base + rest.cost_um;
      const int bound_gait = gait_so_far + rest.steps;
      const bool later = CostLess(it.f, bound) || (!CostLess(bound, it.f) && it.gait < bound_gait);
      if (later || --budget < 0) {
        if (later) {
          it.f = std::max(it.f, bound);
          it.gait = bound_gait;
        }
        it.next_candidate = pos;
        Push(it);
        return;
      }
      if (!DiscsClearOfEngaged(s, x) || !Reaches(f, x, s.t)) continue;
      Entry child = it;
      child.kind = Kind::kChild;
      child.added_sample = x;
      if (Offer(child, false)) {
        it.next_candidate = pos + 1;
        Push(it);
        return;
      }
    }
  }

  // --- closed set and gaiting edges ---------------------------------------------------

  // Whether an expanded node dominates (or is) the node `s` reached with counts `c`:
  // the same key and, in canonical mode, at most as far from T and reached for no more
  // than the cost of `s` plus the rolls between them (then no more gaiting steps).
  // That suffices: a path from `s` shifted onto the expanded node reaches T at least
  // that many rolls sooner (see the top of this file); with a consistent heuristic the
  // first expansion of an exact key is optimal.
  bool Closed(const StateKey& key, const GraphState& s, const StepCounts& c) const {
    const std::int32_t* closed = closed_.Find(key);
    if (closed == nullptr) return false;
    if (!canonical_) return true;
    const Node& other = nodes_[*closed];
    const int delta = Delta(s.t);
    const int other_delta = Delta(other.state.t);
    if (other_delta > delta) return false;
    const double base = Cost(c) + roll_um_ * delta;
    const double other_base = Cost(other.counts) + roll_um_ * other_delta;
    if (CostLess(base, other_base)) return false;
    return CostLess(other_base, base) || other.counts.gaiting() <= c.gaiting();
  }
  bool Closed(const GraphState& s, const StepCounts& c) const { return Closed(KeyOf(s), s, c); }

  // A gaiting edge as the gaiting answer depends on it: the engaged samples before
  // the step (sorted in canonical mode, per finger with t otherwise), the step and the
  // sample it attaches or detaches.
  std::array<std::uint64_t, 3> EdgeKey(int finger, const GraphState& from,
                                       const GraphState& to) const {
    const std::array<std::uint64_t, kMaxPlanFingers> f = Fields(from);
    const bool add = to.sample[finger] >= 0;
    const int moved = add ? to.sample[finger] : from.sample[finger];
    const std::uint64_t where = canonical_ ? 0 : static_cast<std::uint32_t>(from.t);
    const std::uint64_t who = canonical_ ? 0 : static_cast<std::uint64_t>(finger + 1);
    return {f[0] | f[1] << 16 | f[2] << 32 | f[3] << 48, f[4] | where << 32,
            static_cast<std::uint64_t>(moved) | who << 32 | (add ? 1ull : 0ull) << 40};
  }

  // The same step with no other finger engaged: when it has no gaiting path, no step
  // of that finger at that sample and rotation has one (other fingers only add
  // obstacles), so one failure rules out the whole class.
  std::pair<GraphState, GraphState> Alone(int finger, const GraphState& from,
                                          const GraphState& to) const {
    GraphState alone_from, alone_to;
    alone_from.t = from.t;
    alone_to.t = to.t;
    alone_from.sample[finger] = from.sample[finger];
    alone_to.sample[finger] = to.sample[finger];
    return {alone_from, alone_to};
  }
  std::array<std::uint64_t, 3> ClassKey(int finger, const GraphState& from,
                                        const GraphState& to) const {
    const auto [alone_from, alone_to] = Alone(finger, from, to);
    return EdgeKey(finger, alone_from, alone_to);
  }

  // The cheap necessary condition of a gaiting path of a step (SearchHooks::may_gait).
  bool MayGait(int finger, const GraphState& from, const GraphState& to) const {
    if (!use_may_gait_ || !problem_.hooks.may_gait) return true;
    const int moved = to.sample[finger] >= 0 ? to.sample[finger] : from.sample[finger];
    return problem_.hooks.may_gait(finger, moved, to.t);
  }

  // Asks the gaiting hook about an edge (memoized); on a failure, also about its class.
  bool CheckGaiting(int finger, const GraphState& from, const GraphState& to) {
    if (!MayGait(finger, from, to)) return false;
    const auto key = EdgeKey(finger, from, to);
    if (const auto it = gaiting_known_.find(key); it != gaiting_known_.end()) return it->second;
    const bool valid = problem_.hooks.gaiting(finger, from, to);
    gaiting_known_[key] = valid;
    const auto class_key = ClassKey(finger, from, to);
    if (!valid && !gaiting_known_.contains(class_key)) {
      const auto [alone_from, alone_to] = Alone(finger, from, to);
      gaiting_known_[class_key] = problem_.hooks.gaiting(finger, alone_from, alone_to);
      failed_alone_ = failed_alone_ || !gaiting_known_[class_key];
    }
    return valid;
  }

  // Whether a popped gaiting edge may be taken: its known answer, else false when its
  // class has no gaiting path, else (during path validation rounds) true.
  bool GaitingAllowed(int finger, const GraphState& from, const GraphState& to) {
    if (!MayGait(finger, from, to)) return false;
    if (const auto it = gaiting_known_.find(EdgeKey(finger, from, to));
        it != gaiting_known_.end()) {
      return it->second;
    }
    if (const auto it = gaiting_known_.find(ClassKey(finger, from, to));
        it != gaiting_known_.end() && !it->second) {
      return false;
    }
    return !validate_at_pop_ || CheckGaiting(finger, from, to);
  }

  // Checks the gaiting steps of `result.steps`; false when one has no gaiting path.
  bool PathGaitingValid(const SearchResult& result) {
    if (!problem_.hooks.gaiting) return true;
    bool valid = true;
    for (std::size_t i = 1; i < result.steps.size(); ++i) {
      const GraphStep& step = result.steps[i];
      if (step.action != StepAction::kAdd && step.action != StepAction::kRemove) continue;
      valid = CheckGaiting(step.finger, result.steps[i - 1].state, step.state) && valid;
    }
    return valid;
  }

  // --- children --------------------------------------------------------------------

  // Checks a child that an iterator yields right away (it would be popped next anyway)
  // and pushes it, with its exact key, when it is a node and, in phase one, unblocked
  // (phase two yields the blocked ones again). Returns whether it was pushed.
  bool Offer(Entry child, bool phase_one) {
    GraphState s;
    StepCounts c;
    Materialize(child, s, c);
    const int delta = Delta(s.t);
    if (Closed(s, c)) return false;
    if (!Valid(child, s)) return false;
    const Gaiting gait = GaitTerm(s);
    if (gait.cost_um == kInfinity || (phase_one && gait.steps > 0)) return false;
    child.f = Cost(c) + roll_um_ * delta + gait.cost_um;
    child.gait = c.gaiting() + gait.steps;
    child.flags = kValidated | kExactKey | (gait.steps > 0 ? kBlocked : 0);
    Push(child);
    return true;
  }

  void Materialize(const Entry& e, GraphState& s, StepCounts& c) const {
    if (e.parent < 0) {
      c = {};
      if (e.start < 0) {
        s = problem_.starts[-1 - e.start];
        return;
      }
      s = GraphState{};
      const SourceEntry& x = sources_[e.start];
      const SourceEntry& y = sources_[e.start_partner];
      s.sample[canonical_ ? 1 : x.finger] = x.sample;
      s.sample[canonical_ ? 0 : y.finger] = y.sample;
      return;
    }
    const Node& p = nodes_[e.parent];
    s = p.state;
    c = p.counts;
    switch (e.action) {
      case StepAction::kRoll:
        s = Rolled(s, e.roll_direction);
        ++c.roll;
        break;
      case StepAction::kAdd:
        ++(e.finger == s.last_removed ? c.readd : c.add);
        s.sample[e.finger] = e.added_sample;
        s.last_removed = -1;
        break;
      case StepAction::kRemove:
        s.sample[e.finger] = -1;
        s.last_removed = e.finger;
        ++c.remove;
        break;
      case StepAction::kStart:
        break;
    }
  }

  // The map and hand tests of the step (docs/model.md sections 5 and 6).
  bool Valid(const Entry& e, const GraphState& s) const {
    std::array<int, kMaxPlanFingers> set{};
    switch (e.action) {
      case StepAction::kStart: {
        const int k = EngagedSet(s, set);
        return maps_.InI(std::span<const int>(set.data(), k)) && AllReach(s);
      }
      case StepAction::kRoll:
        return RollValid(s);
      case StepAction::kAdd: {
        if (!DetachReaches(e.finger, e.added_sample, s.t)) return false;
        const int k = EngagedSet(s, set);
        return maps_.InM(std::span<const int>(set.data(), k)) &&
               Reaches(e.finger, e.added_sample, s.t);
      }
      case StepAction::kRemove: {
        const GraphState& p = nodes_[e.parent].state;
        if (!DetachReaches(e.finger, p.sample[e.finger], s.t)) return false;
        int k = 0, removed = -1;
        for (int f = 0; f < fingers_; ++f) {
          if (p.sample[f] < 0) continue;
          if (f == e.finger) removed = k;
          set[k++] = p.sample[f];
        }
        return maps_.InD(std::span<const int>(set.data(), k), removed);
      }
    }
    return false;
  }

  // Returns the goal node's index when `e` reaches the goal, else -1.
  int ProcessChild(Entry e) {
    GraphState s;
    StepCounts c;
    Materialize(e, s, c);
    const int delta = Delta(s.t);
    const StateKey key = KeyOf(s);
    if (Closed(key, s, c)) return -1;
    if ((e.flags & kValidated) == 0) {
      if (!Valid(e, s)) return -1;
      e.flags |= kValidated;
    }
    if ((e.flags & kExactKey) == 0) {
      const Gaiting gait = GaitTerm(s);
      if (gait.cost_um == kInfinity) return -1;
      const double exact = Cost(c) + roll_um_ * delta + gait.cost_um;
      const int exact_gait = c.gaiting() + gait.steps;
      e.flags |= kExactKey | (gait.steps > 0 ? kBlocked : 0);
      if (CostLess(e.f, exact) || (!CostLess(exact, e.f) && e.gait < exact_gait)) {
        e.f = std::max(e.f, exact);
        e.gait = exact_gait;
        Push(e);
        return -1;
      }
    }
    if ((e.action == StepAction::kAdd || e.action == StepAction::kRemove) &&
        problem_.hooks.gaiting && !GaitingAllowed(e.finger, nodes_[e.parent].state, s)) {
      return -1;
    }
    nodes_.push_back({s, c, e.parent, e.action, e.finger, (e.flags & kBlocked) != 0});
    const int index = static_cast<int>(nodes_.size()) - 1;
    // Keep the expanded node nearest T for the key (the one that dominates most).
    std::int32_t& slot = closed_.FindOrInsert(key, index);
    if (Delta(nodes_[slot].state.t) > delta) slot = index;
    if (s.t == goal_ && s.Engaged(fingers_) >= 2) return index;
    if (problem_.max_expansions > 0 && expansions_ >= problem_.max_expansions) {
      out_of_expansions_ = true;
      return -1;
    }
    ++expansions_;
    Expand(index);
    return -1;
  }

  void Expand(int index) {
    const Node node = nodes_[index];
    const GraphState& s = node.state;
    const int k = s.Engaged(fingers_);
    // A blocked node's roll children share one gaiting term (their set stops where the
    // node's does; a roll resets last_removed): asked once, when a child needs it.
    std::optional<Gaiting> rolled_gait;
    for (int dir : {1, -1}) {
      const int t = s.t + dir;
      if (t < problem_.grid.t_min || t > problem_.grid.t_max) continue;
      StepCounts counts = node.counts;
      ++counts.roll;
      if (Closed(Rolled(s, dir), counts)) continue;
      Entry e = ChildOf(index, counts, t, StepAction::kRoll);
      e.roll_direction = dir;
      // A roll stays on the node's rolling run, so the child is blocked exactly when
      // the node is (and its last_removed is reset).
      e.flags = kExactKey;
      if (node.blocked) {
        if (!rolled_gait) {
          rolled_gait = Later(Gaiting{Cheapest(k, false), 1}, CoverageCost(s, -1, BlockedReach(s)));
        }
        const Gaiting extra = *rolled_gait;
        if (extra.cost_um == kInfinity) continue;
        e.f += extra.cost_um;
        e.gait += extra.steps;
        e.flags |= kBlocked;
      }
      Push(e);
    }
    if (k >= 3) {
      StepCounts counts = node.counts;
      ++counts.remove;
      for (int f = 0; f < fingers_; ++f) {
        if (s.sample[f] < 0) continue;
        GraphState removed = s;
        removed.sample[f] = -1;
        removed.last_removed = f;
        if (Closed(removed, counts)) continue;
        Entry e = ChildOf(index, counts, s.t, StepAction::kRemove);
        e.finger = static_cast<std::int8_t>(f);
        Push(e);
      }
    }
    if (k < fingers_) PushAdds(index);
  }

  // --- the loop ------------------------------------------------------------------------

  int Loop(SearchResult& result) {
    WithinMemoryBound();  // the previous round's closed set is dropped below
    heap_.clear();
    nodes_.clear();
    closed_ = StateTable();
    sources_.clear();
    PushStarts();
    std::uint64_t pops = 0;
    while (!heap_.empty()) {
      if (++pops % kPollEvery == 0) {
        if (stop_.ShouldStop()) {
          result.status = stop_.Cancelled() ? PlanStatus::kCancelled : PlanStatus::kTimeout;
          if (result.status == PlanStatus::kTimeout) result.stop_reason = "time";
          return -1;
        }
        if (failed_alone_ && !use_may_gait_ && problem_.hooks.may_gait) {
          UseMayGait();
          return kRestartWithMayGait;
        }
        if (!WithinMemoryBound()) {
          result.status = PlanStatus::kTimeout;
          result.stop_reason = "memory";
          return -1;
        }
      }
      const Entry e = Pop();
      switch (e.kind) {
        case Kind::kSources:
          YieldSource(e);
          break;
        case Kind::kAdds:
          YieldAdd(e);
          break;
        case Kind::kChild:
          if (const int goal = ProcessChild(e); goal >= 0) return goal;
          if (out_of_expansions_) {
            result.status = PlanStatus::kTimeout;
            result.stop_reason = "expansions";
            return -1;
          }
          break;
      }
    }
    result.status = PlanStatus::kNoPath;
    return -1;
  }

  // The memory the search holds now (as allocated, huge-page buffers rounded up; the
  // map entries of gaiting_known_ counted with a red-black tree node's overhead).
  std::uint64_t Bytes() const {
    constexpr std::size_t kTreeNodeBytes = 32 + sizeof(std::pair<std::array<std::uint64_t, 3>, bool>);
    std::size_t bytes = internal::HugePageAllocatedBytes(nodes_.capacity() * sizeof(Node)) +
                        internal::HugePageAllocatedBytes(heap_.capacity() * sizeof(Entry)) +
                        closed_.bytes() + reach_memo_.bytes() +
                        gaiting_known_.size() * kTreeNodeBytes +
                        walk_.capacity() * sizeof(StateKey) +
                        sources_.capacity() * sizeof(SourceEntry) + source_in_region_.capacity();
    for (int di = 0; di < 2; ++di) {
      bytes += (run_[di].capacity() + order_[di].capacity()) * sizeof(int);
    }
    if (coverage_) bytes += coverage_->bytes();
    return bytes;
  }

  // Records the peak memory; false once it exceeds the problem's bound.
  bool WithinMemoryBound() {
    peak_bytes_ = std::max(peak_bytes_, Bytes());
    return problem_.max_bytes == 0 || peak_bytes_ <= problem_.max_bytes;
  }

  void Reconstruct(int goal, SearchResult& result) const {
    for (int i = goal; i >= 0; i = nodes_[i].parent) {
      const Node& node = nodes_[i];
      result.steps.push_back({node.action, node.finger, node.state});
    }
    std::reverse(result.steps.begin(), result.steps.end());
    result.counts = nodes_[goal].counts;
  }

  const LazyMaps& maps_;
  const GraspModel& model_;
  const SearchProblem& problem_;
  const StopCondition& stop_;
  const int samples_;
  const int fingers_;
  const int goal_;
  const bool canonical_;
  const double roll_um_, add_um_, readd_um_, remove_um_;

  std::array<std::vector<int>, 2> run_;                // per direction index, per sample
  std::array<std::vector<int>, 2> order_;              // admissible samples, longest run first
  std::vector<SourceEntry> sources_;                   // longest rolling run toward T first
  std::array<internal::BucketPairs, 2> source_pairs_;  // phase one, phase two
  std::vector<std::int8_t> source_in_region_;          // -1 unknown, else 0 or 1

  internal::HugePageVector<Entry> heap_;
  internal::HugePageVector<Node> nodes_;
  StateTable closed_;      // key -> smallest |T - t| expanded
  StateTable reach_memo_;  // reach key -> encoded reach
  std::vector<StateKey> walk_;
  std::map<std::array<std::uint64_t, 3>, bool> gaiting_known_;
  std::optional<internal::CoverageBound> coverage_;
  bool validate_at_pop_ = false;
  bool use_may_gait_ = false;  // see UseMayGait
  bool failed_alone_ = false;  // a gaiting step without a path even alone was found
  std::uint64_t expansions_ = 0;
  std::uint64_t peak_bytes_ = 0;
  bool out_of_expansions_ = false;
};

}  // namespace

SearchResult SearchManipulationGraph(const LazyMaps& maps, const SearchProblem& problem,
                                     const StopCondition& stop) {
  return Search(maps, problem, stop).Run();
}

struct internal::SearchHeuristic::Impl {
  StopCondition never;
  Search search;
  Impl(const LazyMaps& maps, const SearchProblem& problem) : search(maps, problem, never) {
    search.UseMayGait();
  }
};

internal::SearchHeuristic::SearchHeuristic(const LazyMaps& maps, const SearchProblem& problem)
    : impl_(std::make_unique<Impl>(maps, problem)) {}

internal::SearchHeuristic::~SearchHeuristic() = default;

double internal::SearchHeuristic::operator()(const GraphState& s) {
  return impl_->search.Heuristic(s);
}

}  // namespace microdex
