#pragma once

#include <cstdio>
#include <string>

namespace microdex::device::internal {

/// `std::snprintf(format, values...)` as a string of at most 255 characters, for the
/// reasons and logs of the device core.
template <typename... Values>
std::string FormatText(const char* format, Values... values) {
  char text[256];
  std::snprintf(text, sizeof(text), format, values...);
  return text;
}

}  // namespace microdex::device::internal
