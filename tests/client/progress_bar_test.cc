// The progress line of the client (client/progress_bar.h): its text, and that the real
// binary draws it on a terminal only, never with --quiet or into a pipe or file.
#include "client/progress_bar.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/client/run_cli.h"

namespace microdex {
namespace {

using cli::FormatDuration;
using cli::ProgressLine;
using testing::CliResult;
using testing::RunCli;
using testing::TestDir;
using testing::WriteText;
using ::testing::HasSubstr;
using ::testing::Not;

TEST(ProgressLineTest, FormatsDurationsInSecondsMinutesAndHours) {
  EXPECT_EQ(FormatDuration(0), "0s");
  EXPECT_EQ(FormatDuration(7.4), "7s");
  EXPECT_EQ(FormatDuration(59.4), "59s");
  EXPECT_EQ(FormatDuration(65), "1m05s");
  EXPECT_EQ(FormatDuration(3599), "59m59s");
  EXPECT_EQ(FormatDuration(3600 + 3 * 60 + 20), "1h03m");
  EXPECT_EQ(FormatDuration(-3), "0s");
}

TEST(ProgressLineTest, EtaExtrapolatesTheAverageRate) {
  // A quarter done in 10 s: three quarters remain, 30 s at the same rate.
  EXPECT_EQ(ProgressLine("maps", 0.25, 10, 0),
            "maps [#######.......................]  25% 10s, ETA 30s");
  // Half done in 2 minutes: 2 minutes remain.
  EXPECT_THAT(ProgressLine("experiment", 0.5, 120, 0), HasSubstr(" 50% 2m00s, ETA 2m00s"));
  EXPECT_THAT(ProgressLine("x", 1.0, 4, 0), HasSubstr("100% 4s, ETA 0s"));
}

TEST(ProgressLineTest, NoEtaBeforeAnyWorkIsDone) {
  EXPECT_EQ(ProgressLine("maps", 0.0, 3, 0), "maps [..............................]   0% 3s");
}

TEST(ProgressLineTest, UnknownFractionShowsASpinnerAndTheElapsedTime) {
  EXPECT_EQ(ProgressLine("planning", -1, 3.2, 0), "planning | 3s");
  EXPECT_EQ(ProgressLine("planning", -1, 3.2, 1), "planning / 3s");
  EXPECT_EQ(ProgressLine("planning", -1, 3.2, 5), "planning / 3s");
}

// A plan that runs into its 2 s time budget: a search with 100 um fingers on the
// arbitrary object does not end sooner (it explores the whole bounded graph), so the
// run lasts at least 2 s, longer than the 0.5 s before the progress line shows.
constexpr const char* kLongPlan = "plan --config big.json --time-limit 2 --no-files";

// `text` without its "warning: " lines (the 100 um fingers are larger than the object,
// which the CLI says whatever the progress settings).
std::string WithoutWarnings(const std::string& text) {
  std::string kept, line;
  std::istringstream lines(text);
  while (std::getline(lines, line)) {
    if (line.rfind("warning: ", 0) != 0) kept += line + "\n";
  }
  return kept;
}

// `microdex <args>` run in `dir` by `script` under a pseudo-terminal, its stdout
// discarded: what it drew on the terminal (its stderr).
std::string RunOnTerminal(const std::filesystem::path& dir, const std::string& args) {
  const std::filesystem::path terminal = dir / "terminal.txt";
  const std::string command = "cd '" + dir.string() + "' && script -qc \"'" MICRODEX_CLI "' " + args +
                              " >/dev/null\" /dev/null >'" + terminal.string() + "' </dev/null";
  std::system(command.c_str());  // the plan's own status (4, timeout) is not what is tested
  return testing::ReadText(terminal);
}

TEST(ProgressOnTerminalTest, PlanShowsASpinnerOnATerminal) {
  const auto dir = TestDir();
  WriteText(dir, "big.json", R"({"radius_um": 100})");
  const std::string terminal = RunOnTerminal(dir, kLongPlan);
  EXPECT_THAT(terminal, HasSubstr("planning "));
  EXPECT_THAT(terminal, HasSubstr("\r\033[K"));  // the line is redrawn in place, then erased
}

TEST(ProgressOnTerminalTest, QuietDrawsNothingOnATerminal) {
  const auto dir = TestDir();
  WriteText(dir, "big.json", R"({"radius_um": 100})");
  EXPECT_EQ(WithoutWarnings(RunOnTerminal(dir, std::string(kLongPlan) + " --quiet")), "");
}

TEST(ProgressOnTerminalTest, NothingIsDrawnWhenStderrIsNotATerminal) {
  const auto dir = TestDir();
  WriteText(dir, "big.json", R"({"radius_um": 100})");
  const CliResult plan = RunCli(dir, kLongPlan);
  EXPECT_EQ(plan.exit_code, 4) << plan.err;
  EXPECT_EQ(WithoutWarnings(plan.err), "");
  const CliResult maps = RunCli(dir, "maps --no-images");
  EXPECT_EQ(maps.exit_code, 0) << maps.err;
  EXPECT_EQ(maps.err, "");
  EXPECT_THAT(maps.out, Not(HasSubstr("\r")));
}

}  // namespace
}  // namespace microdex
