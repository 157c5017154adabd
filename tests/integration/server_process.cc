#include "tests/integration/server_process.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "tests/integration/wait_until.h"

extern char** environ;

namespace microdex::testing {
namespace {

namespace fs = std::filesystem;

// Spawns the server binary with `args`, its output appended to `log`.
pid_t Spawn(const std::vector<std::string>& args, const fs::path& log) {
  return SpawnLogged(MICRODEX_SERVER_BIN, args, log);
}

}  // namespace

std::string ReadFile(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

pid_t SpawnLogged(const std::string& binary, const std::vector<std::string>& args,
                  const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<std::string> argv_text = {binary};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& arg : argv_text) argv.push_back(arg.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, binary.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + binary);
  return pid;
}

// `timeout` is Scaled like every wait of the test helpers.
int WaitFor(pid_t pid, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + Scaled(timeout);
  while (true) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return status;
    if (std::chrono::steady_clock::now() >= end) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

int SignalAndReap(pid_t pid, int signal) {
  ::kill(pid, signal);
  int status = WaitFor(pid, std::chrono::seconds(20));
  if (status == -1) {
    ::kill(pid, SIGKILL);
    status = WaitFor(pid, std::chrono::seconds(20));
  }
  return status;
}

TempDir::TempDir() {
  std::random_device random;
  path_ = fs::temp_directory_path() /
          ("microdex-test-" + std::to_string(::getpid()) + "-" + std::to_string(random()));
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code error;
  fs::remove_all(path_, error);
}

ServerProcess::ServerProcess(const fs::path& cache_dir, std::vector<std::string> extra_args,
                             const client::ConnectOptions& health_options) {
  static int counter = 0;
  const fs::path run_dir = cache_dir.parent_path();
  const std::string stem = "server-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const fs::path ready = run_dir / (stem + ".ready");
  log_path_ = run_dir / (stem + ".log");
  std::vector<std::string> args = {"--listen",     "127.0.0.1:0",    "--metrics",
                                   "127.0.0.1:0",  "--cache-dir",    cache_dir.string(),
                                   "--ready-file", ready.string()};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  pid_ = Spawn(args, log_path_);
  const auto end = std::chrono::steady_clock::now() + Scaled(std::chrono::seconds(60));
  while (!fs::exists(ready)) {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      throw std::runtime_error("microdex-server exited early:\n" + Log());
    }
    if (std::chrono::steady_clock::now() >= end) {
      Stop(SIGKILL);
      throw std::runtime_error("microdex-server did not become ready:\n" + Log());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::istringstream line(ReadFile(ready));
  std::string grpc_field, metrics_field;
  line >> grpc_field >> metrics_field;
  grpc_port_ = std::stoi(grpc_field.substr(grpc_field.find('=') + 1));
  metrics_port_ = std::stoi(metrics_field.substr(metrics_field.find('=') + 1));
  client::ConnectOptions options = health_options;
  options.address = address();
  if (!client::RemoteClient(options).WaitUntilServing(Scaled(std::chrono::seconds(30)))) {
    Stop(SIGKILL);
    throw std::runtime_error("microdex-server health never answered SERVING:\n" + Log());
  }
}

ServerProcess::~ServerProcess() {
  if (pid_ > 0) Stop(SIGTERM);
}

client::ConnectOptions ServerProcess::connect() const {
  client::ConnectOptions options;
  options.address = address();
  return options;
}

int ServerProcess::Stop(int signal) {
  if (pid_ <= 0) return -1;
  const int status = SignalAndReap(pid_, signal);
  pid_ = -1;
  return status;
}

std::string ServerProcess::Log() const { return ReadFile(log_path_); }

std::string ServerProcess::ScrapeMetrics() const { return HttpGet(metrics_port_, "/metrics"); }

double ServerProcess::Metric(const std::string& name,
                             const std::map<std::string, std::string>& labels) const {
  return ParseMetric(ScrapeMetrics(), name, labels);
}

int RunServerToExit(const std::vector<std::string>& args, std::string& output) {
  TempDir dir;
  const fs::path log = dir.path() / "server.log";
  const pid_t pid = Spawn(args, log);
  int status = WaitFor(pid, std::chrono::seconds(30));
  if (status == -1) {
    ::kill(pid, SIGKILL);
    status = WaitFor(pid, std::chrono::seconds(10));
  }
  output = ReadFile(log);
  return status;
}

double ParseMetric(const std::string& text, const std::string& name,
                   const std::map<std::string, std::string>& labels) {
  std::istringstream lines(text);
  std::string line;
  double total = 0;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '#') continue;
    const size_t name_end = line.find_first_of("{ ");
    if (name_end == std::string::npos || line.substr(0, name_end) != name) continue;
    std::map<std::string, std::string> found;
    size_t value_at = name_end;
    if (line[name_end] == '{') {
      const size_t close = line.find('}', name_end);
      std::string inside = line.substr(name_end + 1, close - name_end - 1);
      size_t at = 0;
      while (at < inside.size()) {
        const size_t eq = inside.find('=', at);
        const size_t quote_end = inside.find('"', eq + 2);
        found[inside.substr(at, eq - at)] = inside.substr(eq + 2, quote_end - eq - 2);
        at = quote_end + 2;  // past '",'
      }
      value_at = close + 1;
    }
    bool match = true;
    for (const auto& [key, value] : labels) {
      auto it = found.find(key);
      match = match && it != found.end() && it->second == value;
    }
    if (match) total += std::stod(line.substr(value_at));
  }
  return total;
}

std::string HttpGet(int port, const std::string& path) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw std::runtime_error("socket() failed");
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0) {
    ::close(fd);
    throw std::runtime_error("cannot connect to 127.0.0.1:" + std::to_string(port));
  }
  const std::string request = "GET " + path + " HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n";
  if (::write(fd, request.data(), request.size()) != static_cast<ssize_t>(request.size())) {
    ::close(fd);
    throw std::runtime_error("cannot send the HTTP request");
  }
  std::string response;
  char buffer[8192];
  ssize_t n = 0;
  while ((n = ::read(fd, buffer, sizeof(buffer))) > 0) response.append(buffer, n);
  ::close(fd);
  const size_t body = response.find("\r\n\r\n");
  return body == std::string::npos ? "" : response.substr(body + 4);
}

}  // namespace microdex::testing
