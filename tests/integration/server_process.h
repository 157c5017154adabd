#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "client/lib/remote_client.h"

namespace microdex::testing {

/// A fresh directory under the system temp directory, deleted with its contents.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// A real microdex-server process on 127.0.0.1 with ports picked by the kernel (port
/// 0), so that every test has its own. The constructor waits until the process has
/// written its ready file and its health service answers SERVING; the destructor
/// sends SIGTERM and reaps it (SIGKILL after 20 s).
class ServerProcess {
 public:
  /// Starts `microdex-server --listen 127.0.0.1:0 --metrics 127.0.0.1:0
  /// --cache-dir <cache_dir> --ready-file ... <extra_args>`.
  /// @throws std::runtime_error (with the server's log) when it does not come up.
  ServerProcess(const std::filesystem::path& cache_dir, std::vector<std::string> extra_args = {},
                const client::ConnectOptions& health_options = {});
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  /// "127.0.0.1:<port>".
  std::string address() const { return "127.0.0.1:" + std::to_string(grpc_port_); }
  int metrics_port() const { return metrics_port_; }
  /// Connect options for this server (plaintext, no token).
  client::ConnectOptions connect() const;

  /// Sends `signal` and waits for the process; returns its wait status.
  int Stop(int signal);
  /// The process id (for /proc readings), -1 once stopped.
  pid_t pid() const { return pid_; }
  /// The server's stdout and stderr so far.
  std::string Log() const;

  /// The body of GET /metrics over loopback.
  std::string ScrapeMetrics() const;
  /// The value of the sample `name` whose labels include `labels` (0 when absent).
  double Metric(const std::string& name, const std::map<std::string, std::string>& labels = {}) const;

 private:
  std::filesystem::path log_path_;
  pid_t pid_ = -1;
  int grpc_port_ = 0;
  int metrics_port_ = 0;
};

/// Spawns `binary` with `args`, its stdout and stderr appended to `log`; its pid.
/// @throws std::runtime_error when it cannot be started.
pid_t SpawnLogged(const std::string& binary, const std::vector<std::string>& args,
                  const std::filesystem::path& log);

/// Waits for `pid` up to `timeout`; its wait status, or -1 if it is still running.
int WaitFor(pid_t pid, std::chrono::milliseconds timeout);

/// Sends `signal` to `pid` and reaps it (SIGKILL after 20 s); its wait status.
int SignalAndReap(pid_t pid, int signal);

/// Runs the server binary with `args` to its end; returns the exit status and puts
/// its output into `output`.
int RunServerToExit(const std::vector<std::string>& args, std::string& output);

/// The value of the sample `name` with `labels` in Prometheus text `text` (0 when
/// absent).
double ParseMetric(const std::string& text, const std::string& name,
                   const std::map<std::string, std::string>& labels);

/// The whole content of the file at `path` (empty when it cannot be read).
std::string ReadFile(const std::filesystem::path& path);

/// HTTP GET of `path` from 127.0.0.1:`port` (HTTP/1.0); the body.
/// @throws std::runtime_error when the connection fails.
std::string HttpGet(int port, const std::string& path);

}  // namespace microdex::testing
