#include "server/shared_jobs.h"

#include "server/job_store.h"

namespace microdex::server {
namespace {

constexpr const char* kInfoHash = "microdex:jobs:info";
constexpr const char* kLogHash = "microdex:jobs:log";
constexpr const char* kCancelHash = "microdex:jobs:cancel";

}  // namespace

SharedJobs::SharedJobs(std::shared_ptr<const RedisStore> redis) : redis_(std::move(redis)) {}

void SharedJobs::Save(const v1::StoredJob& job) const {
  // The log first: a job listed is always one that can be watched.
  redis_->HashSet(kLogHash, job.info().job_id(), EncodeJobEntry(job));
  redis_->HashSet(kInfoHash, job.info().job_id(), EncodeJobEntry(job.info()));
}

void SharedJobs::Remove(const std::string& id) const {
  redis_->HashDelete(kInfoHash, id);
  redis_->HashDelete(kLogHash, id);
  redis_->HashDelete(kCancelHash, id);
}

std::vector<v1::JobInfo> SharedJobs::List() const {
  std::vector<v1::JobInfo> infos;
  for (const auto& [id, bytes] : redis_->HashGetAll(kInfoHash)) {
    v1::JobInfo info;
    if (DecodeJobEntry(bytes, info) && info.job_id() == id) infos.push_back(std::move(info));
  }
  return infos;
}

std::optional<v1::StoredJob> SharedJobs::Load(const std::string& id) const {
  const std::optional<std::string> bytes = redis_->HashGet(kLogHash, id);
  v1::StoredJob job;
  if (!bytes || !DecodeJobEntry(*bytes, job) || job.info().job_id() != id) return std::nullopt;
  return job;
}

void SharedJobs::RequestCancel(const std::string& id, const std::string& why) const {
  redis_->HashSet(kCancelHash, id, why);
}

std::vector<std::pair<std::string, std::string>> SharedJobs::CancelRequests(const std::string& replica) const {
  std::vector<std::pair<std::string, std::string>> requests;
  for (auto& [id, why] : redis_->HashGetAll(kCancelHash)) {
    if (id.ends_with("@" + replica)) requests.emplace_back(std::move(id), std::move(why));
  }
  return requests;
}

void SharedJobs::ClearCancelRequest(const std::string& id) const { redis_->HashDelete(kCancelHash, id); }

}  // namespace microdex::server
