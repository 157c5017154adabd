#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "microdex/v1/microdex.pb.h"
#include "server/redis_store.h"

namespace microdex::server {

/// The jobs of every replica in the shared Redis store, so that each replica lists,
/// watches and cancels the jobs of the others. Three hashes keyed by job id:
/// "microdex:jobs:info" (the JobInfo, for listing), "microdex:jobs:log" (the StoredJob:
/// info and kept events, for watching) and "microdex:jobs:cancel" (cancellations asked
/// through another replica, which the owner polls). Values are EncodeJobEntry's bytes;
/// a damaged one is skipped, never served. The owner writes a job at every change of
/// state and at most once a second while it runs (Job's saves). Every call throws
/// MapStore::Unavailable while Redis cannot be reached. Thread-safe.
class SharedJobs {
 public:
  explicit SharedJobs(std::shared_ptr<const RedisStore> redis);

  /// Stores `job` (its info and its log), replacing any earlier version.
  void Save(const v1::StoredJob& job) const;
  /// Deletes the job of `id` (pruned by its owner).
  void Remove(const std::string& id) const;
  /// The info of every intact job.
  std::vector<v1::JobInfo> List() const;
  /// The job of `id` with its log; nothing when absent or damaged.
  std::optional<v1::StoredJob> Load(const std::string& id) const;

  /// Asks the owner of `id` to cancel it, saying `why`.
  void RequestCancel(const std::string& id, const std::string& why) const;
  /// The cancellations asked for jobs of `replica`: (job id, why).
  std::vector<std::pair<std::string, std::string>> CancelRequests(const std::string& replica) const;
  /// Forgets the cancellation asked for `id` (done, or the job is final).
  void ClearCancelRequest(const std::string& id) const;

 private:
  const std::shared_ptr<const RedisStore> redis_;
};

}  // namespace microdex::server
