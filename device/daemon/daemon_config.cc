#include "device/daemon/daemon_config.h"

#include <vector>

#include "flags/flag_parser.h"

namespace microdex::device {
namespace {

using flags::NonNegative;
using flags::Positive;

// Every flag of microdex-device, each writing into `c`.
void AddDaemonFlags(flags::FlagParser& p, DaemonConfig& c) {
  p.AddInt("domain", &c.domain_id, "N", "DDS domain id, 0..230 (required)", flags::InRange(0, 230));
  p.AddCustom("stage", "KIND", "stage driver: sim (the simulated stage) [sim]", [&c](const std::string& v) {
    if (v != "sim") throw flags::UsageError("--stage must be 'sim', got '" + v + "'");
    c.stage = v;
  });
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
  p.AddString("config", &c.config_file, "FILE", "configuration JSON over the object's defaults (hand, radius)");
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
}

}  // namespace

DaemonConfig ParseDaemonArgs(std::span<const std::string> args) {
  DaemonConfig config;
  flags::FlagParser parser;
  AddDaemonFlags(parser, config);
  const std::vector<std::string> positional = parser.Parse(args);
  if (!positional.empty()) throw flags::UsageError("unexpected argument '" + positional[0] + "'");
  if (config.domain_id < 0) throw flags::UsageError("--domain N is required");
  return config;
}

std::string DaemonUsage() {
  DaemonConfig unused;
  flags::FlagParser parser;
  AddDaemonFlags(parser, unused);
  return "usage: microdex-device --domain N --stage sim [flags]\n"
         "  --check-config[=secrets-later]  check the flags, the object and the files named\n"
         "      (CYCLONEDDS_URI's too), join no domain\n" +
         parser.Help();
}

}  // namespace microdex::device
