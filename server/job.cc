#include "server/job.h"

#include <iostream>

namespace microdex::server {
namespace {

// A running job is written to disk at most this often (and at every change of
// state), so that an interrupted job keeps nearly all it had finished.
constexpr auto kSaveInterval = std::chrono::seconds(1);

}  // namespace

std::int64_t UnixMillisNow() { return UnixMicrosNow() / 1000; }

std::int64_t UnixMicrosNow() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

bool IsFinalState(v1::JobState state) {
  return state == v1::JOB_STATE_SUCCEEDED || state == v1::JOB_STATE_FAILED ||
         state == v1::JOB_STATE_CANCELLED || state == v1::JOB_STATE_INTERRUPTED;
}

Job::Job(v1::StoredJob stored, StopCondition::Clock::time_point deadline, Persist persist,
         Finished finished)
    : id_(stored.info().job_id()),
      control_(std::make_shared<CallControl>(deadline)),
      persist_(std::move(persist)),
      finished_(std::move(finished)),
      info_(std::move(*stored.mutable_info())),
      events_(stored.events().begin(), stored.events().end()) {}

std::string Job::key() const { return id_.substr(0, id_.find('@')); }

v1::JobInfo Job::Info() const {
  std::lock_guard lock(mutex_);
  return info_;
}

v1::StoredJob Job::Snapshot() const {
  std::lock_guard lock(mutex_);
  v1::StoredJob stored;
  *stored.mutable_info() = info_;
  for (const v1::JobEvent& event : events_) *stored.add_events() = event;
  return stored;
}

bool Job::IsFinal() const {
  std::lock_guard lock(mutex_);
  return IsFinalState(info_.state());
}

bool Job::MarkRunning(int trials_total) {
  {
    std::lock_guard lock(mutex_);
    if (info_.state() != v1::JOB_STATE_QUEUED) return false;
    info_.set_state(v1::JOB_STATE_RUNNING);
    info_.set_started_unix_ms(UnixMillisNow());
    info_.set_trials_total(trials_total);
    started_ = std::chrono::steady_clock::now();
    PublishStateLocked(true);
  }
  Save();
  return true;
}

void Job::Append(v1::JobEvent event) {
  bool save = false;
  {
    std::lock_guard lock(mutex_);
    if (IsFinalState(info_.state())) return;
    if (event.has_trial()) info_.set_trials_done(info_.trials_done() + 1);
    event.set_emitted_unix_us(UnixMicrosNow());
    for (const JobWatcher& watcher : watchers_) watcher.event(event);
    events_.push_back(std::move(event));
    const auto now = std::chrono::steady_clock::now();
    if (now - last_saved_ >= kSaveInterval) {
      last_saved_ = now;
      save = true;
    }
  }
  if (save) Save();
}

void Job::Progress(double fraction) {
  std::lock_guard lock(mutex_);
  if (info_.state() != v1::JOB_STATE_RUNNING) return;
  info_.set_fraction_done(fraction);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  info_.set_eta_seconds(fraction > 0 ? elapsed * (1 - fraction) / fraction : -1);
  PublishStateLocked(false);
}

void Job::Finish(const grpc::Status& status) {
  bool changed = false;
  {
    std::lock_guard lock(mutex_);
    if (status.ok()) {
      changed = FinishLocked(v1::JOB_STATE_SUCCEEDED, "", 0);
    } else if (control_->IsCancelled() && status.error_code() == grpc::StatusCode::CANCELLED) {
      changed = FinishLocked(v1::JOB_STATE_CANCELLED, status.error_message(), status.error_code());
    } else {
      changed = FinishLocked(v1::JOB_STATE_FAILED, status.error_message(), status.error_code());
    }
  }
  if (changed) Conclude(true);
}

void Job::Cancel(const std::string& why) {
  bool changed = false;
  {
    std::lock_guard lock(mutex_);
    changed = FinishLocked(v1::JOB_STATE_CANCELLED, why, static_cast<int>(grpc::StatusCode::CANCELLED));
  }
  control_->Cancel();
  if (changed) Conclude(true);
}

void Job::Interrupt(const std::string& why) {
  bool changed = false;
  {
    std::lock_guard lock(mutex_);
    changed = FinishLocked(v1::JOB_STATE_INTERRUPTED, why, static_cast<int>(grpc::StatusCode::UNAVAILABLE));
  }
  control_->Cancel();
  if (changed) Conclude(false);
}

void Job::Conclude(bool finished) {
  // On disk and pruned first, so that a watcher that has seen the end sees a registry
  // and a disk that agree with it.
  Save();
  if (finished) finished_();
  std::lock_guard lock(mutex_);
  PublishStateLocked(true);
  EndWatchersLocked();
}

void Job::Follow(const v1::StoredJob& newer) {
  std::lock_guard lock(mutex_);
  if (IsFinalState(info_.state())) return;
  for (int i = static_cast<int>(events_.size()); i < newer.events_size(); ++i) {
    for (const JobWatcher& watcher : watchers_) watcher.event(newer.events(i));
    events_.push_back(newer.events(i));
  }
  if (newer.info().SerializeAsString() == info_.SerializeAsString()) return;
  const bool new_state = newer.info().state() != info_.state();
  info_ = newer.info();
  PublishStateLocked(new_state);
  if (IsFinalState(info_.state())) EndWatchersLocked();
}

void Job::Watch(JobWatcher watcher) {
  std::lock_guard lock(mutex_);
  v1::JobEvent state;
  *state.mutable_state() = info_;
  watcher.event(state);
  for (const v1::JobEvent& event : events_) watcher.event(event);
  if (IsFinalState(info_.state())) {
    // The log of a finished job ends with its final state: send it once more last,
    // so that a watcher always ends on the final state.
    watcher.event(state);
    watcher.end();
    return;
  }
  watchers_.push_back(std::move(watcher));
}

bool Job::FinishLocked(v1::JobState state, const std::string& error, int code) {
  if (IsFinalState(info_.state())) return false;
  info_.set_state(state);
  info_.set_error(error);
  info_.set_grpc_code(code);
  info_.set_finished_unix_ms(UnixMillisNow());
  if (state == v1::JOB_STATE_SUCCEEDED) {
    info_.set_fraction_done(1);
    info_.set_eta_seconds(0);
  }
  return true;
}

void Job::PublishStateLocked(bool kept) {
  std::erase_if(watchers_, [](const JobWatcher& watcher) { return watcher.gone(); });
  v1::JobEvent event;
  *event.mutable_state() = info_;
  event.set_emitted_unix_us(UnixMicrosNow());
  for (const JobWatcher& watcher : watchers_) {
    if (kept) {
      watcher.event(event);
    } else {
      watcher.progress(event);
    }
  }
}

void Job::EndWatchersLocked() {
  for (const JobWatcher& watcher : watchers_) watcher.end();
  watchers_.clear();
}

void Job::Save() {
  std::lock_guard lock(save_mutex_);
  try {
    persist_(*this);
  } catch (const std::exception& e) {
    std::cerr << "microdex-server: cannot save job " << id_ << ": " << e.what() << std::endl;
  }
}

}  // namespace microdex::server
