#pragma once

#include <chrono>
#include <functional>
#include <thread>

namespace microdex::testing {

/// Polls `condition` every 20 ms until it holds or `timeout` passes; its last value.
inline bool WaitUntil(const std::function<bool()>& condition, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return condition();
}

}  // namespace microdex::testing
