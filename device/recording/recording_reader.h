#pragma once

#include <string>

#include "device/recording/recording.h"

namespace microdex::device {

/// Reads the recording at `path` (docs/recording.md), the one reader of the format
/// (`microdex replay` and anything else that opens recordings).
/// @throws std::invalid_argument "<path>:<line>: <what>" for a line that is not JSON
/// or lacks a field, a first line that is not a microdex recording header of a
/// version this code reads (a foreign file), anything after the end line, and a file
/// without its end line (truncated, or still being written); "<path>: ..." when the
/// file cannot be read.
Recording ReadRecording(const std::string& path);

}  // namespace microdex::device
