// The `microdex` client's device commands: `watch` against a server with
// --device-domain but no microdex-device on that domain ends with a message and exit
// status 8 instead of waiting forever; `watch` and `execute` name goal states alike;
// `execute --out` writes the execution figure.
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <regex>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/integration/cli_process.h"
#include "tests/integration/device_process.h"
#include "tests/integration/server_process.h"
#include "tests/integration/wait_until.h"

namespace microdex {
namespace {

using namespace std::chrono_literals;
using testing::CliRun;
using testing::ServerProcess;
using testing::TempDir;

TEST(DeviceCliTest, WatchWithoutADaemonTimesOutWithAMessage) {
  testing::UseLoopbackDds();
  const int domain = testing::FreshDomainId();  // no microdex-device joins it
  TempDir dir;
  ServerProcess server(dir.path() / "cache", {"--device-domain", std::to_string(domain)});
  const CliRun run =
      testing::RunCli(dir.path(), {"watch", "--server", server.address(), "--idle-timeout", "2"});
  EXPECT_EQ(run.exit_code, 8) << run.err << server.Log();
  EXPECT_NE(run.err.find("no event from the device of microdex-server at " + server.address() +
                         " for 2 s: is microdex-device running"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(run.out, "");
}

// The "goal <id>: STATE" lines of `text`, as (id, state) pairs.
std::set<std::pair<std::string, std::string>> GoalStates(const std::string& text) {
  std::set<std::pair<std::string, std::string>> states;
  const std::regex line(R"(goal +(\S+): ([A-Z_]+))");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), line); it != std::sregex_iterator(); ++it) {
    states.insert({(*it)[1].str(), (*it)[2].str()});
  }
  return states;
}

// A simulated device without error sources, a server in front of it, and `microdex
// watch` following it, subscribed once SetUp returns.
class WatchedDeviceTest : public ::testing::Test {
 protected:
  WatchedDeviceTest()
      : domain_((testing::UseLoopbackDds(), testing::FreshDomainId())),
        device_(dir_.path(), domain_, {"--no-errors"}),
        server_(dir_.path() / "cache", {"--device-domain", std::to_string(domain_)}),
        watch_log_(dir_.path() / "watch.log"),
        watch_(testing::SpawnLogged(
            MICRODEX_CLI_BIN, {"watch", "--server", server_.address(), "--idle-timeout", "120"}, watch_log_)) {}
  ~WatchedDeviceTest() override { StopWatch(); }

  // The daemon's latest pose reaches a new watcher at once: then it is subscribed.
  void SetUp() override {
    ASSERT_TRUE(testing::WaitUntil([&] { return WatchLog().find("pose  frame") != std::string::npos; }, 60s))
        << WatchLog() << server_.Log() << device_.Log();
  }
  std::string WatchLog() const { return testing::ReadFile(watch_log_); }
  void StopWatch() {
    if (watch_ > 0) testing::SignalAndReap(watch_, SIGTERM);
    watch_ = -1;
  }

  TempDir dir_;
  const int domain_;
  testing::DeviceProcess device_;
  ServerProcess server_;
  const std::filesystem::path watch_log_;
  pid_t watch_;
};

TEST_F(WatchedDeviceTest, WatchAndExecuteNameGoalStatesAlike) {
  const CliRun run = testing::RunCli(dir_.path(), {"execute", "--server", server_.address(), "--speed-um-s", "150"});
  ASSERT_EQ(run.exit_code, 0) << run.err << server_.Log() << device_.Log();
  const auto executed = GoalStates(run.out);
  ASSERT_FALSE(executed.empty()) << run.out;
  const std::pair<std::string, std::string> succeeded{executed.begin()->first, "SUCCEEDED"};
  ASSERT_TRUE(executed.count(succeeded)) << run.out;  // open loop: one goal
  // The watcher sees the same goal's final state within its next events.
  EXPECT_TRUE(testing::WaitUntil([&] { return GoalStates(WatchLog()).count(succeeded) == 1; }, 30s))
      << WatchLog();
  StopWatch();
  for (const auto& state : GoalStates(WatchLog())) {
    EXPECT_TRUE(executed.count(state)) << "watch printed " << state.first << ": " << state.second
                                       << ", execute printed:\n" << run.out;
  }
}

// Verifies `execute --out DIR`: the execution figure is written as SVG and PNG, named
// after the device's object and the mode, titled with the rotations that the result
// reports (the planned one from the plan, the tracked one from the device's poses),
// and `watch` prints the same execution's progress, ending with the final tracked
// rotation.
TEST_F(WatchedDeviceTest, ExecuteWritesTheExecutionFigureAndWatchPrintsTheProgress) {
  const std::filesystem::path out = dir_.path() / "figures";
  const CliRun run = testing::RunCli(dir_.path(), {"execute", "--server", server_.address(), "--speed-um-s",
                                                   "150", "--json", "--out", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err << server_.Log() << device_.Log();
  const nlohmann::json result = nlohmann::json::parse(run.out);
  const std::string stem = (out / "arbitrary_open_loop_execution").string();
  EXPECT_EQ(result["files"], nlohmann::json::array({stem + ".svg", stem + ".png"})) << run.out;
  EXPECT_EQ(testing::ReadFile(stem + ".png").substr(1, 3), "PNG");
  char title[200];
  std::snprintf(title, sizeof(title), "arbitrary 132 deg, open loop: planned %.2f deg, tracked %.2f deg",
                result["planned_reached_deg"].get<double>(), result["tracked_final_deg"].get<double>());
  EXPECT_NE(testing::ReadFile(stem + ".svg").find(title), std::string::npos) << title;
  char final_line[100];
  std::snprintf(final_line, sizeof(final_line), "deg, tracked %.2f deg",
                result["tracked_final_deg"].get<double>());
  EXPECT_TRUE(testing::WaitUntil([&] {
    const std::string text = WatchLog();
    const size_t at = text.find(" final: step ");
    return at != std::string::npos && text.find(final_line, at) != std::string::npos;
  }, 30s)) << WatchLog();
}

}  // namespace
}  // namespace microdex
