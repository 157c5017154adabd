#pragma once

#include <optional>

#include "device/daemon/daemon_config.h"
#include "device/daemon/simulated_lab.h"
#include "device/dds/messages.h"

namespace microdex::device {

/// A ResetScene command resolved against the lab it resets: a new lab when it swaps
/// the object or the configuration (the object already at the placement in it), and
/// the object's placement (world pose).
struct SceneRequest {
  std::optional<SimulatedLab> lab;
  Pose2 placement;
};

/// Resolves `command`: the object is `object_json` (an object JSON, default
/// parameters ModelParams{}) or `object_spec` (only "builtin:NAME", its scenario's
/// defaults), else the current one; the parameters are `config_json` over the object's
/// defaults, else the object's defaults for a new object, else the current ones. The
/// placement is `pose` (within two finger radii of the configuration's object
/// position, so that the camera sees it), a RandomPlacement of `seed`, or the
/// ConfiguredPlacement.
/// @throws std::invalid_argument naming the bad object, configuration or pose.
SceneRequest ResolveSceneRequest(const dds::DeviceCommand& command, const SimulatedLab& current,
                                 const DaemonConfig& config);

}  // namespace microdex::device
