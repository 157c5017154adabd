#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <vector>

#include "client/lib/remote_client.h"
#include "device/dds/participant.h"
#include "planner/geometry/vec.h"
#include "tests/integration/device_process.h"
#include "tests/integration/redis_process.h"
#include "tests/integration/server_process.h"

namespace microdex::soak {

/// Which server a call goes to: the one whose map store is its cache directory (on a
/// small filesystem of its own, which a fault fills) and which drives the device, or
/// the one whose map store is the shared Redis.
enum class Tier { kDisk, kRedis };

/// Resident memory and open descriptors of one process.
struct Usage {
  std::uint64_t rss_bytes = 0;
  int fds = 0;
};

/// The processes of the soak, all on 127.0.0.1 and a DDS domain of their own: a
/// redis-server, two microdex-server processes (Tier) and a microdex-device; and the
/// faults it injects into them. Thread-safe: traffic threads take clients while the
/// fault thread kills and restarts processes.
class SoakRig {
 public:
  /// Starts everything under `root`. The disk server's cache directory is a tmpfs of
  /// `disk_mb` MiB mounted there when the system allows it (root), else a plain
  /// directory, and then full_disk() is false.
  SoakRig(const std::filesystem::path& root, int disk_mb);
  ~SoakRig();

  /// A client of `tier`'s server; null while it is down (being restarted).
  std::shared_ptr<const client::RemoteClient> Client(Tier tier) const;
  bool full_disk() const { return mounted_; }
  int domain() const { return domain_; }

  // Faults. Each returns once the system is whole again (restarted, resumed, freed).
  /// kill -9 of `tier`'s server, then a new one on the same store.
  void KillServer(Tier tier);
  /// kill -9 of Redis (its data is gone), then a new empty one on the same port.
  void KillRedis();
  /// SIGSTOP of Redis for `seconds`, then SIGCONT.
  void StallRedis(double seconds);
  /// kill -9 of the device daemon, then a new one (its stage at home).
  void KillDevice();
  /// Damages bytes of one disk map entry; false when there is none yet.
  bool CorruptDiskEntry(std::mt19937_64& random);
  /// Puts one disk map entry's bytes under another's key; false with fewer than two.
  bool SwapDiskEntries(std::mt19937_64& random);
  /// The same two faults on the entries in Redis.
  bool CorruptRedisEntry(std::mt19937_64& random);
  bool SwapRedisEntries(std::mt19937_64& random);
  /// Fills the disk server's filesystem for `seconds`, then frees it; false without
  /// a filesystem of its own.
  bool FillDisk(double seconds);

  /// The finger centres of a stage state published after this call (empty when none
  /// came within 5 s).
  std::vector<Vec2> FreshFingers();

  /// Memory and descriptors of both servers and the daemon, by name.
  std::vector<std::pair<std::string, Usage>> Usages() const;

 private:
  std::vector<std::string> ServerArgs(Tier tier) const;
  void StartServer(Tier tier);
  std::filesystem::path DiskMaps() const { return root_ / "disk-cache" / "maps"; }

  std::filesystem::path root_;
  bool mounted_ = false;
  int domain_;
  testing::RedisProcess redis_;
  std::unique_ptr<testing::DeviceProcess> device_;
  std::unique_ptr<testing::ServerProcess> servers_[2];
  std::shared_ptr<const client::RemoteClient> clients_[2];
  mutable std::mutex mutex_;  // guards servers_, clients_ and device_
  dds::Participant participant_;
  dds::Reader<dds::StageState> stage_;
};

}  // namespace microdex::soak
