#include "server/worker_pool.h"

#include <stdexcept>
#include <string>

namespace microdex::server {

WorkerPool::WorkerPool(int workers, int capacity, int max_background)
    : capacity_(capacity), max_background_(max_background > 0 ? max_background : workers) {
  if (workers < 1) throw std::invalid_argument("workers must be at least 1, got " + std::to_string(workers));
  if (capacity < 1) {
    throw std::invalid_argument("queue capacity must be at least 1, got " + std::to_string(capacity));
  }
  threads_.reserve(workers);
  for (int i = 0; i < workers; ++i) threads_.emplace_back([this] { Run(); });
}

WorkerPool::~WorkerPool() {
  // The workers run every queued task before they return (see Run): each admitted
  // request is finished, also at shutdown.
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  ready_.notify_all();
  for (std::thread& thread : threads_) thread.join();
}

bool WorkerPool::TrySubmit(Task task) {
  // The admission policy: a new request is refused, not held, once `capacity` tasks
  // wait, so that the wait of an admitted request stays bounded and a client under
  // load hears RESOURCE_EXHAUSTED at once. Continuations (Submit) are never refused.
  {
    std::lock_guard lock(mutex_);
    // Queued background work of admitted requests counts too: it bounds pending maps.
    if (static_cast<int>(tasks_.size() + background_.size()) >= capacity_) return false;
    tasks_.push_back(std::move(task));
  }
  ready_.notify_one();
  return true;
}

void WorkerPool::Submit(Task task) {
  // Unbounded on purpose: refusing the next step of an admitted request would leave
  // its call unanswered; the number of these is bounded by the admitted requests.
  {
    std::lock_guard lock(mutex_);
    tasks_.push_back(std::move(task));
  }
  ready_.notify_one();
}

void WorkerPool::SubmitBackground(Task task) {
  {
    std::lock_guard lock(mutex_);
    background_.push_back(std::move(task));
  }
  ready_.notify_one();
}

std::size_t WorkerPool::queued() const {
  std::lock_guard lock(mutex_);
  return tasks_.size() + background_.size();
}

int WorkerPool::busy() const {
  std::lock_guard lock(mutex_);
  return busy_;
}

void WorkerPool::Run() {
  std::unique_lock lock(mutex_);
  while (true) {
    const auto background_ready = [this] {
      return !background_.empty() && background_busy_ < max_background_;
    };
    ready_.wait(lock, [&] {
      return !tasks_.empty() || background_ready() || (stopping_ && background_.empty());
    });
    // Requests first; background tasks only on a free background slot.
    std::deque<Task>& queue = !tasks_.empty() ? tasks_ : background_;
    if (queue.empty()) return;  // stopping, and nothing left to run
    const bool background = &queue == &background_;
    Task task = std::move(queue.front());
    queue.pop_front();
    ++busy_;
    if (background) ++background_busy_;
    lock.unlock();
    task();
    lock.lock();
    --busy_;
    if (background) {
      --background_busy_;
      ready_.notify_all();  // a worker may be waiting for this slot
    }
  }
}

}  // namespace microdex::server
