#pragma once

#include <mutex>
#include <optional>
#include <string>

#include "microdex/v1/device.pb.h"
#include "planner/figures/execution_figure.h"

namespace microdex::dashboard {

/// The latest execution on the device as its progress events arrive (any client's,
/// from the dashboard's one device Watch), drawn as the execution figure that
/// `microdex execute --out` writes: planned and tracked rotation and displacement over
/// time, filling in. Thread-safe.
class LiveExecution {
 public:
  /// Adds `progress`; one of another execution starts the figure afresh.
  void Add(const v1::ExecutionProgress& progress);
  /// The figure as SVG, or nullopt before the first progress event.
  std::optional<std::string> Svg() const;

 private:
  mutable std::mutex mutex_;
  ExecutionTrace trace_;
  v1::ExecutionProgress latest_;
};

}  // namespace microdex::dashboard
