#include "client/device_calls.h"

#include "client/exit_codes.h"
#include "client/lib/remote_client.h"

namespace microdex::cli {

std::string GoalStateName(v1::GoalState state) {
  const std::string prefix = "GOAL_STATE_";
  const std::string name = v1::GoalState_Name(state);
  return name.starts_with(prefix) ? name.substr(prefix.size()) : name;
}

void CallDevice(const std::string& address, const std::function<void()>& call) {
  try {
    call();
  } catch (const client::RemoteError& e) {
    if (e.code() != grpc::StatusCode::UNIMPLEMENTED) throw;
    throw ExitError(kExitDeviceError,
                    "microdex-server at " + address +
                        " has no device: start it with --device-domain N, next to a running "
                        "'microdex-device --domain N' (see docs/cli.md)");
  }
}

}  // namespace microdex::cli
