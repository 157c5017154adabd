#include "client/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include <fmt/format.h>

namespace microdex::cli {
namespace {

constexpr int kBarWidth = 30;
constexpr auto kRedrawPeriod = std::chrono::milliseconds(200);
constexpr char kSpinner[] = {'|', '/', '-', '\\'};

}  // namespace

bool StderrIsTerminal() { return isatty(STDERR_FILENO) == 1; }

bool ProgressWanted(bool quiet) { return !quiet && StderrIsTerminal(); }

void AddQuietFlag(FlagParser& parser, bool* quiet) {
  parser.AddBool("quiet", quiet, "draw no progress on stderr (never drawn when it is not a terminal)");
}

std::string FormatDuration(double seconds) {
  const long total = std::lround(std::max(0.0, seconds));
  if (total < 60) return std::to_string(total) + "s";
  if (total < 3600) return fmt::format("{}m{:02}s", total / 60, total % 60);
  return fmt::format("{}h{:02}m", total / 3600, total % 3600 / 60);
}

std::string ProgressLine(const std::string& label, double fraction, double elapsed_seconds,
                         int tick) {
  if (fraction < 0) {
    return label + " " + kSpinner[tick % 4] + " " + FormatDuration(elapsed_seconds);
  }
  fraction = std::min(fraction, 1.0);
  const int filled = static_cast<int>(fraction * kBarWidth);
  std::string line = label + " [" + std::string(filled, '#') + std::string(kBarWidth - filled, '.') +
                     "] " + fmt::format("{:3}%", static_cast<int>(100 * fraction)) + " " +
                     FormatDuration(elapsed_seconds);
  if (fraction > 0) {
    line += ", ETA " + FormatDuration(elapsed_seconds * (1 - fraction) / fraction);
  }
  return line;
}

ProgressBar::ProgressBar(std::string label, bool enabled, double delay_seconds)
    : label_(std::move(label)), enabled_(enabled), delay_seconds_(delay_seconds) {
  if (!enabled_) return;
  ticker_ = std::thread([this] {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!wake_.wait_for(lock, kRedrawPeriod, [this] { return finished_; })) Redraw();
  });
}

ProgressBar::~ProgressBar() { Finish(); }

void ProgressBar::Update(double fraction) {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  fraction_ = std::clamp(fraction, 0.0, 1.0);
}

ProgressFn ProgressBar::Segment(double lo, double hi) {
  return [this, lo, hi](double fraction) { Update(lo + (hi - lo) * fraction); };
}

void ProgressBar::WriteLine(std::ostream& out, const std::string& line) {
  const std::lock_guard<std::mutex> lock(mutex_);
  Erase();
  out << line << std::endl;
}

void ProgressBar::Redraw() {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  if (finished_ || elapsed < delay_seconds_) return;
  std::fprintf(stderr, "\r\033[K%s", ProgressLine(label_, fraction_, elapsed, tick_++).c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::Erase() {
  if (!drawn_) return;
  std::fputs("\r\033[K", stderr);
  std::fflush(stderr);
  drawn_ = false;
}

void ProgressBar::Finish() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    Erase();
    finished_ = true;
  }
  wake_.notify_all();
  if (ticker_.joinable()) ticker_.join();
}

}  // namespace microdex::cli
