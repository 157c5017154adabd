#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "device/recording/recording_summary.h"

namespace microdex::cli {

/// The summary of the recording at `path` (`microdex replay FILE`, and the dashboard's
/// recording viewer).
/// @throws std::invalid_argument "<path>:<line>: <what>" or "<path>: <what>" for a file
/// that is not a whole recording (ReadRecording) or holds no tracked frame.
device::RecordingSummary ReadRecordingSummary(const std::string& path);

/// How far `value` lies from `reference`, in percent of it (0 for a zero reference).
double PercentOff(double value, double reference);

/// What `microdex replay --json` prints of `summary`, the recording at `path`.
nlohmann::json ReplayJson(const std::string& path, const device::RecordingSummary& summary);

/// The title of the execution figure of `summary` (`microdex replay --figure`).
std::string ReplayFigureTitle(const device::RecordingSummary& summary);

}  // namespace microdex::cli
