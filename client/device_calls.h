#pragma once

// What `microdex execute` and `microdex watch` share: the names of goal states and
// the errors of the Device service explained.

#include <functional>
#include <string>

#include "microdex/v1/device.pb.h"

namespace microdex::cli {

/// The state's name as both commands print it: "SUCCEEDED" for GOAL_STATE_SUCCEEDED.
std::string GoalStateName(v1::GoalState state);

/// Runs `call` (a call of the Device service on the server at `address`). A server
/// without a device answers UNIMPLEMENTED with no message; that becomes an
/// ExitError(kExitDeviceError) saying how to start one. Other errors pass through.
void CallDevice(const std::string& address, const std::function<void()>& call);

}  // namespace microdex::cli
