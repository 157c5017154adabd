// microdex-stage-sim: a stage controller simulator, the test peer of the daemon's TCP
// stage driver (`microdex-device --stage tcp:127.0.0.1:PORT`). It listens on
// 127.0.0.1 only, speaks the line protocol of device/core/stage_protocol.h to one
// client at a time and moves a simulated stage (the fingers of the hand of --object and
// --config, from their homes) in real time. Port 0 lets the kernel choose; the ready
// file says which ("port=N"). SIGTERM or SIGINT ends it.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/ready_file.h"
#include "device/core/line_socket.h"
#include "device/core/simulated_stage.h"
#include "device/core/stage_protocol.h"
#include "device/stage_sim/stage_controller.h"
#include "flags/flag_parser.h"
#include "planner/io/config_file.h"
#include "planner/io/object_file.h"

namespace {

using microdex::device::LineSocket;
using Clock = std::chrono::steady_clock;

volatile sig_atomic_t stopping = 0;
void OnSignal(int) { stopping = 1; }

struct Options {
  int port = 0;
  std::string object = "builtin:arbitrary";
  std::string config_file;
  double max_speed_um_per_s = 1000;
  double repeatability_um = 0;
  double backlash_um = 0;
  std::uint64_t seed = 1;
  std::string ready_file;
};

void AddFlags(microdex::flags::FlagParser& p, Options& o) {
  p.AddInt("port", &o.port, "N", "TCP port on 127.0.0.1, 0: the kernel chooses [0]",
           microdex::flags::InRange(0, 65535));
  p.AddString("object", &o.object, "SPEC", "builtin:NAME or an object file: its hand's fingers [builtin:arbitrary]");
  p.AddString("config", &o.config_file, "FILE", "configuration JSON over the object's defaults (hand)");
  p.AddDouble("max-speed-um-s", &o.max_speed_um_per_s, "X", "every axis's speed limit [1000]",
              microdex::flags::Positive());
  p.AddDouble("repeatability-um", &o.repeatability_um, "X", "sd of each move's landing error per axis [0]",
              microdex::flags::NonNegative());
  p.AddDouble("backlash-um", &o.backlash_um, "X", "dead band per axis on a reversal [0]",
              microdex::flags::NonNegative());
  p.AddInt("seed", &o.seed, "N", "seed of the landing errors [1]");
  p.AddString("ready-file", &o.ready_file, "FILE", "written once listening: 'port=N'");
}

std::string Usage() {
  Options unused;
  microdex::flags::FlagParser parser;
  AddFlags(parser, unused);
  return "usage: microdex-stage-sim [flags]\n"
         "  a stage controller simulator on 127.0.0.1 (the TCP stage protocol of device/README.md)\n" +
         parser.Help();
}

// The stage of the hand that --object and --config describe, at its homes.
microdex::device::SimulatedStage MakeStage(const Options& o) {
  using namespace microdex;
  ModelParams params = DefaultParamsFor(o.object);
  if (!o.config_file.empty()) params = ApplyConfigFile(o.config_file, params);
  const Contour contour = Contour::Make(ResolveObject(o.object));
  const HandModel hand(params.hand, params.fingers, contour, params.radius_um, params.object_position_um);
  device::SimulatedStageConfig config = device::DefaultSimulatedStage(hand, contour, params.radius_um);
  config.limits.max_speed_um_per_s = o.max_speed_um_per_s;
  config.repeatability_um = o.repeatability_um;
  config.backlash_um = o.backlash_um;
  config.seed = o.seed;
  return device::SimulatedStage(std::move(config));
}

// A listening socket on 127.0.0.1:`port`; the port it got.
int Listen(int port, int* bound_port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0 || ::listen(fd, 4) != 0) {
    throw std::runtime_error("cannot listen on 127.0.0.1:" + std::to_string(port) + ": " + std::strerror(errno));
  }
  socklen_t length = sizeof(address);
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  *bound_port = ntohs(address.sin_port);
  return fd;
}

// Serves one client until it leaves or the process stops.
void Serve(LineSocket& client, microdex::device::StageController& controller, Clock::time_point& last) {
  using namespace std::chrono_literals;
  while (!stopping) {
    std::optional<std::string> request;
    try {
      request = client.ReadLine(200ms);
    } catch (const std::runtime_error& e) {
      std::cout << "microdex-stage-sim: client gone (" << e.what() << ")" << std::endl;
      return;
    }
    if (!request) continue;
    const Clock::time_point now = Clock::now();
    const std::string reply = controller.Handle(*request, std::chrono::duration<double>(now - last).count());
    last = now;
    try {
      client.WriteLine(reply, 1s);
    } catch (const std::runtime_error& e) {
      std::cout << "microdex-stage-sim: client gone (" << e.what() << ")" << std::endl;
      return;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << Usage();
    return 0;
  }
  try {
    Options options;
    microdex::flags::FlagParser parser;
    AddFlags(parser, options);
    const std::vector<std::string> positional = parser.Parse(args);
    if (!positional.empty()) throw microdex::flags::UsageError("unexpected argument '" + positional[0] + "'");
    microdex::device::StageController controller(MakeStage(options), "microdex-stage-sim " MICRODEX_VERSION);
    struct sigaction action{};
    action.sa_handler = OnSignal;
    sigaction(SIGTERM, &action, nullptr);
    sigaction(SIGINT, &action, nullptr);
    ::signal(SIGPIPE, SIG_IGN);
    int port = 0;
    const int listener = Listen(options.port, &port);
    if (!options.ready_file.empty()) {
      microdex::WriteReadyFile(options.ready_file, "port=" + std::to_string(port));
    }
    std::cout << "microdex-stage-sim: listening on 127.0.0.1:" << port << " ("
              << controller.stage().fingers() << " fingers, " << 2 * controller.stage().fingers() << " axes)"
              << std::endl;
    Clock::time_point last = Clock::now();
    while (!stopping) {
      pollfd p{listener, POLLIN, 0};
      if (::poll(&p, 1, 200) <= 0) continue;
      const int fd = ::accept4(listener, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
      if (fd < 0) continue;
      const int one = 1;
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
      LineSocket client(fd);
      std::cout << "microdex-stage-sim: client connected" << std::endl;
      Serve(client, controller, last);
    }
    ::close(listener);
    std::cout << "microdex-stage-sim: stopped" << std::endl;
    return 0;
  } catch (const std::invalid_argument& e) {
    std::cerr << "microdex-stage-sim: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "microdex-stage-sim: error: " << e.what() << "\n";
    return 1;
  }
}
