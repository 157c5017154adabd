#include "client/dashboard/live_execution.h"

#include <cstdio>

namespace microdex::dashboard {
namespace {

// The points kept of one execution: an hour at the device's feedback rate of 20 Hz
// (the longest execution the server accepts).
constexpr std::size_t kMaxPoints = 72000;

// "live execution <id>: step 3 of 12, planned 40.10 deg, tracked 39.87 deg", or
// "execution <id> ended: ..." after the final event.
std::string Title(const v1::ExecutionProgress& p) {
  char text[300];
  std::snprintf(text, sizeof(text), "%s %s: step %d of %d, planned %.2f deg, tracked %.2f deg",
                p.final() ? "execution" : "live execution",
                (p.execution_id() + (p.final() ? " ended" : "")).c_str(), p.step(), p.steps(),
                p.planned_deg(), p.tracked_deg());
  return text;
}

}  // namespace

void LiveExecution::Add(const v1::ExecutionProgress& progress) {
  std::lock_guard lock(mutex_);
  if (progress.execution_id() != latest_.execution_id()) trace_ = {};
  latest_ = progress;
  if (trace_.tracked.size() >= kMaxPoints) return;
  trace_.planned.push_back({progress.t_s(), progress.planned_deg(), {0, 0}});
  trace_.tracked.push_back(
      {progress.t_s(), progress.tracked_deg(), {progress.tracked_dx_um(), progress.tracked_dy_um()}});
}

std::optional<std::string> LiveExecution::Svg() const {
  ExecutionTrace trace;
  std::string title;
  {
    std::lock_guard lock(mutex_);
    if (trace_.tracked.empty()) return std::nullopt;
    trace = trace_;
    title = Title(latest_);
  }
  return FigureSvg(ExecutionFigure(trace, title));
}

}  // namespace microdex::dashboard
