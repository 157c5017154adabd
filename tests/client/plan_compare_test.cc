// `microdex plan --compare`: both sides planned as two separate `plan` runs plan them,
// on a start where sticky and non-sticky fingers differ (the one scripts/demo.sh
// shows), the table, the side-by-side figure and the errors.
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/client/run_cli.h"

namespace microdex {
namespace {

using testing::CliResult;
using testing::RunCli;
using testing::TestDir;
using ::testing::HasSubstr;

// The start of scripts/demo.sh: with adhesion the two fingers roll the arbitrary
// object the whole way; without it the grasp cannot roll and must regrasp.
constexpr char kStart[] = "0:286,2:58";

// A plan JSON without its timing, which differs between runs.
nlohmann::json WithoutTiming(nlohmann::json plan) {
  plan.erase("seconds");
  return plan;
}

nlohmann::json PlanJson(const std::filesystem::path& dir, const std::string& flags) {
  const CliResult run =
      RunCli(dir, std::string("plan --start ") + kStart + " --json --no-files " + flags);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return WithoutTiming(nlohmann::json::parse(run.out));
}

// Verifies that each side of the comparison is the plan that a separate `plan` run
// finds (sticky: the object's defaults; non-sticky: a configuration without pull-off),
// and that the two differ in cost and gaiting.
TEST(PlanCompareTest, SidesAreTheSeparatePlansAndDiffer) {
  const auto dir = TestDir();
  testing::WriteText(dir, "no-adhesion.json", R"({"pull_off_uN": 0})");
  const nlohmann::json sticky = PlanJson(dir, "");
  const nlohmann::json non_sticky = PlanJson(dir, "--config no-adhesion.json");
  ASSERT_EQ(sticky["status"], "found");
  ASSERT_EQ(non_sticky["status"], "found");
  EXPECT_NE(sticky["cost_um"], non_sticky["cost_um"]);
  EXPECT_NE(sticky["gaiting_steps"], non_sticky["gaiting_steps"]);

  const CliResult run = RunCli(
      dir, std::string("plan --compare sticky,non-sticky --start ") + kStart + " --json --no-files");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json sides = nlohmann::json::parse(run.out);
  ASSERT_EQ(sides.size(), 2u);
  EXPECT_EQ(sides[0]["label"], "sticky");
  EXPECT_EQ(sides[1]["label"], "non-sticky");
  EXPECT_EQ(WithoutTiming(sides[0]["plan"]), sticky);
  EXPECT_EQ(WithoutTiming(sides[1]["plan"]), non_sticky);

  // Two configuration files: each side labelled by its file's name.
  const CliResult files = RunCli(dir, std::string("plan --compare no-adhesion.json,sticky "
                                                  "--start ") + kStart + " --json --no-files");
  ASSERT_EQ(files.exit_code, 0) << files.err;
  const nlohmann::json swapped = nlohmann::json::parse(files.out);
  EXPECT_EQ(swapped[0]["label"], "no-adhesion");
  EXPECT_EQ(WithoutTiming(swapped[0]["plan"]), non_sticky);
  EXPECT_EQ(WithoutTiming(swapped[1]["plan"]), sticky);
}

// Verifies the printed table (the costs and gaiting steps of the separate runs) and
// the side-by-side figure files.
TEST(PlanCompareTest, PrintsTheTableAndWritesTheFigure) {
  const auto dir = TestDir();
  testing::WriteText(dir, "no-adhesion.json", R"({"pull_off_uN": 0})");
  const nlohmann::json sticky = PlanJson(dir, "");
  const nlohmann::json non_sticky = PlanJson(dir, "--config no-adhesion.json");
  const CliResult run =
      RunCli(dir, std::string("plan --compare sticky,non-sticky --start ") + kStart + " --out out");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  char cost[128];
  std::snprintf(cost, sizeof(cost), "cost (um)           %.3f", sticky["cost_um"].get<double>());
  EXPECT_THAT(run.out, HasSubstr(cost));
  std::snprintf(cost, sizeof(cost), "%.3f\n", non_sticky["cost_um"].get<double>());
  EXPECT_THAT(run.out, HasSubstr(cost));
  EXPECT_THAT(run.out, HasSubstr("gaiting steps       " +
                                 std::to_string(sticky["gaiting_steps"].get<int>())));
  EXPECT_THAT(run.out, HasSubstr("out/arbitrary_compare.svg"));
  const std::string svg = testing::ReadText(dir / "out" / "arbitrary_compare.svg");
  EXPECT_THAT(svg, HasSubstr("sticky (left) against non-sticky (right)"));
  EXPECT_GT(std::filesystem::file_size(dir / "out" / "arbitrary_compare.png"), 1000u);
}

TEST(PlanCompareTest, NamesABadSideList) {
  const auto dir = TestDir();
  const CliResult one = RunCli(dir, "plan --compare sticky --no-files");
  EXPECT_EQ(one.exit_code, 2);
  EXPECT_THAT(one.err, HasSubstr("--compare takes two comma-separated sides"));
  EXPECT_THAT(one.err, HasSubstr("got 'sticky'"));
  const CliResult missing = RunCli(dir, "plan --compare sticky,nothere.json --no-files");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("nothere.json"));
  testing::WriteText(dir, "no-adhesion.json", R"({"pull_off_uN": 0})");
  const CliResult not_sticky =
      RunCli(dir, "plan --config no-adhesion.json --compare sticky,non-sticky --no-files");
  EXPECT_EQ(not_sticky.exit_code, 2);
  EXPECT_THAT(not_sticky.err, HasSubstr("'sticky' needs a positive pull_off_uN"));
}

}  // namespace
}  // namespace microdex
