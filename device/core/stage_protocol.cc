#include "device/core/stage_protocol.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace microdex::device::stage_protocol {

std::string Ok(const std::vector<double>& values) {
  std::string line = "OK";
  for (double v : values) line += fmt::format(" {:.6f}", v);
  return line;
}

std::string Err(StageError code, std::string_view message) {
  return "ERR " + std::to_string(static_cast<int>(code)) + " " + std::string(message);
}

std::vector<std::string> Words(std::string_view line) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && line[i] == ' ') ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ') ++i;
    if (i > start) words.emplace_back(line.substr(start, i - start));
  }
  return words;
}

std::optional<double> Number(std::string_view word) {
  double value = 0;
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (error != std::errc() || end != word.data() + word.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::vector<double> ParseOk(std::string_view request, std::string_view reply, int expected) {
  const std::vector<std::string> words = Words(reply);
  const auto fail = [&](const std::string& what) {
    return std::runtime_error("the controller answered '" + std::string(request) + "' with '" +
                              std::string(reply) + "': " + what);
  };
  if (words.empty() || words[0] != "OK") throw fail(words.empty() || words[0] != "ERR" ? "not OK" : "refused");
  std::vector<double> values;
  for (std::size_t i = 1; i < words.size(); ++i) {
    const std::optional<double> v = Number(words[i]);
    if (!v) throw fail("'" + words[i] + "' is not a number");
    values.push_back(*v);
  }
  if (expected >= 0 && static_cast<int>(values.size()) != expected) {
    throw fail(fmt::format("{} values, expected {}", values.size(), expected));
  }
  return values;
}

}  // namespace microdex::device::stage_protocol
