#include "device/core/line_socket.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "device/core/stage_protocol.h"

namespace microdex::device {
namespace {

using Clock = std::chrono::steady_clock;

std::runtime_error SocketError(const std::string& what) {
  return std::runtime_error(what + ": " + std::strerror(errno));
}

// Waits for `events` on `fd` until `end`; whether they came.
bool WaitFor(int fd, short events, Clock::time_point end) {
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now());
    pollfd p{fd, events, 0};
    const int n = ::poll(&p, 1, static_cast<int>(std::max<long>(0, left.count())));
    if (n > 0) return true;
    if (n == 0) return false;
    if (errno != EINTR) throw SocketError("poll");
  }
}

}  // namespace

LineSocket::~LineSocket() {
  if (fd_ >= 0) ::close(fd_);
}

LineSocket::LineSocket(LineSocket&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), buffer_(std::move(other.buffer_)) {}

LineSocket& LineSocket::operator=(LineSocket&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
    buffer_ = std::move(other.buffer_);
  }
  return *this;
}

LineSocket LineSocket::Connect(const std::string& host, int port, std::chrono::milliseconds timeout) {
  const std::string address = host + ":" + std::to_string(port);
  sockaddr_in peer{};
  peer.sin_family = AF_INET;
  peer.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::inet_pton(AF_INET, host.c_str(), &peer.sin_addr) != 1) {
    throw std::runtime_error("'" + host + "' is not a numeric IPv4 address");
  }
  LineSocket socket(::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
  if (socket.fd_ < 0) throw SocketError("socket");
  const int one = 1;
  // One short request per control period: no Nagle delay.
  ::setsockopt(socket.fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  if (::connect(socket.fd_, reinterpret_cast<const sockaddr*>(&peer), sizeof(peer)) != 0) {
    if (errno != EINPROGRESS) throw SocketError("cannot connect to " + address);
    if (!WaitFor(socket.fd_, POLLOUT, Clock::now() + timeout)) {
      throw std::runtime_error("cannot connect to " + address + ": no answer within " +
                               std::to_string(timeout.count()) + " ms");
    }
    int error = 0;
    socklen_t length = sizeof(error);
    ::getsockopt(socket.fd_, SOL_SOCKET, SO_ERROR, &error, &length);
    if (error != 0) {
      errno = error;
      throw SocketError("cannot connect to " + address);
    }
  }
  return socket;
}

void LineSocket::WriteLine(std::string_view line, std::chrono::milliseconds timeout) {
  const std::string text = std::string(line) + "\n";
  const Clock::time_point end = Clock::now() + timeout;
  std::size_t sent = 0;
  while (sent < text.size()) {
    const ssize_t n = ::send(fd_, text.data() + sent, text.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
    } else if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      if (!WaitFor(fd_, POLLOUT, end)) throw std::runtime_error("the peer takes no more data");
    } else {
      throw SocketError("send");
    }
  }
}

std::optional<std::string> LineSocket::ReadLine(std::chrono::milliseconds timeout) {
  const Clock::time_point end = Clock::now() + timeout;
  while (true) {
    const std::size_t newline = buffer_.find('\n');
    if (newline != std::string::npos) {
      std::string line = buffer_.substr(0, newline);
      buffer_.erase(0, newline + 1);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return line;
    }
    if (buffer_.size() >= stage_protocol::kMaxLineBytes) {
      throw std::runtime_error("a line longer than " + std::to_string(stage_protocol::kMaxLineBytes) +
                               " bytes");
    }
    if (!WaitFor(fd_, POLLIN, end)) return std::nullopt;
    char chunk[1024];
    const ssize_t n = ::recv(fd_, chunk, sizeof(chunk), 0);
    if (n == 0) throw std::runtime_error("the peer closed the connection");
    if (n < 0) {
      if (errno == EAGAIN || errno == EINTR) continue;
      throw SocketError("recv");
    }
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

}  // namespace microdex::device
