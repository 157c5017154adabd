#pragma once

#include <chrono>
#include <mutex>
#include <string>

#include "planner/stop_condition.h"

namespace microdex::cli {

/// True when standard error is a terminal.
bool StderrIsTerminal();

/// A progress bar on standard error for long work: drawn only when `enabled` (by
/// default, when stderr is a terminal) and once the work has run `delay_seconds`, so
/// that pipes, logs and quick runs see nothing. Thread-safe: `Update` may be called
/// from any thread. The bar erases itself when finished or destroyed.
class ProgressBar {
 public:
  explicit ProgressBar(std::string label, bool enabled = StderrIsTerminal(),
                       double delay_seconds = 0.5);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Records that `fraction` (clamped to [0, 1]) of the work is done; redraws at most
  /// every 100 ms.
  void Update(double fraction);
  /// A ProgressFn for a part of the work that maps its [0, 1] onto [lo, hi] of the bar.
  ProgressFn Segment(double lo, double hi);
  /// Erases the bar (if drawn); later updates are ignored.
  void Finish();

 private:
  using Clock = std::chrono::steady_clock;

  std::string label_;
  bool enabled_ = false;
  double delay_seconds_ = 0;
  std::mutex mutex_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_draw_{};
  bool drawn_ = false;
  bool finished_ = false;
};

}  // namespace microdex::cli
