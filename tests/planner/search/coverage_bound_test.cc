#include "planner/search/coverage_bound.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace microdex::internal {
namespace {

// A synthetic bound: 24 samples (a few inadmissible), three fingers whose "travel
// regions" cut pseudo-random stretches out of the rotations, and may_gait false on a
// pseudo-random part of the contacts, nodes in -20 <= t <= 30, goal 10.
struct Scene {
  static constexpr int kSamples = 24, kFingers = 3, kTMin = -20, kTMax = 30, kGoal = 10;
  static bool Hash(int a, int b, int c, int modulo) {
    std::uint64_t h = std::uint64_t{7919} * a + std::uint64_t{104729} * b + std::uint64_t{1299709} * (c + 1000);
    h ^= h >> 13;
    h *= 0x9E3779B97F4A7C15ull;
    return (h >> 40) % modulo == 0;
  }
  std::vector<std::uint8_t> admissible = std::vector<std::uint8_t>(kSamples, 1);
  Scene() {
    admissible[3] = admissible[11] = admissible[17] = 0;
  }
  static bool Reaches(int f, int j, int t) { return !Hash(f, j, t, 9); }
  static bool MayGait(int f, int j, int t) { return !Hash(f + 5, j, t, 2); }
  bool Valid(int f, int j, int t) const {
    return t >= kTMin && t <= kTMax && admissible[((j % kSamples) + kSamples) % kSamples] &&
           Reaches(f, ((j % kSamples) + kSamples) % kSamples, t);
  }
  // Stuck by brute force: walk the rolling line both ways while the contact is valid.
  bool StuckByWalking(int f, int j, int t) const {
    const auto at = [&](int u) { return ((j - (u - t)) % kSamples + kSamples) % kSamples; };
    bool removable = false, reaches_goal = false;
    for (int u = t; Valid(f, at(u), u); ++u) {
      removable |= MayGait(f, at(u), u);
      reaches_goal |= t <= kGoal && u == kGoal;
    }
    for (int u = t; Valid(f, at(u), u); --u) {
      removable |= MayGait(f, at(u), u);
      reaches_goal |= t >= kGoal && u == kGoal;
    }
    return !removable && !reaches_goal;
  }
};

// Verifies Stuck against walking each contact's rolling line, for every finger, sample
// and rotation, in an order that reuses the runs it keeps.
TEST(CoverageBoundTest, StuckEqualsWalkingTheRun) {
  const Scene scene;
  CoverageBound bound(scene.admissible, Scene::kFingers, Scene::kTMin, Scene::kTMax, Scene::kGoal,
                      {4, 2, 3}, &Scene::Reaches, &Scene::MayGait);
  int stuck = 0, free = 0;
  for (int t = Scene::kTMax; t >= Scene::kTMin; --t) {
    for (int f = 0; f < Scene::kFingers; ++f) {
      for (int j = 0; j < Scene::kSamples; ++j) {
        if (!scene.Valid(f, j, t)) continue;
        const bool expected = scene.StuckByWalking(f, j, t);
        ASSERT_EQ(bound.Stuck(f, j, t), expected) << "finger " << f << " sample " << j << " t " << t;
        (expected ? stuck : free)++;
      }
    }
  }
  EXPECT_GT(stuck, 20);
  EXPECT_GT(free, 20);
}

// Verifies that without may_gait nothing is stuck, and that the add order holds
// exactly the valid samples a finger may be added at.
TEST(CoverageBoundTest, AddOrderLeavesOutWhatMayGaitRules) {
  const Scene scene;
  CoverageBound plain(scene.admissible, Scene::kFingers, Scene::kTMin, Scene::kTMax, Scene::kGoal,
                      {4, 2, 3}, &Scene::Reaches);
  CoverageBound bound(scene.admissible, Scene::kFingers, Scene::kTMin, Scene::kTMax, Scene::kGoal,
                      {4, 2, 3}, &Scene::Reaches, &Scene::MayGait);
  for (int t = Scene::kTMin; t <= Scene::kTMax; ++t) {
    for (int f = 0; f < Scene::kFingers; ++f) {
      std::vector<int> expected;
      for (int j = 0; j < Scene::kSamples; ++j) {
        if (scene.Valid(f, j, t)) EXPECT_FALSE(plain.Stuck(f, j, t));
        if (scene.Valid(f, j, t) && Scene::MayGait(f, j, t)) expected.push_back(j);
      }
      for (int di = 0; di < 2; ++di) {
        std::vector<int> order(bound.AddOrder(f, di, t).begin(), bound.AddOrder(f, di, t).end());
        std::sort(order.begin(), order.end());
        EXPECT_EQ(order, expected) << "finger " << f << " t " << t << " direction " << di;
      }
    }
  }
}

}  // namespace
}  // namespace microdex::internal
