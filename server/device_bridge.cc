#include "server/device_bridge.h"

#include <unistd.h>

#include <random>
#include <vector>

namespace microdex::server {
namespace {

std::string ExecutorName() {
  std::random_device random;
  return "microdex-server-" + std::to_string(::getpid()) + "-" + std::to_string(random() % 100000);
}

// A reliable write fails when a matched reader's history stays full: after a daemon
// is killed, its readers stay matched until its DDS lease ends (about 10 s) and take
// nothing. Said as an unavailable device, which it is, not as a server fault.
template <typename Message>
void WriteToDevice(const dds::Writer<Message>& writer, const Message& message, const char* what) {
  try {
    writer.Write(message);
  } catch (const std::runtime_error& e) {
    throw DeviceUnavailable(std::string("the device takes no ") + what + " (" + e.what() +
                            "): a daemon that stopped stays known until its DDS lease ends, about 10 s; try again");
  }
}

}  // namespace

DeviceBridge::DeviceBridge(int domain_id)
    : executor_(ExecutorName()),
      participant_(domain_id),
      goals_(participant_.MakeWriter(dds::kGoalTopic)),
      commands_(participant_.MakeWriter(dds::kCommandTopic)),
      cancels_(participant_.MakeWriter(dds::kCancelTopic)),
      estops_(participant_.MakeWriter(dds::kEmergencyStopTopic)),
      heartbeats_(participant_.MakeWriter(dds::kHeartbeatTopic)),
      status_(participant_.MakeReader(dds::kGoalStatusTopic)),
      feedback_(participant_.MakeReader(dds::kFeedbackTopic)),
      poses_(participant_.MakeReader(dds::kObjectPoseTopic)),
      latest_pose_(participant_.MakeReader(dds::kLatestPoseTopic)),
      stage_(participant_.MakeReader(dds::kStageStateTopic)),
      info_(participant_.MakeReader(dds::kDeviceInfoTopic)) {
  waitset_.Attach(status_);
  waitset_.Attach(feedback_);
  waitset_.Attach(poses_);
  waitset_.Attach(latest_pose_);
  waitset_.Attach(stage_);
  waitset_.Attach(info_);
  receive_thread_ = std::thread([this] { ReceiveLoop(); });
  heartbeat_thread_ = std::thread([this] { HeartbeatLoop(); });
}

DeviceBridge::~DeviceBridge() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  waitset_.Wake();
  wake_heartbeat_.notify_all();
  receive_thread_.join();
  heartbeat_thread_.join();
}

std::uint64_t DeviceBridge::Subscribe(Listener listener) {
  std::lock_guard lock(mutex_);
  listeners_.emplace(next_id_, std::move(listener));
  return next_id_++;
}

void DeviceBridge::Unsubscribe(std::uint64_t id) {
  std::lock_guard lock(mutex_);
  listeners_.erase(id);
}

std::optional<dds::ObjectPose> DeviceBridge::LatestPose() const {
  std::lock_guard lock(mutex_);
  std::optional<dds::ObjectPose> pose = latest_pose_value_;
  if (pose && std::chrono::steady_clock::now() - latest_pose_received_ > kStalePoseAfter) {
    pose->tracking_ok = false;
  }
  return pose;
}

std::optional<dds::StageState> DeviceBridge::LatestStage() const {
  std::lock_guard lock(mutex_);
  return latest_stage_value_;
}

std::optional<dds::DeviceInfo> DeviceBridge::LatestInfo() const {
  std::lock_guard lock(mutex_);
  return latest_info_value_;
}

bool DeviceBridge::WaitForDevice(std::chrono::milliseconds timeout) const {
  const auto end = std::chrono::steady_clock::now() + timeout;
  auto left = [&end] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
  };
  if (!goals_.WaitForReaders(1, timeout) || !status_.WaitForWriters(1, left())) return false;
  while (!LatestStage()) {
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

void DeviceBridge::SendGoal(dds::TrajectoryGoal goal) const {
  goal.executor = executor_;
  WriteToDevice(goals_, goal, "goal");
}

void DeviceBridge::SendCommand(dds::DeviceCommand command) const {
  command.executor = executor_;
  WriteToDevice(commands_, command, "command");
}

void DeviceBridge::Cancel(const std::string& goal_id) const { cancels_.Write({goal_id}); }

void DeviceBridge::EmergencyStop(const dds::EmergencyStop& stop) const { estops_.Write(stop); }

DeviceBridge::Lease::Lease(DeviceBridge& bridge, std::chrono::milliseconds period) : bridge_(bridge) {
  {
    std::lock_guard lock(bridge_.mutex_);
    id_ = bridge_.next_id_++;
    bridge_.leases_.emplace(id_, period);
  }
  bridge_.wake_heartbeat_.notify_all();
}

DeviceBridge::Lease::~Lease() {
  std::lock_guard lock(bridge_.mutex_);
  bridge_.leases_.erase(id_);
}

void DeviceBridge::HeartbeatLoop() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    if (leases_.empty()) {
      wake_heartbeat_.wait(lock, [this] { return stopping_ || !leases_.empty(); });
      continue;
    }
    std::chrono::milliseconds period = leases_.begin()->second;
    for (const auto& [id, p] : leases_) period = std::min(period, p);
    lock.unlock();
    heartbeats_.Write({executor_, dds::NowNs()});
    lock.lock();
    wake_heartbeat_.wait_for(lock, period, [this] { return stopping_.load(); });
  }
}

void DeviceBridge::ReceiveLoop() {
  while (!stopping_) {
    waitset_.Wait(std::chrono::milliseconds(200));
    for (dds::StageState& state : stage_.Take()) {
      std::lock_guard lock(mutex_);
      latest_stage_value_ = std::move(state);
    }
    for (dds::DeviceInfo& info : info_.Take()) {
      std::lock_guard lock(mutex_);
      latest_info_value_ = std::move(info);
    }
    std::vector<dds::ObjectPose> poses = latest_pose_.Take();
    for (dds::ObjectPose& pose : poses_.Take()) poses.push_back(pose);
    for (const dds::ObjectPose& pose : poses) {
      {
        std::lock_guard lock(mutex_);
        // The stream and the latest topic carry the same frames: each one once, in order.
        if (latest_pose_value_ && pose.frame <= latest_pose_value_->frame &&
            pose.stamp_ns <= latest_pose_value_->stamp_ns) {
          continue;
        }
        latest_pose_value_ = pose;
        latest_pose_received_ = std::chrono::steady_clock::now();
      }
      Dispatch(pose);
    }
    for (const dds::GoalStatus& status : status_.Take()) Dispatch(status);
    for (const dds::GoalFeedback& feedback : feedback_.Take()) Dispatch(feedback);
  }
}

void DeviceBridge::Announce(const v1::ExecutionProgress& progress) { Dispatch(progress); }

void DeviceBridge::Dispatch(const DeviceEvent& event) {
  std::lock_guard lock(mutex_);
  for (const auto& [id, listener] : listeners_) listener(event);
}

}  // namespace microdex::server
