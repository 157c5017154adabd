#pragma once

#include <string>
#include <vector>

#include "device/recording/recording.h"
#include "planner/figures/execution_figure.h"

namespace microdex::device {

/// The planned and tracked rotation at the end of one plan step of a goal.
struct StepError {
  std::string goal_id;
  int step = 0;
  double t_s = 0;          ///< when the step ended, since the first goal started
  double planned_deg = 0;  ///< from the execution's start
  double tracked_deg = 0;  ///< the first tracked frame at or after the step's end (as the
                           ///< goal's feedback, or its end, places it on the daemon's clock)
  double error_deg = 0;    ///< tracked - planned
};

/// What `microdex replay` reports of a recording. Rotations are degrees from the
/// execution's start; the tracked rotation is unwrapped over the tracked frames from
/// the first (the scene before the first goal), skipping lost frames.
struct RecordingSummary {
  RecordingHeader header;
  RecordingEnd end;
  int goals = 0;
  double tracked_final_deg = 0;  ///< the last tracked frame's rotation
  double duration_s = 0;         ///< from the first goal's start to the end line
  int frames = 0;                ///< tracked frames recorded
  int frames_lost = 0;           ///< frames in which the tracker lost the object
  int frames_missing = 0;        ///< gaps in the frame numbers (frames never recorded)
  double max_following_error_um = 0;
  std::vector<StepError> steps;
  /// Planned against tracked, seconds since the first goal started (ExecutionFigure).
  ExecutionTrace trace;
};

/// The summary of `recording`.
/// @throws std::invalid_argument when it holds no tracked frame.
RecordingSummary SummariseRecording(const Recording& recording);

}  // namespace microdex::device
