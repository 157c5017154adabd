#include "device/daemon/daemon_config.h"

#include <arpa/inet.h>

#include <vector>

#include "flags/flag_parser.h"

namespace microdex::device {
namespace {

using flags::NonNegative;
using flags::Positive;

// Every flag of microdex-device, each writing into `c`.
void AddDaemonFlags(flags::FlagParser& p, DaemonConfig& c) {
  p.AddInt("domain", &c.domain_id, "N", "DDS domain id, 0..230 (required)", flags::InRange(0, 230));
  p.AddCustom("stage", "KIND",
              "stage driver: sim (the simulated stage) or tcp:HOST:PORT (an external controller, "
              "device/README.md) [sim]",
              [&c](const std::string& v) {
                if (v != "sim") TcpStageAddress(v);  // throws for a bad address
                c.stage = v;
              });
  p.AddDouble("stage-timeout-ms", &c.stage_timeout_ms, "X",
              "halt when a tcp stage controller does not answer this long [250]", Positive());
  p.AddBool("allow-remote-stage", &c.allow_remote_stage, "allow a tcp stage controller off 127.0.0.0/8");
  p.AddDouble("rate-hz", &c.rate_hz, "X", "control loop rate [200]", Positive());
  p.AddDouble("camera-hz", &c.camera_hz, "X", "camera frames tracked per second [10]", Positive());
  p.AddCustom("tracker-prediction", "KIND",
              "where the tracker searches each frame: motion (around the pose the commanded finger "
              "motion implies) or velocity (the former tracker, for comparison: at the last pose moved as "
              "over the last frame, no search around it) [motion]",
              [&c](const std::string& v) {
                if (v != "motion" && v != "velocity") {
                  throw flags::UsageError("--tracker-prediction must be 'motion' or 'velocity', got '" + v + "'");
                }
                c.motion_prediction = v == "motion";
              });
  p.AddDouble("link-timeout-ms", &c.link_timeout_ms, "X", "halt a goal whose executor is silent this long [500]",
              Positive());
  p.AddDouble("feedback-hz", &c.feedback_hz, "X", "feedback and stage state rate [20]", Positive());
  p.AddString("object", &c.object, "SPEC", "builtin:NAME or an object file [builtin:arbitrary]");
  p.AddString("config", &c.config_file, "FILE",
              "configuration JSON over the object's defaults (hand, radius; the placement: "
              "object_position_um, object_rotation_deg, docs/formats.md)");
  p.AddDouble("max-speed-um-s", &c.max_speed_um_per_s, "X", "the stage's speed limit [1000]", Positive());
  p.AddDouble("start-tolerance-um", &c.start_tolerance_um, "X",
              "largest distance of a goal's first waypoint from the fingers [5]", NonNegative());
  SimulationErrors& e = c.errors;
  p.AddDouble("radius-scale", &e.finger_radius_scale, "X", "true finger radius over the planned one [1.02]",
              Positive());
  p.AddDouble("calibration-scale-error", &e.calibration_scale_error, "X", "stage-to-world scale error [0.005]");
  p.AddDouble("calibration-rotation-deg", &e.calibration_rotation_deg, "X", "stage-to-world rotation error [0.2]");
  p.AddDouble("repeatability", &e.repeatability_fraction_of_radius, "X",
              "actuator repeatability, fraction of the radius [0.003]", NonNegative());
  // Resets every error source where it stands: error flags after it still apply.
  p.AddCustom("no-errors", "", "simulate without any error source",
              [&c](const std::string&) { c.errors = SimulationErrors::None(); });
  p.AddInt("seed", &e.seed, "N", "seed of the simulation's noise [1]");
  p.AddString("ready-file", &c.ready_file, "FILE", "written once serving: 'domain=N'");
  p.AddCustom("device-id", "NAME", "the device's name in its device info [microdex-device]",
              [&c](const std::string& v) {
                if (v.empty()) throw flags::UsageError("--device-id must not be empty");
                c.device_id = v;
              });
  p.AddString("recordings", &c.recordings_dir, "DIR",
              "where every execution's recording goes (docs/recording.md) "
              "[$XDG_STATE_HOME/microdex/recordings]");
  p.AddInt("recordings-keep", &c.recordings_keep, "N", "the newest recordings kept, 0: record nothing [100]",
           flags::InRange(0, 1000000));
}

}  // namespace

std::optional<std::pair<std::string, int>> TcpStageAddress(const std::string& stage) {
  if (stage == "sim") return std::nullopt;
  const auto bad = [&](const std::string& why) {
    return flags::UsageError("--stage must be 'sim' or 'tcp:HOST:PORT' (numeric IPv4), got '" + stage +
                             "': " + why);
  };
  if (stage.rfind("tcp:", 0) != 0) throw bad("unknown driver");
  const std::size_t colon = stage.rfind(':');
  const std::string host = stage.substr(4, colon - 4);
  in_addr address{};
  if (colon <= 4 || ::inet_pton(AF_INET, host.c_str(), &address) != 1) throw bad("no numeric IPv4 host");
  int port = 0;
  try {
    std::size_t used = 0;
    port = std::stoi(stage.substr(colon + 1), &used);
    if (used != stage.size() - colon - 1) port = 0;
  } catch (const std::exception&) {
    port = 0;
  }
  if (port < 1 || port > 65535) throw bad("the port must be 1..65535");
  return std::pair{host, port};
}

DaemonConfig ParseDaemonArgs(std::span<const std::string> args) {
  DaemonConfig config;
  flags::FlagParser parser;
  AddDaemonFlags(parser, config);
  const std::vector<std::string> positional = parser.Parse(args);
  if (!positional.empty()) throw flags::UsageError("unexpected argument '" + positional[0] + "'");
  if (config.domain_id < 0) throw flags::UsageError("--domain N is required");
  if (const auto address = TcpStageAddress(config.stage); address && !config.allow_remote_stage) {
    in_addr host{};
    ::inet_pton(AF_INET, address->first.c_str(), &host);
    if ((ntohl(host.s_addr) >> 24) != 127) {
      throw flags::UsageError("--stage " + config.stage +
                              " is not on loopback (127.0.0.0/8): add --allow-remote-stage to use it");
    }
  }
  return config;
}

std::string DaemonUsage() {
  DaemonConfig unused;
  flags::FlagParser parser;
  AddDaemonFlags(parser, unused);
  return "usage: microdex-device --domain N --stage sim|tcp:HOST:PORT [flags]\n"
         "  --check-config[=secrets-later]  check the flags, the object and the files named\n"
         "      (CYCLONEDDS_URI's too), join no domain\n" +
         parser.Help();
}

}  // namespace microdex::device
