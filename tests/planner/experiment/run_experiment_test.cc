#include "planner/experiment/run_experiment.h"

#include <array>
#include <atomic>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "planner/experiment/experiment_report.h"
#include "planner/io/builtin_objects.h"

namespace microdex {
namespace {

// A small, fast study: the polygon scenario (triangular hand, travel regions) at a 3 um
// step and the disk with the default hand at 4 um, two amplitudes, five trials.
ExperimentSpec SmallSpec() {
  ExperimentSpec spec;
  ModelParams polygon = BuiltinScenarioParams("polygon");
  polygon.step_um = 3;
  ModelParams disk = BuiltinScenarioParams("disk");
  disk.step_um = 4;
  spec.objects.push_back({"builtin:polygon", BuiltinObject("polygon"), polygon});
  spec.objects.push_back({"builtin:disk", BuiltinObject("disk"), disk});
  spec.rotations_deg = {45, 120};
  spec.trials = 5;
  spec.seed = 11;
  spec.max_expansions = 20000;
  return spec;
}

ExperimentRun RunStudy(const ExperimentSpec& spec, int threads) {
  ExperimentOptions options;
  options.threads = threads;
  return RunExperiment(spec, options);
}

// The Experiment JSON without its timing, as text.
std::string ResultText(const ExperimentReport& report) {
  nlohmann::json json = ExperimentReportToJson(report);
  json.erase("timing");
  return json.dump();
}

class RunExperimentTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { base_ = new ExperimentRun(RunStudy(SmallSpec(), 2)); }
  static void TearDownTestSuite() { delete base_; }
  static const ExperimentRun& base() { return *base_; }

 private:
  static ExperimentRun* base_;
};

ExperimentRun* RunExperimentTest::base_ = nullptr;

TEST_F(RunExperimentTest, RunsEveryTrialUnderEveryCondition) {
  EXPECT_TRUE(base().complete);
  EXPECT_EQ(base().records.size(), 2u * 2 * 5 * 2);
  int found = 0;
  for (const TrialRecord& r : base().records) found += r.status == PlanStatus::kFound;
  EXPECT_GT(found, 0);
}

TEST_F(RunExperimentTest, SameSeedGivesIdenticalRecords) {
  const ExperimentSpec spec = SmallSpec();
  const ExperimentRun again = RunStudy(spec, 2);
  EXPECT_EQ(again.records, base().records);
  EXPECT_EQ(ResultText(MakeExperimentReport(spec, again)), ResultText(MakeExperimentReport(spec, base())));
}

TEST_F(RunExperimentTest, ThreadCountDoesNotChangeTheResult) {
  const ExperimentSpec spec = SmallSpec();
  EXPECT_EQ(RunStudy(spec, 1).records, base().records);
  EXPECT_EQ(RunStudy(spec, 3).records, base().records);
}

TEST_F(RunExperimentTest, ADifferentSeedDrawsDifferentGrasps) {
  ExperimentSpec spec = SmallSpec();
  spec.seed = 12;
  const ExperimentRun other = RunStudy(spec, 2);
  int differ = 0;
  for (std::size_t i = 0; i < other.records.size(); ++i) {
    differ += other.records[i].start != base().records[i].start;
  }
  EXPECT_GT(differ, 10);
}

// Verifies the merge through the JSON text that shard runs write.
TEST_F(RunExperimentTest, ShardsMergeToTheUnshardedResultExactly) {
  const ExperimentSpec spec = SmallSpec();
  std::vector<ExperimentReport> shards;
  std::size_t records = 0;
  for (const int index : {2, 0, 1}) {
    ExperimentSpec part = spec;
    part.shard = {index, 3};
    const ExperimentRun run = RunStudy(part, 2);
    records += run.records.size();
    const std::string text = ExperimentReportToJson(MakeExperimentReport(part, run)).dump(2);
    shards.push_back(ParseExperimentReport(nlohmann::json::parse(text), "shard"));
  }
  EXPECT_EQ(records, base().records.size());
  const ExperimentReport merged = MergeExperimentReports(shards);
  EXPECT_EQ(merged.parts, 3);
  EXPECT_EQ(ExperimentReportToJson(merged).at("timing").at("parts"), 3);
  EXPECT_EQ(ResultText(merged), ResultText(MakeExperimentReport(spec, base())));
}

TEST_F(RunExperimentTest, ConditionsShareTheInitialGraspOfATrial) {
  const std::vector<TrialRecord>& r = base().records;
  for (std::size_t i = 0; i + 1 < r.size(); i += 2) {
    ASSERT_EQ(r[i].condition, Condition::kSticky);
    ASSERT_EQ(r[i + 1].condition, Condition::kNonSticky);
    EXPECT_EQ(r[i].trial, r[i + 1].trial);
    EXPECT_EQ(r[i].start, r[i + 1].start);
  }
}

TEST_F(RunExperimentTest, InitialGraspsLieInTheNonStickyI2AndAreReachable) {
  const ExperimentSpec spec = SmallSpec();
  for (const TrialRecord& r : base().records) {
    const int o = r.object == "polygon" ? 0 : 1;
    const StudyObject& study = base().objects[o];
    const LazyMaps& non_sticky = *study.maps[static_cast<int>(Condition::kNonSticky)]->lazy;
    const std::array<int, 2> set{r.start[0].sample, r.start[1].sample};
    EXPECT_TRUE(non_sticky.InI(set));
    EXPECT_NE(r.start[0].finger, r.start[1].finger);
    for (const StartContact& c : r.start) {
      EXPECT_TRUE(study.hand->Reaches(c.finger, study.sampled->sample(c.sample).centre_um, 0.0));
    }
    EXPECT_NE(r.status, PlanStatus::kInvalidStart);
  }
}

// With no travel limits every pair of I_2 is one candidate (fingers 0 and 1): the
// count of candidates is |I_2| as the full maps count it.
TEST_F(RunExperimentTest, DefaultHandCandidatesAreExactlyTheNonStickyI2) {
  const StudyObject& disk = base().objects[1];
  ASSERT_TRUE(disk.hand->unlimited());
  const auto& maps = disk.maps[static_cast<int>(Condition::kNonSticky)];
  ASSERT_TRUE(maps->sizes.has_value());
  EXPECT_EQ(disk.grasps.size(), maps->sizes->I[2]);
  for (const auto& grasp : disk.grasps) {
    EXPECT_EQ(grasp[0].finger, 0);
    EXPECT_EQ(grasp[1].finger, 1);
  }
}

// With travel regions, each pair appears once per ordered finger pair that reaches it:
// at most 6 times for three fingers, and some finger pair reaches every candidate.
TEST_F(RunExperimentTest, HandCandidatesNameReachingFingers) {
  const StudyObject& polygon = base().objects[0];
  ASSERT_FALSE(polygon.hand->unlimited());
  std::set<std::array<int, 4>> distinct;
  for (const auto& g : polygon.grasps) {
    EXPECT_LT(g[0].sample, g[1].sample);
    distinct.insert({g[0].finger, g[0].sample, g[1].finger, g[1].sample});
  }
  EXPECT_EQ(distinct.size(), polygon.grasps.size());
  const auto& maps = polygon.maps[static_cast<int>(Condition::kNonSticky)];
  EXPECT_LE(polygon.grasps.size(), 6 * maps->sizes->I[2]);
}

TEST_F(RunExperimentTest, ATinyBudgetIsReportedAsBudgetHitNotNoPath) {
  ExperimentSpec spec = SmallSpec();
  spec.max_expansions = 1;
  const ExperimentRun run = RunStudy(spec, 2);
  int hit = 0;
  for (const TrialRecord& r : run.records) {
    EXPECT_TRUE(r.status == PlanStatus::kFound || r.status == PlanStatus::kTimeout)
        << RecordStatusName(r.status);
    hit += r.status == PlanStatus::kTimeout;
  }
  EXPECT_GT(hit, 0);
  const nlohmann::json json = ExperimentReportToJson(MakeExperimentReport(spec, run));
  int reported = 0;
  for (const nlohmann::json& r : json.at("results")) reported += r.at("budget_hit").get<int>();
  EXPECT_EQ(reported, hit);
}

TEST(RunExperimentStopTest, ACancelledRunIsIncompleteAndGivesNoReport) {
  const ExperimentSpec spec = SmallSpec();
  std::atomic<bool> cancelled{true};
  ExperimentOptions options;
  options.stop = StopCondition(StopCondition::Clock::time_point::max(), &cancelled);
  const ExperimentRun run = RunExperiment(spec, options);
  EXPECT_FALSE(run.complete);
  try {
    MakeExperimentReport(spec, run);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the experiment run was stopped before it ended");
  }
}

TEST(RunExperimentStopTest, RejectsZeroThreads) {
  ExperimentOptions options;
  options.threads = 0;
  try {
    RunExperiment(SmallSpec(), options);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "threads must be at least 1, got 0");
  }
}

}  // namespace
}  // namespace microdex
