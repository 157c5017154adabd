#include "planner/io/json_values.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace microdex::internal {
namespace {

using ::testing::HasSubstr;
using ::testing::StrEq;
using ::testing::ThrowsMessage;

// `levels` nested arrays around 0: "[[[0]]]" for 3.
std::string NestedArrays(int levels) {
  return std::string(static_cast<size_t>(levels), '[') + "0" + std::string(static_cast<size_t>(levels), ']');
}

TEST(ParseJsonTest, AcceptsNestingUpToTheLimit) {
  const nlohmann::json value = ParseJson(NestedArrays(kMaxJsonDepth), "input");
  EXPECT_TRUE(value.is_array());
}

// Verifies that a million levels (about 2 MB) are refused without recursing: the
// depth is checked while parsing, so the stack size does not matter.
TEST(ParseJsonTest, RefusesAMillionLevelsOfArraysAndObjects) {
  EXPECT_THAT([] { ParseJson(NestedArrays(1'000'000), "object JSON"); },
              ThrowsMessage<std::invalid_argument>(StrEq("object JSON nests deeper than 64 levels")));
  std::string objects;
  for (int i = 0; i < 1'000'000; ++i) objects += "{\"a\":";
  objects += "0" + std::string(1'000'000, '}');
  EXPECT_THAT([&] { ParseJson(objects, "configuration"); },
              ThrowsMessage<std::invalid_argument>(StrEq("configuration nests deeper than 64 levels")));
}

TEST(ParseJsonTest, NumberOverflowIsAnErrorNamingTheInput) {
  EXPECT_THAT([] { ParseJson(R"({"mu": 1e309})", "configuration"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("configuration is not valid JSON")));
  EXPECT_THAT([] { ParseJson(R"({"mu": 1e309})", "configuration"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("1e309")));
}

TEST(ReadJsonFileTest, ParsesAFileAndNamesItInErrors) {
  const auto path = (std::filesystem::path(::testing::TempDir()) / "json_values_read.json").string();
  std::ofstream(path, std::ios::binary) << R"({"a": [1, 2]})";
  EXPECT_EQ(ReadJsonFile(path, "server config").at("a").at(1), 2);
  std::ofstream(path, std::ios::binary) << "{\"a\": ";
  EXPECT_THAT([&] { ReadJsonFile(path, "server config"); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("server config '" + path + "' is not valid JSON")));
  EXPECT_THAT([] { ReadJsonFile("/nonexistent/x.json", "precompute list"); },
              ThrowsMessage<std::invalid_argument>(
                  StrEq("cannot read precompute list '/nonexistent/x.json': it does not exist")));
}

}  // namespace
}  // namespace microdex::internal
