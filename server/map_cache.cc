#include "server/map_cache.h"

#include <algorithm>
#include <exception>
#include <iostream>
#include <map>
#include <set>

#include "planner/base/number_text.h"

namespace microdex::server {
namespace {

MapOutcome Found(std::shared_ptr<const FullMaps> maps, MapSource source) {
  MapOutcome outcome;
  outcome.maps = std::move(maps);
  outcome.source = source;
  return outcome;
}

}  // namespace

class MapCache::Waiter {
 public:
  Waiter(std::string key, std::function<void(double)> progress,
         std::function<void(MapOutcome)> done)
      : key_(std::move(key)), progress_(std::move(progress)), done_(std::move(done)) {}

 private:
  friend class MapCache;
  const std::string key_;
  std::function<void(double)> progress_;
  std::function<void(MapOutcome)> done_;
  bool cancelled_ = false;  // guarded by the cache's mutex
};

// One load or computation under way, and the requests waiting for it. A flight lives
// in `flights_` from the first request of its key until its outcome is delivered (or
// no waiter is left): a request for the same key meanwhile joins it instead of loading
// or computing again. Whoever removes a flight from `flights_`, under the lock, is the
// one that answers its waiters, so each waiter is answered exactly once.
struct MapCache::Flight {
  std::vector<Ticket> waiters;  // guarded by the cache's mutex; the first one started it
  std::atomic<bool> abandoned{false};
  std::atomic<int> last_percent{-1};
};

MapCache::MapCache(Options options, std::shared_ptr<const MapStore> store)
    : options_(std::move(options)), store_(std::move(store)) {}

MapCache::~MapCache() { Shutdown(); }

MapCache::Ticket MapCache::MakeTicket(std::string key, std::function<void(double)> progress,
                                      std::function<void(MapOutcome)> done) {
  return std::make_shared<Waiter>(std::move(key), std::move(progress), std::move(done));
}

void MapCache::Get(const Ticket& ticket, const EntryInfo& info, const ComputeFn& compute) {
  const std::string& key = ticket->key_;
  std::shared_ptr<Flight> flight;
  {
    // The lock guards the LRU, the flights and the tickets' `cancelled_`; it is never
    // held while `done` or `progress` runs (they may call back into the cache) nor
    // while the store is read or written.
    std::unique_lock lock(mutex_);
    if (ticket->cancelled_) return;
    if (shut_down_) {
      lock.unlock();
      MapOutcome outcome;
      outcome.shutting_down = true;
      outcome.error = "the server is shutting down";
      ticket->done_(std::move(outcome));
      return;
    }
    if (auto it = memory_.find(key); it != memory_.end()) {
      lru_.splice(lru_.begin(), lru_, it->second.lru);
      ++stats_.memory_hits;
      std::shared_ptr<const FullMaps> maps = it->second.maps;
      lock.unlock();
      ticket->done_(Found(std::move(maps), MapSource::kMemory));
      return;
    }
    if (auto it = flights_.find(key); it != flights_.end()) {
      ++stats_.coalesced;
      it->second->waiters.push_back(ticket);
      it->second->abandoned = false;  // a stop that has not taken effect yet is undone
      return;
    }
    flight = std::make_shared<Flight>();
    flight->waiters.push_back(ticket);
    flights_.emplace(key, flight);
  }
  RunFlight(key, info, compute, flight);
}

void MapCache::RunFlight(const std::string& key, const EntryInfo& info, const ComputeFn& compute,
                         const std::shared_ptr<Flight>& flight) {
  // The store is read on the requesting thread, outside the lock: a slow store holds
  // up only this request and those that joined its flight.
  if (std::shared_ptr<const FullMaps> stored = LoadFromStore(key, info)) {
    Complete(key, info, flight,
             Found(std::move(stored), store_->tier()));
    return;
  }
  {
    std::lock_guard lock(mutex_);
    ++stats_.misses;
  }
  if (options_.run_computation) {
    options_.run_computation([this, key, info, compute, flight] { Compute(key, info, compute, flight); });
  } else {
    Compute(key, info, compute, flight);
  }
}

void MapCache::Compute(const std::string& key, const EntryInfo& info, const ComputeFn& compute,
                       const std::shared_ptr<Flight>& flight) {
  const auto start = StopCondition::Clock::now();
  const auto deadline =
      start + std::chrono::duration_cast<StopCondition::Clock::duration>(
                  std::chrono::duration<double>(options_.max_compute_seconds));
  // The flight's `abandoned` flag stops the computation when its last waiter cancels.
  const StopCondition stop(deadline, &flight->abandoned);
  const ProgressFn progress = [this, flight](double fraction) { Broadcast(flight, fraction); };
  while (true) {
    MapOutcome outcome = ComputeOnce(compute, stop, progress, start);
    if (outcome.maps != nullptr) {
      Complete(key, info, flight, outcome);
      // After the waiters are answered: they need not wait for the store's write.
      WriteToStore(key);
      return;
    }
    switch (AfterStopped(key, flight, deadline, outcome)) {
      case Stopped::kForget: return;
      case Stopped::kRetry: continue;
      case Stopped::kReport:
        Complete(key, info, flight, outcome);
        return;
    }
  }
}

MapOutcome MapCache::ComputeOnce(const ComputeFn& compute, const StopCondition& stop,
                                 const ProgressFn& progress, StopCondition::Clock::time_point start) {
  {
    std::lock_guard lock(mutex_);
    ++stats_.computations;
  }
  auto maps = std::make_shared<FullMaps>();
  MapOutcome outcome;
  try {
    if (compute(stop, progress, *maps) == MapStatus::kComplete) outcome.maps = std::move(maps);
  } catch (const std::exception& e) {
    outcome.error = e.what();
  }
  outcome.compute_seconds = std::chrono::duration<double>(StopCondition::Clock::now() - start).count();
  return outcome;
}

MapCache::Stopped MapCache::AfterStopped(const std::string& key, const std::shared_ptr<Flight>& flight,
                                         StopCondition::Clock::time_point deadline,
                                         MapOutcome& outcome) {
  // Under the lock, so that no request joins the flight between the check for
  // waiters and the flight's removal (it would wait forever).
  std::lock_guard lock(mutex_);
  ++stats_.stopped_computations;
  if (flight->waiters.empty()) {
    flights_.erase(key);
    return Stopped::kForget;
  }
  if (outcome.error.empty() && !shut_down_ && StopCondition::Clock::now() < deadline) {
    return Stopped::kRetry;  // everyone left, then someone new came before the computation ended
  }
  if (outcome.error.empty()) {
    outcome.limit_exceeded = !shut_down_;
    outcome.shutting_down = shut_down_;
    outcome.error = shut_down_ ? "the server is shutting down"
                               : "the map computation exceeded the server's limit of " +
                                     NumberText(options_.max_compute_seconds) + " s";
  }
  return Stopped::kReport;
}

std::shared_ptr<const FullMaps> MapCache::LoadFromStore(const std::string& key,
                                                        const EntryInfo& info) {
  if (store_ == nullptr) return nullptr;
  MapStore::LoadResult loaded;
  try {
    loaded = store_->Load(key);
  } catch (const std::exception& e) {
    // An unreachable store logs when it goes down; the maps are computed without it.
    if (dynamic_cast<const MapStore::Unavailable*>(&e) == nullptr) {
      std::cerr << "microdex-server: cannot read cache entry " << key << ": " << e.what() << "\n";
    }
    std::lock_guard lock(mutex_);
    ++stats_.store_read_errors;
    return nullptr;
  }
  const bool shared = store_->tier() == MapSource::kShared;
  if (loaded.status == MapStore::LoadStatus::kLoaded && loaded.maps.samples == info.samples) {
    std::lock_guard lock(mutex_);
    ++(shared ? stats_.shared_hits : stats_.disk_hits);
    return std::make_shared<const FullMaps>(std::move(loaded.maps));
  }
  if (loaded.status == MapStore::LoadStatus::kMissing) return nullptr;
  std::cerr << "microdex-server: discarded cache entry " << key << ": "
            << (loaded.error.empty() ? "wrong sample count" : loaded.error) << "\n";
  if (loaded.status == MapStore::LoadStatus::kLoaded) {
    try {
      store_->Remove(key);
    } catch (const std::exception&) {
      // Unreachable now; the recomputed entry replaces it when the store is back.
    }
  }
  std::lock_guard lock(mutex_);
  ++(loaded.status == MapStore::LoadStatus::kOutdated ? stats_.outdated_entries : stats_.corrupt_entries);
  return nullptr;
}

void MapCache::WriteToStore(const std::string& key) {
  if (store_ == nullptr) return;
  try {
    std::shared_ptr<const FullMaps> stored;
    {
      std::lock_guard lock(mutex_);
      if (auto it = memory_.find(key); it != memory_.end()) stored = it->second.maps;
    }
    if (stored != nullptr) store_->Store(key, *stored);
  } catch (const MapStore::Unavailable&) {
    std::lock_guard lock(mutex_);
    ++stats_.disk_write_errors;  // logged by the store when it went down
  } catch (const std::exception& e) {
    std::cerr << "microdex-server: cannot store cache entry " << key << ": " << e.what() << "\n";
    std::lock_guard lock(mutex_);
    ++stats_.disk_write_errors;
  }
}

void MapCache::Complete(const std::string& key, const EntryInfo& info,
                        const std::shared_ptr<Flight>& flight, const MapOutcome& outcome) {
  std::vector<Ticket> waiters;
  {
    std::lock_guard lock(mutex_);
    if (outcome.maps != nullptr) InsertLocked(key, outcome.maps, info);
    waiters.swap(flight->waiters);
    flights_.erase(key);
  }
  for (size_t i = 0; i < waiters.size(); ++i) {
    MapOutcome copy = outcome;
    if (i > 0) copy.source = MapSource::kCoalesced;  // the first waiter started the flight
    waiters[i]->done_(std::move(copy));
  }
}

void MapCache::Broadcast(const std::shared_ptr<Flight>& flight, double fraction) {
  // At most one broadcast per whole percent, claimed without the lock: the computation
  // reports far more often than the waiters need.
  const int percent = static_cast<int>(fraction * 100);
  int last = flight->last_percent.load();
  if (percent <= last || !flight->last_percent.compare_exchange_strong(last, percent)) return;
  std::vector<Ticket> waiters;
  {
    std::lock_guard lock(mutex_);
    waiters = flight->waiters;
  }
  for (const Ticket& waiter : waiters) {
    if (waiter->progress_) waiter->progress_(fraction);
  }
}

void MapCache::Cancel(const Ticket& ticket) {
  std::lock_guard lock(mutex_);
  if (ticket->cancelled_) return;
  ticket->cancelled_ = true;
  auto it = flights_.find(ticket->key_);
  if (it == flights_.end()) return;
  std::vector<Ticket>& waiters = it->second->waiters;
  waiters.erase(std::remove(waiters.begin(), waiters.end(), ticket), waiters.end());
  // The computation stops at its next poll; a request that joins before then clears
  // the flag again, and Compute retries if the stop took effect first.
  if (waiters.empty()) it->second->abandoned = true;
}

void MapCache::Shutdown() {
  std::lock_guard lock(mutex_);
  shut_down_ = true;
  for (auto& [key, flight] : flights_) flight->abandoned = true;
}

void MapCache::InsertLocked(const std::string& key, std::shared_ptr<const FullMaps> maps,
                            const EntryInfo& info) {
  if (auto it = memory_.find(key); it != memory_.end()) {
    stats_.memory_bytes -= it->second.maps->bytes();
    lru_.erase(it->second.lru);
    memory_.erase(it);
  }
  stats_.memory_bytes += maps->bytes();
  lru_.push_front(key);
  memory_.emplace(key, MemoryEntry{std::move(maps), info, lru_.begin()});
  // The newest entry stays even when it alone exceeds the budget.
  while (stats_.memory_bytes > options_.memory_budget_bytes && memory_.size() > 1) {
    auto victim = memory_.find(lru_.back());
    stats_.memory_bytes -= victim->second.maps->bytes();
    memory_.erase(victim);
    lru_.pop_back();
  }
  stats_.memory_entries = memory_.size();
}

std::vector<MapCache::ListedEntry> MapCache::List() const {
  std::map<std::string, ListedEntry> entries;
  if (store_ != nullptr) {
    for (const MapStore::Entry& e : store_->List()) {
      ListedEntry& listed = entries[e.key];
      listed.key = e.key;
      listed.bytes = e.bytes;
      listed.on_disk = true;
    }
  }
  std::lock_guard lock(mutex_);
  for (const auto& [key, entry] : memory_) {
    ListedEntry& listed = entries[key];
    listed.key = key;
    listed.info = entry.info;
    listed.bytes = entry.maps->bytes();
    listed.in_memory = true;
  }
  std::vector<ListedEntry> out;
  out.reserve(entries.size());
  for (auto& [key, entry] : entries) out.push_back(std::move(entry));
  return out;
}

int MapCache::Evict(std::string_view key, bool from_disk) {
  std::set<std::string> evicted;
  {
    std::lock_guard lock(mutex_);
    for (auto it = memory_.begin(); it != memory_.end();) {
      if (!key.empty() && it->first != key) {
        ++it;
        continue;
      }
      stats_.memory_bytes -= it->second.maps->bytes();
      lru_.erase(it->second.lru);
      evicted.insert(it->first);
      it = memory_.erase(it);
    }
    stats_.memory_entries = memory_.size();
  }
  if (from_disk && store_ != nullptr) {
    for (const MapStore::Entry& e : store_->List()) {
      if ((key.empty() || e.key == key) && store_->Remove(e.key)) evicted.insert(e.key);
    }
  }
  return static_cast<int>(evicted.size());
}

MapCache::StoreUsage MapCache::StoredUsage() const {
  StoreUsage usage;
  if (store_ == nullptr) return usage;
  try {
    for (const MapStore::Entry& e : store_->List()) {
      ++usage.entries;
      usage.bytes += e.bytes;
    }
  } catch (const MapStore::Unavailable&) {
    return {};
  }
  return usage;
}

MapCacheStats MapCache::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

}  // namespace microdex::server
