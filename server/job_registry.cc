#include "server/job_registry.h"

#include <algorithm>
#include <random>

#include "server/problem.h"

namespace microdex::server {
namespace {

// 16 random hex digits.
std::string RandomKey() {
  static std::mutex mutex;
  static std::mt19937_64 random{std::random_device{}()};
  std::lock_guard lock(mutex);
  static constexpr char kHex[] = "0123456789abcdef";
  std::uint64_t bits = random();
  std::string key(16, '0');
  for (char& c : key) {
    c = kHex[bits & 15];
    bits >>= 4;
  }
  return key;
}

// Newest first.
bool Newer(const v1::JobInfo& a, const v1::JobInfo& b) {
  return a.created_unix_ms() != b.created_unix_ms() ? a.created_unix_ms() > b.created_unix_ms()
                                                    : a.job_id() > b.job_id();
}

}  // namespace

JobRegistry::JobRegistry(std::filesystem::path dir, JobRetention retention)
    : store_(std::move(dir)), retention_(retention) {
  for (v1::StoredJob& stored : store_.LoadAll(discarded_)) {
    const bool was_active = !IsFinalState(stored.info().state());
    std::shared_ptr<Job> job = Adopt(std::move(stored), StopCondition::Clock::time_point::max());
    if (was_active) job->Interrupt("the server stopped while the job ran");
    ++loaded_;
  }
  Prune();
}

std::shared_ptr<Job> JobRegistry::Adopt(v1::StoredJob stored,
                                        StopCondition::Clock::time_point deadline) {
  const std::string id = stored.info().job_id();
  const JobStore* store = &store_;
  auto job = std::make_shared<Job>(
      std::move(stored), deadline,
      [store](const Job& j) { store->Save(j.key(), j.Snapshot()); }, [this] { Prune(); });
  std::lock_guard lock(mutex_);
  jobs_[id] = job;
  return job;
}

void JobRegistry::SetReplica(std::string replica) {
  std::lock_guard lock(mutex_);
  replica_ = std::move(replica);
}

std::string JobRegistry::replica() const {
  std::lock_guard lock(mutex_);
  return replica_;
}

std::shared_ptr<Job> JobRegistry::Create(const v1::JobSpec& spec,
                                         StopCondition::Clock::time_point deadline) {
  const std::string replica = this->replica();
  if (replica.empty()) throw std::runtime_error("the server is starting: retry");
  v1::StoredJob stored;
  v1::JobInfo* info = stored.mutable_info();
  info->set_job_id(RandomKey() + "@" + replica);
  info->set_replica(replica);
  *info->mutable_spec() = spec;
  info->set_state(v1::JOB_STATE_QUEUED);
  info->set_eta_seconds(-1);
  info->set_created_unix_ms(UnixMillisNow());
  return Adopt(std::move(stored), deadline);
}

std::shared_ptr<Job> JobRegistry::Find(const std::string& id) const {
  const size_t at = id.find('@');
  if (at == 0 || at == std::string::npos || at + 1 == id.size()) {
    throw std::invalid_argument("job id must be '<hex>@<replica>', got '" + id + "'");
  }
  {
    std::lock_guard lock(mutex_);
    if (const auto it = jobs_.find(id); it != jobs_.end()) return it->second;
  }
  const std::string owner = id.substr(at + 1);
  if (const std::string self = replica(); owner != self) {
    throw NotFoundError("job '" + id + "' runs on replica " + owner + ", not on this one (" +
                        self + "): ask " + owner);
  }
  throw NotFoundError("no job '" + id + "' on this server (finished jobs are pruned by age and count)");
}

std::vector<v1::JobInfo> JobRegistry::List() const {
  std::vector<std::shared_ptr<Job>> jobs;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [id, job] : jobs_) jobs.push_back(job);
  }
  std::vector<v1::JobInfo> infos;
  for (const auto& job : jobs) infos.push_back(job->Info());
  std::sort(infos.begin(), infos.end(), Newer);
  return infos;
}

int JobRegistry::active() const {
  int count = 0;
  for (const v1::JobInfo& info : List()) count += IsFinalState(info.state()) ? 0 : 1;
  return count;
}

int JobRegistry::kept() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(jobs_.size());
}

void JobRegistry::Shutdown() {
  std::vector<std::shared_ptr<Job>> jobs;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [id, job] : jobs_) jobs.push_back(job);
  }
  for (const auto& job : jobs) job->Interrupt("the server stopped while the job ran");
}

void JobRegistry::Prune() {
  const std::int64_t oldest =
      UnixMillisNow() - static_cast<std::int64_t>(retention_.max_age_hours * 3600 * 1000);
  std::vector<v1::JobInfo> finished;
  for (const v1::JobInfo& info : List()) {
    if (IsFinalState(info.state())) finished.push_back(info);
  }
  std::vector<std::string> removed;
  for (size_t i = 0; i < finished.size(); ++i) {
    const v1::JobInfo& info = finished[i];
    const std::int64_t finished_at = std::max(info.finished_unix_ms(), info.created_unix_ms());
    if (static_cast<int>(i) >= retention_.keep || finished_at < oldest) removed.push_back(info.job_id());
  }
  for (const std::string& id : removed) {
    std::shared_ptr<Job> job;
    {
      std::lock_guard lock(mutex_);
      const auto it = jobs_.find(id);
      if (it == jobs_.end()) continue;
      job = it->second;
      jobs_.erase(it);
    }
    store_.Remove(job->key());
  }
}

}  // namespace microdex::server
