#pragma once

#include "microdex/v1/device.pb.h"
#include "server/calls.h"
#include "server/device_bridge.h"

namespace microdex::server {

/// The command goal of a Home request.
/// @throws std::invalid_argument for a negative or non-finite link timeout.
dds::DeviceCommand HomeCommand(const v1::HomeRequest& request);

/// The command goal of a ResetScene request: a built-in object by name, an inline
/// shape as its object JSON, the configuration JSON as given.
/// @throws std::invalid_argument for a registered object id (the device cannot read
/// the server's store; send the shape), a non-finite pose or a bad link timeout.
dds::DeviceCommand ResetSceneCommand(const v1::ResetSceneRequest& request);

/// Sends `command` to the device behind `bridge` and waits (on the calling thread,
/// a worker of the pool) for its final status, beating the heartbeat meanwhile; the
/// client's cancellation (`control`) cancels it. After a reset that succeeded, also
/// waits for a pose tracked after it, so that the next execution starts from the new
/// scene. Returns the final update (succeeded, or why it was rejected or aborted).
/// @throws DeviceUnavailable when no device answers or no fresh pose comes.
v1::GoalUpdate RunCommand(DeviceBridge& bridge, dds::DeviceCommand command, const CallControl& control);

}  // namespace microdex::server
