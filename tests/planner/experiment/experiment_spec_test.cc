#include "planner/experiment/experiment_spec.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "planner/io/builtin_objects.h"

namespace microdex {
namespace {

template <typename Fn>
std::string ErrorOf(Fn fn) {
  try {
    fn();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

ExperimentSpec PolygonSpec() {
  ExperimentSpec spec;
  spec.objects.push_back({"builtin:polygon", BuiltinObject("polygon"), BuiltinScenarioParams("polygon")});
  spec.rotations_deg = {45, 90};
  spec.trials = 5;
  return spec;
}

TEST(ExperimentSpecTest, ParsesRotationListsWithBlanks) {
  EXPECT_EQ(ParseRotations("45, 90,135 ,-180"), (std::vector<double>{45, 90, 135, -180}));
}

TEST(ExperimentSpecTest, RejectsAnEmptyRotationList) {
  EXPECT_EQ(ErrorOf([] { ParseRotations(""); }),
            "the list of rotation amplitudes is empty (e.g. 45,90,135,180)");
}

TEST(ExperimentSpecTest, RejectsARotationThatIsNotANumber) {
  EXPECT_EQ(ErrorOf([] { ParseRotations("45,ninety"); }),
            "rotation amplitude 'ninety' is not a finite number of degrees");
  EXPECT_EQ(ErrorOf([] { ParseRotations("45,,90"); }),
            "rotation amplitude '' is not a finite number of degrees");
}

TEST(ExperimentSpecTest, ParsesConditions) {
  EXPECT_EQ(ParseConditions("non-sticky,sticky"),
            (std::vector<Condition>{Condition::kNonSticky, Condition::kSticky}));
}

TEST(ExperimentSpecTest, RejectsAnUnknownCondition) {
  EXPECT_EQ(ErrorOf([] { ParseConditions("sticky,slippery"); }),
            "unknown condition 'slippery' (known: sticky, non-sticky)");
}

TEST(ExperimentSpecTest, RejectsARepeatedOrEmptyConditionList) {
  EXPECT_EQ(ErrorOf([] { ParseConditions("sticky,sticky"); }), "condition 'sticky' is given twice");
  EXPECT_EQ(ErrorOf([] { ParseConditions(""); }),
            "the list of conditions is empty (known: sticky, non-sticky)");
}

TEST(ExperimentSpecTest, ParsesAShard) {
  EXPECT_EQ(ParseShard("2/3"), (Shard{2, 3}));
}

TEST(ExperimentSpecTest, RejectsShardsOutOfRange) {
  EXPECT_EQ(ErrorOf([] { ParseShard("3/3"); }),
            "shard 3/3 is out of range: it needs N >= 1 and 0 <= i < N");
  EXPECT_EQ(ErrorOf([] { ParseShard("0/0"); }),
            "shard 0/0 is out of range: it needs N >= 1 and 0 <= i < N");
  EXPECT_EQ(ErrorOf([] { ParseShard("-1/2"); }),
            "shard -1/2 is out of range: it needs N >= 1 and 0 <= i < N");
}

TEST(ExperimentSpecTest, RejectsAMalformedShard) {
  EXPECT_EQ(ErrorOf([] { ParseShard("1of3"); }),
            "shard must be i/N with integers 0 <= i < N, got '1of3'");
  EXPECT_EQ(ErrorOf([] { ParseShard("1/"); }), "shard must be i/N with integers 0 <= i < N, got '1/'");
}

TEST(ExperimentSpecTest, AcceptsThePaperStudy) {
  ExperimentSpec spec = PolygonSpec();
  spec.rotations_deg = {45, 90, 135, 180};
  spec.trials = 50;
  EXPECT_NO_THROW(ValidateExperimentSpec(spec));
}

TEST(ExperimentSpecTest, RejectsZeroTrials) {
  ExperimentSpec spec = PolygonSpec();
  spec.trials = 0;
  EXPECT_EQ(ErrorOf([&] { ValidateExperimentSpec(spec); }), "trials must be in [1, 1000000], got 0");
}

TEST(ExperimentSpecTest, RejectsNoAmplitude) {
  ExperimentSpec spec = PolygonSpec();
  spec.rotations_deg.clear();
  EXPECT_EQ(ErrorOf([&] { ValidateExperimentSpec(spec); }),
            "an experiment needs at least one rotation amplitude");
}

TEST(ExperimentSpecTest, RejectsARepeatedAmplitude) {
  ExperimentSpec spec = PolygonSpec();
  spec.rotations_deg = {45, 90, 45};
  EXPECT_EQ(ErrorOf([&] { ValidateExperimentSpec(spec); }), "rotation amplitude 45 is given twice");
}

TEST(ExperimentSpecTest, RejectsNoCondition) {
  ExperimentSpec spec = PolygonSpec();
  spec.conditions.clear();
  EXPECT_EQ(ErrorOf([&] { ValidateExperimentSpec(spec); }),
            "an experiment needs at least one condition (sticky, non-sticky)");
}

TEST(ExperimentSpecTest, RejectsAShardOutOfRange) {
  ExperimentSpec spec = PolygonSpec();
  spec.shard = {3, 3};
  EXPECT_EQ(ErrorOf([&] { ValidateExperimentSpec(spec); }),
            "shard 3/3 is out of range: it needs N >= 1 and 0 <= i < N");
}

TEST(ExperimentSpecTest, StickyNeedsAPullOffForce) {
  ExperimentSpec spec = PolygonSpec();
  spec.objects[0].params.pull_off_uN = 0;
  EXPECT_EQ(ErrorOf([&] { ValidateExperimentSpec(spec); }),
            "condition 'sticky' needs pull_off_uN > 0, got 0 for object 'polygon' (set pull_off_uN "
            "in the configuration)");
  spec.conditions = {Condition::kNonSticky};
  EXPECT_NO_THROW(ValidateExperimentSpec(spec));
}

TEST(ExperimentSpecTest, RejectsTwoObjectsOfTheSameName) {
  ExperimentSpec spec = PolygonSpec();
  spec.objects.push_back(spec.objects[0]);
  EXPECT_EQ(ErrorOf([&] { ValidateExperimentSpec(spec); }),
            "two objects are named 'polygon'; object names key the records and must differ");
}

TEST(ExperimentSpecTest, NonStickyDropsOnlyThePullOffForce) {
  const ExperimentSpec spec = PolygonSpec();
  const ModelParams non_sticky = ConditionParams(spec.objects[0], Condition::kNonSticky);
  EXPECT_EQ(non_sticky.pull_off_uN, 0);
  EXPECT_EQ(non_sticky.mu, spec.objects[0].params.mu);
  EXPECT_EQ(ConditionParams(spec.objects[0], Condition::kSticky).pull_off_uN, 1.5);
}

}  // namespace
}  // namespace microdex
