#include "server/server_metrics.h"

#include <prometheus/collectable.h>
#include <prometheus/counter.h>
#include <prometheus/exposer.h>
#include <prometheus/family.h>
#include <prometheus/histogram.h>
#include <prometheus/metric_family.h>
#include <prometheus/registry.h>

#include "server/map_cache.h"
#include "server/worker_pool.h"

namespace microdex::server {
namespace {

prometheus::MetricFamily Family(std::string name, std::string help, prometheus::MetricType type) {
  prometheus::MetricFamily family;
  family.name = std::move(name);
  family.help = std::move(help);
  family.type = type;
  return family;
}

void AddValue(prometheus::MetricFamily& family, double value,
              std::vector<prometheus::ClientMetric::Label> labels = {}) {
  prometheus::ClientMetric metric;
  metric.label = std::move(labels);
  if (family.type == prometheus::MetricType::Counter) {
    metric.counter.value = value;
  } else {
    metric.gauge.value = value;
  }
  family.metric.push_back(std::move(metric));
}

}  // namespace

// Reads the cache's and the pool's counters at each scrape.
class ServerMetrics::StatsCollector : public prometheus::Collectable {
 public:
  StatsCollector(const MapCache& cache, const WorkerPool& pool) : cache_(cache), pool_(pool) {}

  std::vector<prometheus::MetricFamily> Collect() const override {
    std::vector<prometheus::MetricFamily> out;
    AddCacheFamilies(out);
    if (const std::optional<MapSource> tier = cache_.store_tier()) AddStoreFamilies(*tier, out);
    AddGauge("microdex_queue_depth", "Tasks waiting for a worker", static_cast<double>(pool_.queued()), out);
    AddGauge("microdex_workers_busy", "Workers running a task", pool_.busy(), out);
    return out;
  }

 private:
  using Labels = std::vector<prometheus::ClientMetric::Label>;

  // A family of one value.
  static void AddCounter(std::string name, std::string help, double value,
                         std::vector<prometheus::MetricFamily>& out) {
    out.push_back(Family(std::move(name), std::move(help), prometheus::MetricType::Counter));
    AddValue(out.back(), value);
  }
  static void AddGauge(std::string name, std::string help, double value,
                       std::vector<prometheus::MetricFamily>& out, Labels labels = {}) {
    out.push_back(Family(std::move(name), std::move(help), prometheus::MetricType::Gauge));
    AddValue(out.back(), value, std::move(labels));
  }

  // The cache's counters and its memory gauges.
  void AddCacheFamilies(std::vector<prometheus::MetricFamily>& out) const {
    const MapCacheStats s = cache_.stats();
    out.push_back(Family("microdex_cache_hits_total", "Map requests served from the cache, by tier",
                         prometheus::MetricType::Counter));
    const auto tier = [](MapSource source) { return Labels{{"tier", std::string(ToString(source))}}; };
    AddValue(out.back(), static_cast<double>(s.memory_hits), tier(MapSource::kMemory));
    AddValue(out.back(), static_cast<double>(s.disk_hits), tier(MapSource::kDisk));
    AddValue(out.back(), static_cast<double>(s.shared_hits), tier(MapSource::kShared));
    struct Count {
      const char* name;
      const char* help;
      std::uint64_t value;
    };
    const Count counts[] = {
        {"microdex_cache_misses_total", "Map requests found neither in memory nor in the store",
         s.misses},
        {"microdex_cache_coalesced_total",
         "Map requests that joined an identical load or computation under way", s.coalesced},
        {"microdex_cache_corrupt_entries_total",
         "Store entries (disk or shared) that failed verification and were discarded",
         s.corrupt_entries},
        {"microdex_cache_disk_write_errors_total",
         "Store entries (disk or shared) that could not be written", s.disk_write_errors},
        {"microdex_cache_outdated_entries_total",
         "Store entries of an older store format that were discarded and recomputed",
         s.outdated_entries},
        {"microdex_cache_store_read_errors_total",
         "Store reads that failed (store unreachable or stalled); the maps were computed instead",
         s.store_read_errors},
        {"microdex_map_computations_total", "Map computations started", s.computations},
        {"microdex_map_computations_stopped_total",
         "Map computations stopped before completion (cancelled, deadline, limit)",
         s.stopped_computations},
    };
    for (const Count& count : counts) {
      AddCounter(count.name, count.help, static_cast<double>(count.value), out);
    }
    AddGauge("microdex_cache_memory_bytes", "Bytes of maps held in memory",
             static_cast<double>(s.memory_bytes), out);
    AddGauge("microdex_cache_memory_entries", "Map entries held in memory",
             static_cast<double>(s.memory_entries), out);
  }

  // The persistent store's size and availability, labelled with its tier. Counted at
  // each scrape: the store may be shared, and other replicas write to it.
  void AddStoreFamilies(MapSource tier, std::vector<prometheus::MetricFamily>& out) const {
    const MapCache::StoreUsage usage = cache_.StoredUsage();
    const Labels label{{"tier", std::string(ToString(tier))}};
    AddGauge("microdex_cache_store_bytes", "Bytes of map entries in the persistent store, by tier (disk, shared)",
             static_cast<double>(usage.bytes), out, label);
    AddGauge("microdex_cache_store_entries", "Map entries in the persistent store, by tier (disk, shared)",
             static_cast<double>(usage.entries), out, label);
    AddGauge("microdex_cache_store_available",
             "1 while the persistent store can be reached, 0 while requests go on without it",
             cache_.store_available() ? 1 : 0, out, label);
  }

  const MapCache& cache_;
  const WorkerPool& pool_;
};

ServerMetrics::ServerMetrics(const std::string& address, const MapCache& cache,
                             const WorkerPool& pool)
    : registry_(std::make_shared<prometheus::Registry>()),
      stats_(std::make_shared<StatsCollector>(cache, pool)),
      requests_(&prometheus::BuildCounter()
                     .Name("microdex_requests_total")
                     .Help("Finished calls by method and status code")
                     .Register(*registry_)),
      latency_(&prometheus::BuildHistogram()
                    .Name("microdex_request_duration_seconds")
                    .Help("Call latency by method")
                    .Register(*registry_)) {
  if (address.empty()) return;
  exposer_ = std::make_unique<prometheus::Exposer>(address, 2);
  exposer_->RegisterCollectable(registry_);
  exposer_->RegisterCollectable(stats_);
}

ServerMetrics::~ServerMetrics() = default;

void ServerMetrics::RecordRequest(std::string_view method, std::string_view code, double seconds) {
  static const prometheus::Histogram::BucketBoundaries kBuckets = {
      0.0005, 0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 30, 60, 120, 300};
  requests_->Add({{"method", std::string(method)}, {"code", std::string(code)}}).Increment();
  latency_->Add({{"method", std::string(method)}}, kBuckets).Observe(seconds);
}

int ServerMetrics::port() const {
  if (exposer_ == nullptr) return 0;
  const std::vector<int> ports = exposer_->GetListeningPorts();
  return ports.empty() ? 0 : ports.front();
}

}  // namespace microdex::server
