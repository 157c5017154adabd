// A day of executions on one daemon (issue 13, item 1): real microdex-device and
// microdex-server processes over real Cyclone DDS on loopback, in a DDS domain of the
// test's own. Between executions the fingers go home (Device/Home) and the scene is
// reset (Device/ResetScene), changing the object and hand between the paper's two
// scenarios; every execution must end as it would on a fresh daemon.
#include <atomic>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <future>
#include <iostream>
#include <map>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "client/lib/remote_client.h"
#include "device/dds/participant.h"
#include "device/recording/recording_reader.h"
#include "device/recording/recording_summary.h"
#include "planner/io/builtin_objects.h"
#include "tests/integration/device_process.h"
#include "tests/integration/server_process.h"
#include "tests/integration/wait_until.h"

namespace microdex {
namespace {

using namespace std::chrono_literals;
using testing::DeviceProcess;
using testing::ServerProcess;
using testing::TempDir;

// The finger speed of every execution: the existing tests' (inside the tracker's
// capture range); the interrupted ones go slower, so that they are surely interrupted.
constexpr double kSpeedUmPerS = 150;
constexpr double kInterruptedSpeedUmPerS = 20;
// Fresh-daemon runs per scenario (the ten), and the two-sided 99.99 % quantile
// of Student's t with their 9 degrees of freedom: the prediction interval of one more
// run is mean +- t s sqrt(1 + 1/n), for roughly normal run-to-run noise.
constexpr int kFreshRuns = 10;
constexpr double kT9Quantile9999 = 6.594;

v1::ExecuteRequest Request(const std::string& object, v1::ExecutionMode mode,
                           double speed_um_per_s = kSpeedUmPerS) {
  v1::ExecuteRequest request;
  v1::PlanRequest& plan = *request.mutable_plan();
  plan.mutable_object()->set_builtin(object);
  plan.set_rotation_deg(BuiltinDefaultRotationDeg(object));
  request.set_mode(mode);
  request.set_finger_speed_um_per_s(speed_um_per_s);
  return request;
}

// Where the tracked open-loop rotation of one more fresh-daemon run lies (99.99 %),
// from `runs` fresh runs: mean +- t s sqrt(1 + 1/n).
struct Spread {
  double mean = 0;
  double half_width = 0;
  double min = 0;
  double max = 0;
};

Spread PredictionInterval(const std::vector<double>& runs) {
  const double n = static_cast<double>(runs.size());
  Spread spread;
  spread.mean = std::accumulate(runs.begin(), runs.end(), 0.0) / n;
  double squares = 0;
  for (double r : runs) squares += (r - spread.mean) * (r - spread.mean);
  const double sd = std::sqrt(squares / (n - 1));
  spread.half_width = kT9Quantile9999 * sd * std::sqrt(1 + 1 / n);
  spread.min = *std::min_element(runs.begin(), runs.end());
  spread.max = *std::max_element(runs.begin(), runs.end());
  return spread;
}

class DeviceDayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::UseLoopbackDds();
    domain_ = testing::FreshDomainId();
  }
  std::vector<std::string> ServerArgs() const { return {"--device-domain", std::to_string(domain_)}; }

  // The tracked open-loop rotation of `object` on fresh daemons (and servers) with
  // seeds 11, 12, ... (the day's daemon has the default seed, 1)
  std::vector<double> FreshOpenLoopRuns(const std::string& object) {
    std::vector<double> tracked;
    for (int run = 0; run < kFreshRuns; ++run) {
      DeviceProcess device(dir_.path(), domain_,
                           {"--object", "builtin:" + object, "--seed", std::to_string(11 + run)});
      ServerProcess server(dir_.path() / "cache", ServerArgs());
      const client::RemoteClient remote(server.connect());
      const v1::ExecuteResult result = remote.Execute(Request(object, v1::EXECUTION_MODE_OPEN_LOOP), nullptr);
      EXPECT_TRUE(result.completed()) << result.reason() << device.Log();
      EXPECT_FALSE(result.tracking_lost());
      tracked.push_back(result.tracked_final_deg());
      std::cout << "fresh open loop " << object << ", seed " << 11 + run << ": tracked " << tracked.back()
                << " deg\n";
    }
    return tracked;
  }

  TempDir dir_;
  int domain_ = 0;
};

// Ten executions in a row on one daemon, open and closed loop, on `arbitrary`
// (rectangular hand) and `polygon` (triangular hand), with a cancelled and an
// emergency-stopped execution in between: each ends as on a fresh daemon. Closed
// loop ends within 0.5 % of the request (on a fresh daemon it does within 0.05 %);
// open loop, which nothing corrects, ends inside the 99.99 % prediction interval of
// fresh-daemon runs with other seeds (stale scenes, fingers or trackers would put it
// degrees off).
TEST_F(DeviceDayTest, TenExecutionsInARowEndAsOnFreshDaemons) {
  const std::map<std::string, Spread> fresh = {{"arbitrary", PredictionInterval(FreshOpenLoopRuns("arbitrary"))},
                                               {"polygon", PredictionInterval(FreshOpenLoopRuns("polygon"))}};
  for (const auto& [object, spread] : fresh) {
    std::cout << "fresh open loop " << object << ": mean " << spread.mean << " deg, range [" << spread.min << ", "
              << spread.max << "], 99.99 % interval +-" << spread.half_width << " deg\n";
  }

  DeviceProcess device(dir_.path(), domain_);
  ServerProcess server(dir_.path() / "cache", ServerArgs());
  const client::RemoteClient remote(server.connect());
  // The test's own DDS reader of the goal status, to see a cancel reach the device.
  dds::Participant probe(domain_);
  const dds::Reader<dds::GoalStatus> statuses = probe.MakeReader(dds::kGoalStatusTopic);
  std::string holding = "arbitrary";
  // Fingers home, then the object (another one when `object` differs) at its placement.
  const auto new_scene = [&](const std::string& object) {
    const v1::GoalUpdate home = remote.Home(v1::HomeRequest());
    ASSERT_EQ(home.state(), v1::GOAL_STATE_SUCCEEDED) << home.reason() << device.Log();
    v1::ResetSceneRequest reset;
    if (object != holding) reset.mutable_object()->set_builtin(object);
    const v1::GoalUpdate done = remote.ResetScene(reset);
    ASSERT_EQ(done.state(), v1::GOAL_STATE_SUCCEEDED) << done.reason() << device.Log();
    holding = object;
  };
  struct Run {
    std::string object;
    v1::ExecutionMode mode;
  };
  const std::vector<Run> day = {
      {"arbitrary", v1::EXECUTION_MODE_OPEN_LOOP}, {"arbitrary", v1::EXECUTION_MODE_CLOSED_LOOP},
      {"polygon", v1::EXECUTION_MODE_OPEN_LOOP},   {"polygon", v1::EXECUTION_MODE_CLOSED_LOOP},
      {"arbitrary", v1::EXECUTION_MODE_CLOSED_LOOP}, {"arbitrary", v1::EXECUTION_MODE_OPEN_LOOP},
      {"polygon", v1::EXECUTION_MODE_CLOSED_LOOP}, {"polygon", v1::EXECUTION_MODE_OPEN_LOOP},
      {"arbitrary", v1::EXECUTION_MODE_OPEN_LOOP}, {"polygon", v1::EXECUTION_MODE_CLOSED_LOOP}};
  std::vector<double> tracked;  // of the ten, in order
  for (size_t i = 0; i < day.size(); ++i) {
    const Run& run = day[i];
    if (i > 0) new_scene(run.object);
    if (HasFatalFailure()) return;
    const v1::ExecuteResult result = remote.Execute(Request(run.object, run.mode), nullptr);
    const std::string what = "execution " + std::to_string(i + 1) + " (" + run.object + ", " +
                             v1::ExecutionMode_Name(run.mode) + "): tracked " +
                             std::to_string(result.tracked_final_deg()) + " deg";
    std::cout << what << ", error vs request " << result.error_vs_requested_percent() << " %\n";
    ASSERT_TRUE(result.completed()) << what << ": " << result.reason() << device.Log();
    EXPECT_FALSE(result.tracking_lost()) << what;
    tracked.push_back(result.tracked_final_deg());
    if (run.mode == v1::EXECUTION_MODE_CLOSED_LOOP) {
      EXPECT_LT(result.error_vs_requested_percent(), 0.5) << what;
    } else {
      const Spread& spread = fresh.at(run.object);
      EXPECT_NEAR(result.tracked_final_deg(), spread.mean, spread.half_width) << what;
    }

    if (i == 3) {  // a cancelled execution: the client cancels its call mid-way
      new_scene("arbitrary");
      grpc::ClientContext context;
      remote.Prepare(context);
      auto reader = remote.device_stub().Execute(
          &context, Request("arbitrary", v1::EXECUTION_MODE_OPEN_LOOP, kInterruptedSpeedUmPerS));
      v1::ExecuteEvent event;
      std::string goal_id;
      while (goal_id.empty() && reader->Read(&event)) {
        if (event.has_goal() && event.goal().state() == v1::GOAL_STATE_EXECUTING) goal_id = event.goal().goal_id();
      }
      ASSERT_FALSE(goal_id.empty()) << server.Log();
      context.TryCancel();
      reader->Finish();
      // The client's call ends at once; the device's goal ends when the cancel reaches it.
      bool canceled = false;
      ASSERT_TRUE(testing::WaitUntil(
          [&] {
            for (const dds::GoalStatus& s : statuses.Take()) canceled |= s.goal_id == goal_id && s.state == dds::GoalState::kCanceled;
            return canceled;
          },
          10s))
          << device.Log();
    }
    if (i == 6) {  // an emergency stop mid-way, released: Home is refused while latched
      new_scene("polygon");
      std::atomic<bool> executing{false};
      auto stopped = std::async(std::launch::async, [&] {
        return remote.Execute(Request("polygon", v1::EXECUTION_MODE_OPEN_LOOP, kInterruptedSpeedUmPerS),
                              [&](const v1::ExecuteEvent& e) {
                                if (e.has_goal() && e.goal().state() == v1::GOAL_STATE_EXECUTING) executing = true;
                              });
      });
      ASSERT_TRUE(testing::WaitUntil([&] { return executing.load(); }, 60s)) << server.Log();
      remote.EmergencyStop("day test", false);
      const v1::ExecuteResult halted = stopped.get();
      EXPECT_FALSE(halted.completed());
      EXPECT_NE(halted.reason().find("day test"), std::string::npos) << halted.reason();
      const v1::GoalUpdate refused = remote.Home(v1::HomeRequest());
      EXPECT_EQ(refused.state(), v1::GOAL_STATE_REJECTED);
      EXPECT_NE(refused.reason().find("emergency stop latched"), std::string::npos) << refused.reason();
      remote.EmergencyStop("", true);
    }
  }

  // With recordings on (the default), every execution wrote a whole one: the ten,
  // each with the tracked rotation of its result, and the cancelled and the stopped.
  const auto finished = [&] {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(device.recordings_dir())) {
      if (e.path().extension() == ".jsonl") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    return files;
  };
  ASSERT_TRUE(testing::WaitUntil([&] { return finished().size() >= day.size() + 2; }, 10s)) << device.Log();
  const std::vector<std::filesystem::path> files = finished();
  ASSERT_EQ(files.size(), day.size() + 2);
  std::vector<double> recorded;
  int interrupted = 0;
  for (const std::filesystem::path& file : files) {
    const device::RecordingSummary summary = device::SummariseRecording(device::ReadRecording(file.string()));
    if (summary.end.state == "succeeded") {
      recorded.push_back(summary.tracked_final_deg);
    } else {
      ++interrupted;
    }
  }
  EXPECT_EQ(interrupted, 2);
  ASSERT_EQ(recorded.size(), tracked.size());
  for (size_t i = 0; i < tracked.size(); ++i) EXPECT_NEAR(recorded[i], tracked[i], 0.5) << "execution " << i + 1;
}

}  // namespace
}  // namespace microdex
