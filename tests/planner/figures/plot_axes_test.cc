#include "planner/figures/plot_axes.h"

#include <cmath>
#include <random>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace microdex {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(NiceTicksTest, PicksRoundSpacings) {
  EXPECT_THAT(NiceTicks(0, 487, 8), ElementsAre(0, 100, 200, 300, 400));
  EXPECT_THAT(NiceTicks(-0.5, 9.5, 8), ElementsAre(0, 2, 4, 6, 8));
  const std::vector<double> fine = NiceTicks(0.1, 0.35, 6);
  ASSERT_EQ(fine.size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(fine[i], 0.1 + 0.05 * i, 1e-12);
}

TEST(NiceTicksTest, EmptyRangeGivesItsOnlyValue) { EXPECT_THAT(NiceTicks(3, 3, 5), ElementsAre(3)); }

TEST(NiceTicksTest, RejectsBadRanges) {
  EXPECT_THAT([] { NiceTicks(2, 1, 5); }, ThrowsMessage<std::invalid_argument>(HasSubstr("tick range is empty")));
  EXPECT_THAT([] { NiceTicks(NAN, 1, 5); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("tick range start must be finite, got nan")));
}

// Verifies over random ranges: between 1 and max_ticks ticks, all inside the range,
// evenly spaced by 1, 2 or 5 times a power of ten, never more than one spacing short
// of either end, and as many as a round spacing allows (the next finer one, half or
// less, would give too many).
TEST(NiceTicksTest, TicksAreFewRoundAndCoverTheRange) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> exponent(-3, 4), unit(0, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    const double scale = std::pow(10.0, exponent(random));
    const double lo = (unit(random) - 0.5) * scale, hi = lo + unit(random) * scale + 1e-9;
    const int max_ticks = 2 + trial % 10;
    const std::vector<double> ticks = NiceTicks(lo, hi, max_ticks);
    ASSERT_GE(ticks.size(), 1u);
    ASSERT_LE(static_cast<int>(ticks.size()), max_ticks);
    for (const double t : ticks) {
      EXPECT_GE(t, lo - 1e-9 * scale);
      EXPECT_LE(t, hi + 1e-9 * scale);
    }
    if (ticks.size() < 2) continue;
    const double spacing = ticks[1] - ticks[0];
    const double mantissa = spacing / std::pow(10.0, std::floor(std::log10(spacing) + 1e-9));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-6 || std::abs(mantissa - 2) < 1e-6 ||
                std::abs(mantissa - 5) < 1e-6)
        << spacing;
    EXPECT_LT(ticks.front() - lo, spacing * (1 + 1e-9));
    EXPECT_LT(hi - ticks.back(), spacing * (1 + 1e-9));
    const double finer = spacing / (std::abs(mantissa - 5) < 1e-6 ? 2.5 : 2);
    EXPECT_GT(std::floor(hi / finer + 1e-9) - std::ceil(lo / finer - 1e-9) + 1, max_ticks);
  }
}

TEST(FormatTickTest, UsesTheDecimalsOfTheSpacing) {
  EXPECT_EQ(FormatTick(200, 100), "200");
  EXPECT_EQ(FormatTick(0.15, 0.05), "0.15");
  EXPECT_EQ(FormatTick(2.5, 0.5), "2.5");
  EXPECT_EQ(FormatTick(-0.0001, 0.5), "0.0");  // no "-0.0"
}

TEST(PlotAreaTest, MapsDataCornersWithYUp) {
  PlotArea area;
  area.min_px = {10, 20};
  area.max_px = {110, 70};
  area.x_min = -1;
  area.x_max = 1;
  area.y_min = 0;
  area.y_max = 5;
  EXPECT_EQ(area.ToCanvas({-1, 0}), (Vec2{10, 70}));
  EXPECT_EQ(area.ToCanvas({1, 5}), (Vec2{110, 20}));
  EXPECT_EQ(area.ToCanvas({0, 2.5}), (Vec2{60, 45}));
}

TEST(LegendTest, BoxGrowsWithEntriesAndTheLongestLabel) {
  const LegendEntry one[] = {{{0, 0, 0}, "ab"}};
  const LegendEntry two[] = {{{0, 0, 0}, "ab"}, {{0, 0, 0}, "abcd"}};
  const Vec2 small = LegendSize(one), large = LegendSize(two);
  EXPECT_DOUBLE_EQ(large.x - small.x, TextWidthPx("abcd", 2) - TextWidthPx("ab", 2));
  EXPECT_GT(large.y, small.y);
}

}  // namespace
}  // namespace microdex
