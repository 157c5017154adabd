// The laws of MODEL.md section 5 that the maps must obey, each checked on maps that
// ComputeFullMaps computed, against an independent statement of the law.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "planner/io/builtin_objects.h"
#include "planner/maps/combinatorics.h"
#include "planner/maps/full_maps.h"
#include "tests/planner/maps/maps_testing.h"
#include "tests/support/random_contacts.h"

namespace microdex {
namespace {

constexpr double kDegPerRad = 180 / std::numbers::pi;

FullMaps Compute(const GraspModel& model, int max_k = 3) {
  FullMaps maps;
  EXPECT_EQ(ComputeFullMaps(model, max_k, 2, StopCondition(), nullptr, maps), MapStatus::kComplete);
  return maps;
}

ModelParams Params(double mu, double pull_off_uN) {
  ModelParams params;
  params.mu = mu;
  params.pull_off_uN = pull_off_uN;
  return params;
}

std::shared_ptr<const GraspModel> Model(const std::string& builtin, const ModelParams& params,
                                        int samples) {
  return test::ModelWithSamples(BuiltinObject(builtin), params, samples);
}

TEST(MapLawsTest, NoSingleContactIsAnEquilibrium) {
  for (const char* name : {"arbitrary", "polygon", "square200", "disk", "ellipse"}) {
    for (double pull_off : {0.0, 0.6}) {
      const FullMaps maps = Compute(*Model(name, Params(0.3, pull_off), 80), 2);
      EXPECT_EQ(maps.M[1].Count(), 0u) << name << ", pull-off " << pull_off;
      EXPECT_EQ(maps.D[2].Count(), 0u) << name << ", pull-off " << pull_off;
    }
  }
}

TEST(MapLawsTest, EveryAdmissibleStickyPairIsAnEquilibrium) {
  for (const char* name : {"arbitrary", "polygon", "square200"}) {
    const auto model = Model(name, Params(0.3, 0.6), 120);
    const FullMaps maps = Compute(*model, 2);
    std::uint64_t admissible = 0;
    test::ForEachSortedSet(model->samples(), 2, [&](const std::vector<int>& pair) {
      if (!model->IsAdmissibleSet(pair)) return;
      ++admissible;
      EXPECT_TRUE(maps.InM(pair)) << name << " " << testing::PrintToString(pair);
    });
    EXPECT_EQ(maps.M[2].Count(), admissible) << name;
    EXPECT_GT(admissible, 0u);
  }
}

// Verifies monotonicity on every triple: an admissible triple holding a pair of M_2
// is in M_3 (and holding a pair of I_2, in I_3), under every option that keeps it.
TEST(MapLawsTest, AddingAnAdmissibleContactKeepsAnEquilibrium) {
  ModelParams loaded = Params(0.3, 0.6);
  loaded.w_ext = {0.2, -0.1, 2};
  loaded.w_sub = {0.1, 0.3, -1};
  ModelParams margin = Params(0.4, 0);
  margin.min_margin = 0.03;
  for (const ModelParams& params : {Params(0.3, 0), loaded, margin}) {
    const auto model = Model("ellipse", params, 70);
    const FullMaps maps = Compute(*model);
    std::uint64_t implied = 0;
    test::ForEachSortedSet(model->samples(), 3, [&](const std::vector<int>& t) {
      if (!model->IsAdmissibleSet(t)) return;
      const std::vector<std::vector<int>> pairs = {{t[1], t[2]}, {t[0], t[2]}, {t[0], t[1]}};
      bool in_m = false, in_i = false;
      for (const auto& pair : pairs) {
        in_m = in_m || maps.InM(pair);
        in_i = in_i || maps.InI(pair);
      }
      implied += in_m;
      if (in_m) EXPECT_TRUE(maps.InM(t)) << testing::PrintToString(t);
      if (in_i && maps.InM(t)) EXPECT_TRUE(maps.InI(t)) << testing::PrintToString(t);
    });
    EXPECT_GT(implied, 0u);
  }
}

TEST(MapLawsTest, AddingAnAdmissibleContactToATripleKeepsAnEquilibrium) {
  const auto model = Model("arbitrary", Params(0.3, 0), 120);
  const FullMaps maps = Compute(*model);
  std::mt19937_64 rng(5);
  int checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<int> set = test::RandomAdmissibleSet(*model, 4, rng);
    ASSERT_EQ(set.size(), 4u);
    std::sort(set.begin(), set.end());
    for (int drop = 0; drop < 4; ++drop) {
      std::vector<int> triple = set;
      triple.erase(triple.begin() + drop);
      if (!maps.InM(triple)) continue;
      ++checked;
      EXPECT_TRUE(model->InM(set)) << testing::PrintToString(set);
    }
  }
  EXPECT_GT(checked, 100);
}

// MODEL.md section 5 (paper V.C.2): with w_ext = 0 scaling every pull-off force (the
// fingers' and the substrate's) by the same factor changes no map.
TEST(MapLawsTest, ScalingThePullOffForceChangesNoMap) {
  for (AdhesionMode adhesion : {AdhesionMode::kNominal, AdhesionMode::kWorstCase}) {
    ModelParams weak = Params(0.3, 0.6), strong = Params(0.3, 2.1);
    weak.adhesion = strong.adhesion = adhesion;
    weak.w_sub = {0.1, 0.2, 0};
    strong.w_sub = (2.1 / 0.6) * weak.w_sub;
    for (const char* name : {"arbitrary", "polygon"}) {
      EXPECT_EQ(Compute(*Model(name, weak, 64)), Compute(*Model(name, strong, 64))) << name;
    }
  }
}

// MODEL.md section 5: without adhesion and with w_ext = 0, D_3 is every admissible
// triple with its removed member's complement in M_2 (the paper's 100 %).
TEST(MapLawsTest, NonStickyRemovalNeedsOnlyTheRemainingPair) {
  for (const char* name : {"arbitrary", "polygon", "square200"}) {
    const auto model = Model(name, Params(0.3, 0), 70);
    const FullMaps maps = Compute(*model);
    test::ForEachSortedSet(model->samples(), 3, [&](const std::vector<int>& t) {
      const bool admissible = model->IsAdmissibleSet(t);
      for (int removed = 0; removed < 3; ++removed) {
        std::vector<int> rest = t;
        rest.erase(rest.begin() + removed);
        EXPECT_EQ(maps.InD(t, removed), admissible && maps.InM(rest))
            << name << " " << testing::PrintToString(t) << " removing " << removed;
      }
    });
  }
}

// The circular separation of two samples of a disk centred at the origin, in degrees.
double SeparationDeg(const GraspModel& model, int a, int b) {
  const Vec2 pa = model.sampled().sample(a).point_um, pb = model.sampled().sample(b).point_um;
  double deg = std::abs(std::atan2(pa.y, pa.x) - std::atan2(pb.y, pb.x)) * kDegPerRad;
  return deg > 180 ? 360 - deg : deg;
}

// MODEL.md section 5, analytic check: a disk of radius R with two non-sticky fingers of
// radius r holds exactly when the contacts are more than 180 - 2 atan(mu) degrees
// apart; discs clear when 2 (R + r) sin(separation / 2) >= 2 r + gap.
void ExpectDiskPairsAnalytic(int samples, double gap_um) {
  constexpr double kRadius = 50, kMu = 0.3, kTolDeg = 0.5;
  ModelParams params = Params(kMu, 0);
  params.gap_um = gap_um;
  // 720 points: dense, yet convex after the rounding to 0.001 um (MODEL.md section 1),
  // so that every sample is admissible.
  const auto model = test::ModelWithSamples(test::DiskShape(kRadius, 720), params, samples);
  for (const Sample& sample : model->sampled().samples()) ASSERT_TRUE(sample.admissible);
  const FullMaps maps = Compute(*model, 2);
  const double hold_deg = 180 - 2 * std::atan(kMu) * kDegPerRad;
  const double clear_deg = 2 *
                           std::asin(std::min(1.0, (2 * params.radius_um + gap_um) /
                                                       (2 * (kRadius + params.radius_um)))) *
                           kDegPerRad;
  std::uint64_t compared = 0;
  test::ForEachSortedSet(model->samples(), 2, [&](const std::vector<int>& pair) {
    const double sep = SeparationDeg(*model, pair[0], pair[1]);
    if (std::abs(sep - hold_deg) < kTolDeg || std::abs(sep - clear_deg) < kTolDeg) return;
    ++compared;
    EXPECT_EQ(maps.InM(pair), sep > hold_deg && sep > clear_deg)
        << testing::PrintToString(pair) << " " << sep << " deg apart";
  });
  EXPECT_GT(compared, Binomial(model->samples(), 2) * 9 / 10);
  // The fraction of pairs more than max(hold, clear) apart: 2 atan(mu) / pi less the
  // pairs excluded by overlap; sampling moves it by at most one separation class of S
  // pairs.
  const double expected = (180 - std::max(hold_deg, clear_deg)) / 180;
  const double fraction = static_cast<double>(maps.M[2].Count()) / Binomial(model->samples(), 2);
  EXPECT_NEAR(fraction, expected, 2.0 / (model->samples() - 1)) << "S = " << model->samples();
}

TEST(MapLawsTest, DiskPairsHoldBeyondTheFrictionAngle) {
  ExpectDiskPairsAnalytic(150, 0);
  ExpectDiskPairsAnalytic(600, 0);
}

TEST(MapLawsTest, DiskPairsHoldBeyondTheFrictionAngleLessOverlap) {
  ExpectDiskPairsAnalytic(300, 97);
}

// Two non-sticky fingers grasp a polygon exactly when the segment between the contacts
// lies strictly inside both friction cones (the classical antipodal grasp).
void ExpectAntipodalPairs(const ObjectShape& shape, double mu, int samples) {
  const auto model = test::ModelWithSamples(shape, Params(mu, 0), samples);
  const FullMaps maps = Compute(*model, 2);
  const double cone_rad = std::atan(mu);
  auto angle_to_normal = [&](int at, Vec2 towards) {
    const Vec2 inward = -model->sampled().sample(at).normal;
    return std::atan2(std::abs(Cross(towards, inward)), Dot(towards, inward));
  };
  std::uint64_t antipodal = 0;
  test::ForEachSortedSet(model->samples(), 2, [&](const std::vector<int>& pair) {
    if (!model->IsAdmissibleSet(pair)) {
      EXPECT_FALSE(maps.InM(pair));
      return;
    }
    const Vec2 d =
        model->sampled().sample(pair[1]).point_um - model->sampled().sample(pair[0]).point_um;
    const double at_a = angle_to_normal(pair[0], d), at_b = angle_to_normal(pair[1], -d);
    if (std::abs(at_a - cone_rad) < 1e-6 || std::abs(at_b - cone_rad) < 1e-6) return;
    const bool expected = at_a < cone_rad && at_b < cone_rad;
    antipodal += expected;
    EXPECT_EQ(maps.InM(pair), expected) << shape.name << " " << testing::PrintToString(pair);
  });
  EXPECT_GT(antipodal, 0u) << shape.name;
}

TEST(MapLawsTest, NonStickyPairsOfAPolygonAreTheAntipodalGrasps) {
  ExpectAntipodalPairs(BuiltinObject("polygon"), 0.26, 200);
  ExpectAntipodalPairs(BuiltinObject("square200"), 0.3, 160);
  std::mt19937_64 rng(21);
  for (int i = 0; i < 3; ++i) {
    ExpectAntipodalPairs(test::RandomStarShape(ContourKind::kPolygon, rng), 0.4, 150);
  }
}

}  // namespace
}  // namespace microdex
