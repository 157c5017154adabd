// Cross-process tests of the device side (issue 6, done-when): real microdex-device,
// microdex-server (--device-domain) and microdex processes over real Cyclone DDS on
// loopback (deploy/dds/cyclonedds-loopback.xml), each test in a DDS domain of its
// own. The test itself joins the domain through the project's DDS wrapper to send raw
// goals and to watch goal status and stage state as any DDS participant would.
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "client/lib/remote_client.h"
#include "device/dds/participant.h"
#include "planner/io/builtin_objects.h"
#include "planner/io/config_file.h"
#include "tests/integration/cli_process.h"
#include "tests/integration/device_process.h"
#include "tests/integration/execute_refusal.h"
#include "tests/integration/server_process.h"
#include "tests/integration/wait_until.h"

namespace microdex {
namespace {

using namespace std::chrono_literals;
using testing::DeviceProcess;
using testing::StageSimProcess;
using testing::ServerProcess;
using testing::TempDir;

// The test's own participant: a raw executor and observer of the device.
class Probe {
 public:
  explicit Probe(int domain_id)
      : participant_(domain_id),
        goals_(participant_.MakeWriter(dds::kGoalTopic)),
        beats_(participant_.MakeWriter(dds::kHeartbeatTopic)),
        status_(participant_.MakeReader(dds::kGoalStatusTopic)),
        stage_(participant_.MakeReader(dds::kStageStateTopic)) {}
  ~Probe() { StopBeating(); }

  // Waits until the daemon's goal reader and status writer are matched.
  void WaitForDevice() {
    ASSERT_TRUE(goals_.WaitForReaders(1, 10s));
    ASSERT_TRUE(status_.WaitForWriters(1, 10s));
  }

  void Send(const std::string& goal_id, device::Trajectory trajectory, const std::string& object_id = "",
            const std::string& hand_digest = "") {
    goals_.Write({goal_id, "probe", 0.0, std::move(trajectory), object_id, hand_digest});
  }

  // The first status of `goal_id` in `state` (or a terminal one), within `timeout` (Scaled).
  std::optional<dds::GoalStatus> WaitStatus(const std::string& goal_id, dds::GoalState state,
                                            std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + testing::Scaled(timeout);
    while (std::chrono::steady_clock::now() < end) {
      for (const dds::GoalStatus& s : status_.WaitAndTake(50ms)) {
        if (s.goal_id == goal_id && (s.state == state || dds::IsTerminal(s.state))) return s;
      }
    }
    return std::nullopt;
  }
  // Every status received so far.
  std::vector<dds::GoalStatus> TakeStatuses() { return status_.Take(); }

  // Measured finger centres from a stage state published after this call.
  std::vector<Vec2> FreshPositions() {
    stage_.Take();
    const auto end = std::chrono::steady_clock::now() + testing::Scaled(5s);
    while (std::chrono::steady_clock::now() < end) {
      std::vector<dds::StageState> states = stage_.WaitAndTake(50ms);
      if (states.empty()) continue;
      std::vector<Vec2> positions;
      for (const device::FingerTarget& f : states.back().fingers) positions.push_back(f.position_um);
      last_halt_reason_ = states.back().halt_reason;
      return positions;
    }
    ADD_FAILURE() << "no stage state within 5 s";
    return {};
  }
  const std::string& last_halt_reason() const { return last_halt_reason_; }

  // Beats the heartbeat of executor "probe" every 50 ms until StopBeating.
  void StartBeating() {
    beating_ = true;
    beater_ = std::thread([this] {
      while (beating_) {
        beats_.Write({"probe", dds::NowNs()});
        std::this_thread::sleep_for(50ms);
      }
    });
  }
  void StopBeating() {
    beating_ = false;
    if (beater_.joinable()) beater_.join();
  }

 private:
  dds::Participant participant_;
  dds::Writer<dds::TrajectoryGoal> goals_;
  dds::Writer<dds::ExecutorHeartbeat> beats_;
  dds::Reader<dds::GoalStatus> status_;
  dds::Reader<dds::StageState> stage_;
  std::string last_halt_reason_;
  std::atomic<bool> beating_{false};
  std::thread beater_;
};

double MaxDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) d = std::max(d, Norm(a[i] - b[i]));
  return d;
}

// A trajectory that holds the fingers at `from`, then moves finger 0 by `offset` over
// `seconds` (all fingers free).
device::Trajectory Move(const std::vector<Vec2>& from, Vec2 offset, double seconds) {
  device::Waypoint start{0.0, {}}, end{seconds, {}};
  for (size_t f = 0; f < from.size(); ++f) {
    start.fingers.push_back({from[f], false});
    end.fingers.push_back({f == 0 ? from[f] + offset : from[f], false});
  }
  return {start, end};
}

// Joins the device through `probe`, beats its heartbeat and starts goal "long": finger
// 0 moves 20 um over 4 s (5 um/s). The fingers' start, once the goal executes.
std::vector<Vec2> StartLongMove(Probe& probe) {
  probe.WaitForDevice();
  probe.StartBeating();
  std::vector<Vec2> start = probe.FreshPositions();
  probe.Send("long", Move(start, {0.0, 20.0}, 4.0));
  EXPECT_TRUE(probe.WaitStatus("long", dds::GoalState::kExecuting, 5s).has_value());
  return start;
}

class DeviceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::UseLoopbackDds();
    domain_ = testing::FreshDomainId();
  }
  std::vector<std::string> ServerArgs() const { return {"--device-domain", std::to_string(domain_)}; }
  static v1::ExecuteRequest Request(v1::ExecutionMode mode, double speed_um_per_s) {
    v1::ExecuteRequest request;
    v1::PlanRequest& plan = *request.mutable_plan();
    plan.mutable_object()->set_builtin("arbitrary");
    plan.set_rotation_deg(BuiltinDefaultRotationDeg("arbitrary"));
    request.set_mode(mode);
    request.set_finger_speed_um_per_s(speed_um_per_s);
    return request;
  }

  TempDir dir_;
  int domain_ = 0;
};

// The execution tests that run on every stage driver: the simulated stage ("sim") and
// the TCP driver against the controller simulator ("tcp").
class DeviceOnDriverTest : public DeviceTest, public ::testing::WithParamInterface<const char*> {
 protected:
  // A daemon with `args` on the parameter's driver. For "tcp", a controller simulator
  // of its own with `stage_args` (the fingers of the default hand, from their homes)
  // and the daemon's --stage naming it.
  std::unique_ptr<DeviceProcess> StartDevice(std::vector<std::string> args,
                                             std::vector<std::string> stage_args = {}) {
    if (std::string(GetParam()) == "tcp") {
      stages_.push_back(std::make_unique<StageSimProcess>(dir_.path(), std::move(stage_args)));
      args.insert(args.end(), {"--stage", stages_.back()->stage()});
    }
    return std::make_unique<DeviceProcess>(dir_.path(), domain_, std::move(args));
  }

  std::vector<std::unique_ptr<StageSimProcess>> stages_;
};

INSTANTIATE_TEST_SUITE_P(Drivers, DeviceOnDriverTest, ::testing::Values("sim", "tcp"),
                         [](const ::testing::TestParamInfo<const char*>& info) { return std::string(info.param); });

// Verifies the whole chain with no error source: the client plans on the server, the
// server executes the plan on the device over DDS, and the rotation the camera
// tracks at the end is the planned one (the synthetic scene's ground truth), within
// the tracker's accuracy (ECC on 1024 x 1024 frames, well under a degree).
TEST_P(DeviceOnDriverTest, ExecutesPlanAndReportsTheTrackedRotationWithoutErrorSources) {
  const std::unique_ptr<DeviceProcess> device = StartDevice({"--no-errors"});
  ServerProcess server(dir_.path() / "cache", ServerArgs());
  const testing::CliRun run = testing::RunCli(
      dir_.path(), {"execute", "--server", server.address(), "--speed-um-s", "150", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err << server.Log() << device->Log();
  const std::string& output = run.out;
  const nlohmann::json result = nlohmann::json::parse(output);
  EXPECT_TRUE(result["completed"].get<bool>()) << output;
  EXPECT_FALSE(result["tracking_lost"].get<bool>()) << output;
  const double planned = result["planned_reached_deg"].get<double>();
  EXPECT_NEAR(planned, 132.0, 12.0);  // within half a rotation step of the request
  EXPECT_NEAR(result["tracked_final_deg"].get<double>(), planned, 1.0) << output << device->Log();
  std::cout << GetParam() << " stage: execution " << result["seconds"].get<double>() << " s\n";
}

// Verifies the execution's progress events, on the Execute stream and on a Watch
// stream of another client: both get the same events of one execution, in time order,
// while the plan runs; the last one (`final`) carries the rotation that the result
// reports as tracked, and the planned rotation at the trajectory's end is the plan's
// reached rotation (goal index times the rotation step, computed by the planner, not
// by the trajectory that the events sample).
TEST_F(DeviceTest, ExecutionProgressReachesTheCallerAndEveryWatcher) {
  DeviceProcess device(dir_.path(), domain_, {"--no-errors"});
  ServerProcess server(dir_.path() / "cache", ServerArgs());
  const client::RemoteClient watcher(server.connect());
  std::vector<v1::ExecutionProgress> watched;
  std::atomic<bool> watching{false};
  auto watch = std::async(std::launch::async, [&] {
    watcher.Watch([&](const v1::WatchEvent& event) {
      watching = true;
      if (event.has_execution()) watched.push_back(event.execution());
      return !(event.has_execution() && event.execution().final());
    }, 300s);
  });
  ASSERT_TRUE(testing::WaitUntil([&] { return watching.load(); }, 60s)) << server.Log();

  const client::RemoteClient remote(server.connect());
  std::vector<v1::ExecutionProgress> executed;
  int plan_steps = 0;
  const v1::ExecuteResult result =
      remote.Execute(Request(v1::EXECUTION_MODE_OPEN_LOOP, 150), [&](const v1::ExecuteEvent& event) {
        if (event.has_plan()) plan_steps = event.plan().plan().steps_size();
        if (event.has_execution()) executed.push_back(event.execution());
      });
  ASSERT_TRUE(result.completed()) << result.reason() << server.Log() << device.Log();
  ASSERT_EQ(watch.wait_for(testing::Scaled(60s)), std::future_status::ready) << server.Log();
  watch.get();

  ASSERT_GE(executed.size(), 5u);
  const v1::ExecutionProgress& last = executed.back();
  EXPECT_TRUE(last.final());
  EXPECT_EQ(last.tracked_deg(), result.tracked_final_deg());
  EXPECT_NEAR(last.planned_deg(), result.planned_reached_deg(), 1e-6);
  double most_tracked = 0;
  for (size_t i = 0; i < executed.size(); ++i) {
    const v1::ExecutionProgress& e = executed[i];
    EXPECT_EQ(e.execution_id(), last.execution_id());
    EXPECT_EQ(e.steps(), plan_steps);
    EXPECT_TRUE(e.step() >= 0 && e.step() < plan_steps) << e.step();
    EXPECT_GE(e.t_s(), 0.0);
    if (i > 0) EXPECT_GE(e.t_s(), executed[i - 1].t_s());
    EXPECT_EQ(e.final(), i + 1 == executed.size());
    most_tracked = std::max(most_tracked, std::abs(e.tracked_deg()));
  }
  EXPECT_GT(most_tracked, 0.5 * std::abs(result.planned_reached_deg()));
  // The watcher got the same events (the Watch stream queues each, none replaced).
  ASSERT_EQ(watched.size(), executed.size());
  for (size_t i = 0; i < executed.size(); ++i) {
    EXPECT_EQ(watched[i].SerializeAsString(), executed[i].SerializeAsString()) << "event " << i;
  }
}

// Verifies open loop with the default error sources (true radius 2 % off, calibration
// scale 0.5 % and 0.2 degrees, repeatability 0.3 % of r): the execution completes
// and drifts from the plan by a few percent at most (the paper's 1.79 % for the same
// kind of errors; 5 % bounds the sum of the radius and scale errors with margin),
// then closed loop corrects between steps to within 1 % of the requested rotation (it
// shortens the plan's last roll, which overshoots 132 to 137.4 degrees).
TEST_P(DeviceOnDriverTest, DefaultErrorSourcesDriftOpenLoopAndClosedLoopCorrects) {
  // The controller simulator's landing error is the daemon's default repeatability.
  const std::vector<std::string> stage_args = {
      "--repeatability-um", std::to_string(0.003 * DefaultParamsFor("builtin:arbitrary").radius_um)};
  std::unique_ptr<DeviceProcess> open_device = StartDevice({}, stage_args);
  ServerProcess server(dir_.path() / "cache", ServerArgs());
  const client::RemoteClient remote(server.connect());
  int poses = 0;
  v1::GoalState last_state = v1::GOAL_STATE_UNSPECIFIED;
  const v1::ExecuteResult open = remote.Execute(Request(v1::EXECUTION_MODE_OPEN_LOOP, 150),
                                                [&](const v1::ExecuteEvent& e) {
                                                  poses += e.has_pose();
                                                  if (e.has_goal()) last_state = e.goal().state();
                                                });
  ASSERT_TRUE(open.completed()) << open.reason() << open_device->Log();
  EXPECT_EQ(open.goals(), 1);
  EXPECT_EQ(last_state, v1::GOAL_STATE_SUCCEEDED);
  EXPECT_GT(poses, 0);
  EXPECT_FALSE(open.tracking_lost());
  EXPECT_LT(open.error_vs_planned_percent(), 5.0) << open.tracked_final_deg();
  open_device->Stop(SIGTERM);

  // A fresh stage, object at its start.
  const std::unique_ptr<DeviceProcess> closed_device = StartDevice({}, stage_args);
  const v1::ExecuteResult closed = remote.Execute(Request(v1::EXECUTION_MODE_CLOSED_LOOP, 150), nullptr);
  ASSERT_TRUE(closed.completed()) << closed.reason() << closed_device->Log();
  EXPECT_GT(closed.goals(), 2);
  EXPECT_LT(closed.error_vs_requested_percent(), 1.0) << closed.tracked_final_deg();
}

// Verifies that a trajectory outside the travel and one above the speed limit are
// refused before any motion, with the reason, and that the fingers stay put.
TEST_P(DeviceOnDriverTest, RefusesBadTrajectoriesWithTheReasonAndNothingMoves) {
  // On tcp the limits are the controller's.
  const std::unique_ptr<DeviceProcess> device =
      StartDevice({"--max-speed-um-s", "200"}, {"--max-speed-um-s", "200"});
  Probe probe(domain_);
  probe.WaitForDevice();
  const std::vector<Vec2> before = probe.FreshPositions();
  ASSERT_FALSE(before.empty());

  probe.Send("outside", Move(before, {5000.0, 0.0}, 100.0));
  const std::optional<dds::GoalStatus> outside = probe.WaitStatus("outside", dds::GoalState::kRejected, 5s);
  ASSERT_TRUE(outside.has_value());
  EXPECT_EQ(outside->state, dds::GoalState::kRejected);
  EXPECT_NE(outside->reason.find("is outside its travel"), std::string::npos) << outside->reason;

  probe.Send("fast", Move(before, {10.0, 0.0}, 0.01));  // 1000 um/s against 200
  const std::optional<dds::GoalStatus> fast = probe.WaitStatus("fast", dds::GoalState::kRejected, 5s);
  ASSERT_TRUE(fast.has_value());
  EXPECT_EQ(fast->state, dds::GoalState::kRejected);
  EXPECT_NE(fast->reason.find("above the limit of 200.000 um/s"), std::string::npos) << fast->reason;

  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(MaxDistance(probe.FreshPositions(), before), 0.0);
}

// Verifies the findings "--speed-um-s 1e-9 is accepted for a goal of 3.3e11 s",
// "--link-timeout-ms 1e12 overflows the heartbeat interval", "Execute mode 7 is
// accepted" and "execute --rotate 3 plans 0 steps and prints error inf %": each is
// refused with the value before the server waits for a device (none runs here).
TEST_F(DeviceTest, RefusesExecutionsOutsideTheirBoundsNamingTheValue) {
  ServerProcess server(dir_.path() / "cache", ServerArgs());
  const client::RemoteClient remote(server.connect());
  v1::ExecuteRequest slow = Request(v1::EXECUTION_MODE_OPEN_LOOP, 1e-9);
  v1::ExecuteRequest long_link = Request(v1::EXECUTION_MODE_OPEN_LOOP, 150);
  long_link.set_link_timeout_ms(1e12);
  v1::ExecuteRequest bad_mode = Request(static_cast<v1::ExecutionMode>(7), 150);
  v1::ExecuteRequest tiny = Request(v1::EXECUTION_MODE_OPEN_LOOP, 150);
  tiny.mutable_plan()->set_rotation_deg(3);
  for (const auto& [request, expected] : std::vector<std::pair<v1::ExecuteRequest, std::string>>{
           {slow, "finger_speed_um_per_s must be in 0.1..10000, got 1e-09"},
           {long_link, "link_timeout_ms must be in 10..60000, got 1e+12"},
           {bad_mode, "mode must be open loop (0) or closed loop (1), got 7"},
           {tiny, "the requested rotation of 3 deg rounds to 0 rotation steps"}}) {
    try {
      remote.Execute(request, nullptr);
      ADD_FAILURE() << "accepted: " << expected;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
}

// Verifies the finding "after the daemon dies, Watch serves a 22 s-old pose marked
// tracking": the pose the server kept is marked not tracking once it is stale.
TEST_F(DeviceTest, WatchMarksThePoseOfADeadDaemonNotTracking) {
  DeviceProcess device(dir_.path(), domain_);
  ServerProcess server(dir_.path() / "cache", ServerArgs());
  const client::RemoteClient remote(server.connect());
  // The first pose a new watcher gets: the server's latest, or the next one.
  const auto first_pose = [&remote] {
    v1::TrackedPose pose;
    remote.Watch([&pose](const v1::WatchEvent& event) {
      if (!event.has_pose()) return true;
      pose = event.pose();
      return false;
    });
    return pose;
  };
  ASSERT_TRUE(testing::WaitUntil([&] { return first_pose().tracking_ok(); }, 30s)) << device.Log();
  device.Stop(SIGKILL);
  EXPECT_TRUE(testing::WaitUntil([&] { return !first_pose().tracking_ok(); }, 30s));
}

// Verifies that an emergency stop through the service halts a moving finger at once,
// aborts its goal with the reason, latches (a new goal is refused) until released.
TEST_P(DeviceOnDriverTest, EmergencyStopHaltsAbortsAndLatchesUntilReleased) {
  const std::unique_ptr<DeviceProcess> device = StartDevice({});
  ServerProcess server(dir_.path() / "cache", ServerArgs());
  Probe probe(domain_);
  const std::vector<Vec2> start = StartLongMove(probe);
  if (HasFailure()) return;
  std::this_thread::sleep_for(500ms);
  ASSERT_GT(MaxDistance(probe.FreshPositions(), start), 0.5);  // it moves

  const client::RemoteClient remote(server.connect());
  remote.EmergencyStop("test stop", false);
  const std::optional<dds::GoalStatus> aborted = probe.WaitStatus("long", dds::GoalState::kAborted, 2s);
  ASSERT_TRUE(aborted.has_value());
  EXPECT_EQ(aborted->state, dds::GoalState::kAborted);
  EXPECT_NE(aborted->reason.find("emergency stop from 'microdex-server': test stop"), std::string::npos)
      << aborted->reason;
  const std::vector<Vec2> halted = probe.FreshPositions();
  std::this_thread::sleep_for(500ms);
  EXPECT_EQ(MaxDistance(probe.FreshPositions(), halted), 0.0);
  EXPECT_NE(probe.last_halt_reason().find("test stop"), std::string::npos);

  probe.Send("while-latched", Move(halted, {0.0, 1.0}, 1.0));
  const std::optional<dds::GoalStatus> refused =
      probe.WaitStatus("while-latched", dds::GoalState::kRejected, 2s);
  ASSERT_TRUE(refused.has_value());
  EXPECT_NE(refused->reason.find("emergency stop latched"), std::string::npos) << refused->reason;

  remote.EmergencyStop("", true);
  std::this_thread::sleep_for(200ms);
  probe.Send("after-release", Move(halted, {0.0, 1.0}, 0.5));
  const std::optional<dds::GoalStatus> done =
      probe.WaitStatus("after-release", dds::GoalState::kSucceeded, 5s);
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(done->state, dds::GoalState::kSucceeded) << done->reason;
}

// Verifies that after an emergency stop mid-roll the execution reports the rotation
// where the object halted, not the last one tracked before the stop (that was 8-10
// degrees stale): once the call has ended, the halted object's pose, read through
// Watch, turns it from the start by what the result says, within the tracker's
// accuracy (well under a degree with no error sources).
TEST_F(DeviceTest, EmergencyStopMidRollReportsTheRotationWhereTheObjectHalted) {
  DeviceProcess device(dir_.path(), domain_, {"--no-errors"});
  ServerProcess server(dir_.path() / "cache", ServerArgs());
  const client::RemoteClient remote(server.connect());
  std::atomic<bool> rolling{false};
  std::optional<double> start_deg;  // written by the Execute thread only, read after it
  auto execution = std::async(std::launch::async, [&] {
    return remote.Execute(Request(v1::EXECUTION_MODE_OPEN_LOOP, 150), [&](const v1::ExecuteEvent& e) {
      if (!e.has_pose() || !e.pose().tracking_ok()) return;
      if (!start_deg) start_deg = e.pose().theta_deg();
      if (std::abs(std::remainder(e.pose().theta_deg() - *start_deg, 360.0)) > 30.0) rolling = true;
    });
  });
  ASSERT_TRUE(testing::WaitUntil([&] { return rolling.load(); }, 120s)) << server.Log() << device.Log();
  remote.EmergencyStop("halt mid-roll", false);
  ASSERT_EQ(execution.wait_for(60s), std::future_status::ready);
  const v1::ExecuteResult result = execution.get();
  EXPECT_FALSE(result.completed());
  EXPECT_NE(result.reason().find("halt mid-roll"), std::string::npos) << result.reason();

  std::optional<v1::TrackedPose> halted;
  remote.Watch([&](const v1::WatchEvent& event) {
    if (event.has_pose() && event.pose().tracking_ok()) halted = event.pose();
    return !halted;
  });
  ASSERT_TRUE(halted.has_value() && start_deg.has_value());
  const double turned = std::remainder(halted->theta_deg() - *start_deg, 360.0);
  EXPECT_GT(turned, 30.0);
  EXPECT_LT(turned, result.planned_reached_deg() - 5.0) << "the stop came after the roll";
  EXPECT_NEAR(result.tracked_final_deg(), turned, 1.0) << device.Log();
  remote.EmergencyStop("", true);
}

// Verifies that a SIGKILLed server (the executor) stops the stage: the heartbeat is
// lost, the goal aborts with the reason within the link timeout, the fingers halt.
TEST_F(DeviceTest, KilledServerStopsTheStage) {
  DeviceProcess device(dir_.path(), domain_, {"--link-timeout-ms", "300"});
  auto server = std::make_unique<ServerProcess>(dir_.path() / "cache", ServerArgs());
  Probe probe(domain_);
  probe.WaitForDevice();
  const client::RemoteClient remote(server->connect());
  auto execution = std::async(std::launch::async, [&remote] {
    try {
      remote.Execute(Request(v1::EXECUTION_MODE_OPEN_LOOP, 20), nullptr);  // slow: many seconds
    } catch (const std::exception&) {
      // The server dies under the call.
    }
  });
  std::optional<std::string> goal_id;
  const auto end = std::chrono::steady_clock::now() + testing::Scaled(120s);
  while (!goal_id && std::chrono::steady_clock::now() < end) {
    for (const dds::GoalStatus& s : probe.TakeStatuses()) {
      if (s.state == dds::GoalState::kExecuting) goal_id = s.goal_id;
    }
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_TRUE(goal_id.has_value()) << server->Log() << device.Log();
  std::this_thread::sleep_for(500ms);
  server->Stop(SIGKILL);
  const std::optional<dds::GoalStatus> aborted = probe.WaitStatus(*goal_id, dds::GoalState::kAborted, 3s);
  ASSERT_TRUE(aborted.has_value()) << device.Log();
  EXPECT_EQ(aborted->state, dds::GoalState::kAborted);
  EXPECT_NE(aborted->reason.find("lost the executor link"), std::string::npos) << aborted->reason;
  const std::vector<Vec2> halted = probe.FreshPositions();
  std::this_thread::sleep_for(500ms);
  EXPECT_EQ(MaxDistance(probe.FreshPositions(), halted), 0.0);
  execution.wait();
}

// Verifies that a client that cancels its Execute call cancels the goal on the device.
TEST_F(DeviceTest, CancellingTheCallCancelsTheGoal) {
  DeviceProcess device(dir_.path(), domain_);
  ServerProcess server(dir_.path() / "cache", ServerArgs());
  Probe probe(domain_);
  probe.WaitForDevice();
  const client::RemoteClient remote(server.connect());
  grpc::ClientContext context;
  remote.Prepare(context);
  auto reader = remote.device_stub().Execute(&context, Request(v1::EXECUTION_MODE_OPEN_LOOP, 20));
  std::string goal_id;
  v1::ExecuteEvent event;
  while (goal_id.empty() && reader->Read(&event)) {
    if (event.has_goal() && event.goal().state() == v1::GOAL_STATE_EXECUTING) goal_id = event.goal().goal_id();
  }
  ASSERT_FALSE(goal_id.empty()) << server.Log();
  context.TryCancel();
  const std::optional<dds::GoalStatus> canceled = probe.WaitStatus(goal_id, dds::GoalState::kCanceled, 3s);
  ASSERT_TRUE(canceled.has_value()) << device.Log();
  EXPECT_EQ(canceled->state, dds::GoalState::kCanceled) << canceled->reason;
  reader->Finish();
}

// Verifies that a restarted daemon replays no command: a goal executing when the
// daemon was killed is not executed by its successor, whose stage stays at home.
TEST_F(DeviceTest, RestartedDaemonDoesNotReplayOldGoals) {
  auto device = std::make_unique<DeviceProcess>(dir_.path(), domain_);
  Probe probe(domain_);
  probe.WaitForDevice();
  probe.StartBeating();
  const std::vector<Vec2> home = probe.FreshPositions();
  probe.Send("before-restart", Move(home, {0.0, 20.0}, 4.0));
  ASSERT_TRUE(probe.WaitStatus("before-restart", dds::GoalState::kExecuting, 5s).has_value());
  std::this_thread::sleep_for(300ms);
  device->Stop(SIGKILL);
  probe.TakeStatuses();

  device = std::make_unique<DeviceProcess>(dir_.path(), domain_);
  probe.WaitForDevice();
  std::this_thread::sleep_for(1500ms);
  EXPECT_TRUE(probe.TakeStatuses().empty());  // no goal was accepted, executed or refused
  EXPECT_EQ(MaxDistance(probe.FreshPositions(), home), 0.0);  // the same seed: exactly home
}

// Verifies that a daemon killed mid-roll and restarted ends the execution as not
// completed, with the rotation tracked before the kill: the successor's poses (its
// own fresh scene, at the start rotation) are not taken for the executed object's.
TEST_F(DeviceTest, DaemonRestartedDuringAnExecutionEndsItWithTheRotationTrackedBefore) {
  auto device = std::make_unique<DeviceProcess>(dir_.path(), domain_, std::vector<std::string>{"--no-errors"});
  ServerProcess server(dir_.path() / "cache", ServerArgs());
  const client::RemoteClient remote(server.connect());
  std::atomic<double> tracked_deg{0};
  auto execution = std::async(std::launch::async, [&] {
    return remote.Execute(Request(v1::EXECUTION_MODE_OPEN_LOOP, 20), [&](const v1::ExecuteEvent& event) {
      if (event.has_execution()) tracked_deg = event.execution().tracked_deg();
    });
  });
  ASSERT_TRUE(testing::WaitUntil([&] { return std::abs(tracked_deg.load()) > 10.0; }, 120s))
      << server.Log() << device->Log();
  device->Stop(SIGKILL);
  const double before_kill_deg = tracked_deg.load();
  device = std::make_unique<DeviceProcess>(dir_.path(), domain_, std::vector<std::string>{"--no-errors"});
  ASSERT_EQ(execution.wait_for(testing::Scaled(60s)), std::future_status::ready) << server.Log();
  const v1::ExecuteResult result = execution.get();
  EXPECT_FALSE(result.completed());
  EXPECT_NE(result.reason().find("the device restarted during the goal"), std::string::npos) << result.reason();
  // The last progress event and the last pose before the kill are a few frames apart
  // (at 20 um/s, well under a degree); the successor's scene lies at 0 degrees.
  EXPECT_NEAR(result.tracked_final_deg(), before_kill_deg, 5.0) << result.reason();
}

// Verifies that a late joiner gets the latest pose at once, both through the Watch
// RPC and as a raw DDS reader of the latest-pose topic: with the camera at one frame
// per 20 s, a pose that arrives within 2 s can only be the latest one kept.
TEST_F(DeviceTest, LateWatcherGetsTheLatestPose) {
  DeviceProcess device(dir_.path(), domain_, {"--camera-hz", "0.05"});
  ServerProcess server(dir_.path() / "cache", ServerArgs());
  std::this_thread::sleep_for(1s);

  const client::RemoteClient remote(server.connect());
  std::optional<v1::WatchEvent> first;
  auto watch = std::async(std::launch::async, [&] {
    remote.Watch([&](const v1::WatchEvent& event) {
      first = event;
      return false;
    });
  });
  ASSERT_EQ(watch.wait_for(2s), std::future_status::ready);
  watch.get();
  ASSERT_TRUE(first.has_value() && first->has_pose());
  EXPECT_TRUE(first->pose().tracking_ok());
  EXPECT_EQ(first->pose().frame(), 0);
  EXPECT_NEAR(first->pose().theta_deg(), 0.0, 0.5);  // the object at its planned placement

  dds::Participant late(domain_);
  const dds::Reader<dds::ObjectPose> latest = late.MakeReader(dds::kLatestPoseTopic);
  const dds::Reader<dds::ObjectPose> stream = late.MakeReader(dds::kObjectPoseTopic);
  const std::vector<dds::ObjectPose> got = latest.WaitAndTake(2s);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].frame, 0);
  EXPECT_TRUE(stream.Take().empty());  // the stream keeps nothing for late joiners
}

// Verifies the command goals' refusal rules, through the service and the CLI: Home
// and ResetScene are refused while a goal executes, a reset while the fingers are
// away from home and a reset with a bad object or pose, each with the reason and
// without moving anything; once the goal is over, Home brings the fingers back to
// where a fresh daemon has them and a reset then places the object, where the
// tracker restarts.
TEST_F(DeviceTest, CommandsFollowTheGoalRulesAndRefuseWithTheReason) {
  DeviceProcess device(dir_.path(), domain_);
  ServerProcess server(dir_.path() / "cache", ServerArgs());
  Probe probe(domain_);
  probe.WaitForDevice();
  probe.StartBeating();
  const client::RemoteClient remote(server.connect());
  const std::vector<Vec2> home = probe.FreshPositions();
  probe.Send("busy", Move(home, {0.0, 20.0}, 3.0));
  ASSERT_TRUE(probe.WaitStatus("busy", dds::GoalState::kExecuting, 5s).has_value());
  const v1::GoalUpdate home_while_busy = remote.Home(v1::HomeRequest());
  EXPECT_EQ(home_while_busy.state(), v1::GOAL_STATE_REJECTED);
  EXPECT_NE(home_while_busy.reason().find("goal 'busy' is executing"), std::string::npos)
      << home_while_busy.reason();
  EXPECT_EQ(remote.ResetScene(v1::ResetSceneRequest()).state(), v1::GOAL_STATE_REJECTED);
  const std::optional<dds::GoalStatus> busy = probe.WaitStatus("busy", dds::GoalState::kSucceeded, 10s);
  ASSERT_TRUE(busy.has_value());
  ASSERT_EQ(busy->state, dds::GoalState::kSucceeded) << busy->reason;

  const std::vector<Vec2> moved = probe.FreshPositions();
  ASSERT_NEAR(MaxDistance(moved, home), 20.0, 0.5);
  const v1::GoalUpdate away = remote.ResetScene(v1::ResetSceneRequest());
  EXPECT_EQ(away.state(), v1::GOAL_STATE_REJECTED);
  EXPECT_NE(away.reason().find("finger 0 is 20."), std::string::npos) << away.reason();
  EXPECT_NE(away.reason().find("send Home first"), std::string::npos) << away.reason();
  EXPECT_EQ(MaxDistance(probe.FreshPositions(), moved), 0.0);

  const testing::CliRun homed = testing::RunCli(dir_.path(), {"device", "home", "--server", server.address()});
  ASSERT_EQ(homed.exit_code, 0) << homed.out << homed.err << device.Log();
  EXPECT_NE(homed.out.find("SUCCEEDED"), std::string::npos) << homed.out;
  // The homes, where a fresh daemon starts, up to the landing error of the move
  // (repeatability 0.3 % of the 5 um radius: sd 0.015 um per axis; 0.1 um is 6.7 sd).
  const std::vector<Vec2> homed_at = probe.FreshPositions();
  EXPECT_LT(MaxDistance(homed_at, home), 0.1);

  const testing::CliRun unknown = testing::RunCli(
      dir_.path(), {"device", "reset", "--server", server.address(), "--object", "builtin:nope"});
  EXPECT_EQ(unknown.exit_code, 1) << unknown.out << unknown.err;
  EXPECT_NE(unknown.out.find("REJECTED (unknown built-in object \"nope\""), std::string::npos) << unknown.out;
  // An object placed outside the camera's view: the reset ends aborted with the reason,
  // and no execution may start (the camera has no pose to start from).
  v1::ResetSceneRequest far;
  far.mutable_pose()->set_x_um(1e6);
  const v1::GoalUpdate out_of_view = remote.ResetScene(far);
  EXPECT_EQ(out_of_view.state(), v1::GOAL_STATE_ABORTED);
  EXPECT_NE(out_of_view.reason().find("outside the field of view"), std::string::npos) << out_of_view.reason();
  const std::string unseen = testing::ExecuteRefusal(remote, Request(v1::EXECUTION_MODE_OPEN_LOOP, 150));
  EXPECT_NE(unseen.find("has not found the object"), std::string::npos) << unseen;
  v1::ResetSceneRequest bad_config;
  bad_config.set_config_json(R"({"fingers": "three"})");
  const v1::GoalUpdate refused_config = remote.ResetScene(bad_config);
  EXPECT_EQ(refused_config.state(), v1::GOAL_STATE_REJECTED);
  EXPECT_NE(refused_config.reason().find("fingers"), std::string::npos) << refused_config.reason();
  const testing::CliRun bad_pose =
      testing::RunCli(dir_.path(), {"device", "reset", "--server", server.address(), "--pose", "1,2"});
  EXPECT_EQ(bad_pose.exit_code, 2) << bad_pose.out << bad_pose.err;
  EXPECT_NE(bad_pose.err.find("--pose must be X,Y,DEG"), std::string::npos) << bad_pose.err;
  EXPECT_EQ(MaxDistance(probe.FreshPositions(), homed_at), 0.0);  // nothing moved

  const testing::CliRun placed = testing::RunCli(
      dir_.path(), {"device", "reset", "--server", server.address(), "--pose", "1.5,-2,30"});
  ASSERT_EQ(placed.exit_code, 0) << placed.out << placed.err << device.Log();
  std::optional<v1::WatchEvent> first;
  remote.Watch([&](const v1::WatchEvent& event) {
    first = event;
    return !event.has_pose();
  });
  ASSERT_TRUE(first.has_value() && first->has_pose());
  // The camera localised the object at the placement: within the localisation's
  // bounds (1 um, 0.5 degree), widened by the default calibration error between the
  // world, where it was placed, and the stage frame that the camera reports (0.5 %
  // scale, 0.2 degree).
  EXPECT_NEAR(first->pose().x_um(), 1.5, 1.0);
  EXPECT_NEAR(first->pose().y_um(), -2.0, 1.0);
  EXPECT_NEAR(first->pose().theta_deg(), 30.0, 0.7);
  // (Executions from such a placement: device_placement_test.cc.)
}

// Verifies the device's identity: its info names the object it holds by the id the
// server gives the same shape when registered, and its hand; a plan for another
// object or another hand is refused by the server with FAILED_PRECONDITION naming
// both, before any goal is sent (the stage state stays exactly where it was); raw
// goals for another object, or engaging the object without naming it, are refused
// by the daemon itself; `microdex execute` without --object executes for the
// device's object and hand (polygon, triangular, its 206 degrees).
TEST_F(DeviceTest, PlansForAnotherObjectOrHandAreRefusedAndTheStageDoesNotMove) {
  DeviceProcess device(dir_.path(), domain_, {"--object", "builtin:polygon", "--device-id", "lab-stage-1"});
  ServerProcess server(dir_.path() / "cache", ServerArgs());
  Probe probe(domain_);
  probe.WaitForDevice();
  probe.StartBeating();
  const client::RemoteClient remote(server.connect());
  const v1::DeviceInfoReply info = remote.DeviceInfo();
  EXPECT_EQ(info.device_id(), "lab-stage-1");
  EXPECT_EQ(info.object_name(), "polygon");
  EXPECT_EQ(info.object_id(), remote.RegisterObject(BuiltinObject("polygon")));
  EXPECT_EQ(info.bases_size(), 3);
  EXPECT_GT(info.finger_radius_um(), 0.0);
  const std::vector<Vec2> before = probe.FreshPositions();
  probe.TakeStatuses();

  const auto expect_refused = [&](const v1::ExecuteRequest& request, const std::vector<std::string>& named) {
    try {
      remote.Execute(request, nullptr);
      ADD_FAILURE() << "the execution was not refused";
    } catch (const client::RemoteError& e) {
      EXPECT_EQ(e.code(), grpc::StatusCode::FAILED_PRECONDITION) << e.what();
      for (const std::string& name : named) EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  expect_refused(Request(v1::EXECUTION_MODE_OPEN_LOOP, 150), {"'arbitrary'", "'polygon'", info.object_id()});
  v1::ExecuteRequest other_hand = Request(v1::EXECUTION_MODE_OPEN_LOOP, 150);
  other_hand.mutable_plan()->mutable_object()->set_builtin("polygon");
  other_hand.mutable_plan()->mutable_params()->mutable_hand()->set_preset("rectangular");
  expect_refused(other_hand, {"hand", info.hand_digest()});
  EXPECT_TRUE(probe.TakeStatuses().empty());  // no goal reached the device
  EXPECT_EQ(MaxDistance(probe.FreshPositions(), before), 0.0);

  device::Trajectory engaging = Move(before, {0.0, 1.0}, 0.5);
  engaging.back().fingers[0].engaged = true;
  probe.Send("unnamed", engaging);
  const std::optional<dds::GoalStatus> unnamed = probe.WaitStatus("unnamed", dds::GoalState::kRejected, 5s);
  ASSERT_TRUE(unnamed.has_value());
  EXPECT_NE(unnamed->reason.find("names no object_id"), std::string::npos) << unnamed->reason;
  probe.Send("other-object", Move(before, {0.0, 1.0}, 0.5), "0123abcd", info.hand_digest());
  const std::optional<dds::GoalStatus> other = probe.WaitStatus("other-object", dds::GoalState::kRejected, 5s);
  ASSERT_TRUE(other.has_value());
  EXPECT_NE(other->reason.find("planned for object id 0123abcd, the stage holds 'polygon'"), std::string::npos)
      << other->reason;
  EXPECT_EQ(MaxDistance(probe.FreshPositions(), before), 0.0);

  const testing::CliRun run = testing::RunCli(
      dir_.path(), {"execute", "--server", server.address(), "--speed-um-s", "150", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err << device.Log();
  const nlohmann::json result = nlohmann::json::parse(run.out);
  EXPECT_TRUE(result["completed"].get<bool>()) << run.out;
  EXPECT_EQ(result["requested_deg"].get<double>(), BuiltinDefaultRotationDeg("polygon"));
  const testing::CliRun shown = testing::RunCli(dir_.path(), {"device", "info", "--server", server.address()});
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  EXPECT_NE(shown.out.find("object    polygon, id " + info.object_id()), std::string::npos) << shown.out;
}

// Verifies that a stage controller that stops answering (SIGSTOP) halts the
// executing goal within the driver's timeout with a reason naming the controller,
// that the stage state says so and goals are refused while it lasts, and that once it
// answers again (SIGCONT) the daemon reconnects and runs goals.
TEST_F(DeviceTest, TcpControllerThatStopsAnsweringHaltsTheGoalWithTheReason) {
  StageSimProcess stage(dir_.path());
  DeviceProcess device(dir_.path(), domain_, {"--stage", stage.stage(), "--stage-timeout-ms", "200"});
  Probe probe(domain_);
  const std::vector<Vec2> start = StartLongMove(probe);
  if (HasFailure()) return;
  ASSERT_TRUE(testing::WaitUntil([&] { return MaxDistance(probe.FreshPositions(), start) > 0.5; }, 5s));

  stage.Signal(SIGSTOP);
  const std::optional<dds::GoalStatus> aborted = probe.WaitStatus("long", dds::GoalState::kAborted, 5s);
  ASSERT_TRUE(aborted.has_value()) << device.Log();
  EXPECT_EQ(aborted->state, dds::GoalState::kAborted);
  const std::string reason = "stage fault: stage controller " + stage.stage() + " failed: no answer to";
  EXPECT_NE(aborted->reason.find(reason), std::string::npos) << aborted->reason;
  EXPECT_NE(aborted->reason.find("within 200 ms"), std::string::npos) << aborted->reason;
  ASSERT_TRUE(testing::WaitUntil(
      [&] {
        probe.FreshPositions();
        return probe.last_halt_reason().find(reason) != std::string::npos;
      },
      5s))
      << probe.last_halt_reason();
  const std::vector<Vec2> halted = probe.FreshPositions();
  probe.Send("while-faulted", Move(halted, {0.0, 1.0}, 1.0));
  const std::optional<dds::GoalStatus> refused = probe.WaitStatus("while-faulted", dds::GoalState::kRejected, 5s);
  ASSERT_TRUE(refused.has_value());
  EXPECT_EQ(refused->state, dds::GoalState::kRejected);
  EXPECT_NE(refused->reason.find("the stage is faulted"), std::string::npos) << refused->reason;

  stage.Signal(SIGCONT);
  // The daemon reconnects within about a second; until then goals are refused.
  bool ran = false;
  for (int attempt = 0; attempt < 30 && !ran; ++attempt) {
    const std::string id = "after-" + std::to_string(attempt);
    const std::vector<Vec2> now = probe.FreshPositions();
    probe.Send(id, Move(now, {0.0, 1.0}, 0.5));
    const std::optional<dds::GoalStatus> done = probe.WaitStatus(id, dds::GoalState::kSucceeded, 10s);
    ASSERT_TRUE(done.has_value());
    ran = done->state == dds::GoalState::kSucceeded;
    if (!ran) std::this_thread::sleep_for(200ms);  // a retry pace, not a synchronisation
  }
  EXPECT_TRUE(ran) << device.Log();
}

// Verifies that a stage controller that dies (SIGKILL) mid-goal halts it with the
// reason: the connection closed.
TEST_F(DeviceTest, TcpControllerThatDiesHaltsTheGoalWithTheReason) {
  StageSimProcess stage(dir_.path());
  DeviceProcess device(dir_.path(), domain_, {"--stage", stage.stage()});
  Probe probe(domain_);
  StartLongMove(probe);
  if (HasFailure()) return;
  stage.Stop(SIGKILL);
  const std::optional<dds::GoalStatus> aborted = probe.WaitStatus("long", dds::GoalState::kAborted, 5s);
  ASSERT_TRUE(aborted.has_value()) << device.Log();
  EXPECT_EQ(aborted->state, dds::GoalState::kAborted);
  EXPECT_NE(aborted->reason.find("stage fault: stage controller " + stage.stage() + " failed"), std::string::npos)
      << aborted->reason;
}

// Verifies that a daemon refuses a TCP controller off loopback unless allowed, and
// names an unreachable one.
TEST_F(DeviceTest, TcpStageOffLoopbackIsRefusedAndAnUnreachableOneNamed) {
  try {
    DeviceProcess device(dir_.path(), domain_, {"--stage", "tcp:10.1.2.3:5000"});
    ADD_FAILURE() << "the daemon started with a controller off loopback";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is not on loopback"), std::string::npos) << e.what();
  }
  try {
    // Port 1 on loopback: nobody listens there.
    DeviceProcess device(dir_.path(), domain_, {"--stage", "tcp:127.0.0.1:1"});
    ADD_FAILURE() << "the daemon started without its controller";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("stage controller tcp:127.0.0.1:1: cannot connect"), std::string::npos)
        << e.what();
  }
}

// The recordings a daemon has finished (not .part), oldest first.
std::vector<std::filesystem::path> FinishedRecordings(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> found;
  if (!std::filesystem::exists(dir)) return found;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".jsonl") found.push_back(entry.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

// Verifies that an execution writes one recording and that `microdex replay`
// summarises it with the execution's own result (requested and planned rotation
// exactly, the tracked final rotation within 0.5 degrees: both unwrap the same camera
// frames, the server's may miss best-effort ones), one per-step error per closed-loop
// goal, small with no error sources; and that truncated and foreign files are refused
// naming the file and line.
TEST_F(DeviceTest, ExecutionWritesARecordingThatReplaySummarisesAndBadFilesAreRefused) {
  DeviceProcess device(dir_.path(), domain_, {"--no-errors"});
  ServerProcess server(dir_.path() / "cache", ServerArgs());
  const client::RemoteClient remote(server.connect());
  const v1::ExecuteResult result = remote.Execute(Request(v1::EXECUTION_MODE_CLOSED_LOOP, 300), nullptr);
  ASSERT_TRUE(result.completed()) << result.reason() << device.Log();
  ASSERT_TRUE(testing::WaitUntil([&] { return !FinishedRecordings(device.recordings_dir()).empty(); }, 10s))
      << device.Log();
  const std::vector<std::filesystem::path> files = FinishedRecordings(device.recordings_dir());
  ASSERT_EQ(files.size(), 1u);
  const std::string file = files[0].string();
  std::cout << "recording " << file << ": " << std::filesystem::file_size(files[0]) << " bytes for "
            << result.seconds() << " s of execution\n";

  const std::filesystem::path figure = dir_.path() / "replay.svg";
  const testing::CliRun run = testing::RunCli(dir_.path(), {"replay", file, "--json", "--figure", figure.string()});
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const nlohmann::json replay = nlohmann::json::parse(run.out);
  EXPECT_EQ(replay["object_name"], "arbitrary");
  EXPECT_EQ(replay["stage_driver"], "sim");
  EXPECT_NE(replay["scenario"].get<std::string>().find("closed loop"), std::string::npos) << run.out;
  EXPECT_EQ(replay["state"], "succeeded") << run.out;
  EXPECT_NEAR(replay["requested_deg"].get<double>(), result.requested_deg(), 1e-9);
  EXPECT_NEAR(replay["planned_reached_deg"].get<double>(), result.planned_reached_deg(), 1e-9);
  EXPECT_NEAR(replay["tracked_final_deg"].get<double>(), result.tracked_final_deg(), 0.5) << run.out;
  EXPECT_EQ(replay["goals"].get<int>(), result.goals());
  EXPECT_EQ(replay["frames_lost"].get<int>() > 0, result.tracking_lost());
  EXPECT_GT(replay["duration_s"].get<double>(), 0.0);
  EXPECT_LE(replay["duration_s"].get<double>(), result.seconds() + 0.5);
  ASSERT_EQ(replay["steps"].size(), static_cast<size_t>(result.goals())) << run.out;
  for (const nlohmann::json& step : replay["steps"]) {
    EXPECT_LT(std::abs(step["error_deg"].get<double>()), 1.5) << step.dump() << "\n" << run.out;
  }
  EXPECT_EQ(testing::ReadFile(figure).rfind("<svg", 0) == 0 || testing::ReadFile(figure).rfind("<?xml", 0) == 0,
            true);

  // A recording cut mid-line, one without its end line, and a foreign file.
  const std::string bytes = testing::ReadFile(files[0]);
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir_.path() / name, std::ios::binary) << text;
    return (dir_.path() / name).string();
  };
  const std::string cut = write("cut.jsonl", bytes.substr(0, bytes.size() / 2));
  const std::string no_end = write("no_end.jsonl", bytes.substr(0, bytes.rfind('\n', bytes.size() - 2) + 1));
  const std::string foreign = write("foreign.jsonl", "{\"name\": \"L-part\", \"kind\": \"polygon\"}\n");
  const int cut_line = static_cast<int>(std::count(bytes.begin(), bytes.begin() + bytes.size() / 2, '\n')) + 1;
  for (const auto& [path, what] : std::vector<std::pair<std::string, std::string>>{
           {cut, cut + ":" + std::to_string(cut_line) + ": "},
           {no_end, "without its 'end' line"},
           {foreign, foreign + ":1: not a microdex recording"}}) {
    const testing::CliRun bad = testing::RunCli(dir_.path(), {"replay", path});
    EXPECT_EQ(bad.exit_code, 2) << path << bad.out << bad.err;
    EXPECT_NE(bad.err.find(what), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find(path), std::string::npos) << bad.err;
  }
}

}  // namespace
}  // namespace microdex
