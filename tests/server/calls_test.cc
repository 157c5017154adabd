#include "server/calls.h"

#include <gtest/gtest.h>

namespace microdex::server {
namespace {

TEST(WithBoundedMessageTest, KeepsAShortMessage) {
  const grpc::Status status(grpc::StatusCode::NOT_FOUND, "unknown object_id 'abc'");
  EXPECT_EQ(WithBoundedMessage(status).error_message(), "unknown object_id 'abc'");
  EXPECT_EQ(WithBoundedMessage(status).error_code(), grpc::StatusCode::NOT_FOUND);
}

// Verifies the finding "an object id, built-in name or map key over ~8 KB is echoed
// into the error metadata and the client sees RESOURCE_EXHAUSTED": the message is cut
// far below the client's header limit, and keeps its code and its beginning.
TEST(WithBoundedMessageTest, CutsAnEchoOfALongRequestText) {
  const std::string id(100000, 'x');
  const grpc::Status bounded =
      WithBoundedMessage(grpc::Status(grpc::StatusCode::NOT_FOUND, "unknown object_id '" + id + "'"));
  EXPECT_EQ(bounded.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_LE(bounded.error_message().size(), kMaxStatusMessageBytes);
  EXPECT_EQ(bounded.error_message().rfind("unknown object_id 'xxx", 0), 0u);
  EXPECT_NE(bounded.error_message().find("bytes cut)"), std::string::npos);
}

}  // namespace
}  // namespace microdex::server
