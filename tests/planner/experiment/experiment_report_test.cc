#include "planner/experiment/experiment_report.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "planner/experiment/experiment_csv.h"
#include "planner/io/builtin_objects.h"

namespace microdex {
namespace {

// A tiny study: the polygon scenario at a 4 um step, two amplitudes, four trials.
ExperimentSpec TinySpec() {
  ExperimentSpec spec;
  ModelParams params = BuiltinScenarioParams("polygon");
  params.step_um = 4;
  spec.objects.push_back({"builtin:polygon", BuiltinObject("polygon"), params});
  spec.rotations_deg = {45, 90};
  spec.trials = 4;
  spec.max_expansions = 20000;
  return spec;
}

ExperimentReport Report(ExperimentSpec spec, Shard shard = {}) {
  spec.shard = shard;
  ExperimentOptions options;
  options.threads = 2;
  return MakeExperimentReport(spec, RunExperiment(spec, options));
}

// The report through its JSON text, as a shard file gives it.
ExperimentReport Reread(const ExperimentReport& report) {
  return ParseExperimentReport(nlohmann::json::parse(ExperimentReportToJson(report).dump()), "file");
}

template <typename Fn>
std::string ErrorOf(Fn fn) {
  try {
    fn();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

class ExperimentReportTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    whole_ = new ExperimentReport(Report(TinySpec()));
    shards_ = new std::vector<ExperimentReport>{Report(TinySpec(), {0, 2}), Report(TinySpec(), {1, 2})};
  }
  static void TearDownTestSuite() {
    delete whole_;
    delete shards_;
  }
  static const ExperimentReport& whole() { return *whole_; }
  static const std::vector<ExperimentReport>& shards() { return *shards_; }

 private:
  static ExperimentReport* whole_;
  static std::vector<ExperimentReport>* shards_;
};

ExperimentReport* ExperimentReportTest::whole_ = nullptr;
std::vector<ExperimentReport>* ExperimentReportTest::shards_ = nullptr;

TEST_F(ExperimentReportTest, JsonHasTheDocumentedResultKeys) {
  const nlohmann::json json = ExperimentReportToJson(whole());
  EXPECT_EQ(json.at("format"), "microdex-experiment");
  EXPECT_FALSE(json.contains("shard"));
  ASSERT_EQ(json.at("results").size(), 2u * 2);
  for (const char* key : {"object", "condition", "rotation_deg", "trials", "converged",
                          "convergence_rate", "convergence_ci95", "cost_mean_um", "cost_sd_um",
                          "gaiting_steps_mean", "budget_hit", "no_path"}) {
    EXPECT_TRUE(json.at("results")[0].contains(key)) << key;
  }
  EXPECT_EQ(json.at("records").size(), 2u * 4 * 2);
  EXPECT_EQ(json.at("paired").size(), 3u);  // two amplitudes and the pooled row
}

TEST_F(ExperimentReportTest, RereadingGivesTheSameJson) {
  EXPECT_EQ(ExperimentReportToJson(Reread(whole())).dump(), ExperimentReportToJson(whole()).dump());
}

TEST_F(ExperimentReportTest, MergeOrderDoesNotMatter) {
  const std::vector<ExperimentReport> reversed = {Reread(shards()[1]), Reread(shards()[0])};
  nlohmann::json merged = ExperimentReportToJson(MergeExperimentReports(reversed));
  nlohmann::json expected = ExperimentReportToJson(whole());
  merged.erase("timing");
  expected.erase("timing");
  EXPECT_EQ(merged.dump(), expected.dump());
}

TEST_F(ExperimentReportTest, MergeTimingSumsTheParts) {
  const ExperimentReport merged = MergeExperimentReports(shards());
  EXPECT_DOUBLE_EQ(merged.timing.wall_seconds, shards()[0].timing.wall_seconds + shards()[1].timing.wall_seconds);
  EXPECT_EQ(merged.parts, 2);
}

TEST_F(ExperimentReportTest, MergeRejectsAMissingShard) {
  const std::vector<ExperimentReport> one = {shards()[1]};
  EXPECT_EQ(ErrorOf([&] { MergeExperimentReports(one); }), "shard 0/2 is missing");
}

TEST_F(ExperimentReportTest, MergeRejectsAShardGivenTwice) {
  const std::vector<ExperimentReport> twice = {shards()[0], shards()[0]};
  EXPECT_EQ(ErrorOf([&] { MergeExperimentReports(twice); }), "shard 0/2 is given twice");
}

TEST_F(ExperimentReportTest, MergeRejectsShardsOfAnotherStudy) {
  ExperimentSpec other = TinySpec();
  other.seed = 2;
  const std::vector<ExperimentReport> mixed = {shards()[0], Report(other, {1, 2})};
  EXPECT_EQ(ErrorOf([&] { MergeExperimentReports(mixed); }),
            "shard 1/2 belongs to another study than shard 0/2 (they differ in \"seed\")");
}

TEST_F(ExperimentReportTest, MergeRejectsDifferentShardCounts) {
  const std::vector<ExperimentReport> mixed = {shards()[0], Report(TinySpec(), {1, 3})};
  EXPECT_EQ(ErrorOf([&] { MergeExperimentReports(mixed); }),
            "shards 0/2 and 1/3 split the study into different numbers of parts");
}

TEST_F(ExperimentReportTest, MergeRejectsAWholeStudyAmongShards) {
  const std::vector<ExperimentReport> mixed = {shards()[0], whole()};
  EXPECT_EQ(ErrorOf([&] { MergeExperimentReports(mixed); }),
            "a whole study cannot be merged with shards; give only the shard files");
}

TEST_F(ExperimentReportTest, ParseRejectsARecordOutsideItsShard) {
  nlohmann::json json = ExperimentReportToJson(shards()[0]);
  json["shard"]["index"] = 1;
  EXPECT_EQ(ErrorOf([&] { ParseExperimentReport(json, "'s.json'"); }),
            "'s.json': the record of object 'polygon', trial 0 does not belong to shard 1/2");
}

TEST_F(ExperimentReportTest, ParseRejectsAWholeStudyWithMissingRecords) {
  nlohmann::json json = ExperimentReportToJson(whole());
  json["records"].erase(json["records"].begin());
  EXPECT_EQ(ErrorOf([&] { ParseExperimentReport(json, "'w.json'"); }),
            "'w.json': a whole study needs 16 records, got 15");
}

TEST(ExperimentReportParseTest, RejectsAnotherKindOfJson) {
  EXPECT_EQ(ErrorOf([] { ParseExperimentReport(nlohmann::json{{"samples", 3}}, "'maps.json'"); }),
            "'maps.json': not an Experiment JSON (no \"format\": \"microdex-experiment\")");
}

TEST(ExperimentReportParseTest, RejectsAnotherVersion) {
  const nlohmann::json json = {{"format", "microdex-experiment"}, {"version", 7}};
  EXPECT_EQ(ErrorOf([&] { ParseExperimentReport(json, "'v.json'"); }),
            "'v.json': Experiment JSON version 7 is not supported (expected 1)");
}

TEST_F(ExperimentReportTest, CsvHasAHeaderAndOneLinePerEntry) {
  const auto lines = [](const std::string& text) {
    std::size_t n = 0;
    for (std::size_t at = text.find("\r\n"); at != std::string::npos; at = text.find("\r\n", at + 2)) ++n;
    return n;
  };
  const std::string records = RecordsCsv(whole());
  EXPECT_EQ(records.rfind("object,condition,rotation_deg,trial,start_finger_a,", 0), 0u);
  EXPECT_EQ(lines(records), 1 + whole().records.size());
  EXPECT_EQ(lines(ResultsCsv(whole())), 1 + whole().summary.results.size());
  EXPECT_EQ(lines(PairedCsv(whole())), 1 + whole().summary.paired.size());
}

TEST(ExperimentCsvTest, QuotesAnObjectNameWithACommaOrQuote) {
  ExperimentReport report;
  TrialRecord r;
  r.object = "a,\"b\"";
  report.records.push_back(r);
  const std::string csv = RecordsCsv(report);
  EXPECT_NE(csv.find("\r\n\"a,\"\"b\"\"\",sticky,"), std::string::npos) << csv;
}

}  // namespace
}  // namespace microdex
