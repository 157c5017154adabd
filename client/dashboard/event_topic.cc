#include "client/dashboard/event_topic.h"

namespace microdex::dashboard {

void EventTopic::Publish(std::string json) {
  auto event = std::make_shared<const std::string>(std::move(json));
  {
    std::lock_guard lock(mutex_);
    if (closed_) return;
    kept_.push_back(std::move(event));
    if (kept_.size() > max_kept_) {
      kept_.pop_front();
      ++first_;
    }
  }
  changed_.notify_all();
}

void EventTopic::Close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

bool EventTopic::closed() const {
  std::lock_guard lock(mutex_);
  return closed_;
}

EventTopic::Batch EventTopic::Read(std::uint64_t& next, std::chrono::milliseconds timeout) const {
  std::vector<std::shared_ptr<const std::string>> events;
  Batch batch;
  {
    std::unique_lock lock(mutex_);
    const auto end_of_kept = [this] { return first_ + kept_.size(); };
    changed_.wait_for(lock, timeout, [&] { return closed_ || next < end_of_kept(); });
    if (next < first_) next = first_;
    for (; next < end_of_kept(); ++next) events.push_back(kept_[next - first_]);
    batch.ended = closed_;
  }
  batch.events.reserve(events.size());
  for (const auto& event : events) batch.events.push_back(*event);
  return batch;
}

}  // namespace microdex::dashboard
