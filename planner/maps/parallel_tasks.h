#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "planner/maps/stop_condition.h"

namespace microdex::internal {

/// Reports the fraction done of a known total of work to a `ProgressFn`, from any
/// thread: calls are serialized, non-decreasing and at most about 200 in all.
class ProgressMeter {
 public:
  ProgressMeter(const ProgressFn& fn, double total_work) : fn_(fn), total_(total_work) {}

  /// Counts `work` more units as done.
  void Add(double work) {
    if (!fn_) return;
    std::lock_guard lock(mutex_);
    done_ += work;
    const double fraction = total_ > 0 ? std::min(1.0, done_ / total_) : 1.0;
    if (fraction >= reported_ + 0.005) {
      reported_ = fraction;
      fn_(fraction);
    }
  }

 private:
  const ProgressFn& fn_;
  double total_;
  std::mutex mutex_;
  double done_ = 0;
  double reported_ = -1;
};

/// Runs `worker(task)` for every task in [0, count), in increasing order of task as
/// taken by `threads` threads from a shared counter; each thread makes its own worker
/// with `make_worker()` (so that it owns its scratch). Polls `stop` before each task.
/// Rethrows the first exception of a worker after every thread has ended.
/// @returns false when it stopped before every task was run.
template <typename MakeWorker>
bool RunTasks(int count, int threads, const StopCondition& stop, MakeWorker make_worker) {
  std::atomic<int> next{0};
  std::atomic<bool> halted{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto run = [&] {
    try {
      auto worker = make_worker();
      while (!halted.load(std::memory_order_relaxed)) {
        const int task = next.fetch_add(1, std::memory_order_relaxed);
        if (task >= count) return;
        if (stop.ShouldStop()) {
          halted = true;
          return;
        }
        worker(task);
      }
    } catch (...) {
      std::lock_guard lock(error_mutex);
      if (!error) error = std::current_exception();
      halted = true;
    }
  };
  if (threads <= 1) {
    run();
  } else {
    std::vector<std::jthread> pool;
    pool.reserve(threads);
    for (int t = 0; t < threads; ++t) pool.emplace_back(run);
  }
  if (error) std::rethrow_exception(error);
  return !halted.load();
}

}  // namespace microdex::internal
