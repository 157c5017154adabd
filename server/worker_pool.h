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
/// Background tasks (map computations) wait in a queue of their own and run on at
/// most `max_background` workers at once, after any queued request: with fewer
/// background slots than workers, requests answered from the cache never wait
/// behind computations.
class WorkerPool {
 public:
  using Task = std::function<void()>;

  /// Starts `workers` threads; `capacity` bounds the requests waiting for a worker;
  /// `max_background` (0: `workers`) bounds the background tasks running at once.
  /// @throws std::invalid_argument when `workers` or `capacity` is below 1.
  WorkerPool(int workers, int capacity, int max_background = 0);
  /// Runs every queued task, then joins the threads.
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Queues a new request's task; false (nothing queued) when `capacity` tasks
  /// (requests and background) are waiting.
  bool TrySubmit(Task task);
  /// Queues the continuation of an admitted request, even past capacity.
  void Submit(Task task);
  /// Queues background work of an admitted request (not bounded by capacity).
  void SubmitBackground(Task task);
  /// Tasks waiting for a worker (requests and background).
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
  const int max_background_;
  std::deque<Task> tasks_;
  std::deque<Task> background_;
  int busy_ = 0;
  int background_busy_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace microdex::server
