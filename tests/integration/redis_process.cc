#include "tests/integration/redis_process.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <hiredis/hiredis.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace microdex::testing {
namespace {

constexpr const char* kRedisServer = "/usr/bin/redis-server";
constexpr const char* kPassword = "microdex-test-password";

// A port on 127.0.0.1 that the kernel reports free (bound to port 0, then released).
int FreeLoopbackPort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
    throw std::runtime_error("cannot pick a free port on 127.0.0.1");
  }
  ::close(fd);
  return ntohs(address.sin_port);
}

std::string ReplyText(const redisReply& reply) {
  switch (reply.type) {
    case REDIS_REPLY_STRING:
    case REDIS_REPLY_STATUS: return std::string(reply.str, reply.len);
    case REDIS_REPLY_INTEGER: return std::to_string(reply.integer);
    case REDIS_REPLY_ARRAY: {
      std::string text;
      for (size_t i = 0; i < reply.elements; ++i) {
        text += (i == 0 ? "" : "\n") + ReplyText(*reply.element[i]);
      }
      return text;
    }
    case REDIS_REPLY_ERROR: throw std::runtime_error("Redis error: " + std::string(reply.str, reply.len));
    default: return "";
  }
}

}  // namespace

RedisProcess::RedisProcess() : port_(FreeLoopbackPort()) {
  std::ofstream(password_file()) << kPassword << "\n";
  Start();
}

void RedisProcess::Start() {
  const std::string log = (dir_.path() / "redis.log").string();
  std::vector<std::string> argv_text = {kRedisServer, "--port", std::to_string(port_), "--bind",
                                        "127.0.0.1", "--save", "", "--appendonly", "no", "--dir",
                                        dir_.path().string(), "--logfile", log, "--requirepass", kPassword};
  std::vector<char*> argv;
  for (std::string& arg : argv_text) argv.push_back(arg.data());
  argv.push_back(nullptr);
  if (posix_spawn(&pid_, kRedisServer, nullptr, nullptr, argv.data(), environ) != 0) {
    throw std::runtime_error(std::string("cannot start ") + kRedisServer);
  }
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < end) {
    context_ = redisConnect("127.0.0.1", port_);
    if (context_ != nullptr && context_->err == 0) {
      auto* auth = static_cast<redisReply*>(redisCommand(context_, "AUTH %s", kPassword));
      if (auth != nullptr) freeReplyObject(auth);
      auto* reply = static_cast<redisReply*>(redisCommand(context_, "PING"));
      const bool pong = reply != nullptr && reply->type == REDIS_REPLY_STATUS;
      if (reply != nullptr) freeReplyObject(reply);
      if (pong) return;
    }
    if (context_ != nullptr) redisFree(context_);
    context_ = nullptr;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ::kill(pid_, SIGKILL);
  waitpid(pid_, nullptr, 0);
  throw std::runtime_error("redis-server on port " + std::to_string(port_) + " did not answer");
}

RedisProcess::~RedisProcess() {
  if (context_ != nullptr) redisFree(context_);
  if (pid_ < 0) return;
  ::kill(pid_, SIGCONT);
  ::kill(pid_, SIGTERM);
  waitpid(pid_, nullptr, 0);
}

void RedisProcess::Kill() {
  if (context_ != nullptr) redisFree(context_);
  context_ = nullptr;
  ::kill(pid_, SIGKILL);
  waitpid(pid_, nullptr, 0);
  pid_ = -1;
}

void RedisProcess::Restart() {
  if (pid_ >= 0) throw std::logic_error("Restart() needs Kill() first");
  Start();
}

void RedisProcess::Pause() { ::kill(pid_, SIGSTOP); }

void RedisProcess::Resume() { ::kill(pid_, SIGCONT); }

std::string RedisProcess::Command(const std::vector<std::string>& args) const {
  std::vector<const char*> argv;
  std::vector<size_t> lengths;
  for (const std::string& arg : args) {
    argv.push_back(arg.data());
    lengths.push_back(arg.size());
  }
  auto* reply = static_cast<redisReply*>(
      redisCommandArgv(context_, static_cast<int>(argv.size()), argv.data(), lengths.data()));
  if (reply == nullptr) throw std::runtime_error("Redis connection failed: " + std::string(context_->errstr));
  std::string text;
  try {
    text = ReplyText(*reply);
  } catch (...) {
    freeReplyObject(reply);
    throw;
  }
  freeReplyObject(reply);
  return text;
}

}  // namespace microdex::testing
