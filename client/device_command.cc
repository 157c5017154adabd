// `microdex device info|home|reset`: the device behind microdex-server: who it is and
// what it holds; the fingers home; or a new scene on the simulated stage (the object
// placed at a given or random pose, optionally another object and hand). A command
// prints its final state and exits non-zero unless it succeeded.
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "client/cli_options.h"
#include "client/commands.h"
#include "client/lib/remote_client.h"
#include "planner/base/file_io.h"

namespace microdex::cli {
namespace {

struct DeviceOptions {
  std::optional<std::string> server, token_file, ca_file;
  std::optional<std::string> pose, object, config;
  std::optional<std::uint64_t> random;
  std::optional<double> link_timeout_ms;
  bool json = false;
  bool help = false;
};

constexpr const char* kUsage =
    "usage: microdex device info --server ADDR [--json]\n"
    "       microdex device home --server ADDR\n"
    "       microdex device reset --server ADDR [--pose X,Y,DEG | --random SEED] [--object SPEC]\n"
    "                             [--config FILE]\n\n"
    "info: the device's id, stage, object (name, content id), hand and calibration.\n"
    "home: the fingers move, free, to their homes. reset (simulated stage, fingers at home):\n"
    "the object is placed at the pose (stage frame, um and degrees), at a random pose near\n"
    "the hand's centre, or at the configuration's placement; the camera then localises it\n"
    "(an object out of its view ends the reset aborted); --object and --config\n"
    "change the object and the hand (the configuration applies over the object's defaults).\n\n"
    "flags:\n";

FlagParser MakeParser(DeviceOptions& o) {
  FlagParser p;
  p.AddString("server", &o.server, "ADDR", "microdex-server started with --device-domain (required)");
  p.AddString("pose", &o.pose, "X,Y,DEG", "reset: place the object here");
  p.AddInt("random", &o.random, "SEED", "reset: place the object at a random pose from SEED");
  p.AddString("object", &o.object, "SPEC", "reset: another object, builtin:NAME or an object file");
  p.AddString("config", &o.config, "FILE", "reset: configuration JSON over the object's defaults");
  p.AddDouble("link-timeout-ms", &o.link_timeout_ms, "X", "halt when the server is silent this long [device's]");
  p.AddString("token-file", &o.token_file, "FILE", "bearer token for --server [$MICRODEX_TOKEN]");
  p.AddString("ca-file", &o.ca_file, "FILE", "CA certificate of a TLS --server");
  p.AddBool("json", &o.json, "info: print the reply as JSON");
  p.AddBool("help", &o.help, "print this help");
  return p;
}

v1::Placement ParsePose(const std::string& text) {
  std::vector<double> values;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    values.push_back(flags::ParseNumberFlag("pose", text.substr(begin, comma - begin)));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  if (values.size() != 3) throw UsageError("--pose must be X,Y,DEG (three numbers), got '" + text + "'");
  v1::Placement pose;
  pose.set_x_um(values[0]);
  pose.set_y_um(values[1]);
  pose.set_theta_deg(values[2]);
  return pose;
}

v1::ResetSceneRequest MakeResetRequest(const DeviceOptions& o) {
  if (o.pose && o.random) throw UsageError("--pose and --random exclude each other");
  v1::ResetSceneRequest request;
  if (o.pose) *request.mutable_pose() = ParsePose(*o.pose);
  if (o.random) request.set_random_seed(*o.random);
  if (o.object) *request.mutable_object() = client::ObjectRefFor(*o.object);
  if (o.config) {
    request.set_config_json(ReadFile(*o.config, "--config file"));
  }
  if (o.link_timeout_ms) request.set_link_timeout_ms(*o.link_timeout_ms);
  return request;
}

nlohmann::json InfoJson(const v1::DeviceInfoReply& info) {
  nlohmann::json bases = nlohmann::json::array();
  for (const v1::FingerBase& b : info.bases()) {
    bases.push_back({{"home_um", {b.home_um().x_um(), b.home_um().y_um()}},
                     {"region_min_um", {b.region_min_um().x_um(), b.region_min_um().y_um()}},
                     {"region_max_um", {b.region_max_um().x_um(), b.region_max_um().y_um()}}});
  }
  return {{"device_id", info.device_id()},
          {"stage_driver", info.stage_driver()},
          {"software_version", info.software_version()},
          {"object_name", info.object_name()},
          {"object_id", info.object_id()},
          {"hand_digest", info.hand_digest()},
          {"finger_radius_um", info.finger_radius_um()},
          {"bases", bases},
          {"config", nlohmann::json::parse(info.config_json())},
          {"calibration_rms_px", info.calibration_rms_px()},
          {"calibrated_at_ns", info.calibrated_at_ns()}};
}

void PrintInfo(const v1::DeviceInfoReply& info, std::ostream& out) {
  out << "device    " << info.device_id() << " (stage " << info.stage_driver() << ", microdex "
      << info.software_version() << ")\n"
      << "object    " << info.object_name() << ", id " << info.object_id() << "\n"
      << "hand      " << info.bases_size() << " fingers of radius " << fmt::format("{:.3f}", info.finger_radius_um())
      << " um, digest " << info.hand_digest() << "\n";
  for (int f = 0; f < info.bases_size(); ++f) {
    const v1::FingerBase& b = info.bases(f);
    out << "  finger " << f << "  home (" << fmt::format("{:.3f}", b.home_um().x_um()) << ", "
        << fmt::format("{:.3f}", b.home_um().y_um()) << ") um, travel [" << fmt::format("{:.3f}", b.region_min_um().x_um())
        << ", " << fmt::format("{:.3f}", b.region_max_um().x_um()) << "] x [" << fmt::format("{:.3f}", b.region_min_um().y_um())
        << ", " << fmt::format("{:.3f}", b.region_max_um().y_um()) << "] um\n";
  }
  out << "camera    calibrated, RMS reprojection " << fmt::format("{:.3f}", info.calibration_rms_px()) << " px\n";
}

}  // namespace

int RunDeviceCommand(std::span<const std::string> args) {
  DeviceOptions o;
  const FlagParser parser = MakeParser(o);
  const std::vector<std::string> positional = parser.Parse(args);
  if (o.help) {
    std::cout << kUsage << parser.Help();
    return kExitOk;
  }
  if (positional.size() != 1 || (positional[0] != "info" && positional[0] != "home" && positional[0] != "reset")) {
    throw UsageError("microdex device takes one of: info, home, reset (see --help)");
  }
  if (!o.server) throw UsageError("--server ADDR is required");
  if (positional[0] == "info") {
    const client::RemoteClient remote(
        client::MakeConnectOptions(*o.server, o.token_file.value_or(""), o.ca_file.value_or("")));
    const v1::DeviceInfoReply info = remote.DeviceInfo();
    if (o.json) {
      std::cout << InfoJson(info).dump(2) << "\n";
    } else {
      PrintInfo(info, std::cout);
    }
    return kExitOk;
  }
  const bool home = positional[0] == "home";
  if (home && (o.pose || o.random || o.object || o.config)) {
    throw UsageError("--pose, --random, --object and --config are for 'microdex device reset'");
  }
  v1::HomeRequest home_request;
  if (home && o.link_timeout_ms) home_request.set_link_timeout_ms(*o.link_timeout_ms);
  const v1::ResetSceneRequest reset_request = home ? v1::ResetSceneRequest() : MakeResetRequest(o);
  const client::RemoteClient remote(
      client::MakeConnectOptions(*o.server, o.token_file.value_or(""), o.ca_file.value_or("")));
  const v1::GoalUpdate goal = home ? remote.Home(home_request) : remote.ResetScene(reset_request);
  std::cout << positional[0] << "  " << goal.goal_id() << ": "
            << v1::GoalState_Name(goal.state()).substr(std::string("GOAL_STATE_").size())
            << (goal.reason().empty() ? "" : " (" + goal.reason() + ")") << std::endl;
  return goal.state() == v1::GOAL_STATE_SUCCEEDED ? kExitOk : kExitFailure;
}

}  // namespace microdex::cli
