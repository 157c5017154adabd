// The exit statuses of the real `microdex` binary (client/exit_codes.h,
// docs/exit-codes.md), one case each, and the messages of the small usability fixes.
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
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
using testing::WriteText;
using ::testing::HasSubstr;
using ::testing::Not;

// An equilateral triangle of side 60 um. With two non-sticky fingers (mu 0.3) no pair
// of contacts is an equilibrium: contacts on two different sides have inward normals
// 120 degrees apart, but the line through them would have to lie within
// atan(0.3) = 16.7 degrees of both; contacts on one side push the same way. So M_2 and
// I_2 are empty and no plan can start.
constexpr const char* kTriangle = R"({"kind": "polygon", "vertices_um": [[0, 0], [60, 0], [30, 51.96]]})";
constexpr const char* kTwoNonStickyFingers = R"({"fingers": 2, "pull_off_uN": 0})";

TEST(ExitCodesTest, FoundPlanExitsZero) {
  const CliResult result = RunCli(TestDir(), "plan --object builtin:polygon --no-files");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("status    found"));
}

TEST(ExitCodesTest, NoPathExitsThree) {
  const auto dir = TestDir();
  WriteText(dir, "triangle.json", kTriangle);
  WriteText(dir, "config.json", kTwoNonStickyFingers);
  const CliResult result =
      RunCli(dir, "plan --object triangle.json --config config.json --step-um 2 --json --no-files");
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_EQ(nlohmann::json::parse(result.out)["status"], "no_path");
}

TEST(ExitCodesTest, ExpansionBudgetStopExitsFour) {
  // The default arbitrary plan needs more than one expansion (it rolls 12 steps).
  const CliResult result = RunCli(TestDir(), "plan --max-expansions 1 --no-files");
  EXPECT_EQ(result.exit_code, 4) << result.err;
  EXPECT_THAT(result.out, HasSubstr("status    timeout (expansions budget)"));
}

TEST(ExitCodesTest, InvalidExplicitStartExitsFive) {
  // Sample 0 sits on the first vertex of the polygon: a vertex sample, never a contact.
  const CliResult result = RunCli(TestDir(), "plan --object builtin:polygon --start 0:0,1:40 --no-files");
  EXPECT_EQ(result.exit_code, 5) << result.err;
  EXPECT_THAT(result.out, HasSubstr("status    invalid_start"));
}

TEST(ExitCodesTest, BadFlagExitsTwoAndSuggestsTheNearestFlag) {
  const CliResult result = RunCli(TestDir(), "plan --rotation 90");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("unknown flag --rotation (did you mean --rotate?)"));
  const CliResult typo = RunCli(TestDir(), "maps --step-mu 1");
  EXPECT_THAT(typo.err, HasSubstr("(did you mean --step-um?)"));
  const CliResult far = RunCli(TestDir(), "plan --colour red");
  EXPECT_EQ(far.exit_code, 2);
  EXPECT_THAT(far.err, Not(HasSubstr("did you mean")));
}

TEST(ExitCodesTest, UnreachableServerExitsSix) {
  // Port 1 on loopback: nothing listens there, the connection is refused.
  for (const char* command : {"plan", "watch"}) {
    const CliResult result = RunCli(TestDir(), std::string(command) + " --server 127.0.0.1:1");
    EXPECT_EQ(result.exit_code, 6) << command << ": " << result.err;
    EXPECT_THAT(result.err, HasSubstr("microdex-server at 127.0.0.1:1 is not serving")) << command;
  }
}

TEST(ExitCodesTest, MissingFilesSayTheyDoNotExist) {
  const auto dir = TestDir();
  const CliResult object = RunCli(dir, "plan --object missing.json");
  EXPECT_EQ(object.exit_code, 2);
  EXPECT_THAT(object.err, HasSubstr("cannot read object file 'missing.json': it does not exist"));
  const CliResult config = RunCli(dir, "plan --config missing.json");
  EXPECT_THAT(config.err, HasSubstr("cannot read configuration file 'missing.json': it does not exist"));
  const CliResult image = RunCli(dir, "contour missing.png --um-per-px 0.5");
  EXPECT_EQ(image.exit_code, 2);
  EXPECT_THAT(image.err, HasSubstr("cannot read image 'missing.png': it does not exist"));
  std::filesystem::create_directory(dir / "folder");
  const CliResult folder = RunCli(dir, "plan --object folder");
  EXPECT_THAT(folder.err, HasSubstr("'folder': it is a directory"));
}

TEST(ExitCodesTest, UnreadableImageNamesTheCauseWithoutOpenCvsWarnings) {
  const auto dir = TestDir();
  WriteText(dir, "fake.png", "not an image");
  const CliResult result = RunCli(dir, "contour fake.png --um-per-px 0.5");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("cannot read an image from 'fake.png': not an image format"));
  // The whole of stderr is our one line: no "[ WARN:0@...] global loadsave.cpp ...".
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_THAT(result.err, Not(HasSubstr("WARN")));
}

// The table of docs/exit-codes.md lists exactly the statuses that `microdex --help`
// prints, with the same names and meanings.
TEST(ExitCodesTest, DocumentedTableMatchesTheHelp) {
  const CliResult help = RunCli(TestDir(), "--help");
  ASSERT_EQ(help.exit_code, 0);
  std::ifstream file(std::filesystem::path(MICRODEX_SOURCE_DIR) / "docs" / "exit-codes.md");
  ASSERT_TRUE(file) << "docs/exit-codes.md is missing";
  const std::regex row(R"(^\| (\d) \| (\w+) \| (.*) \|$)");
  std::set<int> documented;
  for (std::string line; std::getline(file, line);) {
    std::smatch match;
    if (!std::regex_match(line, match, row)) continue;
    documented.insert(std::stoi(match[1]));
    const std::regex help_line("\n  " + match[1].str() + "  " + match[2].str() + " +" +
                               std::regex_replace(match[3].str(), std::regex(R"([.()\[\]+*?|])"), R"(\$&)") +
                               "\n");
    EXPECT_TRUE(std::regex_search(help.out, help_line)) << line << "\nnot in --help:\n" << help.out;
  }
  EXPECT_EQ(documented, (std::set<int>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
}

TEST(ExitCodesTest, EveryCommandsHelpPointsToTheTable) {
  for (const char* command : {"plan", "maps", "experiment", "contour", "report", "execute", "watch"}) {
    const CliResult result = RunCli(TestDir(), std::string(command) + " --help");
    EXPECT_EQ(result.exit_code, 0) << command;
    EXPECT_THAT(result.out, HasSubstr("docs/exit-codes.md")) << command;
  }
}

}  // namespace
}  // namespace microdex
