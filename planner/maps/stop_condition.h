#pragma once

#include <atomic>
#include <chrono>
#include <functional>

namespace microdex {

/// When long work (maps, searches, experiments) must stop: a deadline, a flag that
/// another thread sets (cancellation), or both. Cheap to poll. Like OMPL's
/// PlannerTerminationCondition, it lets the server map deadlines and cancellation
/// without the planner knowing gRPC.
class StopCondition {
 public:
  using Clock = std::chrono::steady_clock;

  /// Never stops.
  StopCondition() = default;
  /// Stops at `deadline` or when `*cancelled` becomes true (either may be absent).
  StopCondition(Clock::time_point deadline, const std::atomic<bool>* cancelled)
      : deadline_(deadline), cancelled_(cancelled) {}
  /// Stops `seconds` from now.
  static StopCondition After(double seconds) {
    return StopCondition(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(seconds)),
                         nullptr);
  }

  /// True once the work must stop.
  bool ShouldStop() const {
    if (cancelled_ != nullptr && cancelled_->load(std::memory_order_relaxed)) return true;
    return deadline_ != Clock::time_point::max() && Clock::now() >= deadline_;
  }
  /// True when the reason to stop is cancellation rather than the deadline.
  bool Cancelled() const {
    return cancelled_ != nullptr && cancelled_->load(std::memory_order_relaxed);
  }

 private:
  Clock::time_point deadline_ = Clock::time_point::max();
  const std::atomic<bool>* cancelled_ = nullptr;
};

/// Receives the fraction of work done, in [0, 1]; may be called from any thread.
using ProgressFn = std::function<void(double fraction_done)>;

}  // namespace microdex
