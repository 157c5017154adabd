// The `microdex` client's device commands: `watch` against a server with
// --device-domain but no microdex-device on that domain ends with a message and exit
// status 8 instead of waiting forever; `watch` and `execute` name goal states alike.
#include <signal.h>

#include <chrono>
#include <regex>
#include <set>
#include <string>

#include <gtest/gtest.h>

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

TEST(DeviceCliTest, WatchAndExecuteNameGoalStatesAlike) {
  testing::UseLoopbackDds();
  const int domain = testing::FreshDomainId();
  TempDir dir;
  testing::DeviceProcess device(dir.path(), domain, {"--no-errors"});
  ServerProcess server(dir.path() / "cache", {"--device-domain", std::to_string(domain)});
  const auto watch_log = dir.path() / "watch.log";
  const pid_t watch = testing::SpawnLogged(
      MICRODEX_CLI_BIN, {"watch", "--server", server.address(), "--idle-timeout", "120"}, watch_log);
  // The daemon's latest pose reaches a new watcher at once: then it is subscribed.
  ASSERT_TRUE(testing::WaitUntil([&] { return testing::ReadFile(watch_log).find("pose  frame") !=
                                              std::string::npos; }, 60s))
      << testing::ReadFile(watch_log) << server.Log() << device.Log();
  const CliRun run = testing::RunCli(dir.path(), {"execute", "--server", server.address(), "--speed-um-s", "150"});
  ASSERT_EQ(run.exit_code, 0) << run.err << server.Log() << device.Log();
  const auto executed = GoalStates(run.out);
  ASSERT_FALSE(executed.empty()) << run.out;
  const std::pair<std::string, std::string> succeeded{executed.begin()->first, "SUCCEEDED"};
  ASSERT_TRUE(executed.count(succeeded)) << run.out;  // open loop: one goal
  // The watcher sees the same goal's final state within its next events.
  EXPECT_TRUE(testing::WaitUntil(
      [&] { return GoalStates(testing::ReadFile(watch_log)).count(succeeded) == 1; }, 30s))
      << testing::ReadFile(watch_log);
  testing::SignalAndReap(watch, SIGTERM);
  for (const auto& state : GoalStates(testing::ReadFile(watch_log))) {
    EXPECT_TRUE(executed.count(state)) << "watch printed " << state.first << ": " << state.second
                                       << ", execute printed:\n" << run.out;
  }
}

}  // namespace
}  // namespace microdex
