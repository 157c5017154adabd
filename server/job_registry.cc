#include "server/job_registry.h"

#include <algorithm>
#include <random>
#include <set>

#include "server/problem.h"

namespace microdex::server {
namespace {

// How often a mirror reads its owner's job, and an owner the cancellations asked.
constexpr auto kSharedPollInterval = std::chrono::milliseconds(250);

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

JobRegistry::JobRegistry(std::filesystem::path dir, JobRetention retention,
                         std::shared_ptr<const SharedJobs> shared)
    : store_(std::move(dir)), shared_(std::move(shared)), retention_(retention) {
  for (v1::StoredJob& stored : store_.LoadAll(discarded_)) {
    const bool was_active = !IsFinalState(stored.info().state());
    std::shared_ptr<Job> job = Adopt(std::move(stored), StopCondition::Clock::time_point::max());
    if (was_active) job->Interrupt("the server stopped while the job ran");
    ++loaded_;
  }
  Prune();
  if (shared_) threads_.emplace_back([this](const std::stop_token& stop) { ServeCancelRequests(stop); });
}

std::shared_ptr<Job> JobRegistry::Adopt(v1::StoredJob stored,
                                        StopCondition::Clock::time_point deadline) {
  const std::string id = stored.info().job_id();
  auto job = std::make_shared<Job>(
      std::move(stored), deadline, [this](const Job& j) { Persist(j); }, [this] { Prune(); });
  std::lock_guard lock(mutex_);
  jobs_[id] = job;
  return job;
}

void JobRegistry::Persist(const Job& job) const {
  const v1::StoredJob snapshot = job.Snapshot();
  store_.Save(job.key(), snapshot);
  if (!shared_) return;
  try {
    shared_->Save(snapshot);
  } catch (const MapStore::Unavailable&) {
    // The store has logged its outage; the next save (at least the final one) retries.
  }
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
  std::shared_ptr<Job> job = Adopt(std::move(stored), deadline);
  if (shared_) Persist(*job);  // listed by every replica while it waits for a worker
  return job;
}

std::shared_ptr<Job> JobRegistry::Find(const std::string& id) const {
  const size_t at = id.find('@');
  if (at == 0 || at == std::string::npos || at + 1 == id.size()) {
    throw std::invalid_argument("job id must be '<hex>@<replica>', got '" + id + "'");
  }
  if (std::shared_ptr<Job> job = Local(id)) return job;
  const std::string owner = id.substr(at + 1);
  if (const std::string self = replica(); owner != self) {
    std::string unshared = "";
    if (shared_) {
      try {
        if (std::shared_ptr<Job> mirror = Mirror(id)) return mirror;
        unshared = " and the shared store does not hold it";
      } catch (const MapStore::Unavailable&) {
        unshared = " and the shared store is unavailable";
      }
    }
    throw NotFoundError("job '" + id + "' runs on replica " + owner + ", not on this one (" +
                        self + ")" + unshared + ": ask " + owner);
  }
  throw NotFoundError("no job '" + id + "' on this server (finished jobs are pruned by age and count)");
}

std::shared_ptr<Job> JobRegistry::Local(const std::string& id) const {
  std::lock_guard lock(mutex_);
  const auto it = jobs_.find(id);
  return it == jobs_.end() ? nullptr : it->second;
}

std::shared_ptr<Job> JobRegistry::Mirror(const std::string& id) const {
  {
    std::lock_guard lock(mutex_);
    if (const auto it = mirrors_.find(id); it != mirrors_.end()) return it->second;
  }
  std::optional<v1::StoredJob> stored = shared_->Load(id);  // not under the lock: Redis may stall
  if (!stored) return nullptr;
  auto mirror = std::make_shared<Job>(std::move(*stored), StopCondition::Clock::time_point::max(),
                                      [](const Job&) {}, [] {});
  if (mirror->IsFinal()) return mirror;
  std::lock_guard lock(mutex_);
  const auto [it, added] = mirrors_.emplace(id, mirror);
  if (!added) return it->second;
  threads_.emplace_back([this, id, mirror](const std::stop_token& stop) {
    while (!mirror->IsFinal() && Pause(stop)) {
      try {
        const std::optional<v1::StoredJob> newer = shared_->Load(id);
        if (!newer) {
          mirror->Interrupt("the job is gone from the shared store (pruned by its replica)");
          break;
        }
        mirror->Follow(*newer);
      } catch (const MapStore::Unavailable&) {
        // Logged by the store; the next poll retries.
      }
    }
    std::lock_guard lock(mutex_);
    mirrors_.erase(id);
  });
  return mirror;
}

v1::JobInfo JobRegistry::Cancel(const std::string& id, const std::string& why) {
  const std::shared_ptr<Job> job = Find(id);
  if (Local(id) == job) {
    job->Cancel(why);
  } else {
    shared_->RequestCancel(id, why + " (through replica " + replica() + ")");
  }
  return job->Info();
}

void JobRegistry::ServeCancelRequests(const std::stop_token& stop) {
  while (Pause(stop)) {
    const std::string self = replica();
    if (self.empty()) continue;
    try {
      for (const auto& [id, why] : shared_->CancelRequests(self)) {
        if (const std::shared_ptr<Job> job = Local(id)) job->Cancel(why);
        shared_->ClearCancelRequest(id);
      }
    } catch (const MapStore::Unavailable&) {
      // Logged by the store; the next poll retries.
    }
  }
}

bool JobRegistry::Pause(const std::stop_token& stop) const {
  std::unique_lock lock(pause_mutex_);
  pause_.wait_for(lock, stop, kSharedPollInterval, [] { return false; });
  return !stop.stop_requested();
}

std::vector<v1::JobInfo> JobRegistry::List() const {
  std::vector<v1::JobInfo> infos = ListLocal();
  if (!shared_) return infos;
  std::set<std::string> local;
  for (const v1::JobInfo& info : infos) local.insert(info.job_id());
  try {
    for (v1::JobInfo& info : shared_->List()) {
      if (!local.contains(info.job_id())) infos.push_back(std::move(info));
    }
  } catch (const MapStore::Unavailable&) {
    return infos;  // this replica's jobs only, while the store is down
  }
  std::sort(infos.begin(), infos.end(), Newer);
  return infos;
}

std::vector<v1::JobInfo> JobRegistry::ListLocal() const {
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
  for (const v1::JobInfo& info : ListLocal()) count += IsFinalState(info.state()) ? 0 : 1;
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
  for (const v1::JobInfo& info : ListLocal()) {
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
    if (!shared_) continue;
    try {
      shared_->Remove(id);
    } catch (const MapStore::Unavailable&) {
      // Left listed in the shared store (the store has logged its outage).
    }
  }
}

}  // namespace microdex::server
