#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "device/core/trajectory.h"
#include "planner/geometry/pose.h"
#include "planner/geometry/vec.h"
#include "planner/contact/params.h"

namespace microdex::dds {

/// The C++ side of the messages of device/dds/microdex_device.idl (see there for
/// what each field means); device/dds/codec.h converts them to and from the C types
/// that idlc generates. Positions are stage-frame micrometres, angles radians.

/// One planned instant of the object during a goal.
struct PlannedRotation {
  double t_s = 0;       ///< the goal's clock
  double theta_rad = 0; ///< the object's planned rotation, stage frame
  int step = 0;         ///< the plan step
};

/// What an executor says a trajectory goal carries out, for the daemon's recording
/// (empty `execution_id`: nothing said, the goal is an execution of its own).
struct GoalPlan {
  std::string execution_id;  ///< the goals of one execution share it
  std::string scenario;      ///< what was asked ("arbitrary 132 deg, closed loop")
  bool last = false;         ///< the execution's last goal (if it succeeds)
  double start_rad = 0;      ///< the planned rotation at the execution's start
  double requested_rad = 0;  ///< the requested rotation, from the start
  double planned_rad = 0;    ///< the rotation the plan reaches, from the start
  std::vector<PlannedRotation> planned;  ///< the planned rotation over the goal
};

/// A trajectory for the daemon to execute (topic microdex_goal).
struct TrajectoryGoal {
  std::string goal_id;
  std::string executor;  ///< whose heartbeat must stay alive during execution
  double link_timeout_ms = 0;  ///< halt when the executor is silent this long; 0: the daemon's
  device::Trajectory trajectory;
  std::string object_id;    ///< the object it was planned for (empty: a free motion)
  std::string hand_digest;  ///< the hand it was planned for (empty: a free motion)
  GoalPlan plan;            ///< what it carries out (for the recording)
};

/// Stop one goal (topic microdex_cancel).
struct CancelGoal {
  std::string goal_id;
};

/// The states of a goal, as in ROS 2 actions.
enum class GoalState { kAccepted, kRejected, kExecuting, kSucceeded, kCanceled, kAborted };

/// "accepted", "rejected", "executing", "succeeded", "canceled" or "aborted".
std::string_view ToString(GoalState state);

/// Whether a goal in `state` is over (rejected, succeeded, canceled or aborted).
bool IsTerminal(GoalState state);

/// Where a goal is (topic microdex_goal_status, one instance per goal).
struct GoalStatus {
  std::string goal_id;
  GoalState state = GoalState::kAccepted;
  std::string reason;     ///< why, for rejected, aborted and canceled
  double progress = 0;    ///< fraction of the trajectory's duration executed, 0..1
  std::int64_t stamp_ns = 0;
};

/// Progress of the executing goal (topic microdex_feedback).
struct GoalFeedback {
  std::string goal_id;
  double t_s = 0;
  int waypoint_index = 0;
  int waypoint_count = 0;
  double max_following_error_um = 0;
};

/// The measured finger centres (topic microdex_stage_state).
struct StageState {
  std::vector<device::FingerTarget> fingers;  ///< measured centre, commanded engaged flag
  bool halted = false;
  std::string halt_reason;
  std::int64_t stamp_ns = 0;
};

/// The object's pose from the camera (topics microdex_object_pose and
/// microdex_object_pose_latest).
struct ObjectPose {
  Pose2 pose_stage;          ///< object frame to stage frame
  bool tracking_ok = false;  ///< false: the tracker lost the object, the pose is stale
  double score = 0;          ///< tracker confidence, 0..1
  std::int64_t frame = 0;
  std::int64_t stamp_ns = 0;
};

/// Halt everything, or with `release` clear the halt (topic microdex_estop).
struct EmergencyStop {
  std::string source;
  std::string reason;
  bool release = false;
};

/// The executor is alive (topic microdex_executor_heartbeat).
struct ExecutorHeartbeat {
  std::string executor;
  std::int64_t stamp_ns = 0;
};

/// What a command goal asks for (topic microdex_command).
enum class CommandKind { kHome, kResetScene };

/// "home" or "reset scene".
std::string_view ToString(CommandKind kind);

/// A command goal (topic microdex_command): fingers home, or (simulated stage) a new
/// scene. Its status travels on the goal status topic like a trajectory goal's.
struct DeviceCommand {
  std::string goal_id;
  std::string executor;        ///< whose heartbeat must stay alive during the command
  double link_timeout_ms = 0;  ///< as TrajectoryGoal's
  CommandKind kind = CommandKind::kHome;
  std::optional<Pose2> pose;           ///< reset: where the object goes
  std::optional<std::uint64_t> seed;   ///< reset: a random pose from this seed
  std::string object_spec;             ///< reset: "builtin:NAME", or empty
  std::string object_json;             ///< reset: an object JSON, or empty
  std::string config_json;             ///< reset: a configuration JSON, or empty
};

/// Who the device is and what it holds (topic microdex_device_info).
struct DeviceInfo {
  std::string device_id;
  std::string stage_driver;
  std::string software_version;
  std::string object_name;
  std::string object_id;    ///< ObjectId of the object (identity/content_id.h)
  std::string object_json;  ///< the object as an object JSON
  std::string config_json;  ///< its parameters as a configuration JSON
  std::string hand_digest;  ///< HandDigest of the hand
  double finger_radius_um = 0;
  std::vector<FingerBase> bases;  ///< homes and travel regions, stage frame
  double calibration_rms_px = 0;
  std::int64_t calibrated_at_ns = 0;
  std::int64_t stamp_ns = 0;
};

/// Nanoseconds since the epoch on the system clock (the stamps of the messages).
std::int64_t NowNs();

}  // namespace microdex::dds
