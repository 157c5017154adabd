#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "planner/maps/full_maps.h"
#include "planner/maps/stop_condition.h"
#include "server/map_source.h"
#include "server/map_store.h"

namespace microdex::server {

/// What a request waiting for maps receives, exactly once.
struct MapOutcome {
  std::shared_ptr<const FullMaps> maps;  ///< null when no maps could be had
  MapSource source = MapSource::kComputed;
  double compute_seconds = 0;  ///< of the computation that made the maps, if any
  /// Why `maps` is null: the server's time limit for one computation ran out
  /// (`limit_exceeded`), the cache is shutting down, or the computation threw.
  bool limit_exceeded = false;
  bool shutting_down = false;
  std::string error;
};

/// Monotonic counters (and two gauges) of the cache, for metrics and tests.
struct MapCacheStats {
  std::uint64_t memory_hits = 0;
  std::uint64_t disk_hits = 0;
  std::uint64_t shared_hits = 0;  ///< hits in a store shared by replicas
  std::uint64_t misses = 0;     ///< neither in memory nor on disk
  std::uint64_t coalesced = 0;  ///< requests that joined an identical load or computation
  std::uint64_t corrupt_entries = 0;  ///< store entries discarded on read
  std::uint64_t computations = 0;     ///< computations started
  std::uint64_t stopped_computations = 0;  ///< computations stopped before completion
  std::uint64_t disk_write_errors = 0;  ///< store entries that could not be written
  std::uint64_t outdated_entries = 0;   ///< store entries of an older format, replaced
  /// Store reads that failed (the store unreachable): the maps were computed instead.
  std::uint64_t store_read_errors = 0;
  std::uint64_t memory_bytes = 0;    ///< gauge
  std::uint64_t memory_entries = 0;  ///< gauge
};

/// The map cache of the service (issue 5, part 3): an in-memory LRU with a byte
/// budget over an optional persistent content-addressed store (on disk, or shared by
/// replicas), with identical
/// concurrent requests coalesced into one load or computation. Keys are `MapKey`s.
///
/// A computation runs where `Options::run_computation` puts it (by default on the
/// thread of the request that started it) and goes on while any request waits for it:
/// when every waiting request has cancelled, its stop condition fires and its thread
/// is freed.
class MapCache {
 public:
  struct Options {
    std::uint64_t memory_budget_bytes = std::uint64_t{1} << 30;
    /// The longest one computation may run (the server's time limit).
    double max_compute_seconds = 600;
    /// Where computations run: given a task, runs it (on a pool of its own, so that
    /// requests answered from memory or the store never wait behind a computation);
    /// empty: on the thread of the request that starts it.
    std::function<void(std::function<void()>)> run_computation;
  };
  /// What a cached entry is about (for ListCache).
  struct EntryInfo {
    std::string object_name;
    int samples = 0;
  };
  /// Computes the maps into its last argument; returns kStopped when the stop
  /// condition fired first.
  using ComputeFn =
      std::function<MapStatus(const StopCondition&, const ProgressFn&, FullMaps&)>;

  class Waiter;
  using Ticket = std::shared_ptr<Waiter>;

  /// `store` may be null (memory only).
  MapCache(Options options, std::shared_ptr<const MapStore> store);
  ~MapCache();

  /// A request for the maps of `key`: `done` will receive them, `progress` (may be
  /// null) the progress of their computation. Nothing happens until `Get`.
  static Ticket MakeTicket(std::string key, std::function<void(double)> progress,
                           std::function<void(MapOutcome)> done);
  /// Delivers the maps of the ticket's key to its `done` exactly once unless the
  /// ticket is cancelled first: at once from memory, else by loading them from the
  /// store on this thread or computing them with `compute` (then `done` runs where the
  /// computation ran), or, when an identical load or computation is under way, from
  /// that one (then `done` runs on its thread and this returns at once).
  void Get(const Ticket& ticket, const EntryInfo& info, const ComputeFn& compute);
  /// The request behind `ticket` is gone: `done` will not be called; the last
  /// request waiting for a computation stops it.
  void Cancel(const Ticket& ticket);
  /// Stops every computation and fails every waiting request; later `Get`s fail.
  void Shutdown();

  struct ListedEntry {
    std::string key;
    EntryInfo info;
    std::uint64_t bytes = 0;
    bool in_memory = false;
    bool on_disk = false;
  };
  /// The entries in memory and in the store, by key (`on_disk`: in the store).
  /// @throws MapStore::Unavailable while the store cannot be reached.
  std::vector<ListedEntry> List() const;
  /// Evicts `key` (every entry when empty) from memory and, with `from_disk`, from
  /// the store; returns how many entries were removed.
  /// @throws MapStore::Unavailable (after the memory eviction) while the store cannot
  /// be reached.
  int Evict(std::string_view key, bool from_disk);

  MapCacheStats stats() const;
  struct StoreUsage {
    std::uint64_t entries = 0;
    std::uint64_t bytes = 0;
  };
  /// The entries and bytes in the store (0 without one, or while it is unavailable),
  /// counted now.
  StoreUsage StoredUsage() const;
  /// False while the store cannot be reached (requests go on without it).
  bool store_available() const { return store_ == nullptr || store_->available(); }
  /// The store's tier (kDisk or kShared), or none without a store.
  std::optional<MapSource> store_tier() const {
    return store_ != nullptr ? std::optional(store_->tier()) : std::nullopt;
  }
  std::uint64_t memory_budget_bytes() const { return options_.memory_budget_bytes; }

 private:
  struct Flight;
  struct MemoryEntry {
    std::shared_ptr<const FullMaps> maps;
    EntryInfo info;
    std::list<std::string>::iterator lru;
  };

  void InsertLocked(const std::string& key, std::shared_ptr<const FullMaps> maps,
                    const EntryInfo& info);
  void RunFlight(const std::string& key, const EntryInfo& info, const ComputeFn& compute,
                 const std::shared_ptr<Flight>& flight);
  // Computes the maps of `key` for `flight` until they are made, or its waiters are
  // told why not, or none is left; a computation that every waiter left is run again
  // when a new waiter joined before it stopped.
  void Compute(const std::string& key, const EntryInfo& info, const ComputeFn& compute,
               const std::shared_ptr<Flight>& flight);
  // One run of `compute` (counted), timed from `start`; its error when it threw.
  MapOutcome ComputeOnce(const ComputeFn& compute, const StopCondition& stop,
                         const ProgressFn& progress, StopCondition::Clock::time_point start);
  // What follows a computation that made no maps (`outcome`).
  enum class Stopped {
    kForget,  ///< no waiter is left: the flight is gone
    kRetry,   ///< it was stopped for waiters that left, and new ones came: compute again
    kReport,  ///< the waiters get `outcome`, now with the reason filled in
  };
  Stopped AfterStopped(const std::string& key, const std::shared_ptr<Flight>& flight,
                       StopCondition::Clock::time_point deadline, MapOutcome& outcome);
  // The maps of `key` from the store, or null (missing, discarded or unreachable).
  std::shared_ptr<const FullMaps> LoadFromStore(const std::string& key, const EntryInfo& info);
  // Writes the maps of `key` held in memory to the store; failures are counted.
  void WriteToStore(const std::string& key);
  void Complete(const std::string& key, const EntryInfo& info,
                const std::shared_ptr<Flight>& flight, const MapOutcome& outcome);
  void Broadcast(const std::shared_ptr<Flight>& flight, double fraction);

  const Options options_;
  const std::shared_ptr<const MapStore> store_;
  mutable std::mutex mutex_;
  bool shut_down_ = false;
  std::list<std::string> lru_;  // most recently used first
  std::unordered_map<std::string, MemoryEntry> memory_;
  std::unordered_map<std::string, std::shared_ptr<Flight>> flights_;
  MapCacheStats stats_;
};

}  // namespace microdex::server
