#include "planner/search/graph_search.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/io/builtin_objects.h"
#include "planner/maps/lazy_maps.h"
#include "planner/search/hand_model.h"
#include "planner/search/initial_grasp.h"
#include "tests/planner/search/search_oracles.h"
#include "tests/support/random_contacts.h"

namespace microdex {
namespace {

// Small graphs (20 to 40 samples, a rotation step of 0.5 to 1 rad) on which the brute
// force enumerates everything in well under a second.
struct Config {
  std::string object;
  int samples;
  double radius_um;
  double mu;
  double pull_off_uN;
};

const Config kStickyPolygon{"polygon", 24, 20.0, 0.26, 1.5};
const Config kPolygon{"polygon", 36, 8.0, 0.26, 0.0};
const Config kSquare{"square200", 32, 25.0, 0.3, 0.0};
const Config kEllipse{"ellipse", 30, 10.0, 0.5, 0.0};

struct SmallCase {
  std::shared_ptr<const GraspModel> model;
  std::unique_ptr<LazyMaps> maps;
};

SmallCase MakeCase(const Config& config, double readd_um = 8.0, int fingers = 3) {
  ModelParams params = BuiltinScenarioParams(config.object);
  params.radius_um = config.radius_um;
  params.mu = config.mu;
  params.pull_off_uN = config.pull_off_uN;
  params.cost_readd_um = readd_um;
  params.fingers = fingers;
  SmallCase c;
  c.model = test::ModelWithSamples(BuiltinObject(config.object), params, config.samples);
  c.maps = std::make_unique<LazyMaps>(c.model);
  return c;
}

std::string Describe(const Config& config, double deg) {
  return config.object + " S=" + std::to_string(config.samples) +
         " pull-off=" + std::to_string(config.pull_off_uN) + " " + std::to_string(deg) + " deg";
}

RotationGrid GridFor(const GraspModel& model, double deg) {
  return MakeRotationGrid(model.sampled().step_um(), model.sampled().radius_um(), deg);
}

SearchProblem Problem(const GraspModel& model, double deg, bool canonical) {
  SearchProblem problem;
  problem.grid = GridFor(model, deg);
  problem.fingers = model.params().fingers;
  problem.canonical = canonical;
  return problem;
}

// Expects the search and the brute force to agree exactly: both find a plan or
// neither, with the same step counts (hence the same cost and gaiting steps).
void ExpectSameOptimum(const SearchResult& result, const test::BruteForceOptimum& brute,
                       const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(result.status == PlanStatus::kFound, brute.found) << ToString(result.status);
  if (!brute.found) return;
  EXPECT_EQ(result.counts.roll, brute.counts.roll);
  EXPECT_EQ(result.counts.add, brute.counts.add);
  EXPECT_EQ(result.counts.readd, brute.counts.readd);
  EXPECT_EQ(result.counts.remove, brute.counts.remove);
}

// Verifies A* equals a brute-force Dijkstra over the same graph for the best start,
// with canonical (finger-folding) and named states, sticky and not, polygon and curve.
TEST(GraphSearchTest, BestStartCostEqualsBruteForceDijkstra) {
  int with_gaiting = 0;
  for (const Config& config : {kStickyPolygon, kPolygon, kSquare, kEllipse}) {
    const SmallCase c = MakeCase(config);
    for (double deg : {90.0, 206.0, -135.0}) {
      test::BruteForceGraph brute(*c.model, 3, GridFor(*c.model, deg));
      const test::BruteForceOptimum optimum = brute.Solve({});
      with_gaiting += optimum.found && optimum.counts.gaiting() > 0;
      for (bool canonical : {true, false}) {
        const SearchResult result =
            SearchManipulationGraph(*c.maps, Problem(*c.model, deg, canonical), StopCondition());
        ExpectSameOptimum(result, optimum,
                          Describe(config, deg) + " canonical " + std::to_string(canonical));
      }
    }
  }
  EXPECT_GE(with_gaiting, 3);
}

// Verifies the equality for explicit starts, most of which need gaiting.
TEST(GraphSearchTest, ExplicitStartCostEqualsBruteForceDijkstra) {
  int compared = 0, with_gaiting = 0;
  for (const Config& config : {kStickyPolygon, kPolygon}) {
    const SmallCase c = MakeCase(config);
    const double deg = 206.0;
    test::BruteForceGraph brute(*c.model, 3, GridFor(*c.model, deg));
    std::mt19937_64 rng(7);
    for (int attempt = 0, tried = 0; attempt < 2000 && tried < 6; ++attempt) {
      const std::vector<int> set = test::RandomAdmissibleSet(*c.model, 2, rng);
      if (set.empty()) continue;
      GraphState start;
      start.sample[0] = set[0];
      start.sample[2] = set[1];
      if (!brute.StartValid(start)) continue;
      ++tried;
      const test::BruteForceOptimum optimum = brute.Solve({start});
      for (bool canonical : {true, false}) {
        SearchProblem problem = Problem(*c.model, deg, canonical);
        problem.starts = {start};
        ExpectSameOptimum(SearchManipulationGraph(*c.maps, problem, StopCondition()), optimum,
                          Describe(config, deg) + " start {" + std::to_string(set[0]) + ", " +
                              std::to_string(set[1]) + "}");
      }
      ++compared;
      with_gaiting += optimum.found && optimum.counts.gaiting() > 0;
    }
  }
  EXPECT_EQ(compared, 12);
  EXPECT_GE(with_gaiting, 6);
}

// Verifies the equality when re-adding costs more than adding another finger (the
// canonical search must then add a finger other than the last removed one).
TEST(GraphSearchTest, CostEqualsBruteForceWhenReaddIsDearerThanAdd) {
  const SmallCase c = MakeCase(kStickyPolygon, /*readd_um=*/200.0);
  for (double deg : {206.0, -135.0}) {
    test::BruteForceGraph brute(*c.model, 3, GridFor(*c.model, deg));
    const test::BruteForceOptimum optimum = brute.Solve({});
    EXPECT_GT(optimum.counts.add, 0);
    ExpectSameOptimum(
        SearchManipulationGraph(*c.maps, Problem(*c.model, deg, true), StopCondition()), optimum,
        std::to_string(deg) + " deg");
  }
}

// Verifies the equality with a hand whose travel regions make finger names matter.
TEST(GraphSearchTest, CostEqualsBruteForceWithTravelRegions) {
  for (const Config& config : {kStickyPolygon, kPolygon}) {
    const SmallCase c = MakeCase(config);
    const SampledContour& sampled = c.model->sampled();
    HandSpec spec;
    spec.preset = "triangular";
    const HandModel hand(spec, 3, sampled.contour(), sampled.radius_um(), {});
    for (double deg : {90.0, 206.0}) {
      const RotationGrid grid = GridFor(*c.model, deg);
      const auto reaches = [&](int f, int j, int t) {
        return hand.Reaches(f, sampled.sample(j).centre_um, t * grid.dtheta_rad);
      };
      test::BruteForceGraph brute(*c.model, 3, grid, reaches);
      SearchProblem problem = Problem(*c.model, deg, true);
      problem.hooks.reaches = reaches;
      ExpectSameOptimum(SearchManipulationGraph(*c.maps, problem, StopCondition()), brute.Solve({}),
                        Describe(config, deg));
    }
  }
}

// Verifies that gaiting edges without a path are left out (validated lazily) and
// that the result still equals the brute force over the graph without them.
TEST(GraphSearchTest, EdgesWithoutGaitingPathAreNotTaken) {
  // No gaiting path attaches to or detaches from a sample divisible by three.
  const auto allowed = [](int sample) { return sample % 3 != 0; };
  int with_gaiting = 0;
  for (const Config& config : {kStickyPolygon, kPolygon}) {
    const SmallCase c = MakeCase(config);
    for (double deg : {206.0, -135.0}) {
      test::BruteForceGraph brute(
          *c.model, 3, GridFor(*c.model, deg), {},
          [&](int, int sample, int, const std::vector<int>&) { return allowed(sample); });
      const test::BruteForceOptimum optimum = brute.Solve({});
      with_gaiting += optimum.found && optimum.counts.gaiting() > 0;
      SearchProblem problem = Problem(*c.model, deg, true);
      problem.hooks.gaiting = [&](int finger, const GraphState& from, const GraphState& to) {
        return allowed(to.sample[finger] >= 0 ? to.sample[finger] : from.sample[finger]);
      };
      const SearchResult result = SearchManipulationGraph(*c.maps, problem, StopCondition());
      ExpectSameOptimum(result, optimum, Describe(config, deg));
      for (std::size_t i = 1; i < result.steps.size(); ++i) {
        const GraphStep& step = result.steps[i];
        if (step.action == StepAction::kAdd) EXPECT_TRUE(allowed(step.state.sample[step.finger]));
        if (step.action == StepAction::kRemove) {
          EXPECT_TRUE(allowed(result.steps[i - 1].state.sample[step.finger]));
        }
      }
    }
  }
  EXPECT_GE(with_gaiting, 2);
}

// Verifies the equality with four fingers, where several fingers may be free at once.
TEST(GraphSearchTest, CostEqualsBruteForceWithFourFingers) {
  int two_adds = 0;
  for (const Config& config :
       {Config{"polygon", 20, 15.0, 0.26, 1.5}, Config{"polygon", 24, 8.0, 0.26, 0.0}}) {
    const SmallCase c = MakeCase(config, 8.0, /*fingers=*/4);
    test::BruteForceGraph brute(*c.model, 4, GridFor(*c.model, -206.0));
    const test::BruteForceOptimum optimum = brute.Solve({});
    two_adds += optimum.counts.add >= 2;
    for (bool canonical : {true, false}) {
      ExpectSameOptimum(
          SearchManipulationGraph(*c.maps, Problem(*c.model, -206.0, canonical), StopCondition()),
          optimum, Describe(config, -206.0) + " canonical " + std::to_string(canonical));
    }
  }
  EXPECT_GT(two_adds, 0);
}

TEST(GraphSearchTest, TwoFingersWithoutRollingPathProveNoPath) {
  const SmallCase c = MakeCase(kPolygon, 8.0, /*fingers=*/2);
  const RotationGrid grid = GridFor(*c.model, 720.0);
  test::BruteForceGraph brute(*c.model, 2, grid);
  ASSERT_FALSE(brute.Solve({}).found);
  SearchProblem problem = Problem(*c.model, 720.0, true);
  problem.fingers = 2;
  EXPECT_EQ(SearchManipulationGraph(*c.maps, problem, StopCondition()).status, PlanStatus::kNoPath);
}

TEST(GraphSearchTest, ExpansionBudgetEndsInTimeout) {
  const SmallCase c = MakeCase(kPolygon);
  SearchProblem problem = Problem(*c.model, 300.0, true);
  problem.max_expansions = 3;
  const SearchResult result = SearchManipulationGraph(*c.maps, problem, StopCondition());
  EXPECT_EQ(result.status, PlanStatus::kTimeout);
  EXPECT_EQ(result.stop_reason, "expansions");
  EXPECT_EQ(result.expansions, 3u);
}

TEST(GraphSearchTest, CancellationEndsInCancelled) {
  const SmallCase c = MakeCase({"polygon", 120, 5.0, 0.26, 0.0});
  std::atomic<bool> cancelled{true};
  const StopCondition stop(StopCondition::Clock::time_point::max(), &cancelled);
  const SearchResult result =
      SearchManipulationGraph(*c.maps, Problem(*c.model, 300.0, false), stop);
  EXPECT_EQ(result.status, PlanStatus::kCancelled);
}

TEST(GraphSearchTest, PassedDeadlineEndsInTimeout) {
  const SmallCase c = MakeCase({"polygon", 120, 5.0, 0.26, 0.0});
  const SearchResult result =
      SearchManipulationGraph(*c.maps, Problem(*c.model, 300.0, false), StopCondition::After(-1.0));
  EXPECT_EQ(result.status, PlanStatus::kTimeout);
  EXPECT_EQ(result.stop_reason, "time");
}

TEST(GraphSearchTest, ZeroRotationIsReachedAtTheStart) {
  const SmallCase c = MakeCase(kStickyPolygon);
  const SearchResult result =
      SearchManipulationGraph(*c.maps, Problem(*c.model, 0.0, true), StopCondition());
  ASSERT_EQ(result.status, PlanStatus::kFound);
  ASSERT_EQ(result.steps.size(), 1u);
  EXPECT_EQ(result.counts, StepCounts{});
}

TEST(RotationGridTest, GoalIndexRoundsHalvesAwayFromZero) {
  // dtheta = 1 / 2 rad; 1.25 steps -> 1, 2.5 steps -> 3, -2.5 steps -> -3.
  const double step_deg = 0.5 * 180 / std::numbers::pi;
  EXPECT_EQ(MakeRotationGrid(1.0, 2.0, 1.25 * step_deg).goal_index, 1);
  EXPECT_EQ(MakeRotationGrid(1.0, 2.0, 2.5 * step_deg).goal_index, 3);
  EXPECT_EQ(MakeRotationGrid(1.0, 2.0, -2.5 * step_deg).goal_index, -3);
}

TEST(RotationGridTest, BoundsExtendOneTurnBeyondStartAndGoal) {
  // W = ceil(2 pi / 0.5) = 13.
  const RotationGrid grid = MakeRotationGrid(1.0, 2.0, -90.0);
  EXPECT_EQ(grid.goal_index, -3);
  EXPECT_EQ(grid.t_min, -3 - 13);
  EXPECT_EQ(grid.t_max, 13);
}

TEST(RotationGridTest, RotationThatIsNotANumberIsRejected) {
  try {
    MakeRotationGrid(1.0, 5.0, std::nan(""));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "rotate_deg must be a finite number, got nan");
  }
  EXPECT_THROW(MakeRotationGrid(1.0, 5.0, INFINITY), std::invalid_argument);
}

TEST(RotationGridTest, HugeRotationIsRejectedWithItsValue) {
  try {
    MakeRotationGrid(1.0, 5.0, 1e12);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rotate_deg 1e+12 needs "), std::string::npos) << e.what();
  }
}


// Hands with travel regions on the small polygons (sticky and non-sticky), for the
// random-start and heuristic tests.
struct HandCase {
  Config config;
  const char* hand;
};
const HandCase kHandCases[] = {
    {kStickyPolygon, "rectangular"}, {kStickyPolygon, "triangular"}, {kPolygon, "triangular"}};

// A gaiting answer that depends on the finger, the sample and the rotation and on the
// other fingers (an engaged sample next to the moved one blocks it), with `may_gait`
// the alone part: a strict necessary condition, as the planner's is. Alone, a fixed
// pseudo-random quarter of the (finger, sample, t) have no path, and so has a quarter
// of each finger's rolling lines (j + t constant modulo S) as a whole: there a finger
// can never be removed, the dead ends that may_gait proves.
struct SyntheticGaiting {
  static bool Quarter(std::uint64_t key) {
    key ^= key >> 13;
    key *= 0x9E3779B97F4A7C15ull;
    return (key >> 62) == 0;
  }
  int samples;
  bool Alone(int finger, int sample, int t) const {
    const int line = ((sample + t) % samples + samples) % samples;
    return !Quarter(std::uint64_t{7919} * finger + std::uint64_t{104729} * line) &&
           !Quarter(std::uint64_t{7919} * finger + std::uint64_t{104729} * sample +
                    std::uint64_t{1299709} * (t + 1000));
  }
  static bool WithOthers(int sample, const std::vector<int>& others, int samples) {
    for (int o : others) {
      const int gap = std::abs(o - sample);
      if (std::min(gap, samples - gap) == 1) return false;
    }
    return true;
  }
  test::BruteForceGraph::Gaiting Oracle() const {
    return [*this](int f, int j, int t, const std::vector<int>& others) {
      return Alone(f, j, t) && WithOthers(j, others, samples);
    };
  }
  void Install(SearchHooks& hooks) const {
    hooks.may_gait = [*this](int f, int j, int t) { return Alone(f, j, t); };
    hooks.gaiting = [*this](int f, const GraphState& from, const GraphState& to) {
      const bool add = to.sample[f] >= 0;
      const GraphState& rest = add ? from : to;
      std::vector<int> others;
      for (int g = 0; g < kMaxPlanFingers; ++g) {
        if (g != f && rest.sample[g] >= 0) others.push_back(rest.sample[g]);
      }
      const int j = add ? to.sample[f] : from.sample[f];
      return Alone(f, j, to.t) && WithOthers(j, others, samples);
    };
  }
};

// Holds A* against the brute force from the random two-finger starts of seeds 0-11
// with each hand case (three fingers, 180 degrees), with SyntheticGaiting or with every
// gaiting step allowed; counts the optima that need gaiting and the starts without a path.
void CompareRandomStarts(bool synthetic_gaiting, int& with_gaiting, int& without_path) {
  for (const HandCase& hand_case : kHandCases) {
    const SmallCase c = MakeCase(hand_case.config);
    const SampledContour& sampled = c.model->sampled();
    HandSpec spec;
    spec.preset = hand_case.hand;
    const HandModel hand(spec, 3, sampled.contour(), sampled.radius_um(), {});
    const RotationGrid grid = GridFor(*c.model, 180.0);
    const auto reaches = [&](int f, int j, int t) {
      return hand.Reaches(f, sampled.sample(j).centre_um, t * grid.dtheta_rad);
    };
    const SyntheticGaiting synthetic{sampled.size()};
    const SyntheticGaiting* gaiting = synthetic_gaiting ? &synthetic : nullptr;
    for (std::uint64_t seed = 0; seed < 12; ++seed) {
      const std::optional<GraphState> start = DrawRandomStart(*c.maps, hand, seed);
      if (!start) continue;
      test::BruteForceGraph brute(*c.model, 3, grid, reaches,
                                  gaiting ? gaiting->Oracle() : test::BruteForceGraph::Gaiting{});
      const test::BruteForceOptimum optimum = brute.Solve({*start});
      with_gaiting += optimum.found && optimum.counts.gaiting() > 0;
      without_path += !optimum.found;
      SearchProblem problem = Problem(*c.model, 180.0, false);
      problem.hooks.reaches = reaches;
      if (gaiting) gaiting->Install(problem.hooks);
      problem.starts = {*start};
      ExpectSameOptimum(SearchManipulationGraph(*c.maps, problem, StopCondition()), optimum,
                        Describe(hand_case.config, 180.0) + " " + hand_case.hand + " seed " +
                            std::to_string(seed));
    }
  }
}

// Verifies A* against the brute force from random two-finger starts with hands whose
// travel regions force gaiting (sticky and not, three fingers, 180 degrees): the
// starts the paper's study draws, where the search needs its coverage bound most.
TEST(GraphSearchTest, RandomStartsWithTravelRegionsEqualBruteForce) {
  int with_gaiting = 0, without_path = 0;
  CompareRandomStarts(false, with_gaiting, without_path);
  EXPECT_GE(with_gaiting, 5);
  EXPECT_GE(without_path + with_gaiting, 5);
}

// Verifies A* against the brute force from random starts with travel regions and
// gaiting paths that fail alone (proven at once through may_gait: dead ends, left-out
// adds) and next to other fingers (found by the lazy checks).
TEST(GraphSearchTest, RandomStartsWithGaitingFailuresEqualBruteForce) {
  int with_gaiting = 0, without_path = 0;
  CompareRandomStarts(true, with_gaiting, without_path);
  EXPECT_GE(with_gaiting, 3);
  EXPECT_GE(without_path, 3);
}



// Counts of HeuristicChecks.
struct HeuristicTally {
  int finite_checked = 0;  // nodes with a path, checked for admissibility and consistency
  int proven_dead = 0;     // nodes the heuristic proves dead (infinite)
  int dead = 0;            // nodes without a path that it does not prove dead
  int dead_by_may_gait = 0;  // proven dead only with SearchHooks::may_gait
};

// Holds the heuristic against exact costs-to-go from a backward Dijkstra over every
// node reachable from every named initial grasp.
void CheckHeuristic(const SmallCase& c, int fingers, double deg,
                    const test::BruteForceGraph::Reaches& reaches, HeuristicTally& tally,
                    const SyntheticGaiting* gaiting = nullptr) {
  const SampledContour& sampled = c.model->sampled();
  const RotationGrid grid = GridFor(*c.model, deg);
  test::BruteForceGraph brute(*c.model, fingers, grid, reaches,
                              gaiting ? gaiting->Oracle() : test::BruteForceGraph::Gaiting{});
  std::vector<GraphState> starts;
  for (int a = 0; a < sampled.size(); ++a) {
    for (int b = 0; b < sampled.size(); ++b) {
      for (int fa = 0; fa < fingers; ++fa) {
        for (int fb = fa + 1; fb < fingers; ++fb) {
          GraphState s;
          s.sample[fa] = a;
          s.sample[fb] = b;
          if (a != b && brute.StartValid(s)) starts.push_back(s);
        }
      }
    }
  }
  const test::BruteForceGraph::CostsToGoal graph = brute.SolveBackward(starts);
  SearchProblem problem = Problem(*c.model, deg, false);
  problem.fingers = fingers;
  problem.hooks.reaches = reaches;
  internal::SearchHeuristic without_may_gait(*c.maps, problem);
  if (gaiting) gaiting->Install(problem.hooks);
  internal::SearchHeuristic heuristic(*c.maps, problem);
  std::vector<double> h(graph.nodes.size());
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
    h[i] = heuristic(graph.nodes[i]);
    tally.dead_by_may_gait += std::isinf(h[i]) && !std::isinf(without_may_gait(graph.nodes[i]));
  }
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
    const double exact = graph.cost_to_goal[i];
    if (std::isinf(h[i])) {
      ++tally.proven_dead;
      EXPECT_TRUE(std::isinf(exact)) << "node " << i << " has a path of cost " << exact;
      continue;
    }
    if (std::isinf(exact)) {
      ++tally.dead;
      continue;
    }
    ++tally.finite_checked;
    EXPECT_LE(h[i], exact + 1e-9 * exact) << "node " << i;
    for (const auto& [j, cost] : graph.edges[i]) {
      EXPECT_LE(h[i], cost + h[j] + 1e-9 * (cost + h[j])) << "edge " << i << " -> " << j;
    }
  }
}

// Verifies the heuristic against exact costs-to-go: never above the cost to the goal,
// consistent on every edge (h(n) <= c(n, n') + h(n')), and infinite only at nodes from
// which no path reaches the goal; with travel regions (three fingers) and without any
// gaiting step possible (two fingers), where dead ends abound.
TEST(GraphSearchTest, HeuristicIsAdmissibleConsistentAndInfiniteOnlyAtDeadEnds) {
  HeuristicTally tally;
  for (const HandCase& hand_case : kHandCases) {
    const SmallCase c = MakeCase(hand_case.config);
    const SampledContour& sampled = c.model->sampled();
    HandSpec spec;
    spec.preset = hand_case.hand;
    const HandModel hand(spec, 3, sampled.contour(), sampled.radius_um(), {});
    for (double deg : {180.0, -135.0}) {
      SCOPED_TRACE(Describe(hand_case.config, deg) + " " + hand_case.hand);
      const double dtheta = GridFor(*c.model, deg).dtheta_rad;
      CheckHeuristic(c, 3, deg, [&, dtheta](int f, int j, int t) {
        return hand.Reaches(f, sampled.sample(j).centre_um, t * dtheta);
      }, tally);
    }
    // The default hand: the bound folds the finger names.
    SCOPED_TRACE(Describe(hand_case.config, 180.0) + " default hand");
    CheckHeuristic(c, 3, 180.0, {}, tally);
  }
  HeuristicTally gaiting_tally;
  for (const HandCase& hand_case : kHandCases) {
    const SmallCase c = MakeCase(hand_case.config);
    const SampledContour& sampled = c.model->sampled();
    HandSpec spec;
    spec.preset = hand_case.hand;
    const HandModel hand(spec, 3, sampled.contour(), sampled.radius_um(), {});
    const SyntheticGaiting gaiting{sampled.size()};
    SCOPED_TRACE(Describe(hand_case.config, 180.0) + " " + hand_case.hand + " with gaiting");
    const double dtheta = GridFor(*c.model, 180.0).dtheta_rad;
    CheckHeuristic(c, 3, 180.0, [&, dtheta](int f, int j, int t) {
      return hand.Reaches(f, sampled.sample(j).centre_um, t * dtheta);
    }, gaiting_tally, &gaiting);
  }
  EXPECT_GT(gaiting_tally.finite_checked, 1000);
  EXPECT_GT(gaiting_tally.proven_dead, 0);
  RecordProperty("dead_by_may_gait", gaiting_tally.dead_by_may_gait);
  for (const Config& config : {kPolygon, kStickyPolygon}) {
    SCOPED_TRACE(Describe(config, 360.0) + " two fingers");
    CheckHeuristic(MakeCase(config, 8.0, /*fingers=*/2), 2, 360.0, {}, tally);
  }
  EXPECT_GT(tally.finite_checked, 1000);
  EXPECT_GT(tally.proven_dead, 0);
  RecordProperty("finite_checked", tally.finite_checked);
  RecordProperty("proven_dead", tally.proven_dead);
  RecordProperty("dead_not_proven", tally.dead);
}

}  // namespace
}  // namespace microdex
