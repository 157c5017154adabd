// The `microdex` client's device commands without a running device: `watch` against a
// server with --device-domain but no microdex-device on that domain ends with a message
// and exit status 8 instead of waiting forever.
#include <chrono>
#include <string>

#include <gtest/gtest.h>

#include "tests/integration/cli_process.h"
#include "tests/integration/device_process.h"
#include "tests/integration/server_process.h"

namespace microdex {
namespace {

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

}  // namespace
}  // namespace microdex
