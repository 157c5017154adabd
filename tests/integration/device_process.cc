#include "tests/integration/device_process.h"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "tests/integration/server_process.h"
#include "tests/integration/wait_until.h"

namespace microdex::testing {

namespace fs = std::filesystem;

void UseLoopbackDds() {
  ::setenv("CYCLONEDDS_URI", "file://" MICRODEX_DDS_CONFIG, 1);
}

int FreshDomainId() {
  static int counter = 0;
  return 1 + static_cast<int>((static_cast<long>(::getpid()) * 13 + counter++) % 230);
}

DeviceProcess::DeviceProcess(const fs::path& dir, int domain_id, std::vector<std::string> extra_args) {
  static int counter = 0;
  const std::string stem = "device-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const fs::path ready = dir / (stem + ".ready");
  log_path_ = dir / (stem + ".log");
  std::vector<std::string> args = {"--domain", std::to_string(domain_id), "--stage", "sim",
                                   "--ready-file", ready.string()};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  pid_ = SpawnLogged(MICRODEX_DEVICE_BIN, args, log_path_);
  const auto end = std::chrono::steady_clock::now() + Scaled(std::chrono::seconds(60));
  while (!fs::exists(ready)) {
    if (WaitFor(pid_, std::chrono::milliseconds(0)) != -1) {
      pid_ = -1;
      throw std::runtime_error("microdex-device exited early:\n" + Log());
    }
    if (std::chrono::steady_clock::now() >= end) {
      Stop(SIGKILL);
      throw std::runtime_error("microdex-device did not become ready:\n" + Log());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

DeviceProcess::~DeviceProcess() {
  if (pid_ > 0) Stop(SIGTERM);
}

int DeviceProcess::Stop(int signal) {
  if (pid_ <= 0) return -1;
  const int status = SignalAndReap(pid_, signal);
  pid_ = -1;
  return status;
}

std::string DeviceProcess::Log() const {
  std::ifstream file(log_path_, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace microdex::testing
