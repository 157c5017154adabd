#include "planner/base/file_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace microdex {
namespace {

using ::testing::StrEq;
using ::testing::ThrowsMessage;

std::filesystem::path TempPath(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / name;
}

TEST(ReadFileTest, ReadsWhatWriteFileWrote) {
  const std::string path = TempPath("file_io_round_trip.bin").string();
  const std::string bytes("a\0b\n", 4);
  WriteFile(path, bytes);
  EXPECT_EQ(ReadFile(path, "test file"), bytes);
}

TEST(ReadFileTest, NamesAMissingFile) {
  EXPECT_THAT([] { ReadFile("/nonexistent/x.json", "object file"); },
              ThrowsMessage<std::invalid_argument>(
                  StrEq("cannot read object file '/nonexistent/x.json': it does not exist")));
}

TEST(ReadFileTest, NamesADirectory) {
  const std::string dir = ::testing::TempDir();
  EXPECT_THAT([&] { ReadFile(dir, "shard file"); },
              ThrowsMessage<std::invalid_argument>(
                  StrEq("cannot read shard file '" + dir + "': it is a directory")));
}

TEST(ReadFileTest, RefusesAnEndlessFileNamingIt) {
  EXPECT_THAT([] { ReadFile("/dev/zero", "object file"); },
              ThrowsMessage<std::invalid_argument>(
                  StrEq("'/dev/zero' is larger than the 64 MiB limit of an input file")));
}

TEST(WriteFileTest, NamesThePathAndTheReasonInAMissingDirectory) {
  const std::string path = TempPath("file_io_missing_dir/out.csv").string();
  EXPECT_THAT([&] { WriteFile(path, "x"); },
              ThrowsMessage<std::runtime_error>(
                  StrEq("cannot write '" + path + "': No such file or directory")));
}

}  // namespace
}  // namespace microdex
