#include "tests/integration/soak_rig.h"

#include <signal.h>
#include <sys/mount.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iterator>
#include <thread>

#include "device/dds/topics.h"

namespace microdex::soak {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// A short link timeout, so that a killed server's goal is aborted quickly.
constexpr const char* kLinkTimeoutMs = "500";

// The map entries under `dir` (one folder per first two key characters).
std::vector<fs::path> Entries(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code error;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(dir, error)) {
    if (entry.is_regular_file() && entry.path().extension() == ".maps") out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void Overwrite(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

Usage UsageOf(pid_t pid) {
  Usage usage;
  if (pid <= 0) return usage;
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) usage.rss_bytes = std::stoull(line.substr(6)) * 1024;
  }
  std::error_code error;
  for (auto it = fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", error);
       !error && it != fs::directory_iterator(); it.increment(error)) {
    ++usage.fds;
  }
  return usage;
}

}  // namespace

SoakRig::SoakRig(const fs::path& root, int disk_mb)
    : root_(root),
      domain_(testing::FreshDomainId()),
      participant_((testing::UseLoopbackDds(), domain_)),
      stage_(participant_.MakeReader(dds::kStageStateTopic)) {
  const fs::path disk = root_ / "disk-cache";
  fs::create_directories(disk);
  const std::string options = "size=" + std::to_string(disk_mb) + "m";
  mounted_ = mount("microdex-soak", disk.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, options.c_str()) == 0;
  device_ = std::make_unique<testing::DeviceProcess>(
      root_, domain_, std::vector<std::string>{"--no-errors", "--link-timeout-ms", kLinkTimeoutMs});
  StartServer(Tier::kDisk);
  StartServer(Tier::kRedis);
}

SoakRig::~SoakRig() {
  {
    std::lock_guard lock(mutex_);
    for (auto& server : servers_) server.reset();
    device_.reset();
  }
  if (mounted_) umount2((root_ / "disk-cache").c_str(), MNT_DETACH);
}

std::vector<std::string> SoakRig::ServerArgs(Tier tier) const {
  if (tier == Tier::kDisk) {
    // The disk budget below the filesystem's size: eviction works before it is full.
    return {"--device-domain", std::to_string(domain_), "--cache-disk-mb", "24"};
  }
  return {"--redis", redis_.address(), "--redis-password-file", redis_.password_file(),
          "--redis-timeout-ms", "500"};
}

void SoakRig::StartServer(Tier tier) {
  const int i = static_cast<int>(tier);
  const fs::path cache = tier == Tier::kDisk ? root_ / "disk-cache" : root_ / "redis-server-cache";
  auto server = std::make_unique<testing::ServerProcess>(cache, ServerArgs(tier));
  auto client = std::make_shared<const client::RemoteClient>(server->connect());
  std::lock_guard lock(mutex_);
  servers_[i] = std::move(server);
  clients_[i] = std::move(client);
}

std::shared_ptr<const client::RemoteClient> SoakRig::Client(Tier tier) const {
  std::lock_guard lock(mutex_);
  return clients_[static_cast<int>(tier)];
}

void SoakRig::KillServer(Tier tier) {
  std::unique_ptr<testing::ServerProcess> dead;
  {
    std::lock_guard lock(mutex_);
    clients_[static_cast<int>(tier)].reset();
    dead = std::move(servers_[static_cast<int>(tier)]);
  }
  dead->Stop(SIGKILL);
  dead.reset();
  StartServer(tier);
}

void SoakRig::KillRedis() {
  redis_.Kill();
  redis_.Restart();
}

void SoakRig::StallRedis(double seconds) {
  redis_.Pause();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  redis_.Resume();
}

void SoakRig::KillDevice() {
  std::unique_ptr<testing::DeviceProcess> dead;
  {
    std::lock_guard lock(mutex_);
    dead = std::move(device_);
  }
  dead->Stop(SIGKILL);
  dead.reset();
  auto device = std::make_unique<testing::DeviceProcess>(
      root_, domain_, std::vector<std::string>{"--no-errors", "--link-timeout-ms", kLinkTimeoutMs});
  std::lock_guard lock(mutex_);
  device_ = std::move(device);
}

bool SoakRig::CorruptDiskEntry(std::mt19937_64& random) {
  const std::vector<fs::path> entries = Entries(DiskMaps());
  if (entries.empty()) return false;
  const fs::path& victim = entries[random() % entries.size()];
  std::string bytes = Slurp(victim);
  if (bytes.empty()) return false;
  for (int i = 0; i < 8; ++i) bytes[random() % bytes.size()] ^= static_cast<char>(1 + random() % 255);
  Overwrite(victim, bytes);
  return true;
}

bool SoakRig::SwapDiskEntries(std::mt19937_64& random) {
  const std::vector<fs::path> entries = Entries(DiskMaps());
  if (entries.size() < 2) return false;
  const std::size_t a = random() % entries.size(), b = (a + 1 + random() % (entries.size() - 1)) % entries.size();
  const std::string bytes_a = Slurp(entries[a]), bytes_b = Slurp(entries[b]);
  Overwrite(entries[a], bytes_b);
  Overwrite(entries[b], bytes_a);
  return true;
}

bool SoakRig::CorruptRedisEntry(std::mt19937_64& random) {
  std::string keys = redis_.Command({"KEYS", "microdex:maps:*"});
  if (keys.empty()) return false;
  std::vector<std::string> list;
  for (std::size_t at = 0; at <= keys.size();) {
    const std::size_t end = std::min(keys.find('\n', at), keys.size());
    list.push_back(keys.substr(at, end - at));
    at = end + 1;
  }
  const std::string& victim = list[random() % list.size()];
  std::string bytes = redis_.Command({"GET", victim});
  if (bytes.empty()) return false;
  for (int i = 0; i < 8; ++i) bytes[random() % bytes.size()] ^= static_cast<char>(1 + random() % 255);
  redis_.Command({"SET", victim, bytes});
  return true;
}

bool SoakRig::SwapRedisEntries(std::mt19937_64& random) {
  std::string keys = redis_.Command({"KEYS", "microdex:maps:*"});
  std::vector<std::string> list;
  for (std::size_t at = 0; !keys.empty() && at <= keys.size();) {
    const std::size_t end = std::min(keys.find('\n', at), keys.size());
    list.push_back(keys.substr(at, end - at));
    at = end + 1;
  }
  if (list.size() < 2) return false;
  const std::size_t a = random() % list.size(), b = (a + 1 + random() % (list.size() - 1)) % list.size();
  const std::string bytes_a = redis_.Command({"GET", list[a]}), bytes_b = redis_.Command({"GET", list[b]});
  redis_.Command({"SET", list[a], bytes_b});
  redis_.Command({"SET", list[b], bytes_a});
  return true;
}

bool SoakRig::FillDisk(double seconds) {
  if (!mounted_) return false;
  const fs::path filler = root_ / "disk-cache" / "filler";
  {
    std::ofstream out(filler, std::ios::binary);
    const std::string block(1 << 16, 'x');
    while (out.write(block.data(), block.size())) {
    }
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  fs::remove(filler);
  return true;
}

std::vector<Vec2> SoakRig::FreshFingers() {
  stage_.Take();
  const auto end = std::chrono::steady_clock::now() + 5s;
  while (std::chrono::steady_clock::now() < end) {
    const std::vector<dds::StageState> states = stage_.WaitAndTake(50ms);
    if (states.empty()) continue;
    std::vector<Vec2> fingers;
    for (const device::FingerTarget& f : states.back().fingers) fingers.push_back(f.position_um);
    return fingers;
  }
  return {};
}

std::vector<std::pair<std::string, Usage>> SoakRig::Usages() const {
  std::lock_guard lock(mutex_);
  return {{"disk server", UsageOf(servers_[0] ? servers_[0]->pid() : -1)},
          {"redis server", UsageOf(servers_[1] ? servers_[1]->pid() : -1)},
          {"device", UsageOf(device_ ? device_->pid() : -1)}};
}

}  // namespace microdex::soak
