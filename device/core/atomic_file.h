#pragma once

#include <filesystem>
#include <string_view>

namespace microdex::device {

/// Writes `text` to `path` through a temporary beside it and a rename, so that a
/// reader sees the whole file or none (ready files).
/// @throws std::runtime_error naming the file when it cannot be written.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view text);

}  // namespace microdex::device
