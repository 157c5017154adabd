#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <variant>

#include "device/dds/participant.h"
#include "microdex/v1/device.pb.h"

namespace microdex::server {

/// What the device publishes, as the bridge hands it on, and the progress of the
/// server's own executions (Announce).
using DeviceEvent =
    std::variant<dds::GoalStatus, dds::GoalFeedback, dds::ObjectPose, v1::ExecutionProgress>;

/// No device answers in the bridge's domain, or it takes no goal (UNAVAILABLE).
class DeviceUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How long a tracked pose stays current without a newer one (the device publishes
/// one per camera frame, many a second).
inline constexpr std::chrono::milliseconds kStalePoseAfter{2000};

/// The server's side of DDS (the executor of docs/architecture.md): joins the device's
/// domain, sends goals, cancels and emergency stops, beats the executor heartbeat
/// while an execution holds a lease, and hands what the device publishes (goal
/// status, feedback, tracked poses) to its listeners from one thread of its own,
/// keeping the latest pose (from the transient-local topic, so it is known at once)
/// and the latest stage state. Thread-safe.
class DeviceBridge {
 public:
  using Listener = std::function<void(const DeviceEvent&)>;

  /// Joins DDS domain `domain_id` as executor "microdex-server-<pid>-<random>".
  /// @throws std::invalid_argument for a bad domain id, std::runtime_error when DDS fails.
  explicit DeviceBridge(int domain_id);
  ~DeviceBridge();
  DeviceBridge(const DeviceBridge&) = delete;
  DeviceBridge& operator=(const DeviceBridge&) = delete;

  const std::string& executor() const { return executor_; }
  int domain_id() const { return participant_.domain_id(); }

  /// Calls `listener` (on the bridge's thread; it must not block) for every event
  /// from now on; returns the subscription's id.
  std::uint64_t Subscribe(Listener listener);
  void Unsubscribe(std::uint64_t id);
  /// Hands an execution's `progress` to every listener, on the calling thread, so that
  /// watchers follow any client's execution.
  void Announce(const v1::ExecutionProgress& progress);

  /// The last tracked pose received. One received more than kStalePoseAfter ago
  /// comes marked not tracking (`tracking_ok` false): the device stopped publishing.
  std::optional<dds::ObjectPose> LatestPose() const;
  std::optional<dds::StageState> LatestStage() const;
  /// The device's latest info (from the transient-local topic: known at once).
  std::optional<dds::DeviceInfo> LatestInfo() const;
  /// Waits until a device is there: its goal and status endpoints matched and a stage
  /// state received; false at `timeout`.
  bool WaitForDevice(std::chrono::milliseconds timeout) const;

  /// Sends `goal` (its executor set to this bridge's).
  /// @throws DeviceUnavailable when the device takes no goal (the write times out).
  void SendGoal(dds::TrajectoryGoal goal) const;
  /// Sends a command goal (its executor set to this bridge's).
  /// @throws DeviceUnavailable when the device takes no command (the write times out).
  void SendCommand(dds::DeviceCommand command) const;
  void Cancel(const std::string& goal_id) const;
  void EmergencyStop(const dds::EmergencyStop& stop) const;

  /// While a lease lives, heartbeats go out every `period`; the shortest period of
  /// the live leases wins.
  class Lease {
   public:
    Lease(DeviceBridge& bridge, std::chrono::milliseconds period);
    ~Lease();
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;

   private:
    DeviceBridge& bridge_;
    std::uint64_t id_;
  };

 private:
  void ReceiveLoop();
  void HeartbeatLoop();
  void Dispatch(const DeviceEvent& event);

  const std::string executor_;
  dds::Participant participant_;
  dds::Writer<dds::TrajectoryGoal> goals_;
  dds::Writer<dds::DeviceCommand> commands_;
  dds::Writer<dds::CancelGoal> cancels_;
  dds::Writer<dds::EmergencyStop> estops_;
  dds::Writer<dds::ExecutorHeartbeat> heartbeats_;
  dds::Reader<dds::GoalStatus> status_;
  dds::Reader<dds::GoalFeedback> feedback_;
  dds::Reader<dds::ObjectPose> poses_;
  dds::Reader<dds::ObjectPose> latest_pose_;
  dds::Reader<dds::StageState> stage_;
  dds::Reader<dds::DeviceInfo> info_;
  dds::WaitSet waitset_;

  mutable std::mutex mutex_;
  std::condition_variable wake_heartbeat_;
  std::map<std::uint64_t, Listener> listeners_;
  std::map<std::uint64_t, std::chrono::milliseconds> leases_;
  std::uint64_t next_id_ = 1;
  std::optional<dds::ObjectPose> latest_pose_value_;
  std::chrono::steady_clock::time_point latest_pose_received_;
  std::optional<dds::StageState> latest_stage_value_;
  std::optional<dds::DeviceInfo> latest_info_value_;
  std::atomic<bool> stopping_{false};
  std::thread receive_thread_;
  std::thread heartbeat_thread_;
};

}  // namespace microdex::server
