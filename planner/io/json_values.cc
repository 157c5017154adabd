#include "planner/io/json_values.h"

#include <filesystem>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace microdex::internal {

std::optional<std::string> ReadFileText(const std::string& path) {
  if (std::filesystem::is_directory(path)) return std::nullopt;  // opens, but reading throws
  std::ifstream file(path, std::ios::binary);
  if (!file) return std::nullopt;
  // Read in chunks up to the bound: the file may be a device or a pipe without a size.
  std::string text;
  char chunk[1 << 16];
  while (file.read(chunk, sizeof chunk) || file.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(file.gcount()));
    if (text.size() > kMaxInputFileBytes) {
      throw std::invalid_argument("'" + path + "' is larger than the " +
                                  std::to_string(kMaxInputFileBytes >> 20) +
                                  " MiB limit of an input file");
    }
  }
  return text;
}

void WriteFileText(const std::string& path, std::string_view bytes) {
  errno = 0;
  std::ofstream file(path, std::ios::binary);
  file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.close();
  if (!file) {
    throw std::runtime_error("cannot write '" + path + "'" +
                             (errno != 0 ? std::string(": ") + std::strerror(errno) : std::string()));
  }
}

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
