#include <cmath>
#include <filesystem>
#include <numbers>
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

void ExpectBadInput(const CliResult& result, const std::string& message) {
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_THAT(result.err, HasSubstr("microdex: error: "));
  EXPECT_THAT(result.err, HasSubstr(message));
}

// Verifies the paper's Fig. 8 result through the command line: with sticky fingers the
// polygon turns 206 degrees on two fingers without gaiting, at the least cost any plan
// can have (|T| rolls of d, the A* heuristic's bound), and the storyboard is written.
TEST(PlanCommandTest, StickyPolygonTurns206DegreesByRollingAlone) {
  const auto dir = TestDir();
  const CliResult result = RunCli(dir, "plan --object builtin:polygon --rotate 206 --json --out out");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json plan = nlohmann::json::parse(result.out);
  EXPECT_EQ(plan["status"], "found");
  EXPECT_EQ(plan["gaiting_steps"], 0);
  const double step_um = plan["step_um"];
  const double dtheta = step_um / 5.0;  // MODEL.md section 6, r = 5 um
  const int goal = static_cast<int>(std::round(206.0 * std::numbers::pi / 180.0 / dtheta));
  EXPECT_EQ(plan["goal_index"], goal);
  EXPECT_EQ(plan["roll_steps"], goal);
  EXPECT_NEAR(plan["cost_um"].get<double>(), goal * step_um, 1e-9 * goal * step_um);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "polygon_plan.svg"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "polygon_plan.html"));
}

// Verifies the default limit of an offline plan: the search's memory is bounded (4 GiB
// unless --max-search-mb says otherwise), and the bound, not a budget of time or
// expansions, is what a user lifts. Two turns from a random grasp need a search of more
// than 1 MiB (it stops as timeout, reason memory, exit 4) and far less than the
// default, under which it finds the plan; 0 lifts the bound.
TEST(PlanCommandTest, SearchMemoryIsBoundedByDefaultAndTheBoundCanBeChanged) {
  const std::string plan = "plan --rotate 720 --start random:4 --no-files --json";
  const CliResult small = RunCli(TestDir(), plan + " --max-search-mb 1");
  EXPECT_EQ(small.exit_code, 4) << small.err;
  EXPECT_EQ(nlohmann::json::parse(small.out)["stop_reason"], "memory");
  for (const std::string bound : {"", " --max-search-mb 0"}) {
    const CliResult found = RunCli(TestDir(), plan + bound);
    EXPECT_EQ(found.exit_code, 0) << bound << found.err;
    EXPECT_EQ(nlohmann::json::parse(found.out)["status"], "found") << bound;
  }
  ExpectBadInput(RunCli(TestDir(), "plan --max-search-mb -1"), "--max-search-mb must not be negative, got '-1'");
  EXPECT_THAT(RunCli(TestDir(), "plan --help").out, HasSubstr("--max-search-mb N "));
}

TEST(PlanCommandTest, SummaryNamesStatusCostAndFiles) {
  const auto dir = TestDir();
  const CliResult result = RunCli(dir, "plan --object builtin:polygon --rotate 90 --out out");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("status    found"));
  EXPECT_THAT(result.out, HasSubstr("cost      "));
  EXPECT_THAT(result.out, HasSubstr("out/polygon_plan.png"));
}

// Verifies the finding "--csv and --html writes that fail are listed as written, exit
// 0": a file in a missing directory is an error naming it, exit 1.
TEST(PlanCommandTest, AFileThatCannotBeWrittenIsAnErrorNamingIt) {
  for (const char* flag : {"--csv", "--html"}) {
    const auto dir = TestDir();
    const CliResult result =
        RunCli(dir, std::string("plan --object builtin:polygon --rotate 90 --no-files ") + flag + " missing/file");
    EXPECT_EQ(result.exit_code, 1) << flag << "\n" << result.out << result.err;
    EXPECT_THAT(result.err, HasSubstr("cannot write 'missing/file'")) << flag;
    EXPECT_THAT(result.out, ::testing::Not(HasSubstr("missing/file"))) << flag;
  }
}

// Verifies the finding "non-UTF-8 file names fail only after the whole computation":
// refused while the flags are read (exit 2, nothing planned), with the bytes shown.
TEST(PlanCommandTest, RejectsAFileNameThatIsNotUtf8BeforePlanning) {
  const CliResult result =
      RunCli(TestDir(), "plan --object builtin:polygon --rotate 90 --no-files --svg \"$(printf 'a\\377.svg')\"");
  ExpectBadInput(result, "--svg expects UTF-8 text, got 'a\\xff.svg'");
  EXPECT_EQ(result.out, "");
}

TEST(PlanCommandTest, RejectsRotationThatIsNotANumber) {
  ExpectBadInput(RunCli(TestDir(), "plan --rotate abc --no-files"), "abc");
}

TEST(PlanCommandTest, RejectsUnknownFinger) {
  ExpectBadInput(RunCli(TestDir(), "plan --object builtin:polygon --start 7:10,0:100 --no-files"),
                 "unknown finger 7");
}

TEST(PlanCommandTest, RejectsStartSampleOutOfRange) {
  ExpectBadInput(
      RunCli(TestDir(), "plan --object builtin:polygon --start 0:100000,1:10 --no-files"),
      "start sample 100000");
}

}  // namespace
}  // namespace microdex
