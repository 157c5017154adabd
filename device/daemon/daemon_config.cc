#include "device/daemon/daemon_config.h"

#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

#include "planner/io/flag_value.h"

namespace microdex::device {
namespace {

struct Flag {
  std::string name;
  std::string value_name;  // empty: a flag without a value
  std::string help;
  std::function<void(DaemonConfig&, const std::string&)> set;
};

double Positive(const std::string& flag, const std::string& text) {
  const double value = ParseNumberFlag(flag, text);
  if (!(value > 0)) throw std::invalid_argument("--" + flag + " must be positive, got " + text);
  return value;
}

double NonNegative(const std::string& flag, const std::string& text) {
  const double value = ParseNumberFlag(flag, text);
  if (value < 0) throw std::invalid_argument("--" + flag + " must not be negative, got " + text);
  return value;
}

const std::vector<Flag>& Flags() {
  static const std::vector<Flag> flags = {
      {"domain", "N", "DDS domain id, 0..230 (required)",
       [](DaemonConfig& c, const std::string& v) { c.domain_id = static_cast<int>(ParseIntegerFlag("domain", v)); }},
      {"stage", "KIND", "stage driver: sim (the simulated stage) [sim]",
       [](DaemonConfig& c, const std::string& v) {
         if (v != "sim") throw std::invalid_argument("--stage must be 'sim', got '" + v + "'");
         c.stage = v;
       }},
      {"rate-hz", "X", "control loop rate [200]",
       [](DaemonConfig& c, const std::string& v) { c.rate_hz = Positive("rate-hz", v); }},
      {"camera-hz", "X", "camera frames tracked per second [10]",
       [](DaemonConfig& c, const std::string& v) { c.camera_hz = Positive("camera-hz", v); }},
      {"link-timeout-ms", "X", "halt a goal whose executor is silent this long [500]",
       [](DaemonConfig& c, const std::string& v) { c.link_timeout_ms = Positive("link-timeout-ms", v); }},
      {"feedback-hz", "X", "feedback and stage state rate [20]",
       [](DaemonConfig& c, const std::string& v) { c.feedback_hz = Positive("feedback-hz", v); }},
      {"object", "SPEC", "builtin:NAME or an object file [builtin:arbitrary]",
       [](DaemonConfig& c, const std::string& v) { c.object = v; }},
      {"config", "FILE", "configuration JSON over the object's defaults (hand, radius)",
       [](DaemonConfig& c, const std::string& v) { c.config_file = v; }},
      {"max-speed-um-s", "X", "the stage's speed limit [1000]",
       [](DaemonConfig& c, const std::string& v) { c.max_speed_um_per_s = Positive("max-speed-um-s", v); }},
      {"start-tolerance-um", "X", "largest distance of a goal's first waypoint from the fingers [5]",
       [](DaemonConfig& c, const std::string& v) { c.start_tolerance_um = NonNegative("start-tolerance-um", v); }},
      {"radius-scale", "X", "true finger radius over the planned one [1.02]",
       [](DaemonConfig& c, const std::string& v) { c.errors.finger_radius_scale = Positive("radius-scale", v); }},
      {"calibration-scale-error", "X", "stage-to-world scale error [0.005]",
       [](DaemonConfig& c, const std::string& v) { c.errors.calibration_scale_error = ParseNumberFlag("calibration-scale-error", v); }},
      {"calibration-rotation-deg", "X", "stage-to-world rotation error [0.2]",
       [](DaemonConfig& c, const std::string& v) { c.errors.calibration_rotation_deg = ParseNumberFlag("calibration-rotation-deg", v); }},
      {"repeatability", "X", "actuator repeatability, fraction of the radius [0.003]",
       [](DaemonConfig& c, const std::string& v) {
         c.errors.repeatability_fraction_of_radius = NonNegative("repeatability", v);
       }},
      {"no-errors", "", "simulate without any error source",
       [](DaemonConfig& c, const std::string&) { c.errors = SimulationErrors::None(); }},
      {"seed", "N", "seed of the simulation's noise [1]",
       [](DaemonConfig& c, const std::string& v) { c.errors.seed = static_cast<std::uint64_t>(ParseIntegerFlag("seed", v)); }},
      {"ready-file", "FILE", "written once serving: 'domain=N'",
       [](DaemonConfig& c, const std::string& v) { c.ready_file = v; }},
      {"device-id", "NAME", "the device's name in its device info [microdex-device]",
       [](DaemonConfig& c, const std::string& v) {
         if (v.empty()) throw std::invalid_argument("--device-id must not be empty");
         c.device_id = v;
       }},
  };
  return flags;
}

}  // namespace

DaemonConfig ParseDaemonArgs(std::span<const std::string> args) {
  DaemonConfig config;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.rfind("--", 0) != 0) throw std::invalid_argument("unexpected argument '" + arg + "'");
    std::string name = arg.substr(2), value;
    bool has_value = false;
    if (const size_t eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name.resize(eq);
      has_value = true;
    }
    const Flag* flag = nullptr;
    for (const Flag& f : Flags()) flag = f.name == name ? &f : flag;
    if (flag == nullptr) throw std::invalid_argument("unknown flag '--" + name + "' (see --help)");
    if (!flag->value_name.empty() && !has_value) {
      if (i + 1 >= args.size()) throw std::invalid_argument("--" + name + " needs a value");
      value = args[++i];
    }
    flag->set(config, value);
  }
  if (config.domain_id < 0) throw std::invalid_argument("--domain N is required");
  return config;
}

std::string DaemonUsage() {
  std::string out =
      "usage: microdex-device --domain N --stage sim [flags]\n"
      "  --check-config[=secrets-later]  check the flags, the object and the files named\n"
      "      (CYCLONEDDS_URI's too), join no domain\n";
  for (const Flag& f : Flags()) {
    out += "  --" + f.name + (f.value_name.empty() ? "" : " " + f.value_name) + "  " + f.help + "\n";
  }
  return out;
}

}  // namespace microdex::device
