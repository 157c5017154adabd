#pragma once

#include <condition_variable>
#include <filesystem>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

#include "server/job.h"
#include "server/job_store.h"
#include "server/shared_jobs.h"

namespace microdex::server {

/// How many finished jobs a server keeps, and how long.
struct JobRetention {
  int keep = 100;                ///< the newest finished jobs kept
  double max_age_hours = 24 * 7; ///< finished jobs older than this are deleted
};

/// The jobs of one server replica: created here, kept in memory and in a JobStore,
/// loaded back at start (a job that was running is then interrupted, with what it
/// had finished), pruned by age and count. Ids are "<16 hex>@<replica>", so that any
/// replica can say which one runs a job.
///
/// With `shared` (replicas sharing a Redis store) every job is also written there, and
/// the registry lists the jobs of every replica, serves another replica's job as a
/// mirror that follows the owner's saves (polled every 250 ms; the owner saves at every
/// change of state and with an event at least 1 s after its last save, so an event
/// reaches a watcher of another replica with the owner's next save), and passes a CancelJob of
/// another replica's job on to its owner, which polls for them. Thread-safe.
class JobRegistry {
 public:
  /// Loads the jobs of `dir`.
  /// @throws std::runtime_error when `dir` cannot be made.
  JobRegistry(std::filesystem::path dir, JobRetention retention,
              std::shared_ptr<const SharedJobs> shared = nullptr);
  /// Names this server in new job ids (once its address is known, before serving).
  void SetReplica(std::string replica);

  /// A new queued job of `spec`, cancelled at `deadline`.
  /// @throws std::runtime_error before SetReplica.
  std::shared_ptr<Job> Create(const v1::JobSpec& spec, StopCondition::Clock::time_point deadline);
  /// The job of `id` (another replica's, from the shared store, as a mirror).
  /// @throws std::invalid_argument for a malformed id; NotFoundError for an unknown
  /// one, naming the replica that runs it when that is another.
  std::shared_ptr<Job> Find(const std::string& id) const;
  /// Cancels the job of `id` saying `why`; another replica's is asked to its owner
  /// through the shared store (the info returned is then still its last saved one).
  /// @throws as Find.
  v1::JobInfo Cancel(const std::string& id, const std::string& why);
  /// Every job (with a shared store, of every replica), newest first.
  std::vector<v1::JobInfo> List() const;
  /// Jobs queued or running.
  int active() const;
  int kept() const;
  /// Interrupts every job that has not finished (the server is stopping).
  void Shutdown();

  std::string replica() const;
  /// What the constructor found on disk: jobs loaded, files discarded (checksum).
  int loaded() const { return loaded_; }
  const std::vector<std::string>& discarded() const { return discarded_; }

 private:
  std::shared_ptr<Job> Adopt(v1::StoredJob stored, StopCondition::Clock::time_point deadline);
  // Writes `job` to disk and (when shared) to the shared store.
  void Persist(const Job& job) const;
  // This replica's job of `id`, or null.
  std::shared_ptr<Job> Local(const std::string& id) const;
  // The mirror of another replica's job from the shared store (followed until final
  // by a thread of its own), or null when the store does not hold it.
  // @throws MapStore::Unavailable.
  std::shared_ptr<Job> Mirror(const std::string& id) const;
  // The jobs of this replica only, newest first.
  std::vector<v1::JobInfo> ListLocal() const;
  // Cancels this replica's jobs that other replicas asked to cancel, until `stop`.
  void ServeCancelRequests(const std::stop_token& stop);
  // Waits one poll interval; false when `stop` was requested.
  bool Pause(const std::stop_token& stop) const;
  // Deletes the finished jobs past the retention, oldest first.
  void Prune();

  const JobStore store_;
  const std::shared_ptr<const SharedJobs> shared_;
  const JobRetention retention_;
  mutable std::mutex mutex_;
  std::string replica_;
  std::map<std::string, std::shared_ptr<Job>> jobs_;  // by id
  int loaded_ = 0;
  std::vector<std::string> discarded_;
  mutable std::map<std::string, std::shared_ptr<Job>> mirrors_;  // followed, by id
  mutable std::mutex pause_mutex_;
  mutable std::condition_variable_any pause_;
  mutable std::list<std::jthread> threads_;  // last: stopped and joined first
};

}  // namespace microdex::server
