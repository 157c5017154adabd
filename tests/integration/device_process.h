#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace microdex::testing {

/// Sets CYCLONEDDS_URI to deploy/dds/cyclonedds-loopback.xml (loopback only) for this
/// process and every process it starts. Call before the first DDS participant.
void UseLoopbackDds();

/// A DDS domain id of this test's own: from the pid and a per-process counter, in
/// 1..230 (the range Cyclone's port mapping allows), so that concurrent test
/// processes and successive tests do not share a domain.
int FreshDomainId();

/// A real microdex-device process (`--stage sim` unless the extra arguments say
/// otherwise) on DDS domain `domain_id`, recording into `recordings_dir()`. The
/// constructor waits for its ready file; the destructor sends SIGTERM and reaps it
/// (SIGKILL after 20 s).
class DeviceProcess {
 public:
  /// Starts `microdex-device --domain <domain_id> --stage sim --ready-file ...
  /// --recordings ... <extra_args>`, its log, ready file and recordings in `dir`.
  /// @throws std::runtime_error (with the daemon's log) when it does not come up.
  DeviceProcess(const std::filesystem::path& dir, int domain_id,
                std::vector<std::string> extra_args = {});
  ~DeviceProcess();
  DeviceProcess(const DeviceProcess&) = delete;
  DeviceProcess& operator=(const DeviceProcess&) = delete;

  /// Sends `signal` and waits for the process; its wait status.
  int Stop(int signal);
  /// The process id (for /proc readings), -1 once stopped.
  pid_t pid() const { return pid_; }
  /// The daemon's stdout and stderr so far.
  std::string Log() const;
  /// Where the daemon writes its recordings (its --recordings).
  const std::filesystem::path& recordings_dir() const { return recordings_dir_; }

 private:
  std::filesystem::path log_path_;
  std::filesystem::path recordings_dir_;
  pid_t pid_ = -1;
};

/// A real microdex-stage-sim process (the stage controller simulator) on
/// 127.0.0.1, port chosen by the kernel. The constructor waits for its ready file;
/// the destructor sends SIGTERM (after SIGCONT, in case it was stopped) and reaps it.
class StageSimProcess {
 public:
  /// Starts `microdex-stage-sim --port 0 --ready-file ... <extra_args>` in `dir`.
  /// @throws std::runtime_error (with its log) when it does not come up.
  StageSimProcess(const std::filesystem::path& dir, std::vector<std::string> extra_args = {});
  ~StageSimProcess();
  StageSimProcess(const StageSimProcess&) = delete;
  StageSimProcess& operator=(const StageSimProcess&) = delete;

  /// "tcp:127.0.0.1:<port>", the daemon's --stage for it.
  std::string stage() const { return "tcp:127.0.0.1:" + std::to_string(port_); }
  /// Sends `signal` (SIGSTOP and SIGCONT leave it running).
  void Signal(int signal) const;
  /// Sends `signal` and waits for the process; its wait status.
  int Stop(int signal);
  /// Its stdout and stderr so far.
  std::string Log() const;

 private:
  std::filesystem::path log_path_;
  pid_t pid_ = -1;
  int port_ = 0;
};

}  // namespace microdex::testing
