#pragma once

#include <chrono>
#include <cstdlib>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>

namespace microdex::testing {

/// `timeout` times the factor in MICRODEX_TIMEOUT_SCALE (1 when unset, at least 1): the
/// sanitized builds run the same processes several times slower (scripts/sanitize.sh).
inline std::chrono::milliseconds Scaled(std::chrono::milliseconds timeout) {
  static const double kScale = [] {
    const char* text = std::getenv("MICRODEX_TIMEOUT_SCALE");
    if (text == nullptr) return 1.0;
    char* end = nullptr;
    const double value = std::strtod(text, &end);
    if (end == text || *end != '\0' || !(value >= 1 && value <= 1000)) {
      throw std::invalid_argument("MICRODEX_TIMEOUT_SCALE must be a number in 1..1000, got '" +
                                  std::string(text) + "'");
    }
    return value;
  }();
  return std::chrono::milliseconds(static_cast<long long>(timeout.count() * kScale));
}

/// Polls `condition` every 20 ms until it holds or `timeout` (Scaled) passes; its last value.
inline bool WaitUntil(const std::function<bool()>& condition, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + Scaled(timeout);
  while (std::chrono::steady_clock::now() < end) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return condition();
}

}  // namespace microdex::testing
