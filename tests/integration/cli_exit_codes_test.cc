// The exit statuses of the real `microdex` binary with --server against a real
// microdex-server (client/exit_codes.h): a remote plan exits as the offline one, a
// server's refusal is 7, and a server without a device is 8 with a message that says so.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/integration/cli_process.h"
#include "tests/integration/server_process.h"

namespace microdex {
namespace {

using testing::CliRun;
using testing::RunCli;
using testing::ServerProcess;
using testing::TempDir;

class CliExitCodesTest : public ::testing::Test {
 protected:
  CliExitCodesTest() : server_(dir_.path() / "cache") {}

  CliRun Run(std::vector<std::string> args) {
    args.insert(args.end(), {"--server", server_.address()});
    return RunCli(dir_.path(), args);
  }

  TempDir dir_;
  ServerProcess server_;
};

TEST_F(CliExitCodesTest, RemotePlanStatusesExitAsOffline) {
  // Two non-sticky fingers on an equilateral triangle: no equilibrium pair (contacts on
  // two sides have normals 120 degrees apart, beyond two friction cones of 16.7), so no
  // plan can start (see tests/client/exit_codes_test.cc).
  std::ofstream(dir_.path() / "triangle.json")
      << R"({"kind": "polygon", "vertices_um": [[0, 0], [60, 0], [30, 51.96]]})";
  std::ofstream(dir_.path() / "config.json") << R"({"fingers": 2, "pull_off_uN": 0})";
  const CliRun no_path = Run({"plan", "--object", "triangle.json", "--config", "config.json",
                              "--step-um", "2", "--json", "--no-files"});
  EXPECT_EQ(no_path.exit_code, 3) << no_path.err;
  EXPECT_EQ(nlohmann::json::parse(no_path.out)["status"], "no_path");
  const CliRun found = Run({"plan", "--object", "builtin:polygon", "--no-files"});
  EXPECT_EQ(found.exit_code, 0) << found.err;
  const CliRun invalid = Run({"plan", "--object", "builtin:polygon", "--start", "0:0,1:40", "--no-files"});
  EXPECT_EQ(invalid.exit_code, 5) << invalid.err;
}

TEST(CliServerErrorTest, RequestOverTheServersLimitExitsSeven) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache", {"--max-samples", "50"});
  const CliRun run = RunCli(dir.path(), {"plan", "--object", "builtin:polygon", "--server",
                                         server.address(), "--no-files"});
  EXPECT_EQ(run.exit_code, 7) << run.err;
  EXPECT_NE(run.err.find("RESOURCE_EXHAUSTED"), std::string::npos) << run.err;
}

// A server started without --device-domain has no Device service; gRPC answers
// UNIMPLEMENTED with an empty message, which the client explains.
TEST_F(CliExitCodesTest, ExecuteAndWatchWithoutADeviceExitEightAndSaySo) {
  for (const char* command : {"execute", "watch"}) {
    const CliRun run = Run({command});
    EXPECT_EQ(run.exit_code, 8) << command << ": " << run.err;
    EXPECT_NE(run.err.find("microdex-server at " + server_.address() + " has no device: start it "
                           "with --device-domain N"),
              std::string::npos)
        << command << ": " << run.err;
    EXPECT_EQ(run.err.find("UNIMPLEMENTED"), std::string::npos) << command << ": " << run.err;
  }
}

}  // namespace
}  // namespace microdex
