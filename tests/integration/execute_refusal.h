#pragma once

// The refusal of an execution before any motion, for the device tests.

#include <string>

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include "client/lib/remote_client.h"

namespace microdex::testing {

/// The message of the FAILED_PRECONDITION with which the server refuses `request`
/// (a failure, and "", when it runs or fails otherwise).
inline std::string ExecuteRefusal(const client::RemoteClient& remote, const v1::ExecuteRequest& request) {
  try {
    remote.Execute(request, nullptr);
  } catch (const client::RemoteError& e) {
    EXPECT_EQ(e.code(), grpc::StatusCode::FAILED_PRECONDITION) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "the execution was not refused";
  return "";
}

}  // namespace microdex::testing
