#include "planner/contact/params.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace microdex {
namespace {

using ::testing::HasSubstr;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// The message of the invalid_argument that ValidateParams throws for `params`.
std::string ErrorOf(const ModelParams& params) {
  try {
    ValidateParams(params);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

ModelParams WithCustomHand(int bases) {
  ModelParams params;
  params.hand.preset = "custom";
  for (int i = 0; i < bases; ++i) params.hand.bases.push_back({{0, 50}, {-100, 0}, {100, 100}});
  return params;
}

TEST(ValidateParamsTest, AcceptsDefaults) { EXPECT_NO_THROW(ValidateParams(ModelParams{})); }

TEST(ValidateParamsTest, AcceptsBoundaryValues) {
  ModelParams params;
  params.fingers = 2;
  params.mu = 0;
  params.pull_off_uN = 0;
  params.gap_um = 0;
  params.corner_clearance_um = 0;
  params.min_margin = 0;
  EXPECT_NO_THROW(ValidateParams(params));
  params.fingers = 5;
  EXPECT_NO_THROW(ValidateParams(params));
}

TEST(ValidateParamsTest, RejectsFingerCountOutsideTwoToFive) {
  ModelParams params;
  params.fingers = 1;
  EXPECT_EQ(ErrorOf(params), "fingers must be between 2 and 5, got 1");
  params.fingers = 6;
  EXPECT_EQ(ErrorOf(params), "fingers must be between 2 and 5, got 6");
}

TEST(ValidateParamsTest, RejectsNonPositiveOrNonFiniteRadius) {
  ModelParams params;
  params.radius_um = -1;
  EXPECT_EQ(ErrorOf(params), "radius_um must be positive, got -1");
  params.radius_um = 0;
  EXPECT_EQ(ErrorOf(params), "radius_um must be positive, got 0");
  params.radius_um = kInf;
  EXPECT_EQ(ErrorOf(params), "radius_um must be finite, got inf");
  params.radius_um = kNan;
  EXPECT_THAT(ErrorOf(params), HasSubstr("radius_um must be finite, got"));
  EXPECT_THAT(ErrorOf(params), HasSubstr("nan"));
}

// Verifies the finding "a huge radius_um overflows the rotation grid and the message
// blames the rotation": the radius against the step is refused, with both values.
TEST(ValidateParamsTest, RejectsARadiusTooLargeForTheStep) {
  ModelParams params;
  params.radius_um = 1e12;
  params.step_um = 0.5;
  EXPECT_EQ(ErrorOf(params),
            "radius_um / step_um must be at most 159154 (one turn in at most 1000000 rotation steps), "
            "got 1e+12 / 0.5");
  params.radius_um = 1000;  // 12566 steps a turn
  EXPECT_EQ(ErrorOf(params), "(no error)");
}

TEST(ValidateParamsTest, RejectsNegativeOrNonFiniteFriction) {
  ModelParams params;
  params.mu = -0.1;
  EXPECT_EQ(ErrorOf(params), "mu must be non-negative, got -0.1");
  params.mu = kInf;
  EXPECT_EQ(ErrorOf(params), "mu must be finite, got inf");
}

TEST(ValidateParamsTest, RejectsNegativePullOff) {
  ModelParams params;
  params.pull_off_uN = -0.5;
  EXPECT_EQ(ErrorOf(params), "pull_off_uN must be non-negative, got -0.5");
}

TEST(ValidateParamsTest, RejectsNonPositiveStep) {
  ModelParams params;
  params.step_um = 0;
  EXPECT_EQ(ErrorOf(params), "step_um must be positive, got 0");
  params.step_um = -0.25;
  EXPECT_EQ(ErrorOf(params), "step_um must be positive, got -0.25");
}

TEST(ValidateParamsTest, RejectsNegativeGap) {
  ModelParams params;
  params.gap_um = -2;
  EXPECT_EQ(ErrorOf(params), "gap_um must be non-negative, got -2");
}

TEST(ValidateParamsTest, RejectsCornerAngleOutsideOpenInterval) {
  ModelParams params;
  params.corner_deg = 0;
  EXPECT_EQ(ErrorOf(params), "corner_deg must be in (0, 180), got 0");
  params.corner_deg = 180;
  EXPECT_EQ(ErrorOf(params), "corner_deg must be in (0, 180), got 180");
  params.corner_deg = kNan;
  EXPECT_THAT(ErrorOf(params), HasSubstr("corner_deg must be in (0, 180), got"));
  params.corner_deg = 179.5;
  EXPECT_NO_THROW(ValidateParams(params));
}

TEST(ValidateParamsTest, RejectsNegativeCornerClearance) {
  ModelParams params;
  params.corner_clearance_um = -0.1;
  EXPECT_EQ(ErrorOf(params), "corner_clearance_um must be non-negative, got -0.1");
}

TEST(ValidateParamsTest, RejectsNegativeMinMargin) {
  ModelParams params;
  params.min_margin = -1e-3;
  EXPECT_EQ(ErrorOf(params), "min_margin must be non-negative, got -0.001");
}

TEST(ValidateParamsTest, RejectsNonFiniteWrenches) {
  ModelParams params;
  params.w_ext = {0, kInf, 0};
  EXPECT_EQ(ErrorOf(params), "w_ext must be finite, got [0, inf, 0]");
  params.w_ext = {};
  params.w_sub = {1, 2, -kInf};
  EXPECT_EQ(ErrorOf(params), "w_sub must be finite, got [1, 2, -inf]");
}

// Verifies MODEL.md section 6: every cost must be positive.
TEST(ValidateParamsTest, RejectsNonPositiveCosts) {
  ModelParams params;
  params.cost_add_um = 0;
  EXPECT_EQ(ErrorOf(params), "cost_add_um must be positive, got 0");
  params = {};
  params.cost_readd_um = -8;
  EXPECT_EQ(ErrorOf(params), "cost_readd_um must be positive, got -8");
  params = {};
  params.cost_remove_um = 0;
  EXPECT_EQ(ErrorOf(params), "cost_remove_um must be positive, got 0");
}

TEST(ValidateParamsTest, AcceptsPresetHandsWithoutBases) {
  for (const char* preset : {"default", "triangular", "rectangular"}) {
    ModelParams params;
    params.hand.preset = preset;
    EXPECT_NO_THROW(ValidateParams(params)) << preset;
  }
}

TEST(ValidateParamsTest, RejectsUnknownHandPreset) {
  ModelParams params;
  params.hand.preset = "octopus";
  EXPECT_EQ(ErrorOf(params),
            "hand.preset must be one of default, triangular, rectangular, custom, got \"octopus\"");
}

TEST(ValidateParamsTest, AcceptsCustomHandWithOneBasePerFinger) {
  EXPECT_NO_THROW(ValidateParams(WithCustomHand(3)));
}

TEST(ValidateParamsTest, RejectsCustomHandWithWrongBaseCount) {
  EXPECT_EQ(ErrorOf(WithCustomHand(2)), "hand.bases must be one base per finger (3), got 2 bases");
  EXPECT_EQ(ErrorOf(WithCustomHand(0)), "hand.bases must be one base per finger (3), got 0 bases");
}

TEST(ValidateParamsTest, RejectsBaseRegionWithMinAboveMax) {
  ModelParams params = WithCustomHand(3);
  params.hand.bases[1].region_min_um = {-100, 101};
  EXPECT_EQ(
      ErrorOf(params),
      "hand.bases[1].region_min_um must be at most region_max_um [100, 100], got [-100, 101]");
}

TEST(ValidateParamsTest, RejectsNonFiniteBaseHome) {
  ModelParams params = WithCustomHand(3);
  params.hand.bases[2].home_um = {kInf, 0};
  EXPECT_EQ(ErrorOf(params), "hand.bases[2].home_um must be finite, got [inf, 0]");
}

TEST(ValidateParamsTest, RejectsNonFiniteObjectPosition) {
  ModelParams params;
  params.object_position_um = {0, -kInf};
  EXPECT_EQ(ErrorOf(params), "object_position_um must be finite, got [0, -inf]");
}

}  // namespace
}  // namespace microdex
