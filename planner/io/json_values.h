#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "planner/geometry/vec.h"

namespace microdex::internal {

/// The deepest nesting of arrays and objects that ParseJson accepts. Real inputs nest
/// at most a few levels; the bound keeps every later recursive walk of the value
/// (nlohmann's dump() among them) far from the end of the stack.
inline constexpr int kMaxJsonDepth = 64;

/// Parses `text`.
/// @throws std::invalid_argument "<what> is not valid JSON: ..." on a syntax error or a
/// number out of range, "<what> nests deeper than 64 levels" past kMaxJsonDepth.
nlohmann::json ParseJson(std::string_view text, std::string_view what);

/// The JSON document in the file at `path`, read with ReadFile and parsed with
/// ParseJson; `what` names the file in errors ("server config").
/// @throws std::invalid_argument "cannot read <what> '<path>': ..." or "<what> '<path>'
/// is not valid JSON: ..." (and the other errors of ReadFile and ParseJson).
nlohmann::json ReadJsonFile(const std::string& path, std::string_view what);

/// `value` as compact JSON text, cut to about 80 characters, for error messages.
std::string DescribeJson(const nlohmann::json& value);

/// The number `value`.
/// @throws std::invalid_argument "<key> must be a number, got <value>".
double ReadNumber(const std::string& key, const nlohmann::json& value);

/// The point `[x, y]`.
/// @throws std::invalid_argument "<key> must be [x, y] (two numbers), got <value>".
Vec2 ReadPoint(const std::string& key, const nlohmann::json& value);

}  // namespace microdex::internal
