#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>

#include "server/device_bridge.h"

namespace microdex::server {

/// The device's events for one call (an execution or a command), queued by the
/// bridge's thread from construction on, taken by the call's worker in order.
class DeviceEventQueue {
 public:
  explicit DeviceEventQueue(DeviceBridge& bridge) : bridge_(bridge) {
    id_ = bridge_.Subscribe([this](const DeviceEvent& event) {
      {
        std::lock_guard lock(mutex_);
        events_.push_back(event);
      }
      ready_.notify_one();
    });
  }
  ~DeviceEventQueue() { bridge_.Unsubscribe(id_); }
  DeviceEventQueue(const DeviceEventQueue&) = delete;
  DeviceEventQueue& operator=(const DeviceEventQueue&) = delete;

  /// The oldest event not yet taken, waiting up to `timeout` for one.
  std::optional<DeviceEvent> Next(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    if (!ready_.wait_for(lock, timeout, [this] { return !events_.empty(); })) return std::nullopt;
    DeviceEvent event = std::move(events_.front());
    events_.pop_front();
    return event;
  }

 private:
  DeviceBridge& bridge_;
  std::uint64_t id_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<DeviceEvent> events_;
};

/// How long the device may take to show up, to answer a goal, and to report a fresh
/// frame or stage state.
inline constexpr std::chrono::milliseconds kDeviceWait(5000);
inline constexpr std::chrono::milliseconds kAnswerWait(3000);
inline constexpr std::chrono::milliseconds kFreshWait(3000);

/// The heartbeat period for a goal's link timeout: five beats per timeout (the
/// device's default, 500 ms, when it is 0), at least 10 ms.
inline std::chrono::milliseconds HeartbeatPeriod(double link_timeout_ms) {
  return std::chrono::milliseconds(
      static_cast<int>(link_timeout_ms > 0 ? std::max(10.0, link_timeout_ms / 5) : 100));
}

}  // namespace microdex::server
