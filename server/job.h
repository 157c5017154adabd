#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <grpcpp/grpcpp.h>

#include "microdex/v1/microdex.pb.h"
#include "server/calls.h"

namespace microdex::server {

/// Someone following a job (a WatchJob call, a RunExperiment call): called under the
/// job's lock, in order, so each must only queue and return.
struct JobWatcher {
  /// True once the watcher has left; it is then dropped.
  std::function<bool()> gone;
  /// The state first, then every kept event (the log so far, then live ones), and a
  /// state after each change of state.
  std::function<void(const v1::JobEvent&)> event;
  /// A state with new progress; a newer one may replace it before it is sent.
  std::function<void(const v1::JobEvent&)> progress;
  /// After the final state: nothing follows.
  std::function<void()> end;
};

/// One job: its info, the events it has produced (kept for late watchers and on
/// disk), its watchers and its cancellation. Thread-safe.
class Job {
 public:
  /// Writes the job to disk (JobStore::Save of `Snapshot()`).
  using Persist = std::function<void(const Job&)>;
  /// Runs once when the job reaches a final state.
  using Finished = std::function<void()>;

  /// A job in the state of `stored` (queued for a new one, final for a loaded one),
  /// cancelled at `deadline`.
  Job(v1::StoredJob stored, StopCondition::Clock::time_point deadline, Persist persist,
      Finished finished);

  const std::string& id() const { return id_; }
  /// The id's hex part: the job's file name.
  std::string key() const;
  v1::JobInfo Info() const;
  v1::StoredJob Snapshot() const;
  bool IsFinal() const;
  /// Stopped by CancelJob, a RunExperiment caller leaving, the deadline or shutdown.
  const std::shared_ptr<CallControl>& control() const { return control_; }

  /// Queued -> running (false, nothing done, when the job is final already).
  bool MarkRunning(int trials_total);
  /// Keeps `event`, sends it to the watchers; a trial counts as done.
  void Append(v1::JobEvent event);
  /// Records the fraction done (and the ETA from it) and tells the watchers.
  void Progress(double fraction);
  /// Succeeded with OK, cancelled when `control()` was cancelled, else failed with
  /// `status`; does nothing when the job is final already.
  void Finish(const grpc::Status& status);
  /// Cancelled now (a queued job never starts; a running one stops at its next check).
  void Cancel(const std::string& why);
  /// Interrupted (the server is stopping), with what it had finished.
  void Interrupt(const std::string& why);
  /// For a view of another replica's job (JobRegistry's mirrors): takes the info and
  /// the events of `newer`, its owner's later snapshot, past those it has, and tells
  /// the watchers (a final state ends them). Nothing once final.
  void Follow(const v1::StoredJob& newer);
  /// Adds `watcher`: the state and the log at once, then live events; a final job
  /// ends it at once.
  void Watch(JobWatcher watcher);

 private:
  // Sets the final state under the lock; false when the job was final already.
  bool FinishLocked(v1::JobState state, const std::string& error, int code);
  // After a final state: saves, runs `finished_` (when `finished`), then tells the
  // watchers and ends them.
  void Conclude(bool finished);
  // Sends the current state to the watchers (as an event when `kept`), under the lock.
  void PublishStateLocked(bool kept);
  void EndWatchersLocked();
  void Save();

  const std::string id_;
  const std::shared_ptr<CallControl> control_;
  const Persist persist_;
  const Finished finished_;
  mutable std::mutex mutex_;
  v1::JobInfo info_;
  std::vector<v1::JobEvent> events_;
  std::vector<JobWatcher> watchers_;
  std::chrono::steady_clock::time_point started_;
  std::chrono::steady_clock::time_point last_saved_;
  std::mutex save_mutex_;  // one write at a time, so that a newer snapshot is never overwritten
};

/// Milliseconds since the Unix epoch, now.
std::int64_t UnixMillisNow();
/// Microseconds since the Unix epoch, now.
std::int64_t UnixMicrosNow();

/// Whether `state` is final (succeeded, failed, cancelled or interrupted).
bool IsFinalState(v1::JobState state);

}  // namespace microdex::server
