#pragma once

#include "device/dds/messages.h"

namespace microdex::dds {

/// The QoS of one topic, the same for its writers and readers.
struct TopicQos {
  bool reliable = false;         ///< reliable, else best effort
  bool transient_local = false;  ///< late joiners get the writer's history, else volatile
  int keep_last = 1;             ///< history depth per instance; 0: keep all
};

/// A topic: its name and QoS, typed by the message that travels on it.
template <typename Message>
struct Topic {
  const char* name;
  TopicQos qos;
};

// Every topic between the executor (microdex-server) and the daemon (microdex-device),
// in the style of ROS 2 actions. Commands (goal, cancel, emergency stop) are never
// transient-local: a restarted daemon replays no old command.

/// Goals: reliable, volatile, keep all (no goal is ever dropped for a newer one).
inline constexpr Topic<TrajectoryGoal> kGoalTopic{"microdex_goal", {true, false, 0}};
/// Cancel requests: reliable, volatile.
inline constexpr Topic<CancelGoal> kCancelTopic{"microdex_cancel", {true, false, 0}};
/// Goal status: reliable, transient-local, the last status of each goal (keyed by id),
/// so that a late executor or watcher learns how a goal ended.
inline constexpr Topic<GoalStatus> kGoalStatusTopic{"microdex_goal_status", {true, true, 1}};
/// Feedback of the executing goal: best effort, newest only.
inline constexpr Topic<GoalFeedback> kFeedbackTopic{"microdex_feedback", {false, false, 1}};
/// Measured finger centres: best effort, newest only.
inline constexpr Topic<StageState> kStageStateTopic{"microdex_stage_state", {false, false, 1}};
/// Every tracked pose: best effort, newest only.
inline constexpr Topic<ObjectPose> kObjectPoseTopic{"microdex_object_pose", {false, false, 1}};
/// The latest tracked pose: reliable, transient-local, keep last 1, so that a late
/// joiner gets it at once.
inline constexpr Topic<ObjectPose> kLatestPoseTopic{"microdex_object_pose_latest",
                                                    {true, true, 1}};
/// Emergency stop and its release: reliable, volatile, keep all.
inline constexpr Topic<EmergencyStop> kEmergencyStopTopic{"microdex_estop", {true, false, 0}};
/// Executor heartbeats: best effort, the newest of each executor.
inline constexpr Topic<ExecutorHeartbeat> kHeartbeatTopic{"microdex_executor_heartbeat",
                                                          {false, false, 1}};

/// Command goals (home, reset scene): reliable, volatile, keep all, as goals.
inline constexpr Topic<DeviceCommand> kCommandTopic{"microdex_command", {true, false, 0}};

/// Device info: reliable, transient-local, the latest, so that a late executor knows
/// at once what the device holds.
inline constexpr Topic<DeviceInfo> kDeviceInfoTopic{"microdex_device_info", {true, true, 1}};

}  // namespace microdex::dds
