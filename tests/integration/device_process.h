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

/// A real microdex-device process (`--stage sim`) on DDS domain `domain_id`. The
/// constructor waits for its ready file; the destructor sends SIGTERM and reaps it
/// (SIGKILL after 20 s).
class DeviceProcess {
 public:
  /// Starts `microdex-device --domain <domain_id> --stage sim --ready-file ...
  /// <extra_args>`, its log and ready file in `dir`.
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

 private:
  std::filesystem::path log_path_;
  pid_t pid_ = -1;
};

}  // namespace microdex::testing
