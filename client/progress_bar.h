#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>

#include "client/cli_options.h"
#include "planner/maps/stop_condition.h"

namespace microdex::cli {

/// True when standard error is a terminal.
bool StderrIsTerminal();

/// Whether a command draws progress: never with `--quiet`, else when stderr is a
/// terminal (so that pipes, logs and tests see nothing).
bool ProgressWanted(bool quiet);

/// Adds `--quiet`, which turns the progress line off.
void AddQuietFlag(FlagParser& parser, bool* quiet);

/// `seconds` rounded to whole seconds as "7s", "1m05s" or "2h03m".
std::string FormatDuration(double seconds);

/// The text of one progress line: for a known `fraction` (in [0, 1]) a bar, the
/// percentage, the elapsed time and, once some work is done, the remaining time
/// extrapolated at the average rate so far ("maps [#####...] 42% 3s, ETA 4s"); for an
/// unknown fraction (negative) a spinner frame `tick` and the elapsed time
/// ("plan | 3s").
std::string ProgressLine(const std::string& label, double fraction, double elapsed_seconds,
                         int tick);

/// A progress line on standard error for long work: drawn only when `enabled` (see
/// ProgressWanted) and once the work has run `delay_seconds`. A background thread
/// redraws it every 200 ms, so the elapsed time and the spinner move even while the
/// work reports nothing. Thread-safe: `Update` may be called from any thread. The line
/// erases itself when finished or destroyed.
class ProgressBar {
 public:
  /// Starts the bar; it shows a spinner until the first Update.
  explicit ProgressBar(std::string label, bool enabled = StderrIsTerminal(),
                       double delay_seconds = 0.5);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Records that `fraction` (clamped to [0, 1]) of the work is done.
  void Update(double fraction);
  /// A ProgressFn for a part of the work that maps its [0, 1] onto [lo, hi] of the bar.
  ProgressFn Segment(double lo, double hi);
  /// Writes `line` and a newline to `out` without mixing it into the bar (which is
  /// erased first and redrawn at the next tick).
  void WriteLine(std::ostream& out, const std::string& line);
  /// Erases the bar (if drawn) and stops redrawing; later updates are ignored.
  void Finish();

 private:
  using Clock = std::chrono::steady_clock;

  void Redraw();  // with mutex_ held
  void Erase();   // with mutex_ held

  std::string label_;
  bool enabled_ = false;
  double delay_seconds_ = 0;
  std::mutex mutex_;
  std::condition_variable wake_;
  Clock::time_point start_ = Clock::now();
  double fraction_ = -1;  // negative: unknown
  int tick_ = 0;
  bool drawn_ = false;
  bool finished_ = false;
  std::thread ticker_;
};

}  // namespace microdex::cli
