#include "common/ready_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace microdex {
namespace {

using ::testing::StrEq;
using ::testing::ThrowsMessage;

TEST(ReadyFileTest, HoldsTheLineAndLeavesNoTemporary) {
  const auto path = std::filesystem::path(::testing::TempDir()) / "ready_file_test.ready";
  WriteReadyFile(path.string(), "grpc=50051 metrics=9100");
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  EXPECT_EQ(text.str(), "grpc=50051 metrics=9100\n");
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
}

TEST(ReadyFileTest, NamesThePathInAMissingDirectory) {
  const std::string path = ::testing::TempDir() + "/ready_file_missing_dir/x.ready";
  EXPECT_THAT([&] { WriteReadyFile(path, "http=8080"); },
              ThrowsMessage<std::runtime_error>(
                  StrEq("cannot write ready file '" + path + ".tmp': No such file or directory")));
}

}  // namespace
}  // namespace microdex
