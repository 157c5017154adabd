// `microdex watch`: streams the device's tracked object pose (the latest first) and
// goal updates through microdex-server, one line each (or one JSON object a line).
#include <iostream>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "client/cli_options.h"
#include "client/commands.h"
#include "client/lib/remote_client.h"

namespace microdex::cli {
namespace {

nlohmann::json EventJson(const v1::WatchEvent& event) {
  if (event.has_pose()) {
    const v1::TrackedPose& p = event.pose();
    return {{"pose", {{"x_um", p.x_um()}, {"y_um", p.y_um()}, {"theta_deg", p.theta_deg()},
                      {"tracking_ok", p.tracking_ok()}, {"score", p.score()}, {"frame", p.frame()},
                      {"stamp_ns", p.stamp_ns()}}}};
  }
  const v1::GoalUpdate& g = event.goal();
  return {{"goal", {{"goal_id", g.goal_id()}, {"state", v1::GoalState_Name(g.state())},
                    {"reason", g.reason()}, {"progress", g.progress()}}}};
}

std::string EventLine(const v1::WatchEvent& event) {
  if (event.has_pose()) {
    const v1::TrackedPose& p = event.pose();
    return "pose  frame " + std::to_string(p.frame()) + ": x " + Format("%.3f", p.x_um()) + " um, y " +
           Format("%.3f", p.y_um()) + " um, theta " + Format("%.3f", p.theta_deg()) + " deg, " +
           (p.tracking_ok() ? "tracking" : "LOST") + ", score " + Format("%.3f", p.score());
  }
  const v1::GoalUpdate& g = event.goal();
  return "goal  " + g.goal_id() + ": " + v1::GoalState_Name(g.state()) +
         (g.reason().empty() ? "" : " (" + g.reason() + ")");
}

}  // namespace

int RunWatchCommand(std::span<const std::string> args) {
  std::optional<std::string> server, token_file, ca_file;
  std::optional<int> count;
  bool json = false, help = false;
  FlagParser parser;
  parser.AddString("server", &server, "ADDR", "microdex-server started with --device-domain (required)");
  parser.AddInt("count", &count, "N", "stop after N events [never]");
  parser.AddBool("json", &json, "one JSON object a line");
  parser.AddString("token-file", &token_file, "FILE", "bearer token for --server [$MICRODEX_TOKEN]");
  parser.AddString("ca-file", &ca_file, "FILE", "CA certificate of a TLS --server");
  parser.AddBool("help", &help, "print this help");
  const std::vector<std::string> positional = parser.Parse(args);
  if (help) {
    std::cout << "usage: microdex watch --server ADDR [--count N] [--json]\n\nStreams the tracked "
                 "pose and goal updates of the server's device.\n\nflags:\n"
              << parser.Help();
    return kExitOk;
  }
  if (!positional.empty()) throw UsageError("unexpected argument '" + positional[0] + "'");
  if (!server) throw UsageError("--server ADDR is required");
  if (count && *count < 1) throw UsageError("--count must be positive, got " + std::to_string(*count));
  const client::RemoteClient remote(
      client::MakeConnectOptions(*server, token_file.value_or(""), ca_file.value_or("")));
  int seen = 0;
  remote.Watch([&](const v1::WatchEvent& event) {
    std::cout << (json ? EventJson(event).dump() : EventLine(event)) << std::endl;
    return !count || ++seen < *count;
  });
  return kExitOk;
}

}  // namespace microdex::cli
