#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "planner/geometry/vec.h"

namespace microdex::internal {

/// The contents of the file at `path`, or nothing when it cannot be opened or is a
/// directory.
std::optional<std::string> ReadFileText(const std::string& path);

/// Parses `text`.
/// @throws std::invalid_argument "<what> is not valid JSON: ..." on a syntax error.
nlohmann::json ParseJson(std::string_view text, std::string_view what);

/// `value` as compact JSON text, cut to about 80 characters, for error messages.
std::string DescribeJson(const nlohmann::json& value);

/// The number `value`.
/// @throws std::invalid_argument "<key> must be a number, got <value>".
double ReadNumber(const std::string& key, const nlohmann::json& value);

/// The point `[x, y]`.
/// @throws std::invalid_argument "<key> must be [x, y] (two numbers), got <value>".
Vec2 ReadPoint(const std::string& key, const nlohmann::json& value);

}  // namespace microdex::internal
