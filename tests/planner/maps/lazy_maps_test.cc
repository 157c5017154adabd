#include "planner/maps/lazy_maps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "planner/io/builtin_objects.h"
#include "tests/support/random_contacts.h"

namespace microdex {
namespace {

ModelParams StickyLoaded() {
  ModelParams params;
  params.pull_off_uN = 0.8;
  params.w_ext = {0.1, -0.2, 1};
  params.w_sub = {0.2, 0.1, -2};  // so that I_k differs from M_k
  return params;
}

std::shared_ptr<const GraspModel> Model(const ModelParams& params, int samples = 70) {
  return test::ModelWithSamples(BuiltinObject("arbitrary"), params, samples);
}

std::shared_ptr<const FullMaps> Full(const GraspModel& model) {
  auto maps = std::make_shared<FullMaps>();
  EXPECT_EQ(ComputeFullMaps(model, 3, 2, StopCondition(), nullptr, *maps), MapStatus::kComplete);
  return maps;
}

// Random sets of k distinct samples in random order, half of them admissible.
std::vector<std::vector<int>> RandomSets(const GraspModel& model, int k, int count,
                                         std::mt19937_64& rng) {
  std::vector<std::vector<int>> sets;
  std::uniform_int_distribution<int> pick(0, model.samples() - 1);
  while (static_cast<int>(sets.size()) < count) {
    std::vector<int> set =
        sets.size() % 2 == 0 ? test::RandomAdmissibleSet(model, k, rng) : std::vector<int>{};
    while (static_cast<int>(set.size()) < k) {
      const int s = pick(rng);
      if (std::find(set.begin(), set.end(), s) == set.end()) set.push_back(s);
    }
    std::shuffle(set.begin(), set.end(), rng);
    sets.push_back(set);
  }
  return sets;
}

void ExpectLazyEqualsModel(const LazyMaps& lazy, const GraspModel& model,
                           const std::vector<std::vector<int>>& sets) {
  int in_m = 0;
  for (const auto& set : sets) {
    EXPECT_EQ(lazy.InM(set), model.InM(set)) << testing::PrintToString(set);
    EXPECT_EQ(lazy.InI(set), model.InI(set)) << testing::PrintToString(set);
    for (int removed = 0; removed < static_cast<int>(set.size()); ++removed) {
      EXPECT_EQ(lazy.InD(set, removed), model.InD(set, removed))
          << testing::PrintToString(set) << " removing " << removed;
    }
    in_m += model.InM(set);
  }
  EXPECT_GT(in_m, 0);
}

TEST(LazyMapsTest, WithFullMapsAnswersEveryKAsTheModel) {
  const auto model = Model(StickyLoaded());
  const LazyMaps lazy(model, Full(*model));
  std::mt19937_64 rng(1);
  for (int k = 2; k <= 5; ++k) ExpectLazyEqualsModel(lazy, *model, RandomSets(*model, k, 150, rng));
}

TEST(LazyMapsTest, WithoutFullMapsAnswersEveryKAsTheModel) {
  for (double pull_off : {0.0, 0.6}) {
    ModelParams params;
    params.pull_off_uN = pull_off;
    const auto model = Model(params);
    const LazyMaps lazy(model);
    std::mt19937_64 rng(2);
    for (int k = 2; k <= 5; ++k) {
      ExpectLazyEqualsModel(lazy, *model, RandomSets(*model, k, 150, rng));
    }
  }
}

TEST(LazyMapsTest, WorstCaseRemovalAnswersAsTheModel) {
  ModelParams params = StickyLoaded();
  params.adhesion = AdhesionMode::kWorstCase;
  const auto model = Model(params);
  const LazyMaps lazy(model);
  std::mt19937_64 rng(3);
  for (int k = 3; k <= 5; ++k) ExpectLazyEqualsModel(lazy, *model, RandomSets(*model, k, 100, rng));
}

TEST(LazyMapsTest, WithFullMapsAnswersSmallSetsFromThem) {
  const auto model = Model(StickyLoaded());
  const auto full = Full(*model);
  const LazyMaps lazy(model, full);
  std::mt19937_64 rng(4);
  for (int k = 1; k <= 3; ++k) {
    for (auto set : RandomSets(*model, k, 200, rng)) {
      const int member = set[0];
      std::vector<int> sorted = set;
      std::sort(sorted.begin(), sorted.end());
      const int position =
          static_cast<int>(std::find(sorted.begin(), sorted.end(), member) - sorted.begin());
      EXPECT_EQ(lazy.InM(set), full->InM(sorted));
      EXPECT_EQ(lazy.InI(set), full->InI(sorted));
      EXPECT_EQ(lazy.InD(set, 0), full->InD(sorted, position));
    }
  }
  EXPECT_EQ(lazy.memoized(), 0u);
}

TEST(LazyMapsTest, MemoizesEachSetOnceWhateverItsOrder) {
  const auto model = Model(StickyLoaded());
  const LazyMaps lazy(model, Full(*model));
  const std::vector<int> set = {40, 3, 22, 61};
  const std::vector<int> same = {61, 22, 40, 3};
  const bool first = lazy.InM(set);
  EXPECT_EQ(lazy.memoized(), 1u);
  EXPECT_EQ(lazy.InM(same), first);
  lazy.InI(same);
  lazy.InD(same, 2);
  EXPECT_EQ(lazy.memoized(), 1u);
  const std::vector<int> other = {40, 3, 22, 60};
  lazy.InM(other);
  EXPECT_EQ(lazy.memoized(), 2u);
}

// Verifies that concurrent callers get the model's answers and each set is stored once.
TEST(LazyMapsTest, ConcurrentCallersGetTheModelsAnswers) {
  const auto model = Model(StickyLoaded(), 90);
  const LazyMaps lazy(model);
  std::mt19937_64 rng(5);
  std::vector<std::vector<int>> sets;
  for (int k = 2; k <= 5; ++k) {
    for (auto& set : RandomSets(*model, k, 300, rng)) sets.push_back(set);
  }
  std::vector<char> expected_m, expected_d, expected_i;
  for (const auto& set : sets) {
    expected_m.push_back(model->InM(set));
    expected_d.push_back(model->InD(set, 1));
    expected_i.push_back(model->InI(set));
  }
  std::vector<int> wrong(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int pass = 0; pass < 3; ++pass) {
        for (std::size_t n = 0; n < sets.size(); ++n) {
          const std::size_t i = (t % 2 == 0) ? n : sets.size() - 1 - n;
          wrong[t] += lazy.InM(sets[i]) != static_cast<bool>(expected_m[i]);
          wrong[t] += lazy.InD(sets[i], 1) != static_cast<bool>(expected_d[i]);
          wrong[t] += lazy.InI(sets[i]) != static_cast<bool>(expected_i[i]);
        }
      }
    });
  }
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(wrong, std::vector<int>(4, 0));
  // Every queried set and every complement that InD looked up, memoized exactly once.
  std::vector<std::vector<int>> distinct;
  for (const auto& set : sets) {
    std::vector<int> sorted = set, rest = set;
    std::sort(sorted.begin(), sorted.end());
    rest.erase(rest.begin() + 1);
    std::sort(rest.begin(), rest.end());
    distinct.push_back(sorted);
    distinct.push_back(rest);
  }
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  EXPECT_EQ(lazy.memoized(), distinct.size());
}

template <typename F>
void ExpectInvalid(F&& f, const std::string& message) {
  try {
    f();
    FAIL() << "expected invalid_argument: " << message;
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(e.what(), message);
  }
}

TEST(LazyMapsTest, RejectsMalformedSets) {
  const auto model = Model(StickyLoaded());
  const LazyMaps lazy(model);
  ExpectInvalid(
      [&] {
        lazy.InM(std::vector<int>{4, 9, 4});
      },
      "sample 4 appears twice in a contact set");
  ExpectInvalid([&] { lazy.InI(std::vector<int>{4, 70}); }, "sample 70 is outside [0, 70)");
  ExpectInvalid([&] { lazy.InM(std::vector<int>{}); }, "a contact set needs 1 to 5 samples, got 0");
  ExpectInvalid(
      [&] {
        lazy.InM(std::vector<int>{1, 2, 3, 4, 5, 6});
      },
      "a contact set needs 1 to 5 samples, got 6");
  ExpectInvalid(
      [&] {
        lazy.InD(std::vector<int>{1, 20, 40}, -1);
      },
      "removed member -1 is outside a set of 3");
}

TEST(LazyMapsTest, RejectsFullMapsOfAnotherObject) {
  const auto model = Model(StickyLoaded());
  const auto other = Model(StickyLoaded(), 60);
  ExpectInvalid([&] { LazyMaps lazy(model, Full(*other)); },
                "full maps of 60 samples do not match a model of 70");
  ExpectInvalid([&] { LazyMaps lazy(nullptr); }, "LazyMaps needs a model, got null");
}

}  // namespace
}  // namespace microdex
