// `microdex execute`: plans a rotation on microdex-server and executes it on the
// device behind it (microdex-device over DDS), open or closed loop, printing the
// goals' states as they come and the tracked final rotation with its errors, and
// with --out writing the execution figure (planned against tracked, over time).
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "client/cli_options.h"
#include "client/commands.h"
#include "client/lib/remote_client.h"
#include "client/device_calls.h"
#include "client/object_setup.h"
#include "client/progress_bar.h"
#include "client/server_flags.h"
#include "planner/figures/execution_figure.h"
#include "planner/io/builtin_objects.h"
#include "planner/io/config_file.h"
#include "planner/search/start_spec.h"
#include "planner/trajectory/plan_geometry.h"
#include "proto/convert.h"

namespace microdex::cli {
namespace {

// The share of the progress bar that planning takes (the rest is execution).
constexpr double kPlanningShare = 0.2;

struct ExecuteOptions {
  std::optional<std::string> object;
  DrawingFlags drawing;
  std::optional<std::string> config;
  std::optional<double> step_um;
  std::optional<double> rotation_deg;
  std::string start = "best";
  std::string mode = "open";
  std::optional<double> speed_um_per_s;
  std::optional<double> link_timeout_ms;
  std::optional<std::string> out;
  bool json = false;
  ServerFlags remote;
  bool quiet = false;
  bool help = false;
};

FlagParser MakeParser(ExecuteOptions& o) {
  FlagParser p;
  p.AddString("server", &o.remote.server, "ADDR", "microdex-server started with --device-domain (required)");
  p.AddString("object", &o.object, "SPEC", "builtin:NAME or an object file [the device's object and hand]");
  AddDrawingFlags(p, o.drawing);
  p.AddString("config", &o.config, "FILE", "configuration JSON over the object's defaults [the device's]");
  p.AddDouble("step-um", &o.step_um, "X", "sampling step in um (overrides the config)");
  p.AddDouble("rotate", &o.rotation_deg, "DEG",
              "rotation from the measured start, CCW positive (as plan) [the built-in's, else 90]");
  p.AddString("start", &o.start, "SPEC", "best | random | random:SEED | finger:sample,... [best]");
  p.AddString("mode", &o.mode, "open|closed", "open loop (as planned) or closed loop [open]");
  p.AddDouble("speed-um-s", &o.speed_um_per_s, "X", "largest finger speed [100]");
  p.AddDouble("link-timeout-ms", &o.link_timeout_ms, "X", "halt when the server is silent this long [device's]");
  p.AddString("out", &o.out, "DIR",
              "also write the execution figure (OBJECT_MODE_loop_execution.svg, .png: rotation "
              "and position over time, planned and tracked) here");
  p.AddBool("json", &o.json, "print the result as JSON");
  p.AddString("token-file", &o.remote.token_file, "FILE", "bearer token for --server [$MICRODEX_TOKEN]");
  p.AddString("ca-file", &o.remote.ca_file, "FILE", "CA certificate of a TLS --server");
  AddQuietFlag(p, &o.quiet);
  p.AddBool("help", &o.help, "print this help");
  return p;
}

// The default rotation of a built-in object's name (the device reports names), else 90.
double DefaultRotationOf(const std::string& name) {
  try {
    return BuiltinDefaultRotationDeg(name);
  } catch (const std::invalid_argument&) {
    return 90.0;
  }
}

// The request and what the execution figure needs to plan the same trajectory: the
// object's name, shape and parameters.
struct ExecutionSetup {
  v1::ExecuteRequest request;
  std::string name;
  ObjectShape shape;
  ModelParams params;
};

ExecutionSetup MakeRequest(const ExecuteOptions& o, const client::RemoteClient& remote) {
  ExecutionSetup setup;
  v1::ObjectRef object;
  ModelParams& params = setup.params;
  double default_rotation_deg = 90.0;
  if (o.object) {
    ObjectSetup loaded = LoadObjectSetup(*o.object, o.config, o.step_um, o.drawing.Options());
    object = client::ObjectRefFor(*o.object, o.drawing.Options());
    params = loaded.params;
    setup.name = loaded.name;
    setup.shape = std::move(loaded.shape);
    if (o.object->starts_with(kBuiltinPrefix)) {
      default_rotation_deg = BuiltinDefaultRotationDeg(o.object->substr(kBuiltinPrefix.size()));
    }
  } else {
    // What the device holds: its object and its parameters (hand, radius), the
    // configuration file and the step over them.
    const v1::DeviceInfoReply device = remote.DeviceInfo();
    *object.mutable_shape() = device.object();
    setup.name = device.object_name();
    setup.shape = ShapeFromProto(device.object());
    params = ApplyConfigJson(device.config_json(), ModelParams{});
    if (o.config) params = ApplyConfigFile(*o.config, params);
    if (o.step_um) params.step_um = *o.step_um;
    ValidateParams(params);
    default_rotation_deg = DefaultRotationOf(device.object_name());
  }
  PlanRequest plan;
  plan.rotate_deg = o.rotation_deg.value_or(default_rotation_deg);
  plan.start = ParseStartSpec(o.start);
  v1::ExecuteRequest& request = setup.request;
  *request.mutable_plan() = client::PlanRequestMessage(object, params, plan);
  request.set_mode(o.mode == "open" ? v1::EXECUTION_MODE_OPEN_LOOP : v1::EXECUTION_MODE_CLOSED_LOOP);
  if (o.speed_um_per_s) request.set_finger_speed_um_per_s(*o.speed_um_per_s);
  if (o.link_timeout_ms) request.set_link_timeout_ms(*o.link_timeout_ms);
  return setup;
}

// The execution figure of `plan` executed as `setup` asked, with the `tracked` poses
// the server streamed, as OBJECT_MODE_loop_execution.svg and .png in `dir`: the planned
// series is the plan's trajectory at the request's finger speed, as the server built
// it (and as `plan --csv` writes it). Returns the paths written.
std::vector<std::string> WriteExecutionFigure(const ExecutionSetup& setup, Plan plan,
                                              std::vector<TimedPose> tracked, const v1::ExecuteResult& result,
                                              const std::string& mode, const std::string& dir) {
  const SampledContour sampled(Contour::Make(setup.shape), setup.params);
  const HandModel hand(setup.params.hand, setup.params.fingers, sampled.contour(),
                       setup.params.radius_um, setup.params.object_position_um);
  FillPlanGeometry(plan, sampled, hand);
  TrajectoryOptions speed;
  if (setup.request.has_finger_speed_um_per_s()) {
    speed.max_speed_um_per_s = setup.request.finger_speed_um_per_s();
  }
  const ExecutionTrace trace{PlannedPoses(BuildTrajectory(plan, sampled, hand, speed)), std::move(tracked)};
  const Figure figure =
      ExecutionFigure(trace, ExecutionTitle(setup.name, result.requested_deg(), mode + " loop",
                                            result.planned_reached_deg(), result.tracked_final_deg()));
  std::filesystem::create_directories(dir);
  const std::string stem =
      (std::filesystem::path(dir) / (FileStem(setup.name) + "_" + mode + "_loop_execution")).string();
  std::vector<std::string> written;
  for (const char* extension : {".svg", ".png"}) {
    WriteFigure(figure, stem + extension);
    written.push_back(stem + extension);
  }
  return written;
}

nlohmann::json ResultJson(const v1::ExecuteResult& r, const std::string& mode) {
  return {{"completed", r.completed()},
          {"reason", r.reason()},
          {"mode", mode},
          {"requested_deg", r.requested_deg()},
          {"planned_reached_deg", r.planned_reached_deg()},
          {"tracked_final_deg", r.tracked_final_deg()},
          {"error_vs_planned_percent", r.error_vs_planned_percent()},
          {"error_vs_requested_percent", r.error_vs_requested_percent()},
          {"goals", r.goals()},
          {"tracking_lost", r.tracking_lost()},
          {"seconds", r.seconds()},
          {"start",
           {{"x_um", r.start_pose().x_um()},
            {"y_um", r.start_pose().y_um()},
            {"theta_deg", r.start_pose().theta_deg()},
            {"placed_rotation_deg", r.start_placed_rotation_deg()},
            {"symmetry", r.start_symmetry()}}}};
}

void PrintResult(const v1::ExecuteResult& r, const std::string& mode, std::ostream& out) {
  if (!r.start_symmetry().empty()) {
    out << "start     measured at (" << fmt::format("{:.3f}, {:.3f}", r.start_pose().x_um(), r.start_pose().y_um())
      << ") um, " << fmt::format("{:.2f}", r.start_pose().theta_deg()) << " deg (outline symmetry: "
      << r.start_symmetry() << "); planned for the object turned by "
      << fmt::format("{:.1f}", r.start_placed_rotation_deg()) << " deg\n";
  }
  out << "rotation  requested " << fmt::format("{:.2f}", r.requested_deg()) << " deg, planned reached "
      << fmt::format("{:.2f}", r.planned_reached_deg()) << " deg\n"
      << "executed  " << mode << " loop, " << r.goals() << " goal(s), "
      << fmt::format("{:.2f}", r.seconds()) << " s: "
      << (r.completed() ? std::string("completed") : "not completed: " + r.reason()) << "\n"
      << "tracked   final rotation " << fmt::format("{:.2f}", r.tracked_final_deg()) << " deg"
      << (r.tracking_lost() ? " (the tracker lost the object in some frames: try a lower --speed-um-s)" : "")
      << "\n"
      << "error     " << fmt::format("{:.2f}", r.error_vs_planned_percent())
      << " % vs the planned reached rotation, " << fmt::format("{:.2f}", r.error_vs_requested_percent())
      << " % vs the requested one\n";
}

}  // namespace

int RunExecuteCommand(std::span<const std::string> args) {
  ExecuteOptions o;
  const FlagParser parser = MakeParser(o);
  const std::vector<std::string> positional = parser.Parse(args);
  if (o.help) {
    std::cout << "usage: microdex execute --server ADDR [flags]\n\nPlans on the server and executes "
                 "the plan on its device (microdex-device), printing the tracked result.\n"
                 "The plan starts where the device's camera measures the object (its position and "
                 "rotation, modulo the outline's symmetry); --rotate turns it from there.\n"
                 "Exits 0 when the execution completed; 3, 4 or 5 when no plan was found (as plan); "
                 "8 (device_error) when the server has no device or the execution did not "
                 "complete.\n\nflags:\n"
              << parser.Help() << kExitStatusHelp;
    return kExitOk;
  }
  if (!positional.empty()) throw UsageError("unexpected argument '" + positional[0] + "'");
  if (!o.remote.server) throw UsageError("--server ADDR is required");
  if (o.mode != "open" && o.mode != "closed") {
    throw UsageError("--mode must be 'open' or 'closed', got '" + o.mode + "'");
  }
  const std::unique_ptr<client::RemoteClient> remote = ConnectToServer(o.remote);
  ExecutionSetup setup;  // asks the device for its object unless --object is given
  CallDevice(*o.remote.server, [&] { setup = MakeRequest(o, *remote); });
  const bool json = o.json;
  v1::ExecuteResult result;
  Plan plan;
  PlanStatus plan_status = PlanStatus::kFound;
  std::vector<TimedPose> tracked;
  {
    // Planning (the maps' progress) fills the first fifth of the bar, the waypoints the rest.
    ProgressBar bar("executing", ProgressWanted(o.quiet));
    CallDevice(*o.remote.server, [&] {
      result = remote->Execute(setup.request, [&](const v1::ExecuteEvent& event) {
        if (event.has_plan()) {
          plan = PlanFromProto(event.plan().plan());
          plan_status = plan.status;
        }
        if (event.has_execution()) {
          const v1::ExecutionProgress& p = event.execution();
          tracked.push_back({p.t_s(), p.tracked_deg(), {p.tracked_dx_um(), p.tracked_dy_um()}});
        }
        if (event.has_progress()) bar.Update(kPlanningShare * event.progress().fraction_done());
        if (event.has_feedback() && event.feedback().waypoint_count() > 0) {
          const v1::ExecuteFeedback& f = event.feedback();
          bar.Update(kPlanningShare + (1 - kPlanningShare) * f.waypoint_index() / f.waypoint_count());
        }
        if (json || !event.has_goal()) return;
        const v1::GoalUpdate& goal = event.goal();
        bar.WriteLine(std::cout, "goal      " + goal.goal_id() + ": " + GoalStateName(goal.state()) +
                                     (goal.reason().empty() ? "" : " (" + goal.reason() + ")"));
      });
    });
  }
  std::vector<std::string> written;
  if (o.out && plan_status == PlanStatus::kFound && !tracked.empty()) {
    written = WriteExecutionFigure(setup, std::move(plan), std::move(tracked), result, o.mode, *o.out);
  }
  if (json) {
    nlohmann::json out = ResultJson(result, o.mode);
    if (o.out) out["files"] = written;
    std::cout << out.dump(2) << "\n";
  } else {
    PrintResult(result, o.mode, std::cout);
    for (const std::string& path : written) std::cout << "figure    " << path << "\n";
  }
  if (plan_status != PlanStatus::kFound) return ExitCodeFor(plan_status);
  return result.completed() ? kExitOk : kExitDeviceError;
}

}  // namespace microdex::cli
