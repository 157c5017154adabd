#include "planner/io/json_values.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace microdex::internal {

std::optional<std::string> ReadFileText(const std::string& path) {
  if (std::filesystem::is_directory(path)) return std::nullopt;  // opens, but reading throws
  std::ifstream file(path, std::ios::binary);
  if (!file) return std::nullopt;
  return std::string(std::istreambuf_iterator<char>(file), {});
}

nlohmann::json ParseJson(std::string_view text, std::string_view what) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::invalid_argument(std::string(what) + " is not valid JSON: " + e.what());
  }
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
