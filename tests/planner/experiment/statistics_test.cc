#include "planner/experiment/statistics.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace microdex {
namespace {

// 45 successes of 50, z = 1.959964: p = 0.9, z^2 = 3.841459, z^2/n = 0.076829;
// centre = (0.9 + 0.038415) / 1.076829 = 0.871470;
// half = 1.959964 / 1.076829 * sqrt(0.9 * 0.1 / 50 + 3.841459 / 10000) = 1.820131 * 0.046735
//      = 0.085064; so [0.786406, 0.956534] (also by hand in Python).
TEST(WilsonIntervalTest, MatchesAHandComputedBinomialCase) {
  const Interval ci = WilsonInterval(45, 50);
  EXPECT_NEAR(ci.lo, 0.7864, 5e-5);
  EXPECT_NEAR(ci.hi, 0.9565, 5e-5);
}

// With no success the interval is [0, z^2 / (n + z^2)] = [0, 3.841459 / 53.841459].
TEST(WilsonIntervalTest, NoSuccessGivesZeroAndTheRuleOfThreeLikeBound) {
  const Interval ci = WilsonInterval(0, 50);
  EXPECT_EQ(ci.lo, 0.0);
  EXPECT_NEAR(ci.hi, 3.841459 / 53.841459, 1e-6);
}

TEST(WilsonIntervalTest, AllSuccessesGiveExactlyOneAsUpperBound) {
  const Interval ci = WilsonInterval(50, 50);
  EXPECT_EQ(ci.hi, 1.0);
  EXPECT_NEAR(ci.lo, 50.0 / 53.841459, 1e-6);
}

TEST(WilsonIntervalTest, NoTrialGivesTheWholeRange) {
  const Interval ci = WilsonInterval(0, 0);
  EXPECT_EQ(ci.lo, 0.0);
  EXPECT_EQ(ci.hi, 1.0);
}

TEST(WilsonIntervalTest, MoreSuccessesThanTrialsIsAnError) {
  try {
    WilsonInterval(6, 5);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "successes must not exceed trials, got 6 of 5");
  }
}

// {1, 2, 3, 4}: mean 2.5, sd sqrt(5/3); type-7 quartiles at h = 0.75, 1.5, 2.25 (0-based):
// 1.75, 2.5, 3.25.
TEST(DescribeTest, GivesMeanSampleSdAndType7Quartiles) {
  const std::vector<double> v = {3, 1, 4, 2};
  const SampleStats s = Describe(v);
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.sd, std::sqrt(5.0 / 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.min, 1);
  EXPECT_DOUBLE_EQ(s.q1, 1.75);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.q3, 3.25);
  EXPECT_DOUBLE_EQ(s.max, 4);
}

TEST(DescribeTest, OneValueHasZeroSpread) {
  const std::vector<double> v = {7};
  const SampleStats s = Describe(v);
  EXPECT_EQ(s.count, 1u);
  EXPECT_EQ(s.mean, 7);
  EXPECT_EQ(s.sd, 0);
  EXPECT_EQ(s.q1, 7);
  EXPECT_EQ(s.q3, 7);
}

TEST(DescribeTest, EmptySampleIsAllZero) {
  const SampleStats s = Describe({});
  EXPECT_EQ(s.count, 0u);
  EXPECT_EQ(s.mean, 0);
  EXPECT_EQ(s.max, 0);
}

}  // namespace
}  // namespace microdex
