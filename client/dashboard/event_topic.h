#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace microdex::dashboard {

/// The events of one upstream stream (a job, the device), fanned out to any number of
/// browsers: kept in order (the newest `max_kept`), so that a browser arriving late
/// first gets what is kept, then live events. Thread-safe; its lock is held only to
/// take or hand out references to the events, never while one is copied, so that a
/// reader preempted on a loaded machine does not hold up the others (a lock convoy of
/// one thread per browser).
class EventTopic {
 public:
  explicit EventTopic(std::size_t max_kept) : max_kept_(max_kept) {}

  /// Adds an event (one JSON text).
  void Publish(std::string json);
  /// No more events: waiting readers wake, and readers that caught up end.
  void Close();
  bool closed() const;

  /// What a reader gets from one wait.
  struct Batch {
    std::vector<std::string> events;
    bool ended = false;  ///< closed and every event read
  };
  /// The events from sequence number `next` on (advancing it; a reader behind the kept
  /// window skips to its start), waiting up to `timeout` for one.
  Batch Read(std::uint64_t& next, std::chrono::milliseconds timeout) const;

 private:
  const std::size_t max_kept_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::deque<std::shared_ptr<const std::string>> kept_;
  std::uint64_t first_ = 0;  // sequence number of kept_.front()
  bool closed_ = false;
};

}  // namespace microdex::dashboard
