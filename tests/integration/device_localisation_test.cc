// A measured start and tracking at full speed (issue 13, items 3 and 4): real
// microdex-device and microdex-server processes over real Cyclone DDS on loopback,
// each test in a DDS domain of its own. The test places the object (Device/ResetScene
// with a pose it draws itself: the truth) and reads the pose that the daemon's camera
// localised, from the frame alone, through Device/Watch.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "client/lib/remote_client.h"
#include "device/dds/participant.h"
#include "planner/geometry/contour.h"
#include "planner/geometry/symmetry.h"
#include "planner/io/builtin_objects.h"
#include "planner/io/object_file.h"
#include "proto/convert.h"
#include "tests/integration/device_process.h"
#include "tests/integration/execute_refusal.h"
#include "tests/integration/server_process.h"

namespace microdex {
namespace {

using testing::DeviceProcess;
using testing::ServerProcess;
using testing::TempDir;

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// The bounds of issue 13: within 1 um and 0.5 degree of the truth, over 20 placements.
constexpr double kPositionBoundUm = 1.0;
constexpr double kAngleBoundDeg = 0.5;
constexpr int kPlacements = 20;
// The daemon's default speed limit, and the execution speed at it.
constexpr double kSpeedLimitUmPerS = 1000;

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The latest tracked pose that the server's Watch gives first.
v1::TrackedPose LatestPose(const client::RemoteClient& remote) {
  std::optional<v1::TrackedPose> pose;
  remote.Watch([&](const v1::WatchEvent& event) {
    if (event.has_pose()) pose = event.pose();
    return !pose.has_value();
  });
  EXPECT_TRUE(pose.has_value());
  return pose.value_or(v1::TrackedPose());
}

class DeviceLocalisationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::UseLoopbackDds();
    domain_ = testing::FreshDomainId();
  }
  std::vector<std::string> ServerArgs() const { return {"--device-domain", std::to_string(domain_)}; }

  TempDir dir_;
  int domain_ = 0;
};

// Verifies that the daemon localises 20 random placements of each object (the two
// scenario objects, the symmetric built-ins and an object file) without being told
// the pose: each within 1 um and 0.5 degree of where the test put it, modulo the
// outline's symmetry, whose rotation the camera reports in one period (square200:
// [-45, 45) degrees; disk: 0, then tracked). The daemon runs without error sources, so that the world
// where the test places the object is the stage frame the camera reports in.
TEST_F(DeviceLocalisationTest, FindsRandomPlacementsWithoutAStartPose) {
  DeviceProcess device(dir_.path(), domain_, {"--no-errors", "--object", "builtin:arbitrary"});
  ServerProcess server(dir_.path() / "cache", ServerArgs());
  const client::RemoteClient remote(server.connect());
  const ObjectShape kidney = ParseObjectJson(ReadText(std::string(MICRODEX_SOURCE_DIR) + "/examples/objects/kidney.json"));
  struct Case {
    std::string name;
    v1::ObjectRef object;
    Contour contour;
  };
  std::vector<Case> cases;
  for (const std::string name : {"arbitrary", "polygon", "square200", "disk"}) {
    v1::ObjectRef ref;
    ref.set_builtin(name);
    cases.push_back({name, ref, Contour::Make(BuiltinObject(name))});
  }
  v1::ObjectRef kidney_ref;
  *kidney_ref.mutable_shape() = ShapeToProto(kidney);
  cases.push_back({"kidney", kidney_ref, Contour::Make(kidney)});

  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> offset(-5.0, 5.0), turn(-180.0, 180.0);
  for (const Case& c : cases) {
    const RotationalSymmetry symmetry = SymmetryOf(c.contour);
    double worst_um = 0, worst_deg = 0;
    for (int i = 0; i < kPlacements; ++i) {
      v1::ResetSceneRequest reset;
      *reset.mutable_object() = c.object;
      v1::Placement& truth = *reset.mutable_pose();
      truth.set_x_um(offset(rng));
      truth.set_y_um(offset(rng));
      truth.set_theta_deg(turn(rng));
      const v1::GoalUpdate done = remote.ResetScene(reset);
      ASSERT_EQ(done.state(), v1::GOAL_STATE_SUCCEEDED) << c.name << " " << i << ": " << done.reason() << device.Log();
      const v1::TrackedPose found = LatestPose(remote);
      ASSERT_TRUE(found.tracking_ok()) << c.name << " " << i;
      const double error_um = std::hypot(found.x_um() - truth.x_um(), found.y_um() - truth.y_um());
      const double truth_rad = truth.theta_deg() / kDegPerRad, found_rad = found.theta_deg() / kDegPerRad;
      const double error_deg = std::abs(found_rad - symmetry.Nearest(truth_rad, found_rad)) * kDegPerRad;
      EXPECT_LT(error_um, kPositionBoundUm) << c.name << " placement " << i;
      EXPECT_LT(error_deg, kAngleBoundDeg) << c.name << " placement " << i;
      const double period_deg = symmetry.period_rad() * kDegPerRad;
      if (symmetry.order > 1) EXPECT_LE(std::abs(found.theta_deg()), period_deg / 2 + kAngleBoundDeg) << c.name;
      // The pose read may be a tracked frame just after the localisation (which gives 0).
      if (symmetry.continuous()) EXPECT_LT(std::abs(found.theta_deg()), kAngleBoundDeg) << c.name;
      worst_um = std::max(worst_um, error_um);
      worst_deg = std::max(worst_deg, error_deg);
    }
    std::cout << c.name << ": worst localisation error over " << kPlacements << " placements " << worst_um << " um, "
              << worst_deg << " deg\n";
  }
}

// Every pose the daemon's camera publishes while it runs (the stream is best effort,
// keep last 1: taken as it comes).
class PoseRecorder {
 public:
  explicit PoseRecorder(int domain_id)
      : participant_(domain_id), reader_(participant_.MakeReader(dds::kObjectPoseTopic)), thread_([this] {
          while (!done_) {
            for (dds::ObjectPose& pose : reader_.WaitAndTake(std::chrono::milliseconds(10))) poses_.push_back(pose);
          }
        }) {}
  // Stops recording; the poses received.
  std::vector<dds::ObjectPose> Stop() {
    done_ = true;
    thread_.join();
    return poses_;
  }

 private:
  dds::Participant participant_;
  dds::Reader<dds::ObjectPose> reader_;
  std::vector<dds::ObjectPose> poses_;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

// Verifies that an open-loop execution at the daemon's speed limit (1000 um/s, 10
// camera frames per second) loses no frame, with the tracker predicting from the
// commanded finger motion, and that its tracked rotation is near the planned one (no
// error sources: the object turns as planned but for the stage lagging at its own
// speed limit, measured at most 1.6 % short; a tracker that slipped to a wrong pose
// ends tens of percent off, as the former one does on polygon). The same execution on a daemon with the former tracker (constant-velocity
// guess, no search) runs first, for comparison; its figures are printed.
TEST_F(DeviceLocalisationTest, TracksEveryFrameAtTheSpeedLimit) {
  for (const std::string prediction : {"velocity", "motion"}) {
    for (const std::string object : {"polygon", "arbitrary"}) {
      DeviceProcess device(dir_.path(), domain_,
                           {"--no-errors", "--object", "builtin:" + object, "--tracker-prediction", prediction});
      ServerProcess server(dir_.path() / "cache", ServerArgs());
      const client::RemoteClient remote(server.connect());
      v1::ExecuteRequest request;
      request.mutable_plan()->mutable_object()->set_builtin(object);
      request.mutable_plan()->set_rotation_deg(BuiltinDefaultRotationDeg(object));
      request.set_mode(v1::EXECUTION_MODE_OPEN_LOOP);
      request.set_finger_speed_um_per_s(kSpeedLimitUmPerS);
      PoseRecorder recorder(domain_);
      const v1::ExecuteResult result = remote.Execute(request, nullptr);
      const std::vector<dds::ObjectPose> poses = recorder.Stop();
      const auto lost = std::count_if(poses.begin(), poses.end(), [](const dds::ObjectPose& p) { return !p.tracking_ok; });
      std::cout << object << " at " << kSpeedLimitUmPerS << " um/s, tracker prediction " << prediction << ": " << lost
                << " of " << poses.size() << " frames lost, tracked " << result.tracked_final_deg() << " deg, planned "
                << result.planned_reached_deg() << " deg (" << result.error_vs_planned_percent() << " % off)\n";
      if (prediction == "motion") {
        EXPECT_TRUE(result.completed()) << result.reason() << device.Log();
        EXPECT_GE(poses.size(), 5u) << object;  // the execution lasts about a second at 10 frames/s
        EXPECT_EQ(lost, 0) << object;
        EXPECT_FALSE(result.tracking_lost()) << object;
        EXPECT_LT(result.error_vs_planned_percent(), 2.5) << object;
      }
    }
  }
}

}  // namespace
}  // namespace microdex
