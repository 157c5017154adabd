#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/client/run_cli.h"

namespace microdex {
namespace {

using testing::CliResult;
using testing::ReadText;
using testing::RunCli;
using testing::TestDir;
using testing::WriteText;
using ::testing::HasSubstr;

// A small, fast study: the polygon scenario (triangular hand) at a 4 um step.
const std::string kSmall =
    "experiment --object builtin:polygon --step-um 4 --rotations 45,90 --trials 4 "
    "--max-expansions 20000 --threads 2";

void ExpectBadInput(const CliResult& result, const std::string& message) {
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_THAT(result.err, HasSubstr("microdex: error: " + message));
  EXPECT_EQ(result.out, "");
}

// The Experiment JSON of `path` without its timing, as text.
std::string ResultText(const std::filesystem::path& path) {
  nlohmann::json json = nlohmann::json::parse(ReadText(path));
  json.erase("timing");
  return json.dump();
}

// Verifies that an output file that cannot be written (here a directory stands where
// trials.csv goes) is an error naming it, exit 1, and is not listed as written.
TEST(ExperimentCliTest, AnOutputThatCannotBeWrittenIsAnErrorNamingIt) {
  const auto dir = TestDir();
  std::filesystem::create_directories(dir / "out" / "trials.csv");
  const CliResult result = RunCli(dir, kSmall + " --trials 1 --rotations 45 --no-images --out out");
  EXPECT_EQ(result.exit_code, 1) << result.out << result.err;
  EXPECT_THAT(result.err, HasSubstr("cannot write 'out/trials.csv': Is a directory"));
  EXPECT_THAT(result.out, ::testing::Not(HasSubstr("trials.csv")));
}

TEST(ExperimentCliTest, RejectsAnEmptyListOfAmplitudes) {
  ExpectBadInput(RunCli(TestDir(), kSmall + " --rotations ''"),
                 "the list of rotation amplitudes is empty (e.g. 45,90,135,180)");
}

TEST(ExperimentCliTest, RejectsZeroTrials) {
  ExpectBadInput(RunCli(TestDir(), kSmall + " --trials 0"), "trials must be in [1, 1000000], got 0");
}

TEST(ExperimentCliTest, RejectsAnUnknownCondition) {
  ExpectBadInput(RunCli(TestDir(), kSmall + " --conditions sticky,dry"),
                 "unknown condition 'dry' (known: sticky, non-sticky)");
}

TEST(ExperimentCliTest, RejectsShardsOutOfRange) {
  ExpectBadInput(RunCli(TestDir(), kSmall + " --shard 3/3"),
                 "shard 3/3 is out of range: it needs N >= 1 and 0 <= i < N");
  ExpectBadInput(RunCli(TestDir(), kSmall + " --shard 0/0"),
                 "shard 0/0 is out of range: it needs N >= 1 and 0 <= i < N");
}

TEST(ExperimentCliTest, RejectsStickyWithoutAPullOffForce) {
  const auto dir = TestDir();
  WriteText(dir, "dry.json", R"({"pull_off_uN": 0})");
  ExpectBadInput(RunCli(dir, kSmall + " --config dry.json"),
                 "condition 'sticky' needs pull_off_uN > 0, got 0 for object 'polygon'");
}

TEST(ExperimentCliTest, RejectsABadSeed) {
  ExpectBadInput(RunCli(TestDir(), kSmall + " --seed -3"),
                 "--seed expects an integer in 0..18446744073709551615, got '-3'");
}

TEST(ExperimentCliTest, WritesJsonCsvAndFigures) {
  const auto dir = TestDir();
  const CliResult result = RunCli(dir, kSmall + " --out out");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("wall time "));
  for (const char* name : {"experiment.json", "trials.csv", "results.csv", "paired.csv",
                           "polygon_costs.png", "polygon_costs.svg", "polygon_m2_overlay.png",
                           "polygon_m2_overlay.svg"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / name)) << name;
  }
  const nlohmann::json json = nlohmann::json::parse(ReadText(dir / "out" / "experiment.json"));
  EXPECT_EQ(json.at("records").size(), 2u * 4 * 2);
}

TEST(ExperimentCliTest, ShardsMergeToTheUnshardedJson) {
  const auto dir = TestDir();
  ASSERT_EQ(RunCli(dir, kSmall + " --no-images --out whole").exit_code, 0);
  for (const char* shard : {"0/3", "1/3", "2/3"}) {
    const CliResult part = RunCli(dir, kSmall + " --threads 1 --out parts --shard " + shard);
    ASSERT_EQ(part.exit_code, 0) << part.err;
  }
  const CliResult merged = RunCli(dir,
                                  "experiment merge --no-images --out merged parts/experiment.shard-2-of-3.json "
                                  "parts/experiment.shard-0-of-3.json parts/experiment.shard-1-of-3.json");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_THAT(merged.out, HasSubstr("summed over 3 parts"));
  EXPECT_EQ(ResultText(dir / "merged" / "experiment.json"), ResultText(dir / "whole" / "experiment.json"));
  EXPECT_EQ(ReadText(dir / "merged" / "trials.csv"), ReadText(dir / "whole" / "trials.csv"));
}

TEST(ExperimentCliTest, MergeRejectsInconsistentShards) {
  const auto dir = TestDir();
  ASSERT_EQ(RunCli(dir, kSmall + " --out a --shard 0/2").exit_code, 0);
  ASSERT_EQ(RunCli(dir, kSmall + " --out b --seed 9 --shard 1/2").exit_code, 0);
  ExpectBadInput(RunCli(dir, "experiment merge --out m a/experiment.shard-0-of-2.json "
                             "b/experiment.shard-1-of-2.json"),
                 "shard 1/2 belongs to another study than shard 0/2 (they differ in \"seed\")");
}

TEST(ExperimentCliTest, MergeRejectsAMissingShard) {
  const auto dir = TestDir();
  ASSERT_EQ(RunCli(dir, kSmall + " --out a --shard 1/2").exit_code, 0);
  ExpectBadInput(RunCli(dir, "experiment merge --out m a/experiment.shard-1-of-2.json"),
                 "shard 0/2 is missing");
}

TEST(ExperimentCliTest, MergeRejectsAFileThatIsNotAnExperiment) {
  const auto dir = TestDir();
  WriteText(dir, "maps.json", R"({"samples": 3})");
  ExpectBadInput(RunCli(dir, "experiment merge maps.json"),
                 "'maps.json': not an Experiment JSON (no \"format\": \"microdex-experiment\")");
}

}  // namespace
}  // namespace microdex
