#include "client/lib/remote_client.h"

#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "tests/integration/server_process.h"

namespace microdex::client {
namespace {

TEST(RemoteClientTest, ReadsTheTokenFromItsFileOrTheEnvironment) {
  testing::TempDir dir;
  const std::string file = (dir.path() / "token").string();
  std::ofstream(file) << "lab-token \n";
  EXPECT_EQ(MakeConnectOptions("127.0.0.1:1", file, "").token, "lab-token");
  ::setenv("MICRODEX_TOKEN", "from-env", 1);
  EXPECT_EQ(MakeConnectOptions("127.0.0.1:1", "", "").token, "from-env");
  ::unsetenv("MICRODEX_TOKEN");
  try {
    MakeConnectOptions("127.0.0.1:1", (dir.path() / "missing").string(), "");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read token file '" + (dir.path() / "missing").string() + "': it does not exist");
  }
}

TEST(RemoteClientTest, InvalidArgumentBecomesTheOfflineException) {
  try {
    ThrowIfFailed(grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "mu must be non-negative, got -1"));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "mu must be non-negative, got -1");
  }
  try {
    ThrowIfFailed(grpc::Status(grpc::StatusCode::UNAUTHENTICATED, "invalid bearer token"));
    FAIL();
  } catch (const RemoteError& e) {
    EXPECT_EQ(e.code(), grpc::StatusCode::UNAUTHENTICATED);
    EXPECT_STREQ(e.what(), "server answered UNAUTHENTICATED: invalid bearer token");
  }
}

TEST(RemoteClientTest, BuiltinSpecsGoByNameAndFilesInline) {
  EXPECT_EQ(ObjectRefFor("builtin:disk").builtin(), "disk");
  testing::TempDir dir;
  const std::string file = (dir.path() / "tri.json").string();
  std::ofstream(file) << R"({"kind": "polygon", "vertices_um": [[0, 0], [10, 0], [0, 10]]})";
  const v1::ObjectRef object = ObjectRefFor(file);
  ASSERT_TRUE(object.has_shape());
  EXPECT_EQ(object.shape().name(), "tri");
  EXPECT_EQ(object.shape().points_um_size(), 3);
}

}  // namespace
}  // namespace microdex::client
