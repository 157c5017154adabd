#pragma once

#include <sys/types.h>

#include <memory>
#include <string>
#include <vector>

#include "tests/integration/server_process.h"

struct redisContext;

namespace microdex::testing {

/// A real redis-server (Debian's) on 127.0.0.1 at a port the kernel picked as free,
/// without persistence, requiring a password, and a connection to it for the test's
/// own commands. The constructor waits until it answers PING; the destructor stops it
/// (SIGTERM).
class RedisProcess {
 public:
  RedisProcess();
  ~RedisProcess();
  RedisProcess(const RedisProcess&) = delete;
  RedisProcess& operator=(const RedisProcess&) = delete;

  /// "127.0.0.1:<port>".
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }
  /// A file whose first line is the password (for --redis-password-file).
  std::string password_file() const { return (dir_.path() / "password").string(); }

  /// Kills the process (SIGKILL) and reaps it: its data is gone.
  void Kill();
  /// Starts a new, empty redis-server on the same port after Kill().
  void Restart();
  /// Stalls the process (SIGSTOP) and lets it go on (SIGCONT): connections stay open,
  /// nothing is answered meanwhile.
  void Pause();
  void Resume();

  /// Runs one command; the reply as text: a string's bytes, an integer in decimal,
  /// an array's elements joined by '\n', "" for nil.
  /// @throws std::runtime_error on an error reply.
  std::string Command(const std::vector<std::string>& args) const;

 private:
  // Spawns redis-server on port_ and connects once it answers PING.
  void Start();

  TempDir dir_;
  int port_ = 0;
  pid_t pid_ = -1;
  redisContext* context_ = nullptr;
};

}  // namespace microdex::testing
