#include "planner/maps/full_maps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/io/builtin_objects.h"
#include "planner/maps/combinatorics.h"
#include "planner/maps/map_sizes.h"
#include "tests/planner/maps/maps_testing.h"
#include "tests/support/random_contacts.h"

namespace microdex {
namespace {

FullMaps Compute(const GraspModel& model, int max_k = 3, int threads = 2) {
  FullMaps maps;
  EXPECT_EQ(ComputeFullMaps(model, max_k, threads, StopCondition(), nullptr, maps),
            MapStatus::kComplete);
  return maps;
}

ObjectShape RandomShape(ContourKind kind, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  return test::RandomStarShape(kind, rng);
}

// One object under one set of parameters, with the sample count of the brute force.
struct Scenario {
  std::string name;
  ObjectShape shape;
  ModelParams params;
  int samples;
};

void PrintTo(const Scenario& scenario, std::ostream* out) { *out << scenario.name; }

ModelParams Params(double mu, double pull_off_uN) {
  ModelParams params;
  params.mu = mu;
  params.pull_off_uN = pull_off_uN;
  return params;
}

ModelParams With(ModelParams params, auto&& change) {
  change(params);
  return params;
}

std::vector<Scenario> Scenarios() {
  const ObjectShape arbitrary = BuiltinObject("arbitrary"), polygon = BuiltinObject("polygon"),
                    square = BuiltinObject("square200"), disk = BuiltinObject("disk"),
                    ellipse = BuiltinObject("ellipse");
  return {
      {"ArbitraryNonSticky", arbitrary, Params(0.3, 0), 70},
      {"ArbitrarySticky", arbitrary, Params(0.3, 0.6), 60},
      {"PolygonStickyWorstCase", polygon,
       With(Params(0.26, 1.5), [](auto& p) { p.adhesion = AdhesionMode::kWorstCase; }), 60},
      {"SquareNonSticky", square, Params(0.3, 0), 64},
      {"SquareSticky", square, Params(0.3, 0.6), 56},
      {"DiskNonStickyExternalWrench", disk,
       With(Params(0.3, 0),
            [](auto& p) {
              p.w_ext = {0.05, -0.1, 0.5};
            }),
       60},
      {"EllipseStickyExternalWrench", ellipse,
       With(Params(0.3, 0.6),
            [](auto& p) {
              p.w_ext = {0.2, 0.1, -3};
            }),
       60},
      {"PolygonStickySubstrate", polygon,
       With(Params(0.26, 1.5),
            [](auto& p) {
              p.w_sub = {0.3, -0.2, 1};
            }),
       60},
      {"ArbitraryNonStickyMinMargin", arbitrary,
       With(Params(0.3, 0), [](auto& p) { p.min_margin = 0.02; }), 60},
      {"EllipseWorstCaseAllLoads", ellipse,
       With(Params(0.4, 1.0),
            [](auto& p) {
              p.adhesion = AdhesionMode::kWorstCase;
              p.w_ext = {-0.3, 0.2, 2};
              p.w_sub = {0.1, 0.4, -1};
            }),
       56},
      {"RandomPolygonStickyFrictionless", RandomShape(ContourKind::kPolygon, 11), Params(0, 0.6),
       56},
      {"RandomCurveNonSticky", RandomShape(ContourKind::kCurve, 12), Params(0.5, 0), 70},
      {"RandomCurveStickyMinMargin", RandomShape(ContourKind::kCurve, 13),
       With(Params(0.3, 0.8), [](auto& p) { p.min_margin = 0.05; }), 56},
  };
}

class FullMapsScenarioTest : public testing::TestWithParam<Scenario> {};

// Verifies the fast, pruned, multi-threaded computation against GraspModel on every
// set of 1, 2 and 3 samples.
TEST_P(FullMapsScenarioTest, EqualsTheModelOnEverySet) {
  const Scenario& scenario = GetParam();
  const auto model = test::ModelWithSamples(scenario.shape, scenario.params, scenario.samples);
  const FullMaps maps = Compute(*model);
  EXPECT_EQ(maps.max_k, 3);
  test::ExpectMapsEqualModel(maps, *model);
}

TEST_P(FullMapsScenarioTest, SizesCountTheSetsOfTheModel) {
  const Scenario& scenario = GetParam();
  const auto model = test::ModelWithSamples(scenario.shape, scenario.params, scenario.samples);
  const MapSizes sizes = CountSizes(Compute(*model));
  for (int k = 1; k <= 3; ++k) {
    std::uint64_t m = 0, d = 0, i = 0;
    test::ForEachSortedSet(model->samples(), k, [&](const std::vector<int>& set) {
      m += model->InM(set);
      i += model->InI(set);
      for (int removed = 0; removed < k; ++removed) d += model->InD(set, removed);
    });
    EXPECT_EQ(sizes.M[k], m) << "k = " << k;
    EXPECT_EQ(sizes.D[k], d) << "k = " << k;
    EXPECT_EQ(sizes.I[k], i) << "k = " << k;
  }
  EXPECT_EQ(sizes.M[4], 0u);
  EXPECT_GT(sizes.M[3], 0u);  // the scenario is not vacuous
}

INSTANTIATE_TEST_SUITE_P(Scenarios, FullMapsScenarioTest, testing::ValuesIn(Scenarios()),
                         [](const auto& info) { return info.param.name; });

std::shared_ptr<const GraspModel> StickyArbitrary(int samples) {
  return test::ModelWithSamples(BuiltinObject("arbitrary"), Params(0.3, 0.6), samples);
}

TEST(FullMapsTest, OneAndTwoThreadsGiveTheSameMaps) {
  const auto model = test::ModelWithSamples(BuiltinObject("polygon"), Params(0.26, 1.5), 90);
  EXPECT_EQ(Compute(*model, 3, 1), Compute(*model, 3, 2));
  const auto non_sticky = test::ModelWithSamples(BuiltinObject("polygon"), Params(0.26, 0), 90);
  EXPECT_EQ(Compute(*non_sticky, 3, 1), Compute(*non_sticky, 3, 3));
}

TEST(FullMapsTest, HoldsOneBitPerSetAndOnePerRemovableMember) {
  const auto model = StickyArbitrary(50);
  const FullMaps maps = Compute(*model);
  EXPECT_EQ(maps.samples, 50);
  EXPECT_DOUBLE_EQ(maps.step_um, model->sampled().step_um());
  for (int k = 1; k <= 3; ++k) {
    EXPECT_EQ(maps.M[k].size(), Binomial(50, k));
    EXPECT_EQ(maps.D[k].size(), k >= 2 ? k * Binomial(50, k) : 0u);
  }
  EXPECT_TRUE(maps.i_equals_m);  // w_sub = 0
  EXPECT_EQ(maps.I[3].size(), 0u);
  EXPECT_EQ(maps.bytes(), FullMapsBytes(*model, 3));
}

TEST(FullMapsTest, SmallerMaxKComputesOnlyThoseMaps) {
  const auto model = StickyArbitrary(50);
  const FullMaps full = Compute(*model, 3), pairs = Compute(*model, 2);
  EXPECT_EQ(pairs.max_k, 2);
  EXPECT_EQ(pairs.M[2], full.M[2]);
  EXPECT_EQ(pairs.D[2], full.D[2]);
  EXPECT_EQ(pairs.M[3].size(), 0u);
  EXPECT_EQ(pairs.bytes(), FullMapsBytes(*model, 2));
}

TEST(FullMapsTest, RejectsMaxKOutOfRange) {
  const auto model = StickyArbitrary(20);
  FullMaps maps;
  try {
    ComputeFullMaps(*model, 4, 1, StopCondition(), nullptr, maps);
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "max_k must be in 1..3, got 4");
  }
}

TEST(FullMapsTest, RejectsThreadsOutOfRange) {
  const auto model = StickyArbitrary(20);
  FullMaps maps;
  try {
    ComputeFullMaps(*model, 3, 0, StopCondition(), nullptr, maps);
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "threads must be in 1..256, got 0");
  }
}

TEST(FullMapsTest, CancelledBeforeStartStops) {
  const auto model = StickyArbitrary(60);
  const std::atomic<bool> cancelled{true};
  FullMaps maps;
  EXPECT_EQ(ComputeFullMaps(*model, 3, 2,
                            StopCondition(StopCondition::Clock::time_point::max(), &cancelled),
                            nullptr, maps),
            MapStatus::kStopped);
}

TEST(FullMapsTest, PastDeadlineStops) {
  const auto model = StickyArbitrary(60);
  FullMaps maps;
  EXPECT_EQ(ComputeFullMaps(*model, 3, 2, StopCondition::After(-1), nullptr, maps),
            MapStatus::kStopped);
}

// Verifies that a cancellation during the triples is seen before the work ends.
TEST(FullMapsTest, CancellingMidwayStopsWithoutFinishing) {
  const auto model = StickyArbitrary(150);
  std::atomic<bool> cancelled{false};
  double last = 0;
  FullMaps maps;
  const MapStatus status = ComputeFullMaps(
      *model, 3, 2, StopCondition(StopCondition::Clock::time_point::max(), &cancelled),
      [&](double fraction) {
        last = fraction;
        if (fraction > 0.3) cancelled = true;
      },
      maps);
  EXPECT_EQ(status, MapStatus::kStopped);
  EXPECT_LT(last, 1.0);
}

TEST(FullMapsTest, ProgressRisesToOne) {
  const auto model = StickyArbitrary(80);
  std::vector<double> reported;
  FullMaps maps;
  ComputeFullMaps(
      *model, 3, 2, StopCondition(), [&](double f) { reported.push_back(f); }, maps);
  ASSERT_GE(reported.size(), 10u);
  EXPECT_TRUE(std::is_sorted(reported.begin(), reported.end()));
  EXPECT_GE(reported.front(), 0.0);
  EXPECT_DOUBLE_EQ(reported.back(), 1.0);
}

TEST(FullMapsTest, LookupRejectsUnsortedSets) {
  const FullMaps maps = Compute(*StickyArbitrary(30));
  const std::vector<int> unsorted = {5, 3};
  try {
    maps.InM(unsorted);
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "sample 3 at position 1 breaks a strictly increasing set of samples in [0, 30)");
  }
}

TEST(FullMapsTest, LookupRejectsSamplesOutOfRange) {
  const FullMaps maps = Compute(*StickyArbitrary(30));
  const std::vector<int> set = {3, 30};
  EXPECT_THROW(maps.InI(set), std::invalid_argument);
}

TEST(FullMapsTest, LookupRejectsSetsLargerThanMaxK) {
  const FullMaps maps = Compute(*StickyArbitrary(30));
  const std::vector<int> set = {1, 2, 3, 4};
  try {
    maps.InM(set);
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "full maps hold sets of 1 to 3 samples, got 4");
  }
}

TEST(FullMapsTest, LookupRejectsRemovedMemberOutsideTheSet) {
  const FullMaps maps = Compute(*StickyArbitrary(30));
  const std::vector<int> set = {1, 12, 23};
  try {
    maps.InD(set, 3);
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "removed member 3 is outside a set of 3");
  }
}

}  // namespace
}  // namespace microdex
