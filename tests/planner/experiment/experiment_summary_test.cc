#include "planner/experiment/experiment_summary.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace microdex {
namespace {

StudyLayout TwoAmplitudes() {
  StudyLayout layout;
  layout.objects = {"disk"};
  layout.rotations_deg = {45, 90};
  layout.trials = 3;
  layout.conditions = {Condition::kSticky, Condition::kNonSticky};
  return layout;
}

TrialRecord Record(Condition condition, double rotation, int trial, PlanStatus status, double cost = 0,
                   int gaiting = 0) {
  TrialRecord r;
  r.object = "disk";
  r.condition = condition;
  r.rotation_deg = rotation;
  r.trial = trial;
  r.status = status;
  r.cost_um = cost;
  r.gaiting_steps = gaiting;
  r.expansions = 10 * (trial + 1);
  return r;
}

constexpr Condition kS = Condition::kSticky;
constexpr Condition kN = Condition::kNonSticky;
constexpr PlanStatus kFound = PlanStatus::kFound;

// At 45 deg: sticky converges in trials 0, 1 (costs 10, 20) and hits the budget in 2;
// non-sticky converges in 0, 2 (costs 160, 170) and finds no path in 1.
std::vector<TrialRecord> Records() {
  return {Record(kS, 45, 0, kFound, 10, 0),  Record(kN, 45, 0, kFound, 160, 1),
          Record(kS, 45, 1, kFound, 20, 2),  Record(kN, 45, 1, PlanStatus::kNoPath),
          Record(kS, 45, 2, PlanStatus::kTimeout), Record(kN, 45, 2, kFound, 170, 1),
          Record(kS, 90, 0, kFound, 8, 0),   Record(kN, 90, 0, kFound, 8, 0),
          Record(kS, 90, 1, kFound, 8, 0),   Record(kN, 90, 1, kFound, 158, 1),
          Record(kS, 90, 2, kFound, 8, 0),   Record(kN, 90, 2, kFound, 158, 1)};
}

TEST(ExperimentSummaryTest, CountsOutcomesApart) {
  const std::vector<TrialRecord> records = Records();
  const ExperimentSummary summary = Summarize(TwoAmplitudes(), records);
  ASSERT_EQ(summary.results.size(), 4u);  // sticky 45, 90, non-sticky 45, 90
  const ConditionSummary& s45 = summary.results[0];
  EXPECT_EQ(s45.condition, kS);
  EXPECT_EQ(s45.rotation_deg, 45);
  EXPECT_EQ(s45.trials, 3u);
  EXPECT_EQ(s45.converged, 2u);
  EXPECT_EQ(s45.budget_hit, 1u);
  EXPECT_EQ(s45.no_path, 0u);
  const ConditionSummary& n45 = summary.results[2];
  EXPECT_EQ(n45.condition, kN);
  EXPECT_EQ(n45.converged, 2u);
  EXPECT_EQ(n45.no_path, 1u);
  EXPECT_EQ(n45.budget_hit, 0u);
}

TEST(ExperimentSummaryTest, ConvergenceHasItsWilsonInterval) {
  const std::vector<TrialRecord> records = Records();
  const ConditionSummary s45 = Summarize(TwoAmplitudes(), records).results[0];
  EXPECT_DOUBLE_EQ(s45.convergence_rate, 2.0 / 3.0);
  const Interval expected = WilsonInterval(2, 3);
  EXPECT_EQ(s45.convergence_ci95.lo, expected.lo);
  EXPECT_EQ(s45.convergence_ci95.hi, expected.hi);
}

TEST(ExperimentSummaryTest, CostsAndStepsAreOverConvergedTrials) {
  const std::vector<TrialRecord> records = Records();
  const ConditionSummary s45 = Summarize(TwoAmplitudes(), records).results[0];
  EXPECT_EQ(s45.cost_um.count, 2u);
  EXPECT_DOUBLE_EQ(s45.cost_um.mean, 15);
  EXPECT_NEAR(s45.cost_um.sd, std::sqrt(50.0), 1e-12);  // (25 + 25) / (2 - 1)
  EXPECT_DOUBLE_EQ(s45.gaiting_steps_mean, 1);
  EXPECT_DOUBLE_EQ(s45.expansions_mean, 20);  // 10, 20, 30 over all trials
  EXPECT_EQ(s45.expansions_max, 30u);
}

// At 45 deg only trial 0 converged in both conditions (10 vs 160); at 90 all three.
TEST(ExperimentSummaryTest, PairsOnlyTrialsConvergedInBothConditions) {
  const std::vector<TrialRecord> records = Records();
  const ExperimentSummary summary = Summarize(TwoAmplitudes(), records);
  ASSERT_EQ(summary.paired.size(), 3u);
  const PairedSummary& p45 = summary.paired[0];
  EXPECT_EQ(*p45.rotation_deg, 45);
  EXPECT_EQ(p45.pairs, 1u);
  EXPECT_DOUBLE_EQ(p45.cost_difference_um.mean, 150);
  EXPECT_DOUBLE_EQ(p45.relative_saving.mean, 150.0 / 160.0);
  const PairedSummary& p90 = summary.paired[1];
  EXPECT_EQ(p90.pairs, 3u);
  EXPECT_DOUBLE_EQ(p90.cost_difference_um.mean, 100);  // 0, 150, 150
  EXPECT_NEAR(p90.cost_difference_um.sd, std::sqrt((100.0 * 100 + 50 * 50 + 50 * 50) / 2), 1e-9);
  EXPECT_NEAR(p90.relative_saving.mean, (0 + 2 * 150.0 / 158.0) / 3, 1e-12);
  EXPECT_NEAR(p90.saving_of_means, 1 - 24.0 / 324.0, 1e-12);
  const PairedSummary& pooled = summary.paired[2];
  EXPECT_FALSE(pooled.rotation_deg.has_value());
  EXPECT_EQ(pooled.pairs, 4u);
  EXPECT_DOUBLE_EQ(pooled.cost_difference_um.mean, (150.0 + 0 + 150 + 150) / 4);
}

TEST(ExperimentSummaryTest, NoPairsWithoutBothConditions) {
  StudyLayout layout = TwoAmplitudes();
  layout.conditions = {kS};
  std::vector<TrialRecord> records;
  for (const TrialRecord& r : Records()) {
    if (r.condition == kS) records.push_back(r);
  }
  const ExperimentSummary summary = Summarize(layout, records);
  EXPECT_EQ(summary.results.size(), 2u);
  EXPECT_TRUE(summary.paired.empty());
}

TEST(ExperimentSummaryTest, SortRecordsOrdersByObjectAmplitudeTrialCondition) {
  std::vector<TrialRecord> records = Records();
  std::vector<TrialRecord> shuffled(records.rbegin(), records.rend());
  SortRecords(TwoAmplitudes(), shuffled);
  EXPECT_EQ(shuffled, records);
}

TEST(ExperimentSummaryTest, SortRecordsRejectsARepeatedRecord) {
  std::vector<TrialRecord> records = Records();
  records.push_back(records[3]);
  try {
    SortRecords(TwoAmplitudes(), records);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "two records of object 'disk', non-sticky, rotation 45, trial 1");
  }
}

TEST(ExperimentSummaryTest, SortRecordsRejectsARecordOutsideTheStudy) {
  std::vector<TrialRecord> records = Records();
  records[0].rotation_deg = 60;
  try {
    SortRecords(TwoAmplitudes(), records);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "rotation amplitude 60 is not part of the study");
  }
}

}  // namespace
}  // namespace microdex
