#pragma once

#include <memory>
#include <string>
#include <string_view>

namespace prometheus {
class Exposer;
class Registry;
template <typename T> class Family;
class Counter;
class Histogram;
}  // namespace prometheus

namespace microdex::server {

class MapCache;
class WorkerPool;

/// The service's Prometheus metrics, served over HTTP at /metrics: requests by
/// method and status code, latency histograms by method, and, read at each scrape,
/// the map cache's hits (by tier), misses, coalesced requests, corrupt and outdated
/// entries, store read and write errors, computations, bytes in memory, and bytes and
/// entries in its store (disk or shared, counted at each scrape) and whether it can be
/// reached, and the worker pool's queue depth and busy workers.
class ServerMetrics {
 public:
  /// Serves at `address` ("127.0.0.1:9464"; port 0 picks one), or nowhere when empty.
  /// `cache` and `pool` must outlive this.
  /// @throws std::exception when the address cannot be bound.
  ServerMetrics(const std::string& address, const MapCache& cache, const WorkerPool& pool);
  ~ServerMetrics();

  /// Counts one finished call of `method` with status `code` ("OK", "INVALID_ARGUMENT",
  /// ...) that took `seconds`.
  void RecordRequest(std::string_view method, std::string_view code, double seconds);
  /// The bound port, or 0 when not serving.
  int port() const;

 private:
  class StatsCollector;
  std::shared_ptr<prometheus::Registry> registry_;
  std::shared_ptr<StatsCollector> stats_;
  prometheus::Family<prometheus::Counter>* requests_;
  prometheus::Family<prometheus::Histogram>* latency_;
  std::unique_ptr<prometheus::Exposer> exposer_;
};

}  // namespace microdex::server
