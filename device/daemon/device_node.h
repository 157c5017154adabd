#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <variant>

#include "device/core/trajectory_follower.h"
#include "device/daemon/daemon_config.h"
#include "device/daemon/recorder.h"
#include "device/daemon/scene_camera.h"
#include "device/daemon/simulated_lab.h"
#include "device/dds/participant.h"

namespace microdex::device {

/// The daemon on the stage computer, over DDS (issue 6, item 2). Three threads:
/// - the control loop, at a fixed rate, alone owns the stage: it starts goals
///   (CheckTrajectory and the start position before any motion; a refusal says why),
///   ticks the trajectory follower, halts on an emergency stop (latched until a
///   release), on a lost executor link (no heartbeat for the link timeout) and on a
///   stall, and publishes goal status, feedback and stage state. Command goals follow
///   the same rules: Home runs a free move to the homes through the follower;
///   ResetScene (fingers home) places the object, or builds a new lab for another
///   object or hand (and calibrates its camera), then localises the object in a
///   camera frame without being told where it is; a scene whose object the camera
///   does not find ends aborted with the reason;
/// - the receive thread waits on the command readers and only queues what arrives
///   (goals, commands, cancels, emergency stops) and notes heartbeats, so that DDS
///   never waits on motion;
/// - the camera thread renders the simulated scene at the camera rate, tracks the
///   object from the pose that the commanded finger motion predicts (MotionModel,
///   stepped by the control loop) and publishes its pose (stream and latest).
/// Construction calibrates the camera and publishes the localised pose; the
/// destructor stops and joins the threads.
class DeviceNode {
 public:
  /// @throws std::runtime_error when DDS or the camera calibration fails.
  DeviceNode(const DaemonConfig& config, SimulatedLab lab);
  ~DeviceNode();
  DeviceNode(const DeviceNode&) = delete;
  DeviceNode& operator=(const DeviceNode&) = delete;

  /// The calibration's RMS reprojection error, pixels.
  double reprojection_px() const { return camera_->reprojection_px(); }

 private:
  using Command =
      std::variant<dds::TrajectoryGoal, dds::DeviceCommand, dds::CancelGoal, dds::EmergencyStop>;
  using Clock = std::chrono::steady_clock;
  struct ActiveGoal {
    std::string goal_id;
    std::string executor;
    Clock::time_point accepted_at;
    double link_timeout_ms = 0;
    double duration_s = 0;
    int waypoints = 0;
  };

  void ReceiveLoop();
  void ControlLoop();
  void CameraLoop();

  void Handle(dds::TrajectoryGoal goal);
  void Handle(const dds::DeviceCommand& command);
  void Handle(const dds::CancelGoal& cancel);
  void Handle(const dds::EmergencyStop& stop);
  /// Why no goal may start now (any kind), or nullopt.
  std::optional<std::string> BusyRefusal(const std::string& goal_id, double link_timeout_ms) const;
  std::optional<std::string> Refusal(const dds::TrajectoryGoal& goal) const;
  /// Why a goal planned for another object or hand, or engaging the object unnamed,
  /// must not run.
  std::optional<std::string> IdentityRefusal(const dds::TrajectoryGoal& goal) const;
  /// Starts `trajectory` as goal `goal_id` (refused with the reason when it does not pass
  /// CheckTrajectory or does not start at the fingers).
  void StartGoal(const std::string& goal_id, const std::string& executor, double link_timeout_ms,
                 Trajectory trajectory);
  /// Carries out a ResetScene command; the refusal when it may not (nothing changed).
  std::optional<std::string> ResetScene(const dds::DeviceCommand& command);
  /// The fingers' homes of the lab's hand, stage frame.
  std::vector<Vec2> Homes() const;
  SimulatedWorld& world() { return *lab_.world; }
  const SimulatedWorld& world() const { return *lab_.world; }
  void CheckLink();
  /// Halts the executing goal when the stage reports a fault (StageDriver::Fault).
  void CheckStage();
  void Finish(dds::GoalState state, const std::string& reason);
  void PublishStatus(const std::string& goal_id, dds::GoalState state, const std::string& reason,
                     double progress);
  void PublishPeriodic();
  /// Publishes the device info of the lab and camera now (camera_mutex_ held or no
  /// camera thread yet).
  void PublishInfo();
  /// The device's part of a recording's header (control loop).
  RecordingHeader RecordingIdentity() const;
  /// Publishes a tracked pose stamped with the time its scene was captured (camera_mutex_ held).
  void PublishPose(const vision::TrackResult& result, std::int64_t captured_ns);
  /// Takes a fresh snapshot of the scene for the camera, after one step of the motion
  /// model (scene_mutex_ free).
  void TakeSnapshot();
  /// Starts the motion model at the camera's localisation, and logs it (or why the
  /// object is not found).
  void RestartMotionModel();
  /// Tracks the latest snapshot and publishes the pose (camera_mutex_ held).
  void CaptureLatestScene();
  /// Publishes the camera's localisation of a new scene as its first pose (score: the
  /// localisation's confidence; not ok when the object was not found), stamped with
  /// the latest snapshot (camera_mutex_ held or no camera thread yet).
  void PublishLocalisation();

  const DaemonConfig config_;
  SimulatedLab lab_;  // its world is driven by the control loop alone
  TrajectoryFollower follower_;

  dds::Participant participant_;
  dds::Reader<dds::TrajectoryGoal> goals_;
  dds::Reader<dds::DeviceCommand> commands_;
  dds::Reader<dds::CancelGoal> cancels_;
  dds::Reader<dds::EmergencyStop> estops_;
  dds::Reader<dds::ExecutorHeartbeat> heartbeats_;
  dds::Writer<dds::GoalStatus> status_;
  dds::Writer<dds::GoalFeedback> feedback_;
  dds::Writer<dds::StageState> stage_state_;
  dds::Writer<dds::ObjectPose> pose_;
  dds::Writer<dds::ObjectPose> latest_pose_;
  dds::Writer<dds::DeviceInfo> info_;
  dds::WaitSet waitset_;
  Recorder recorder_;  // every execution's recording; called from the control and camera threads

  // Shared between the threads.
  std::mutex inbox_mutex_;
  std::deque<Command> inbox_;
  std::map<std::string, Clock::time_point> last_beat_;
  // The camera and its frame counter: the camera thread captures under it, the
  // control loop replaces or restarts the camera under it (a new scene).
  std::mutex camera_mutex_;
  std::unique_ptr<SceneCamera> camera_;
  std::int64_t calibrated_at_ns_ = 0;
  std::int64_t frame_ = 0;
  std::mutex scene_mutex_;
  SceneSnapshot scene_;
  std::int64_t scene_stamp_ns_ = 0;  // when scene_ was taken (guarded by scene_mutex_)
  std::atomic<bool> stopping_{false};
  std::mutex stop_mutex_;
  std::condition_variable stop_;  // wakes the camera thread's wait for its next frame

  // Owned by the control loop: the object's motion as the commanded finger motion
  // implies it (the camera's prediction), and the identity of what the lab holds
  // (DeviceInfo).
  std::optional<MotionModel> motion_model_;
  std::string object_id_;
  std::string hand_digest_;
  std::optional<ActiveGoal> active_;
  std::optional<std::string> estop_reason_;  // latched until a release
  std::string fault_reason_;                 // the last halt that was not an estop
  bool stage_faulted_ = false;               // the stage reported a fault last period
  Clock::time_point next_publish_;

  std::thread receive_thread_;
  std::thread control_thread_;
  std::thread camera_thread_;
};

}  // namespace microdex::device
