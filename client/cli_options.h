#pragma once

#include <cstdio>
#include <string>

#include "flags/flag_parser.h"

namespace microdex::cli {

// The CLI's commands name the shared flag parser (flags/flag_parser.h) as their own.
using flags::FlagParser;
using flags::UsageError;

/// `std::snprintf(format, args...)` as a string (up to 255 characters), for printing
/// numbers with a chosen precision.
template <typename... Args>
std::string Format(const char* format, Args... args) {
  char text[256];
  std::snprintf(text, sizeof(text), format, args...);
  return text;
}

}  // namespace microdex::cli
