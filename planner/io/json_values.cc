#include "planner/io/json_values.h"

#include <stdexcept>

#include "planner/base/file_io.h"

namespace microdex::internal {

nlohmann::json ParseJson(std::string_view text, std::string_view what) {
  // The callback sees the depth of every value before the parser (which keeps its own
  // stack, not the call stack) goes deeper.
  const auto limit_depth = [what](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
    if (depth > kMaxJsonDepth) {
      throw std::invalid_argument(std::string(what) + " nests deeper than " +
                                  std::to_string(kMaxJsonDepth) + " levels");
    }
    return true;
  };
  try {
    return nlohmann::json::parse(text, limit_depth);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string(what) + " is not valid JSON: " + e.what());
  }
}

nlohmann::json ReadJsonFile(const std::string& path, std::string_view what) {
  return ParseJson(ReadFile(path, what), std::string(what) + " '" + path + "'");
}

std::string DescribeJson(const nlohmann::json& value) {
  constexpr size_t kMaxChars = 80;
  std::string text = value.dump();
  if (text.size() > kMaxChars) text = text.substr(0, kMaxChars) + "...";
  return text;
}

double ReadNumber(const std::string& key, const nlohmann::json& value) {
  if (!value.is_number()) {
    throw std::invalid_argument(key + " must be a number, got " + DescribeJson(value));
  }
  return value.get<double>();
}

Vec2 ReadPoint(const std::string& key, const nlohmann::json& value) {
  if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number()) {
    throw std::invalid_argument(key + " must be [x, y] (two numbers), got " + DescribeJson(value));
  }
  return {value[0].get<double>(), value[1].get<double>()};
}

}  // namespace microdex::internal
