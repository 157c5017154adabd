// `microdex watch`: streams the device's tracked object pose (the latest first), goal
// updates and the progress of executions through microdex-server, one line each (or
// one JSON object a line).
#include <iostream>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "client/cli_options.h"
#include "client/commands.h"
#include "client/device_calls.h"
#include "client/lib/remote_client.h"
#include "client/server_flags.h"

namespace microdex::cli {
namespace {

// How long `watch` waits for an event by default: the daemon sends its latest pose at
// once and then at its camera rate, so a silent stream means no daemon.
constexpr double kDefaultIdleTimeoutS = 10;

nlohmann::json EventJson(const v1::WatchEvent& event) {
  if (event.has_pose()) {
    const v1::TrackedPose& p = event.pose();
    return {{"pose", {{"x_um", p.x_um()}, {"y_um", p.y_um()}, {"theta_deg", p.theta_deg()},
                      {"tracking_ok", p.tracking_ok()}, {"score", p.score()}, {"frame", p.frame()},
                      {"stamp_ns", p.stamp_ns()}}}};
  }
  if (event.has_execution()) {
    const v1::ExecutionProgress& e = event.execution();
    return {{"execution", {{"execution_id", e.execution_id()}, {"step", e.step()}, {"steps", e.steps()},
                           {"t_s", e.t_s()}, {"planned_deg", e.planned_deg()},
                           {"tracked_deg", e.tracked_deg()}, {"tracked_dx_um", e.tracked_dx_um()},
                           {"tracked_dy_um", e.tracked_dy_um()}, {"final", e.final()}}}};
  }
  const v1::GoalUpdate& g = event.goal();
  return {{"goal", {{"goal_id", g.goal_id()}, {"state", GoalStateName(g.state())},
                    {"reason", g.reason()}, {"progress", g.progress()}}}};
}

std::string EventLine(const v1::WatchEvent& event) {
  if (event.has_pose()) {
    const v1::TrackedPose& p = event.pose();
    return "pose  frame " + std::to_string(p.frame()) + ": x " + fmt::format("{:.3f}", p.x_um()) + " um, y " +
           fmt::format("{:.3f}", p.y_um()) + " um, theta " + fmt::format("{:.3f}", p.theta_deg()) + " deg, " +
           (p.tracking_ok() ? "tracking" : "LOST") + ", score " + fmt::format("{:.3f}", p.score());
  }
  if (event.has_execution()) {
    const v1::ExecutionProgress& e = event.execution();
    return "exec  " + e.execution_id() + (e.final() ? " final" : "") + ": step " +
           std::to_string(e.step()) + " of " + std::to_string(e.steps()) + ", t " +
           fmt::format("{:.3f}", e.t_s()) + " s, planned " + fmt::format("{:.2f}", e.planned_deg()) +
           " deg, tracked " + fmt::format("{:.2f}", e.tracked_deg()) + " deg";
  }
  const v1::GoalUpdate& g = event.goal();
  return "goal  " + g.goal_id() + ": " + GoalStateName(g.state()) +
         (g.reason().empty() ? "" : " (" + g.reason() + ")");
}

}  // namespace

int RunWatchCommand(std::span<const std::string> args) {
  ServerFlags remote;
  std::optional<int> count;
  std::optional<double> idle_timeout_s;
  bool json = false, help = false;
  FlagParser parser;
  parser.AddString("server", &remote.server, "ADDR",
                   "microdex-server started with --device-domain (required)");
  parser.AddInt("count", &count, "N", "stop after N events [never]");
  parser.AddDouble("idle-timeout", &idle_timeout_s, "S",
                   "fail when no event comes for S seconds (no device running?) [" +
                       fmt::format("{:g}", kDefaultIdleTimeoutS) + "]");
  parser.AddBool("json", &json, "one JSON object a line");
  parser.AddString("token-file", &remote.token_file, "FILE", "bearer token for --server [$MICRODEX_TOKEN]");
  parser.AddString("ca-file", &remote.ca_file, "FILE", "CA certificate of a TLS --server");
  parser.AddBool("help", &help, "print this help");
  const std::vector<std::string> positional = parser.Parse(args);
  if (help) {
    std::cout << "usage: microdex watch --server ADDR [--count N] [--json]\n\nStreams the tracked "
                 "pose, goal updates and execution progress of the server's device.\nExits 8 "
                 "(device_error) when the server has no device or no event comes within "
                 "--idle-timeout.\n\nflags:\n"
              << parser.Help() << kExitStatusHelp;
    return kExitOk;
  }
  if (!positional.empty()) throw UsageError("unexpected argument '" + positional[0] + "'");
  if (!remote.server) throw UsageError("--server ADDR is required");
  if (count && *count < 1) throw UsageError("--count must be positive, got " + std::to_string(*count));
  const double idle_s = idle_timeout_s.value_or(kDefaultIdleTimeoutS);
  if (!(idle_s > 0)) throw UsageError("--idle-timeout must be positive, got " + fmt::format("{:g}", idle_s));
  const std::unique_ptr<client::RemoteClient> client = ConnectToServer(remote);
  int seen = 0;
  bool active = true;
  CallDevice(*remote.server, [&] {
    active = client->Watch(
        [&](const v1::WatchEvent& event) {
          std::cout << (json ? EventJson(event).dump() : EventLine(event)) << std::endl;
          return !count || ++seen < *count;
        },
        std::chrono::milliseconds(static_cast<long>(1000 * idle_s)));
  });
  if (!active) {
    throw ExitError(kExitDeviceError, "no event from the device of microdex-server at " + *remote.server +
                                          " for " + fmt::format("{:g}", idle_s) +
                                          " s: is microdex-device running on its --device-domain?");
  }
  return kExitOk;
}

}  // namespace microdex::cli
