#include "device/recording/recording_reader.h"

#include <optional>
#include <stdexcept>
#include <string_view>

#include "device/recording/recording_lines.h"
#include "planner/base/file_io.h"
#include "planner/io/json_values.h"

namespace microdex::device {
namespace {

// The "type" of a line, or "" when it has none.
std::string TypeOf(const nlohmann::json& entry) {
  if (!entry.is_object()) return "";
  const auto it = entry.find("type");
  return it != entry.end() && it->is_string() ? it->get<std::string>() : "";
}

}  // namespace

Recording ReadRecording(const std::string& path) {
  const std::string text = ReadFile(path, "recording");
  Recording recording;
  bool ended = false;
  int number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t newline = text.find('\n', start);
    const bool complete = newline != std::string::npos;
    if (!complete) newline = text.size();
    const std::string_view line(text.data() + start, newline - start);
    start = newline + 1;
    ++number;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    try {
      if (ended) throw std::invalid_argument("a line after the end line");
      if (!complete) throw std::invalid_argument("the last line has no newline: truncated");
      const nlohmann::json entry = internal::ParseJson(line, "the line");
      const bool header = TypeOf(entry) == "recording";
      if ((number == 1) != header) {
        throw std::invalid_argument(number == 1 ? "not a microdex recording (its first line is no 'recording' header)"
                                                : "a second 'recording' header");
      }
      AddRecordingLine(entry, recording);
      ended = TypeOf(entry) == "end";
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + e.what());
    }
  }
  if (number == 0) throw std::invalid_argument(path + ":1: empty: not a microdex recording");
  if (!ended) {
    throw std::invalid_argument(path + ":" + std::to_string(number) +
                                ": the file ends without its 'end' line: truncated, or still being written");
  }
  return recording;
}

}  // namespace microdex::device
