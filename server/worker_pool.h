#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace microdex::server {

/// A fixed set of worker threads with a bounded queue of admitted tasks: the
/// service's planning and map work runs here, never on gRPC's reactor threads.
class WorkerPool {
 public:
  using Task = std::function<void()>;

  /// Starts `workers` threads; `capacity` bounds the tasks waiting for a worker.
  /// @throws std::invalid_argument when either is below 1.
  WorkerPool(int workers, int capacity);
  /// Runs every queued task, then joins the threads.
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Queues a new request's task; false (nothing queued) when the queue is full.
  bool TrySubmit(Task task);
  /// Queues the continuation of an admitted request, even past capacity.
  void Submit(Task task);
  /// Tasks waiting for a worker.
  std::size_t queued() const;
  /// Workers running a task.
  int busy() const;
  int workers() const { return static_cast<int>(threads_.size()); }
  int capacity() const { return capacity_; }

 private:
  void Run();

  const int capacity_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Task> tasks_;
  int busy_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace microdex::server
