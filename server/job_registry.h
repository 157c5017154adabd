#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "server/job.h"
#include "server/job_store.h"

namespace microdex::server {

/// How many finished jobs a server keeps, and how long.
struct JobRetention {
  int keep = 100;                ///< the newest finished jobs kept
  double max_age_hours = 24 * 7; ///< finished jobs older than this are deleted
};

/// The jobs of one server replica: created here, kept in memory and in a JobStore,
/// loaded back at start (a job that was running is then interrupted, with what it
/// had finished), pruned by age and count. Ids are "<16 hex>@<replica>", so that any
/// replica can say which one runs a job. Thread-safe.
class JobRegistry {
 public:
  /// Loads the jobs of `dir`.
  /// @throws std::runtime_error when `dir` cannot be made.
  JobRegistry(std::filesystem::path dir, JobRetention retention);
  /// Names this server in new job ids (once its address is known, before serving).
  void SetReplica(std::string replica);

  /// A new queued job of `spec`, cancelled at `deadline`.
  /// @throws std::runtime_error before SetReplica.
  std::shared_ptr<Job> Create(const v1::JobSpec& spec, StopCondition::Clock::time_point deadline);
  /// The job of `id`.
  /// @throws std::invalid_argument for a malformed id; NotFoundError for an unknown
  /// one, naming the replica that runs it when that is another.
  std::shared_ptr<Job> Find(const std::string& id) const;
  /// Every job, newest first.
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
  // Deletes the finished jobs past the retention, oldest first.
  void Prune();

  const JobStore store_;
  const JobRetention retention_;
  mutable std::mutex mutex_;
  std::string replica_;
  std::map<std::string, std::shared_ptr<Job>> jobs_;  // by id
  int loaded_ = 0;
  std::vector<std::string> discarded_;
};

}  // namespace microdex::server
