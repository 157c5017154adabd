// The flag parser (client/cli_options.h), seen through `microdex maps`.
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

void ExpectUsageError(const std::string& args, const std::string& message) {
  const CliResult result = RunCli(TestDir(), args);
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_THAT(result.err, HasSubstr("microdex: error: " + message));
}

TEST(CliOptionsTest, UnknownFlagIsNamed) { ExpectUsageError("maps --bogus 3", "unknown flag --bogus"); }

TEST(CliOptionsTest, UnknownFlagWithValueIsNamedWithoutTheValue) {
  ExpectUsageError("maps --bogus=3", "unknown flag --bogus\n");
}

TEST(CliOptionsTest, NonNumberIsNamedWithItsFlag) {
  ExpectUsageError("maps --step-um abc", "--step-um expects a number, got 'abc'");
}

TEST(CliOptionsTest, NumberWithTrailingTextIsRejected) {
  ExpectUsageError("maps --step-um=1.5x", "--step-um expects a number, got '1.5x'");
}

TEST(CliOptionsTest, NonFiniteNumberIsRejected) {
  ExpectUsageError("maps --step-um nan", "--step-um expects a number, got 'nan'");
}

TEST(CliOptionsTest, NonIntegerIsRejectedForIntegerFlag) {
  ExpectUsageError("maps --threads 2.5", "--threads expects an integer, got '2.5'");
}

TEST(CliOptionsTest, FlagAtTheEndWithoutValueIsRejected) {
  ExpectUsageError("maps --out", "flag --out needs a value (DIR)");
}

TEST(CliOptionsTest, FlagFollowedByFlagLacksItsValue) {
  ExpectUsageError("maps --out --json", "flag --out needs a value (DIR)");
}

TEST(CliOptionsTest, BooleanFlagTakesNoValue) {
  ExpectUsageError("maps --json=yes", "flag --json takes no value, got 'yes'");
}

TEST(CliOptionsTest, NegativeNumberIsAValueNotAFlag) {
  ExpectUsageError("maps --d3-removed-sample -1 --object builtin:square200 --step-um 8",
                   "--d3-removed-sample must be a sample index in [0, 100), got -1");
}

}  // namespace
}  // namespace microdex
