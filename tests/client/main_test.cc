#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/client/run_cli.h"

namespace microdex {
namespace {

using testing::CliResult;
using testing::RunCli;
using testing::TestDir;
using ::testing::HasSubstr;

TEST(MainTest, NoCommandPrintsUsageAndFails) {
  const CliResult result = RunCli(TestDir(), "");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("usage: microdex <command>"));
  EXPECT_THAT(result.err, HasSubstr("maps"));
}

TEST(MainTest, HelpListsCommandsOnStdout) {
  const CliResult result = RunCli(TestDir(), "--help");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_THAT(result.out, HasSubstr("usage: microdex <command>"));
  EXPECT_THAT(result.out, HasSubstr("  maps "));
}

TEST(MainTest, UnknownCommandIsBadInput) {
  const CliResult result = RunCli(TestDir(), "mapz");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("microdex: error: unknown command 'mapz'"));
}

}  // namespace
}  // namespace microdex
