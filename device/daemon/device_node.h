#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <variant>

#include "device/core/trajectory_follower.h"
#include "device/daemon/daemon_config.h"
#include "device/daemon/scene_camera.h"
#include "device/daemon/simulated_lab.h"
#include "device/dds/participant.h"

namespace microdex::device {

/// The daemon on the stage computer, over DDS (issue 6, item 2). Three threads:
/// - the control loop, at a fixed rate, alone owns the stage: it starts goals
///   (CheckTrajectory and the start position before any motion; a refusal says why),
///   ticks the trajectory follower, halts on an emergency stop (latched until a
///   release), on a lost executor link (no heartbeat for the link timeout) and on a
///   stall, and publishes goal status, feedback and stage state;
/// - the receive thread waits on the command readers and only queues what arrives
///   (goals, cancels, emergency stops) and notes heartbeats, so that DDS never waits
///   on motion;
/// - the camera thread renders the simulated scene at the camera rate, tracks the
///   object and publishes its pose (stream and latest).
/// Construction calibrates the camera and publishes the first tracked pose; the
/// destructor stops and joins the threads.
class DeviceNode {
 public:
  /// @throws std::runtime_error when DDS or the camera calibration fails.
  DeviceNode(const DaemonConfig& config, SimulatedLab lab);
  ~DeviceNode();
  DeviceNode(const DeviceNode&) = delete;
  DeviceNode& operator=(const DeviceNode&) = delete;

  /// The calibration's RMS reprojection error, pixels.
  double reprojection_px() const { return camera_.reprojection_px(); }

 private:
  using Command = std::variant<dds::TrajectoryGoal, dds::CancelGoal, dds::EmergencyStop>;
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
  void Handle(const dds::CancelGoal& cancel);
  void Handle(const dds::EmergencyStop& stop);
  std::optional<std::string> Refusal(const dds::TrajectoryGoal& goal) const;
  void CheckLink();
  void Finish(dds::GoalState state, const std::string& reason);
  void PublishStatus(const std::string& goal_id, dds::GoalState state, const std::string& reason,
                     double progress);
  void PublishPeriodic();
  /// Publishes a tracked pose stamped with the time its scene was captured.
  void PublishPose(const vision::TrackResult& result, std::int64_t captured_ns);

  const DaemonConfig config_;
  SimulatedLab lab_;
  SimulatedWorld& world_;  // the lab's, driven by the control loop alone
  SceneCamera camera_;
  TrajectoryFollower follower_;

  dds::Participant participant_;
  dds::Reader<dds::TrajectoryGoal> goals_;
  dds::Reader<dds::CancelGoal> cancels_;
  dds::Reader<dds::EmergencyStop> estops_;
  dds::Reader<dds::ExecutorHeartbeat> heartbeats_;
  dds::Writer<dds::GoalStatus> status_;
  dds::Writer<dds::GoalFeedback> feedback_;
  dds::Writer<dds::StageState> stage_state_;
  dds::Writer<dds::ObjectPose> pose_;
  dds::Writer<dds::ObjectPose> latest_pose_;
  dds::WaitSet waitset_;

  // Shared between the threads.
  std::mutex inbox_mutex_;
  std::deque<Command> inbox_;
  std::map<std::string, Clock::time_point> last_beat_;
  std::mutex scene_mutex_;
  SceneSnapshot scene_;
  std::int64_t scene_stamp_ns_ = 0;  // when scene_ was taken (guarded by scene_mutex_)
  std::atomic<bool> stopping_{false};
  std::mutex stop_mutex_;
  std::condition_variable stop_;  // wakes the camera thread's wait for its next frame

  // Owned by the control loop.
  std::optional<ActiveGoal> active_;
  std::optional<std::string> estop_reason_;  // latched until a release
  std::string fault_reason_;                 // the last halt that was not an estop
  Clock::time_point next_publish_;

  std::int64_t frame_ = 0;  // camera thread only

  std::thread receive_thread_;
  std::thread control_thread_;
  std::thread camera_thread_;
};

}  // namespace microdex::device
