// Executions from the measured start (issue 13, item 3): a real microdex-device with
// its default error sources, microdex-server (--device-domain) and the `microdex`
// client over real Cyclone DDS on loopback, each test in a DDS domain of its own. The
// object is placed where the plans do not start it (a random reset, a configured
// rotation); the execution plans from the pose the camera measures and completes.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "client/lib/remote_client.h"
#include "planner/geometry/pose.h"
#include "planner/io/builtin_objects.h"
#include "tests/integration/cli_process.h"
#include "tests/integration/device_process.h"
#include "tests/integration/server_process.h"

namespace microdex {
namespace {

using testing::DeviceProcess;
using testing::ServerProcess;
using testing::TempDir;

// The localisation's accuracy (issue 13: 1 um, 0.5 degree; the worst of 20 placements
// over DDS was 0.18 um and 0.14 degree), which also covers the default calibration
// error between the world, where the object is placed, and the stage frame the camera
// reports (0.2 degree, 0.5 % of a position a few um from the origin).
constexpr double kPositionUm = 1.0;
constexpr double kRotationDeg = 0.5;
// The issue's bar for closed loop.
constexpr double kClosedLoopPercent = 0.5;

// The last placement the daemon logged ("object placed at (X, Y) um, DEG deg"): where
// the simulated world put the object, which the camera is not told.
Pose2 LastPlacement(const std::string& log) {
  static const std::regex placed(
      R"(object placed at \((-?[0-9.]+), (-?[0-9.]+)\) um, (-?[0-9.]+) deg)");
  Pose2 pose;
  bool found = false;
  for (auto it = std::sregex_iterator(log.begin(), log.end(), placed); it != std::sregex_iterator();
       ++it) {
    pose = {{std::stod((*it)[1]), std::stod((*it)[2])},
            std::stod((*it)[3]) * std::numbers::pi / 180};
    found = true;
  }
  EXPECT_TRUE(found) << log;
  return pose;
}

// The difference of two rotations in degrees, in (-180, 180].
double TurnDeg(double a_deg, double b_deg) { return std::remainder(a_deg - b_deg, 360.0); }

class DevicePlacementTest : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::UseLoopbackDds();
    domain_ = testing::FreshDomainId();
  }
  std::vector<std::string> ServerArgs() const {
    return {"--device-domain", std::to_string(domain_)};
  }
  static v1::ExecuteRequest ClosedLoop() {
    v1::ExecuteRequest request;
    v1::PlanRequest& plan = *request.mutable_plan();
    plan.mutable_object()->set_builtin("arbitrary");
    plan.set_rotation_deg(BuiltinDefaultRotationDeg("arbitrary"));
    request.set_mode(v1::EXECUTION_MODE_CLOSED_LOOP);
    request.set_finger_speed_um_per_s(150);
    return request;
  }

  TempDir dir_;
  int domain_ = 0;
};

// Verifies that random placements (any rotation, within a finger radius of the
// hand's centre) execute: for each seed, after Home and `reset --random SEED`, a
// closed-loop execution completes within 0.5 % of the request, counted from the
// measured start, and reports the start it planned from: the placement the simulated
// world made, within the localisation's accuracy.
TEST_F(DevicePlacementTest, ExecutionsAfterRandomResetsCompleteFromTheMeasuredStart) {
  DeviceProcess device(dir_.path(), domain_);
  ServerProcess server(dir_.path() / "cache", ServerArgs());
  const client::RemoteClient remote(server.connect());
  for (const std::uint64_t seed : {3u, 8u, 21u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const v1::GoalUpdate home = remote.Home(v1::HomeRequest());
    ASSERT_EQ(home.state(), v1::GOAL_STATE_SUCCEEDED) << home.reason() << device.Log();
    v1::ResetSceneRequest reset;
    reset.set_random_seed(seed);
    const v1::GoalUpdate placed = remote.ResetScene(reset);
    ASSERT_EQ(placed.state(), v1::GOAL_STATE_SUCCEEDED) << placed.reason() << device.Log();
    const Pose2 truth = LastPlacement(device.Log());

    const v1::ExecuteResult result = remote.Execute(ClosedLoop(), nullptr);
    ASSERT_TRUE(result.completed()) << result.reason() << device.Log();
    EXPECT_LT(result.error_vs_requested_percent(), kClosedLoopPercent)
        << result.tracked_final_deg();
    EXPECT_FALSE(result.tracking_lost());
    EXPECT_NEAR(result.start_pose().x_um(), truth.position_um.x, kPositionUm);
    EXPECT_NEAR(result.start_pose().y_um(), truth.position_um.y, kPositionUm);
    const double truth_deg = truth.theta_rad * 180 / std::numbers::pi;
    EXPECT_NEAR(TurnDeg(result.start_pose().theta_deg(), truth_deg), 0.0, kRotationDeg);
    EXPECT_NEAR(TurnDeg(result.start_placed_rotation_deg(), truth_deg), 0.0, kRotationDeg);
    EXPECT_EQ(result.start_symmetry(), "none");
  }
}

// Verifies the configuration's placement rotation: a daemon configured with
// object_rotation_deg places the object turned by it, and `microdex execute --json`
// (no --object: the device's object and configuration) completes closed loop from
// there and prints the measured start; a bad object_rotation_deg is refused by the
// daemon and by the client, naming the value.
TEST_F(DevicePlacementTest, ConfiguredRotationExecutesAndBadValuesAreRefusedNamingThem) {
  const std::filesystem::path config = dir_.path() / "turned.json";
  std::ofstream(config) << R"({"object_rotation_deg": -120})";
  DeviceProcess device(dir_.path(), domain_, {"--config", config.string()});
  ServerProcess server(dir_.path() / "cache", ServerArgs());
  const testing::CliRun run =
      testing::RunCli(dir_.path(), {"execute", "--server", server.address(), "--mode", "closed",
                                    "--speed-um-s", "150", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err << device.Log();
  const nlohmann::json out = nlohmann::json::parse(run.out);
  EXPECT_TRUE(out["completed"].get<bool>()) << run.out;
  EXPECT_LT(out["error_vs_requested_percent"].get<double>(), kClosedLoopPercent) << run.out;
  EXPECT_NEAR(TurnDeg(out["start"]["theta_deg"].get<double>(), -120.0), 0.0, kRotationDeg)
      << run.out;
  EXPECT_NEAR(out["start"]["x_um"].get<double>(), 0.0, kPositionUm) << run.out;
  EXPECT_NEAR(out["start"]["y_um"].get<double>(), 0.0, kPositionUm) << run.out;
  EXPECT_EQ(out["start"]["symmetry"], "none") << run.out;

  for (const auto& [value, named] :
       {std::pair{"400", "object_rotation_deg must be in [-180, 180], got 400"},
        std::pair{"\"north\"", "object_rotation_deg"}}) {
    const std::filesystem::path bad = dir_.path() / "bad.json";
    std::ofstream(bad) << R"({"object_rotation_deg": )" << value << "}";
    const testing::CliRun refused =
        testing::RunProgram(dir_.path(), MICRODEX_DEVICE_BIN,
                            {"--domain", "1", "--config", bad.string(), "--check-config"});
    EXPECT_NE(refused.exit_code, 0) << refused.out << refused.err;
    EXPECT_NE((refused.out + refused.err).find(named), std::string::npos)
        << refused.out << refused.err;
    EXPECT_NE((refused.out + refused.err).find(value), std::string::npos)
        << refused.out << refused.err;
    const testing::CliRun client = testing::RunCli(
        dir_.path(), {"execute", "--server", server.address(), "--config", bad.string(), "--json"});
    EXPECT_NE(client.exit_code, 0) << client.out << client.err;
    EXPECT_NE((client.out + client.err).find(named), std::string::npos) << client.out << client.err;
  }
}

}  // namespace
}  // namespace microdex
