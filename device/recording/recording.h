#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "device/core/trajectory.h"
#include "device/dds/messages.h"
#include "planner/geometry/pose.h"

namespace microdex::device {

/// The name in a recording's first line ("format") and the version this code writes
/// and reads (docs/recording.md).
inline constexpr const char* kRecordingFormat = "microdex-recording";
inline constexpr int kRecordingVersion = 1;

/// The first line: which device ran what. Times are nanoseconds since the Unix epoch
/// (the daemon's clock), rotations degrees counter-clockwise from the execution's start.
struct RecordingHeader {
  int version = kRecordingVersion;
  std::int64_t t_ns = 0;
  std::string device_id;
  std::string software_version;
  std::string stage_driver;
  std::string object_name;
  std::string object_id;
  std::string hand_digest;
  int fingers = 0;
  double finger_radius_um = 0;
  std::string execution_id;
  std::string scenario;      ///< empty when the executor said nothing
  double requested_deg = 0;  ///< 0 when the executor said nothing
  double planned_deg = 0;    ///< what the plan reaches; 0 when the executor said nothing
};

/// The planned rotation at one instant of a goal.
struct RecordedPlan {
  double t_s = 0;          ///< the goal's clock
  double rotation_deg = 0; ///< from the execution's start
  int step = 0;            ///< the plan step
};

/// A goal as it started: its trajectory and the plan it carries out.
struct RecordedGoal {
  std::int64_t t_ns = 0;  ///< when it started (its clock's zero)
  std::string goal_id;
  std::string executor;
  Trajectory trajectory;
  std::vector<RecordedPlan> planned;
};

/// A goal status ("accepted", "executing", "succeeded", "canceled", "aborted").
struct RecordedStatus {
  std::int64_t t_ns = 0;
  std::string goal_id;
  std::string state;
  std::string reason;
  double progress = 0;
};

// Feedback, stage states and tracked poses are recorded as the daemon publishes them
// (device/dds/messages.h: plain structs, no DDS).

/// The feedback of the executing goal, stamped when published.
struct RecordedFeedback {
  std::int64_t t_ns = 0;
  dds::GoalFeedback feedback;
};

/// A stage state (the measured fingers), stamped (`stamp_ns`) when published.
using RecordedStage = dds::StageState;

/// A tracked pose, stamped (`stamp_ns`) when its frame was captured; `tracking_ok`
/// false: the tracker lost the object in this frame.
using RecordedPose = dds::ObjectPose;

/// The last line: how the execution ended.
struct RecordingEnd {
  std::int64_t t_ns = 0;
  std::string state;  ///< the last goal's terminal state, or why the recording stopped
  std::string reason;
  int goals = 0;
};

/// A whole recording, each stream in file order.
struct Recording {
  RecordingHeader header;
  std::vector<RecordedGoal> goals;
  std::vector<RecordedStatus> statuses;
  std::vector<RecordedFeedback> feedback;
  std::vector<RecordedStage> stages;
  std::vector<RecordedPose> poses;
  RecordingEnd end;
};

}  // namespace microdex::device
