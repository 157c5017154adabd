#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <string_view>

namespace microdex::device {

/// A connected TCP socket that carries '\n'-terminated lines (the stage protocol,
/// stage_protocol.h), with every wait bounded. It owns and closes the descriptor.
class LineSocket {
 public:
  explicit LineSocket(int fd) : fd_(fd) {}
  ~LineSocket();
  LineSocket(LineSocket&& other) noexcept;
  LineSocket& operator=(LineSocket&& other) noexcept;
  LineSocket(const LineSocket&) = delete;
  LineSocket& operator=(const LineSocket&) = delete;

  /// Connects to IPv4 `host` (numeric) and `port`, waiting at most `timeout`.
  /// @throws std::runtime_error naming the address and why.
  static LineSocket Connect(const std::string& host, int port, std::chrono::milliseconds timeout);

  /// Sends `line` and a newline, waiting at most `timeout` for room to send.
  /// @throws std::runtime_error when the peer is gone or the wait is over.
  void WriteLine(std::string_view line, std::chrono::milliseconds timeout);
  /// The next line (without its newline; a trailing '\r' dropped), or nullopt when
  /// none has come within `timeout`.
  /// @throws std::runtime_error when the peer closed the connection, on a socket
  /// error, or for a line longer than stage_protocol::kMaxLineBytes.
  std::optional<std::string> ReadLine(std::chrono::milliseconds timeout);

  int fd() const { return fd_; }

 private:
  int fd_ = -1;
  std::string buffer_;  // received bytes after the last line returned
};

}  // namespace microdex::device
