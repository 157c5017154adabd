#pragma once

// Test oracles for the manipulation-graph search, written from MODEL.md section 6
// alone: a brute-force Dijkstra over the explicitly enumerated graph (every finger
// named, no heuristic, no pruning, predicates straight from GraspModel) and a checker
// that re-validates every step of a plan.

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "planner/contact/grasp_model.h"
#include "planner/search/graph_search.h"
#include "planner/search/hand_model.h"
#include "planner/search/plan.h"

namespace microdex::test {

/// The optimum of the brute force: found or not, and its step counts.
struct BruteForceOptimum {
  bool found = false;
  StepCounts counts;
  double cost_um = 0;
};

/// Explicit graph of MODEL.md section 6 over named fingers.
class BruteForceGraph {
 public:
  using Reaches = std::function<bool(int finger, int sample, int t)>;
  /// Whether a gaiting step of `finger` attaching or detaching at `sample` at rotation
  /// index `t` with the other engaged samples `others` is allowed (empty: always).
  using Gaiting =
      std::function<bool(int finger, int sample, int t, const std::vector<int>& others)>;

  BruteForceGraph(const GraspModel& model, int fingers, RotationGrid grid, Reaches reaches = {},
                  Gaiting gaiting = {})
      : model_(model),
        n_(fingers),
        grid_(grid),
        reaches_(std::move(reaches)),
        gaiting_(std::move(gaiting)) {}

  /// Dijkstra from `starts` (empty: every named two-finger grasp in I_2 that the hand
  /// reaches at t = 0) to any node at t = T with >= 2 fingers, minimizing the cost and
  /// then the number of gaiting steps.
  BruteForceOptimum Solve(const std::vector<GraphState>& starts) {
    std::vector<GraphState> sources = starts;
    if (sources.empty()) {
      for (int fa = 0; fa < n_; ++fa) {
        for (int fb = fa + 1; fb < n_; ++fb) {
          for (int a = 0; a < S(); ++a) {
            for (int b = 0; b < S(); ++b) {
              if (a == b) continue;
              GraphState s;
              s.sample[fa] = a;
              s.sample[fb] = b;
              if (StartValid(s)) sources.push_back(s);
            }
          }
        }
      }
    }
    using Item = std::tuple<std::int64_t, int, std::uint64_t>;  // (cost key, gait, state)
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    std::unordered_map<std::uint64_t, std::pair<std::int64_t, int>> best;
    std::unordered_map<std::uint64_t, StepCounts> counts;
    for (const GraphState& s : sources) {
      const std::uint64_t key = Pack(s);
      best[key] = {0, 0};
      counts[key] = {};
      open.emplace(0, 0, key);
    }
    while (!open.empty()) {
      const auto [cost, gait, key] = open.top();
      open.pop();
      if (best[key] != std::make_pair(cost, gait)) continue;
      const GraphState s = Unpack(key);
      const StepCounts c = counts[key];
      if (s.t == grid_.goal_index && s.Engaged(n_) >= 2) {
        return {true, c, Cost(c)};
      }
      for (const auto& [next, step] : Successors(s)) {
        StepCounts nc = c;
        switch (step) {
          case kRoll:
            ++nc.roll;
            break;
          case kAdd:
            ++nc.add;
            break;
          case kReadd:
            ++nc.readd;
            break;
          case kRemove:
            ++nc.remove;
            break;
        }
        const std::int64_t next_cost = CostKey(nc);
        const int next_gait = nc.gaiting();
        const std::uint64_t next_key = Pack(next);
        const auto it = best.find(next_key);
        if (it != best.end() && it->second <= std::make_pair(next_cost, next_gait)) continue;
        best[next_key] = {next_cost, next_gait};
        counts[next_key] = nc;
        open.emplace(next_cost, next_gait, next_key);
      }
    }
    return {};
  }

  /// The nodes reachable from `starts` with their edges, and each node's least cost to
  /// a goal (infinity where none), by a backward Dijkstra over the explicit graph.
  struct CostsToGoal {
    std::vector<GraphState> nodes;
    std::vector<double> cost_to_goal;
    std::vector<std::vector<std::pair<int, double>>> edges;  // (node, step cost)
  };
  CostsToGoal SolveBackward(const std::vector<GraphState>& starts) {
    CostsToGoal out;
    std::unordered_map<std::uint64_t, int> index;
    const auto intern = [&](const GraphState& s) {
      const auto [it, inserted] = index.emplace(Pack(s), static_cast<int>(out.nodes.size()));
      if (inserted) {
        out.nodes.push_back(s);
        out.edges.emplace_back();
      }
      return it->second;
    };
    for (const GraphState& s : starts) intern(s);
    for (std::size_t i = 0; i < out.nodes.size(); ++i) {
      const GraphState s = out.nodes[i];
      if (s.t == grid_.goal_index && s.Engaged(n_) >= 2) continue;  // a goal ends paths
      for (const auto& [next, step] : Successors(s)) {
        const ModelParams& p = model_.params();
        const double cost = step == kRoll    ? model_.sampled().step_um()
                            : step == kAdd   ? p.cost_add_um
                            : step == kReadd ? p.cost_readd_um
                                             : p.cost_remove_um;
        const int j = intern(next);
        out.edges[i].emplace_back(j, cost);
      }
    }
    std::vector<std::vector<std::pair<int, double>>> into(out.nodes.size());
    for (std::size_t i = 0; i < out.nodes.size(); ++i) {
      for (const auto& [j, cost] : out.edges[i]) into[j].emplace_back(static_cast<int>(i), cost);
    }
    out.cost_to_goal.assign(out.nodes.size(), std::numeric_limits<double>::infinity());
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    for (std::size_t i = 0; i < out.nodes.size(); ++i) {
      const GraphState& s = out.nodes[i];
      if (s.t == grid_.goal_index && s.Engaged(n_) >= 2) {
        out.cost_to_goal[i] = 0;
        open.emplace(0.0, static_cast<int>(i));
      }
    }
    while (!open.empty()) {
      const auto [cost, j] = open.top();
      open.pop();
      if (cost > out.cost_to_goal[j]) continue;
      for (const auto& [i, step] : into[j]) {
        if (cost + step < out.cost_to_goal[i]) {
          out.cost_to_goal[i] = cost + step;
          open.emplace(cost + step, i);
        }
      }
    }
    return out;
  }

  /// Whether `s` (at t = 0) is an admissible named initial grasp.
  bool StartValid(const GraphState& s) {
    const std::vector<int> set = Engaged(s);
    return Admissible(set) && model_.InI(set) && AllReach(s);
  }

 private:
  enum Step { kRoll, kAdd, kReadd, kRemove };

  int S() const { return model_.samples(); }
  double Cost(const StepCounts& c) const {
    const ModelParams& p = model_.params();
    return model_.sampled().step_um() * c.roll + p.cost_add_um * c.add + p.cost_readd_um * c.readd +
           p.cost_remove_um * c.remove;
  }
  // Costs to 1e-6 um: values that are equal in exact arithmetic share a key.
  std::int64_t CostKey(const StepCounts& c) const { return std::llround(Cost(c) * 1e6); }

  std::uint64_t Pack(const GraphState& s) const {
    std::uint64_t key = static_cast<std::uint32_t>(s.t - grid_.t_min);
    for (int f = 0; f < n_; ++f)
      key = key * (S() + 1) + static_cast<std::uint64_t>(s.sample[f] + 1);
    return key * (n_ + 1) + static_cast<std::uint64_t>(s.last_removed + 1);
  }
  GraphState Unpack(std::uint64_t key) const {
    GraphState s;
    s.last_removed = static_cast<int>(key % (n_ + 1)) - 1;
    key /= n_ + 1;
    for (int f = n_ - 1; f >= 0; --f) {
      s.sample[f] = static_cast<int>(key % (S() + 1)) - 1;
      key /= S() + 1;
    }
    s.t = static_cast<int>(key) + grid_.t_min;
    return s;
  }

  std::vector<int> Engaged(const GraphState& s) const {
    std::vector<int> set;
    for (int f = 0; f < n_; ++f) {
      if (s.sample[f] >= 0) set.push_back(s.sample[f]);
    }
    return set;
  }
  bool Admissible(const std::vector<int>& set) const {
    for (std::size_t i = 0; i < set.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (set[i] == set[j]) return false;
      }
    }
    return true;
  }
  bool AllReach(const GraphState& s) const {
    for (int f = 0; f < n_; ++f) {
      if (s.sample[f] >= 0 && reaches_ && !reaches_(f, s.sample[f], s.t)) return false;
    }
    return true;
  }
  bool InM(const std::vector<int>& set) {
    const auto key = Sorted(set);
    const auto it = m_.find(key);
    if (it != m_.end()) return it->second;
    return m_[key] = model_.InM(set);
  }
  bool InD(const std::vector<int>& set, int removed) {
    auto key = Sorted(set);
    key.push_back(set[removed]);
    const auto it = d_.find(key);
    if (it != d_.end()) return it->second;
    return d_[key] = model_.InD(set, removed);
  }
  static std::vector<int> Sorted(std::vector<int> set) {
    std::sort(set.begin(), set.end());
    return set;
  }

  std::vector<std::pair<GraphState, Step>> Successors(const GraphState& s) {
    std::vector<std::pair<GraphState, Step>> out;
    const std::vector<int> set = Engaged(s);
    const int k = static_cast<int>(set.size());
    // Rolling: every engaged finger moves by -dir with t + dir.
    for (int dir : {1, -1}) {
      GraphState r = s;
      r.t += dir;
      r.last_removed = -1;
      if (r.t < grid_.t_min || r.t > grid_.t_max) continue;
      for (int f = 0; f < n_; ++f) {
        if (r.sample[f] >= 0) r.sample[f] = ((r.sample[f] - dir) % S() + S()) % S();
      }
      if (InM(Engaged(r)) && AllReach(r)) out.emplace_back(r, kRoll);
    }
    // Adding a free finger at any sample.
    for (int f = 0; f < n_; ++f) {
      if (s.sample[f] >= 0) continue;
      for (int j = 0; j < S(); ++j) {
        std::vector<int> bigger = set;
        bigger.push_back(j);
        if (!Admissible(bigger) || !InM(bigger)) continue;
        if (reaches_ && !reaches_(f, j, s.t)) continue;
        if (gaiting_ && !gaiting_(f, j, s.t, set)) continue;
        GraphState a = s;
        a.sample[f] = j;
        a.last_removed = -1;
        out.emplace_back(a, f == s.last_removed ? kReadd : kAdd);
      }
    }
    // Removing an engaged finger.
    for (int f = 0, i = 0; f < n_; ++f) {
      if (s.sample[f] < 0) continue;
      const int index = i++;
      if (k < 2 || !InD(set, index)) continue;
      std::vector<int> rest;
      for (int g = 0; g < n_; ++g) {
        if (g != f && s.sample[g] >= 0) rest.push_back(s.sample[g]);
      }
      if (gaiting_ && !gaiting_(f, s.sample[f], s.t, rest)) continue;
      GraphState r = s;
      r.sample[f] = -1;
      r.last_removed = f;
      out.emplace_back(r, kRemove);
    }
    return out;
  }

  const GraspModel& model_;
  int n_;
  RotationGrid grid_;
  Reaches reaches_;
  Gaiting gaiting_;
  std::map<std::vector<int>, bool> m_, d_;
};

/// Re-checks every step of `plan` against GraspModel and the rolling rule (MODEL.md
/// section 6) and its totals; returns an empty string when all holds, else the first
/// violation.
inline std::string CheckPlan(const Plan& plan, const GraspModel& model, const HandModel& hand,
                             const RotationGrid& grid) {
  const SampledContour& sampled = model.sampled();
  const ModelParams& p = model.params();
  const int n = hand.fingers();
  const int S = sampled.size();
  const double d = sampled.step_um();
  const auto state_of = [&](const PlanStep& step) {
    GraphState s;
    s.t = step.rotation_index;
    for (const PlanContact& c : step.contacts) s.sample[c.finger] = c.sample;
    return s;
  };
  const auto engaged = [&](const GraphState& s) {
    std::vector<int> set;
    for (int f = 0; f < n; ++f) {
      if (s.sample[f] >= 0) set.push_back(s.sample[f]);
    }
    return set;
  };
  const auto where = [](std::size_t i) { return "step " + std::to_string(i) + ": "; };
  if (plan.steps.empty()) return "no steps";
  StepCounts counts;
  double cost = 0;
  int last_removed = -1;
  GraphState before;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const PlanStep& step = plan.steps[i];
    const GraphState s = state_of(step);
    const std::vector<int> set = engaged(s);
    const double theta = s.t * grid.dtheta_rad;
    for (const PlanContact& c : step.contacts) {
      if (sampled.sample(c.sample).vertex)
        return where(i) + "vertex sample " + std::to_string(c.sample);
      if (std::abs(c.s_um - sampled.sample(c.sample).s_um) > 1e-9) return where(i) + "wrong s_um";
      if (!hand.Reaches(c.finger, sampled.sample(c.sample).centre_um, theta)) {
        return where(i) + "finger " + std::to_string(c.finger) + " outside its region";
      }
      const Vec2 world = hand.ToWorld(sampled.sample(c.sample).centre_um, theta);
      if (!step.fingers_world_um[c.finger] ||
          std::abs(step.fingers_world_um[c.finger]->x - world.x) > 1e-9 ||
          std::abs(step.fingers_world_um[c.finger]->y - world.y) > 1e-9) {
        return where(i) + "wrong world position";
      }
    }
    if (std::abs(step.rotation_deg - theta * 180 / 3.14159265358979323846) > 1e-9) {
      return where(i) + "wrong rotation_deg";
    }
    double step_cost = 0;
    if (i == 0) {
      if (step.action != StepAction::kStart || s.t != 0) return where(i) + "not a start at t = 0";
      if (!model.InI(set)) return where(i) + "start not in I_k";
    } else if (step.action == StepAction::kRoll) {
      const int dir = s.t - before.t;
      if (dir != 1 && dir != -1) return where(i) + "roll changes t by " + std::to_string(dir);
      for (int f = 0; f < n; ++f) {
        const int expected = before.sample[f] < 0 ? -1 : ((before.sample[f] - dir) % S + S) % S;
        if (s.sample[f] != expected) return where(i) + "breaks the rolling rule";
      }
      if (!model.InM(set)) return where(i) + "rolled set not in M_k";
      step_cost = d;
      ++counts.roll;
      last_removed = -1;
    } else if (step.action == StepAction::kAdd) {
      const int f = step.finger;
      if (s.t != before.t || before.sample[f] >= 0 || s.sample[f] < 0) return where(i) + "bad add";
      for (int g = 0; g < n; ++g) {
        if (g != f && s.sample[g] != before.sample[g]) return where(i) + "add moves another finger";
      }
      if (!model.InM(set)) return where(i) + "added set not in M_k";
      const bool readd = f == last_removed;
      step_cost = readd ? p.cost_readd_um : p.cost_add_um;
      ++(readd ? counts.readd : counts.add);
      last_removed = -1;
    } else if (step.action == StepAction::kRemove) {
      const int f = step.finger;
      if (s.t != before.t || before.sample[f] < 0 || s.sample[f] >= 0)
        return where(i) + "bad remove";
      const std::vector<int> old = engaged(before);
      const int removed =
          static_cast<int>(std::find(old.begin(), old.end(), before.sample[f]) - old.begin());
      if (!model.InD(old, removed)) return where(i) + "removal not in D_k";
      step_cost = p.cost_remove_um;
      ++counts.remove;
      last_removed = f;
    } else {
      return where(i) + "a start after the first step";
    }
    if (std::abs(step.cost_um - step_cost) > 1e-9) return where(i) + "wrong step cost";
    cost += step_cost;
    before = s;
  }
  if (before.t != grid.goal_index || engaged(before).size() < 2) return "does not end at the goal";
  if (counts.roll != plan.roll_steps || counts.add != plan.add_steps ||
      counts.readd != plan.readd_steps || counts.remove != plan.remove_steps ||
      counts.gaiting() != plan.gaiting_steps) {
    return "wrong step counts";
  }
  if (std::abs(cost - plan.cost_um) > 1e-9 * std::max(1.0, cost)) return "wrong total cost";
  return "";
}

}  // namespace microdex::test
