// microdex-device: the daemon on the stage computer (docs/architecture.md, issue 6). Joins
// a DDS domain (CYCLONEDDS_URI names the Cyclone configuration), executes trajectory
// goals on the stage (the simulated one: `--stage sim`), publishes goal status,
// feedback, stage state and the tracked object pose; exits cleanly on SIGTERM or
// SIGINT.
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "device/daemon/daemon_config.h"
#include "device/daemon/device_node.h"
#include "device/daemon/simulated_lab.h"

namespace {

// Written through a temporary and a rename, so that a reader never sees half of it.
void WriteReadyFile(const std::string& path, int domain_id) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream file(temporary);
    file << "domain=" << domain_id << "\n";
    if (!file) throw std::runtime_error("cannot write ready file '" + temporary + "'");
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace microdex::device;
  // Every thread inherits this mask, so that only sigwait() sees the signals.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  const std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << DaemonUsage();
    return 0;
  }
  try {
    const DaemonConfig config = ParseDaemonArgs(args);
    SimulatedLab lab = MakeSimulatedLab(config);
    const std::string object = lab.contour.name();
    {
      DeviceNode node(config, std::move(lab));
      if (!config.ready_file.empty()) WriteReadyFile(config.ready_file, config.domain_id);
      std::cout << "microdex-device: serving DDS domain " << config.domain_id << " (stage sim, "
                << object << ", " << config.rate_hz << " Hz control, " << config.camera_hz
                << " Hz camera, link timeout " << config.link_timeout_ms << " ms)" << std::endl;
      int received = 0;
      sigwait(&signals, &received);
      std::cout << "microdex-device: stopping (signal " << received << ")" << std::endl;
    }
    std::cout << "microdex-device: stopped" << std::endl;
    return 0;
  } catch (const std::invalid_argument& e) {
    std::cerr << "microdex-device: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "microdex-device: error: " << e.what() << "\n";
    return 1;
  }
}
