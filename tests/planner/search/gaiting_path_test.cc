#include "planner/search/gaiting_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/io/builtin_objects.h"

namespace microdex {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadius = 5.0;

ModelParams Params() {
  ModelParams params;
  params.radius_um = kRadius;
  params.step_um = 1.0;
  return params;
}

// A 40 um square about the origin: 160 samples, sample j at abscissa j from (-20, -20).
SampledContour Square() {
  return SampledContour(
      Contour::Make(
          {"square", ContourKind::kPolygon, {{-20, -20}, {20, -20}, {20, 20}, {-20, 20}}}),
      Params());
}

HandModel DefaultHand(const SampledContour& sampled, Vec2 position = {}) {
  return HandModel(HandSpec{}, 3, sampled.contour(), kRadius, position);
}

HandModel CustomHand(const SampledContour& sampled, FingerBase base) {
  HandSpec spec;
  spec.preset = "custom";
  spec.bases = {base};
  return HandModel(spec, 1, sampled.contour(), kRadius, {});
}

// Checks every point of the path at 0.02 um spacing against MODEL.md section 7,
// skipping the first and last segment when they are detach/attach segments.
void ExpectCollisionFree(const std::vector<Vec2>& world, const SampledContour& sampled,
                         const HandModel& hand, int finger, double theta, bool first_exempt,
                         bool last_exempt, const std::vector<Vec2>& others, double clearance) {
  const Contour& contour = sampled.contour();
  for (std::size_t i = 1; i < world.size(); ++i) {
    const bool exempt = (i == 1 && first_exempt) || (i + 1 == world.size() && last_exempt);
    const Vec2 a = world[i - 1], b = world[i];
    const int pieces = static_cast<int>(std::ceil(Norm(b - a) / 0.02)) + 1;
    for (int k = 0; k <= pieces; ++k) {
      const Vec2 w = a + (static_cast<double>(k) / pieces) * (b - a);
      ASSERT_TRUE(hand.ReachesWorld(finger, w)) << "segment " << i;
      const Vec2 q = hand.ToObject(w, theta);
      ASSERT_FALSE(contour.Contains(q)) << "segment " << i;
      const double object_limit = exempt ? kRadius * (1 - 1e-6) : kRadius + clearance - 1e-9;
      ASSERT_GE(contour.DistanceTo(q), object_limit) << "segment " << i << " piece " << k;
      for (Vec2 o : others) {
        const double finger_limit =
            exempt ? 2 * kRadius * (1 - 1e-9) : 2 * kRadius + clearance - 1e-9;
        ASSERT_GE(Norm(q - o), finger_limit) << "segment " << i;
      }
    }
  }
}

// A brute-force Dijkstra (O(V^2), no heap, no heuristic) over the same graph as the
// planner's grid: the links of both ends and the 8-connected free nodes.
double DijkstraLength(const internal::GaitingSpace& space, Vec2 a, Vec2 b) {
  const int n = space.side(), nodes = n * n;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(nodes, inf);
  std::vector<bool> done(nodes, false);
  for (const auto& [i, length] : space.Links(a)) dist[i] = std::min(dist[i], length);
  std::vector<double> to_goal(nodes, inf);
  for (const auto& [i, length] : space.Links(b)) to_goal[i] = length;
  double best = inf;
  for (;;) {
    int u = -1;
    for (int i = 0; i < nodes; ++i) {
      if (!done[i] && dist[i] < inf && (u < 0 || dist[i] < dist[u])) u = i;
    }
    if (u < 0 || dist[u] >= best) break;
    done[u] = true;
    best = std::min(best, dist[u] + to_goal[u]);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = u % n + dx, y = u / n + dy;
        if ((dx == 0 && dy == 0) || x < 0 || y < 0 || x >= n || y >= n) continue;
        const int v = y * n + x;
        if (!space.NodeFree(v)) continue;
        dist[v] = std::min(dist[v], dist[u] + space.cell_um() * std::hypot(dx, dy));
      }
    }
  }
  return best;
}

TEST(GaitingPathTest, RemoveStartsAtTheContactDetachesAlongTheNormalAndEndsAtHome) {
  GaitingCache cache;
  const SampledContour sampled = Square();
  const HandModel hand = DefaultHand(sampled, {30, -10});
  const double theta = 0.7;
  const int j = 10;  // on the bottom edge, normal (0, -1)
  const auto path = PlanGaitingPath(sampled, hand, 0, theta, {true, j}, {false, 0}, {}, 1.0, cache);
  ASSERT_TRUE(path.has_value());
  ASSERT_GE(path->size(), 3u);
  const Vec2 c = sampled.sample(j).centre_um;
  EXPECT_NEAR(Norm(path->front() - hand.ToWorld(c, theta)), 0, 1e-9);
  const Vec2 detach = (*path)[1] - (*path)[0];
  EXPECT_NEAR(Norm(detach), 2 * kRadius, 1e-9);
  const Vec2 normal_world = Rotate(sampled.sample(j).normal, theta);
  EXPECT_NEAR(Cross(detach, normal_world), 0, 1e-9);
  EXPECT_GT(Dot(detach, normal_world), 0);
  EXPECT_NEAR(Norm(path->back() - hand.HomeWorld(0)), 0, 1e-9);
  ExpectCollisionFree(*path, sampled, hand, 0, theta, true, false, {}, 1.0);
}

TEST(GaitingPathTest, ContactToContactAcrossTheObjectGoesAroundIt) {
  GaitingCache cache;
  const SampledContour sampled = Square();
  const HandModel hand = DefaultHand(sampled);
  const int from = 20, to = 100;  // bottom edge middle, top edge middle
  const std::vector<Vec2> others{sampled.sample(60).centre_um};  // right edge middle
  const auto path = PlanGaitingPath(sampled, hand, 1, 0.0, {true, from}, {true, to}, others, 0.5, cache);
  ASSERT_TRUE(path.has_value());
  EXPECT_NEAR(Norm(path->front() - sampled.sample(from).centre_um), 0, 1e-9);
  EXPECT_NEAR(Norm(path->back() - sampled.sample(to).centre_um), 0, 1e-9);
  const Vec2 attach = (*path)[path->size() - 2] - path->back();
  EXPECT_NEAR(Norm(attach - 2 * kRadius * sampled.sample(to).normal), 0, 1e-9);
  // Around the left side: the shortest way keeps x <= -(20 + r + clearance).
  const double straight = Norm(sampled.sample(to).centre_um - sampled.sample(from).centre_um);
  EXPECT_GT(PathLength(*path), straight + 20);
  bool passes_left = false;
  for (Vec2 p : *path) passes_left |= p.x < -25;
  EXPECT_TRUE(passes_left);
  ExpectCollisionFree(*path, sampled, hand, 1, 0.0, true, true, others, 0.5);
}

TEST(GaitingPathTest, NoPathWhenOtherFingersEncloseTheHome) {
  GaitingCache cache;
  const SampledContour sampled = Square();
  const HandModel hand = DefaultHand(sampled);
  const Vec2 home = hand.HomeWorld(0);
  std::vector<Vec2> ring;
  for (int k = 0; k < 12; ++k)
    ring.push_back(home + 3 * kRadius * Vec2{std::cos(k * kPi / 6), std::sin(k * kPi / 6)});
  EXPECT_FALSE(PlanGaitingPath(sampled, hand, 0, 0.0, {true, 100}, {false, 0}, ring, 0.0, cache));
  // With three neighbours gone (a gap wider than 4 r), the home is reachable again.
  ring.erase(ring.begin() + 8, ring.begin() + 11);  // the side facing the object
  const auto path = PlanGaitingPath(sampled, hand, 0, 0.0, {true, 100}, {false, 0}, ring, 0.0, cache);
  ASSERT_TRUE(path.has_value());
  ExpectCollisionFree(*path, sampled, hand, 0, 0.0, true, false, ring, 0.0);
}

TEST(GaitingPathTest, NoPathWhenTheTravelRegionForbidsGoingAround) {
  GaitingCache cache;
  const SampledContour sampled = Square();
  // Home above the object, target on the bottom edge: the way around needs |x| >= 25.
  const HandModel narrow = CustomHand(sampled, {{0, 60}, {-10, -40}, {10, 70}});
  EXPECT_FALSE(PlanGaitingPath(sampled, narrow, 0, 0.0, {false, 0}, {true, 20}, {}, 0.0, cache));
  const HandModel wide = CustomHand(sampled, {{0, 60}, {-40, -40}, {40, 70}});
  const auto path = PlanGaitingPath(sampled, wide, 0, 0.0, {false, 0}, {true, 20}, {}, 0.0, cache);
  ASSERT_TRUE(path.has_value());
  ExpectCollisionFree(*path, sampled, wide, 0, 0.0, false, true, {}, 0.0);
}

TEST(GaitingPathTest, NoPathWhenTheDetachSegmentLeavesTheRegion) {
  GaitingCache cache;
  const SampledContour sampled = Square();
  // Sample 20 has centre (0, -25) and detaches to (0, -35), below the region.
  const HandModel hand = CustomHand(sampled, {{0, 60}, {-40, -30}, {40, 70}});
  EXPECT_FALSE(PlanGaitingPath(sampled, hand, 0, 0.0, {true, 20}, {false, 0}, {}, 0.0, cache));
}

TEST(GaitingPathTest, StraightPathWhenNothingIsInTheWay) {
  GaitingCache cache;
  const SampledContour sampled = Square();
  const HandModel hand = DefaultHand(sampled);
  // Sample 100 is the top middle (centre (0, 25)); home 0 is straight above it.
  const auto path = PlanGaitingPath(sampled, hand, 0, 0.0, {false, 0}, {true, 100}, {}, 0.0, cache);
  ASSERT_TRUE(path.has_value());
  ASSERT_EQ(path->size(), 3u);
  EXPECT_NEAR(PathLength(*path), Norm(hand.HomeWorld(0) - Vec2{0, 25}), 1e-9);
}

// Verifies, over random queries on the built-in polygon, that every path found is
// collision-free, that the grid A* is as short as a brute-force Dijkstra on the same
// graph, and that the shortcut path is never longer than either.
TEST(GaitingPathTest, PathsAreFreeAndNoLongerThanTheGridOptimum) {
  GaitingCache cache;
  const SampledContour sampled(Contour::Make(BuiltinObject("polygon")), Params());
  const HandModel hand(HandSpec{.preset = "triangular"}, 3, sampled.contour(), kRadius, {});
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> sample(0, sampled.size() - 1);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  int compared = 0, found = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const double theta = angle(rng);
    const int finger = trial % 3, from = sample(rng), to = sample(rng);
    const std::vector<Vec2> others{sampled.sample(sample(rng)).centre_um};
    const double clearance = trial % 2 == 0 ? 0.0 : 1.0;
    const auto path = PlanGaitingPath(sampled, hand, finger, theta, {true, from},
                                      {trial % 4 == 0 ? false : true, to}, others, clearance, cache);
    if (path) {
      ++found;
      ExpectCollisionFree(*path, sampled, hand, finger, theta, true, trial % 4 != 0, others,
                          clearance);
    }
    const internal::GaitingSpace space(sampled, hand, finger, theta, others, clearance, cache);
    const Sample& s = sampled.sample(from);
    const Vec2 a = s.centre_um + 2 * kRadius * s.normal;
    const Vec2 b = hand.ToObject(hand.HomeWorld(finger), theta);
    const auto grid = space.GridPath(a, b);
    const double dijkstra = DijkstraLength(space, a, b);
    if (!space.PointFree(a) || !space.PointFree(b)) continue;
    ASSERT_EQ(grid.has_value(), std::isfinite(dijkstra)) << "trial " << trial;
    if (!grid) continue;
    ++compared;
    EXPECT_NEAR(PathLength(*grid), dijkstra, 1e-9) << "trial " << trial;
    const auto free = space.FreePath(a, b);
    ASSERT_TRUE(free.has_value());
    EXPECT_LE(PathLength(*free), dijkstra + 1e-9) << "trial " << trial;
  }
  EXPECT_GE(found, 8);
  EXPECT_GE(compared, 8);
}

// Verifies that the searches that share one source (a home) and one free space,
// resumed from query to query, stay exact: each equals a fresh brute-force Dijkstra,
// also after a query that exhausted the search (a goal walled in by other fingers).
TEST(GaitingPathTest, SearchesSharingAHomeStayOptimal) {
  GaitingCache cache;
  const SampledContour sampled(Contour::Make(BuiltinObject("polygon")), Params());
  const HandModel hand(HandSpec{.preset = "rectangular"}, 3, sampled.contour(), kRadius, {});
  const double theta = 2.0;
  const Vec2 walled = hand.ToObject(hand.HomeWorld(2) + Vec2{0, 40}, theta);
  std::vector<Vec2> others{sampled.sample(40).centre_um};
  for (int k = 0; k < 12; ++k) {
    others.push_back(walled + 3 * kRadius * Vec2{std::cos(k * kPi / 6), std::sin(k * kPi / 6)});
  }
  const internal::GaitingSpace space(sampled, hand, 2, theta, others, 0.5, cache);
  const Vec2 home = hand.ToObject(hand.HomeWorld(2), theta);
  ASSERT_TRUE(space.PointFree(walled));
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> sample(0, sampled.size() - 1);
  int found = 0;
  for (int query = 0; query < 14; ++query) {
    const Sample& s = sampled.sample(sample(rng));
    const Vec2 goal = query % 5 == 2 ? walled : s.centre_um + 2 * kRadius * s.normal;
    if (!space.PointFree(goal)) continue;
    const auto path = space.GridPath(home, goal);
    const double dijkstra = DijkstraLength(space, home, goal);
    ASSERT_EQ(path.has_value(), std::isfinite(dijkstra)) << "query " << query;
    if (goal == walled) {
      EXPECT_FALSE(path.has_value());
    } else if (path) {
      ++found;
      EXPECT_NEAR(PathLength(*path), dijkstra, 1e-9) << "query " << query;
    }
  }
  EXPECT_GE(found, 5);
}

TEST(GaitingPathTest, RejectsABadFingerSampleOrClearance) {
  GaitingCache cache;
  const SampledContour sampled = Square();
  const HandModel hand = DefaultHand(sampled);
  const auto error = [&](int finger, int sample, double clearance) -> std::string {
    try {
      PlanGaitingPath(sampled, hand, finger, 0.0, {true, sample}, {false, 0}, {}, clearance, cache);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_EQ(error(3, 0, 0), "finger must be in [0, 3), got 3");
  EXPECT_EQ(error(0, 160, 0), "sample must be in [0, 160), got 160");
  EXPECT_EQ(error(0, 0, -1), "clearance_um must be non-negative, got -1");
}

// Verifies the flood-fill answers of AloneGaitingPaths against a path search per
// sample (PlanGaitingPath, with no other finger) on the built-in objects with their
// travel-limited scenario hands, every finger, at rotations around the circle, both
// ways (add from the home, remove to it), with and without clearance.
TEST(AloneGaitingPathsTest, EqualsAPathSearchPerSample) {
  int with_path = 0, without_path = 0;
  for (const char* object : {"arbitrary", "polygon"}) {
    const ModelParams params = BuiltinScenarioParams(object);
    const SampledContour sampled(Contour::Make(BuiltinObject(object)), params);
    const HandModel hand(params.hand, params.fingers, sampled.contour(), params.radius_um,
                         params.object_position_um);
    ASSERT_FALSE(hand.unlimited()) << object;
    std::vector<std::uint8_t> detach_clear;  // shared by every call, as in a plan
    GaitingCache cache, oracle_cache;
    for (double clearance : {0.0, 1.5}) {
      for (int f = 0; f < hand.fingers(); ++f) {
        for (int step = 0; step < 12; ++step) {
          const double theta = step * std::numbers::pi / 6 + 0.1;
          const std::vector<std::uint8_t> alone =
              AloneGaitingPaths(sampled, hand, f, theta, clearance, detach_clear, cache);
          ASSERT_EQ(alone.size(), static_cast<std::size_t>(sampled.size()));
          for (int j = 0; j < sampled.size(); j += 3) {
            const GaitingEnd home{false, 0}, contact{true, j};
            const bool add =
                PlanGaitingPath(sampled, hand, f, theta, home, contact, {}, clearance, oracle_cache)
                    .has_value();
            const bool remove =
                PlanGaitingPath(sampled, hand, f, theta, contact, home, {}, clearance, oracle_cache)
                    .has_value();
            ASSERT_EQ(add, remove) << object << " finger " << f << " sample " << j;
            ASSERT_EQ(alone[j] != 0, add) << object << " finger " << f << " theta " << theta
                                          << " sample " << j << " clearance " << clearance;
            (add ? with_path : without_path)++;
          }
        }
      }
    }
  }
  // Both answers occur often: the travel regions cut off much of each object.
  EXPECT_GT(with_path, 1000);
  EXPECT_GT(without_path, 1000);
}

}  // namespace
}  // namespace microdex
