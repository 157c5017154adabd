#pragma once

#include <nlohmann/json.hpp>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "planner/geometry/vec.h"

namespace microdex::internal {

/// The largest input file that ReadFileText reads (object, configuration, shard and
/// list files): far above any real one, and a bound for `/dev/zero` or a FIFO.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{64} << 20;

/// The deepest nesting of arrays and objects that ParseJson accepts. Real inputs nest
/// at most a few levels; the bound keeps every later recursive walk of the value
/// (nlohmann's dump() among them) far from the end of the stack.
inline constexpr int kMaxJsonDepth = 64;

/// The contents of the file at `path`, or nothing when it cannot be opened or is a
/// directory.
/// @throws std::invalid_argument naming `path` when it holds more than
/// kMaxInputFileBytes.
std::optional<std::string> ReadFileText(const std::string& path);

/// Writes `bytes` to the file at `path`, replacing it.
/// @throws std::runtime_error "cannot write '<path>': <reason>" when it cannot be
/// created or written in full.
void WriteFileText(const std::string& path, std::string_view bytes);

/// Parses `text`.
/// @throws std::invalid_argument "<what> is not valid JSON: ..." on a syntax error or a
/// number out of range, "<what> nests deeper than 64 levels" past kMaxJsonDepth.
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
