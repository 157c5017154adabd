#include "client/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <utility>

namespace microdex::cli {
namespace {

constexpr int kBarWidth = 30;

}  // namespace

bool StderrIsTerminal() { return isatty(STDERR_FILENO) == 1; }

ProgressBar::ProgressBar(std::string label, bool enabled, double delay_seconds)
    : label_(std::move(label)), enabled_(enabled), delay_seconds_(delay_seconds) {}

ProgressBar::~ProgressBar() { Finish(); }

void ProgressBar::Update(double fraction) {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  const Clock::time_point now = Clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < delay_seconds_) return;
  if (drawn_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const int filled = static_cast<int>(fraction * kBarWidth);
  std::fprintf(stderr, "\r%s [%s%s] %3d%% %.0fs", label_.c_str(), std::string(filled, '#').c_str(),
               std::string(kBarWidth - filled, '.').c_str(), static_cast<int>(100 * fraction),
               elapsed);
  std::fflush(stderr);
  drawn_ = true;
  last_draw_ = now;
}

ProgressFn ProgressBar::Segment(double lo, double hi) {
  return [this, lo, hi](double fraction) { Update(lo + (hi - lo) * fraction); };
}

void ProgressBar::Finish() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (drawn_ && !finished_) {
    std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
  }
  finished_ = true;
}

}  // namespace microdex::cli
