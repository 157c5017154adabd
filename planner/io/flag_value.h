#pragma once

#include <string>

namespace microdex {

/// The number in `text`, the value of command-line flag or config key `--name`: all
/// of it must parse and be finite.
/// @throws std::invalid_argument "--<name> expects a number, got '<text>'".
double ParseNumberFlag(const std::string& name, const std::string& text);

/// The integer in `text` (a number without a fraction, |n| <= 9e15), for `--name`.
/// @throws std::invalid_argument "--<name> expects an integer, got '<text>'".
long long ParseIntegerFlag(const std::string& name, const std::string& text);

}  // namespace microdex
