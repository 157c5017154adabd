#pragma once

#include <nlohmann/json.hpp>

#include "device/recording/recording.h"

namespace microdex::device {

/// One line of a recording per entry (docs/recording.md): a JSON object whose "type"
/// (its first key) says which ("recording", "goal", "status", "feedback", "stage",
/// "pose", "end").
nlohmann::ordered_json RecordingLine(const RecordingHeader& header);
nlohmann::ordered_json RecordingLine(const RecordedGoal& goal);
nlohmann::ordered_json RecordingLine(const RecordedStatus& status);
nlohmann::ordered_json RecordingLine(const RecordedFeedback& feedback);
nlohmann::ordered_json RecordingLine(const RecordedStage& stage);
nlohmann::ordered_json RecordingLine(const RecordedPose& pose);
nlohmann::ordered_json RecordingLine(const RecordingEnd& end);

/// Adds the entry of `line` (a parsed JSON object) to `recording`: the header for a
/// "recording" line, the end for an "end" line, else its stream.
/// @throws std::invalid_argument naming the missing or bad field, or the unknown type.
void AddRecordingLine(const nlohmann::json& line, Recording& recording);

}  // namespace microdex::device
