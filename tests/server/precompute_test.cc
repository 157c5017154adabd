#include "server/precompute.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace microdex::server {
namespace {

using ::testing::StrEq;
using ::testing::ThrowsMessage;

std::string WriteList(const std::string& text) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto path = std::filesystem::path(::testing::TempDir()) /
                    (std::string("precompute_") + info->name() + ".json");
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

TEST(ReadPrecomputeListTest, ReadsBuiltinJobs) {
  const std::string path = WriteList(R"([{"object": "builtin:disk"}, {"object": "builtin:disk", "config": {"mu": 0.2}}])");
  EXPECT_EQ(ReadPrecomputeList(path).size(), 2u);
}

// Verifies the finding "deeply nested JSON in a --precompute list crashes": a million
// levels in an entry's config are refused, naming the list.
TEST(ReadPrecomputeListTest, RefusesDeeplyNestedJson) {
  const std::string path = WriteList(R"([{"object": "builtin:disk", "config": )" +
                                     std::string(1'000'000, '[') + std::string(1'000'000, ']') + "}]");
  EXPECT_THAT([&] { ReadPrecomputeList(path); },
              ThrowsMessage<std::invalid_argument>(
                  StrEq("precompute list '" + path + "' nests deeper than 64 levels")));
}

}  // namespace
}  // namespace microdex::server
