// microdex-device: the daemon on the stage computer (docs/architecture.md, issue 6). Joins
// a DDS domain (CYCLONEDDS_URI names the Cyclone configuration), executes trajectory
// goals on the stage (the simulated one, `--stage sim`, or an external controller,
// `--stage tcp:HOST:PORT`), publishes goal status,
// feedback, stage state and the tracked object pose; exits cleanly on SIGTERM or
// SIGINT. `--check-config` parses the flags, loads the object and checks the files
// named (the Cyclone configuration of CYCLONEDDS_URI too), and joins no domain.
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "common/ready_file.h"
#include "common/stop_signals.h"
#include "device/daemon/daemon_config.h"
#include "device/daemon/device_node.h"
#include "device/daemon/simulated_lab.h"
#include "planner/io/check_config.h"

namespace {

// The Cyclone DDS configuration file that CYCLONEDDS_URI names ("file://PATH" or a
// plain path); empty when it is unset or inline XML.
std::string CycloneConfigFile() {
  const char* uri = std::getenv("CYCLONEDDS_URI");
  if (uri == nullptr) return "";
  const std::string text = uri;
  if (text.rfind("file://", 0) == 0) return text.substr(7);
  return text.find('<') == std::string::npos ? text : "";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace microdex::device;
  microdex::BlockStopSignals();

  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << DaemonUsage();
    return 0;
  }
  try {
    const std::optional<microdex::SecretFiles> check = microdex::TakeCheckConfigFlag(args);
    const DaemonConfig config = ParseDaemonArgs(args);
    SimulatedLab lab = MakeSimulatedLab(config);
    if (check) {
      microdex::CheckNamedFiles({{"Cyclone DDS configuration (CYCLONEDDS_URI)", CycloneConfigFile()}},
                                *check);
      microdex::CheckParentDirectory("the ready file", config.ready_file);
      std::cout << "microdex-device: config OK (DDS domain " << config.domain_id << ", "
                << lab.contour.name() << ")" << std::endl;
      return 0;
    }
    AttachConfiguredStage(lab, config);
    const std::string object = lab.contour.name();
    {
      DeviceNode node(config, std::move(lab));
      if (!config.ready_file.empty()) {
        microdex::WriteReadyFile(config.ready_file, "domain=" + std::to_string(config.domain_id));
      }
      std::cout << "microdex-device: serving DDS domain " << config.domain_id << " (stage " << config.stage << ", "
                << object << ", " << config.rate_hz << " Hz control, " << config.camera_hz
                << " Hz camera, link timeout " << config.link_timeout_ms << " ms)" << std::endl;
      const int received = microdex::WaitForStopSignal();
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
