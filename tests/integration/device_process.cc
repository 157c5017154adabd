#include "tests/integration/device_process.h"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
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

namespace {

// A file stem of this process's own for the next process named `name`.
std::string Stem(const std::string& name) {
  static int counter = 0;
  return name + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

// Waits until `pid` has written `ready`.
// @throws std::runtime_error with `log` when it exits first or takes over 60 s (Scaled).
void WaitReady(pid_t& pid, const fs::path& ready, const std::string& name, const fs::path& log) {
  const auto end = std::chrono::steady_clock::now() + Scaled(std::chrono::seconds(60));
  while (!fs::exists(ready)) {
    if (WaitFor(pid, std::chrono::milliseconds(0)) != -1) {
      pid = -1;
      throw std::runtime_error(name + " exited early:\n" + ReadFile(log));
    }
    if (std::chrono::steady_clock::now() >= end) {
      SignalAndReap(pid, SIGKILL);
      pid = -1;
      throw std::runtime_error(name + " did not become ready:\n" + ReadFile(log));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace

DeviceProcess::DeviceProcess(const fs::path& dir, int domain_id, std::vector<std::string> extra_args) {
  const std::string stem = Stem("device");
  const fs::path ready = dir / (stem + ".ready");
  log_path_ = dir / (stem + ".log");
  recordings_dir_ = dir / (stem + "-recordings");
  std::vector<std::string> args = {"--domain",   std::to_string(domain_id), "--stage",      "sim",
                                   "--ready-file", ready.string(),         "--recordings", recordings_dir_.string()};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  pid_ = SpawnLogged(MICRODEX_DEVICE_BIN, args, log_path_);
  WaitReady(pid_, ready, "microdex-device", log_path_);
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

std::string DeviceProcess::Log() const { return ReadFile(log_path_); }

StageSimProcess::StageSimProcess(const fs::path& dir, std::vector<std::string> extra_args) {
  const std::string stem = Stem("stage-sim");
  const fs::path ready = dir / (stem + ".ready");
  log_path_ = dir / (stem + ".log");
  std::vector<std::string> args = {"--port", "0", "--ready-file", ready.string()};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  pid_ = SpawnLogged(MICRODEX_STAGE_SIM_BIN, args, log_path_);
  WaitReady(pid_, ready, "microdex-stage-sim", log_path_);
  const std::string text = ReadFile(ready);
  if (text.rfind("port=", 0) != 0) throw std::runtime_error("bad ready file: " + text);
  port_ = std::stoi(text.substr(5));
}

StageSimProcess::~StageSimProcess() {
  if (pid_ > 0) Stop(SIGTERM);
}

void StageSimProcess::Signal(int signal) const {
  if (pid_ > 0) ::kill(pid_, signal);
}

int StageSimProcess::Stop(int signal) {
  if (pid_ <= 0) return -1;
  ::kill(pid_, SIGCONT);  // a stopped process would not see the signal
  const int status = SignalAndReap(pid_, signal);
  pid_ = -1;
  return status;
}

std::string StageSimProcess::Log() const { return ReadFile(log_path_); }

}  // namespace microdex::testing
