#pragma once

#include <string>
#include <string_view>

namespace microdex {

/// Writes `line` and a newline to the ready file at `path` through a temporary and a
/// rename, so that a test or a supervisor that polls for the file never reads half of
/// it. The processes write it once they serve ("grpc=PORT metrics=PORT", "http=PORT").
/// @throws std::runtime_error "cannot write ready file '<path>.tmp': <OS error>" or
/// "cannot rename ready file ... : <OS error>".
void WriteReadyFile(const std::string& path, std::string_view line);

}  // namespace microdex
