#include "device/daemon/scene_request.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "planner/io/builtin_objects.h"
#include "planner/io/config_file.h"
#include "planner/io/object_file.h"

namespace microdex::device {
namespace {

// The placement the command asks for (`params` give the planned and the random ones).
Pose2 Placement(const dds::DeviceCommand& command, const ModelParams& params) {
  if (command.pose && command.seed) {
    throw std::invalid_argument("a reset takes a pose or a random seed, not both");
  }
  if (command.seed) return RandomPlacement(params, *command.seed);
  if (!command.pose) return ConfiguredPlacement(params);
  const Pose2& pose = *command.pose;
  if (!std::isfinite(pose.position_um.x) || !std::isfinite(pose.position_um.y) ||
      !std::isfinite(pose.theta_rad)) {
    throw std::invalid_argument(fmt::format("the pose ({:g}, {:g}) um, {:g} rad is not finite", pose.position_um.x,
                                           pose.position_um.y, pose.theta_rad));
  }
  // Anywhere: the camera finds the object or says why not (an operator may put it
  // outside the field of view).
  return pose;
}

}  // namespace

SceneRequest ResolveSceneRequest(const dds::DeviceCommand& command, const SimulatedLab& current,
                                 const DaemonConfig& config) {
  if (!command.object_spec.empty() && !command.object_json.empty()) {
    throw std::invalid_argument("a reset takes object_spec or object_json, not both");
  }
  const bool new_object = !command.object_spec.empty() || !command.object_json.empty();
  if (!new_object && command.config_json.empty()) {
    return {std::nullopt, Placement(command, current.params)};
  }
  ObjectShape shape = current.shape;
  ModelParams defaults = current.defaults;
  if (!command.object_json.empty()) {
    shape = ParseObjectJson(command.object_json);
    defaults = ModelParams{};
  } else if (!command.object_spec.empty()) {
    if (!command.object_spec.starts_with(kBuiltinPrefix)) {
      throw std::invalid_argument("object_spec must be builtin:NAME (send an object file as object_json), got '" +
                                  command.object_spec + "'");
    }
    shape = ResolveObject(command.object_spec);
    defaults = DefaultParamsFor(command.object_spec);
  }
  ModelParams params = command.config_json.empty() ? defaults : ApplyConfigJson(command.config_json, defaults);
  const Pose2 placement = Placement(command, params);
  return {MakeSimulatedLab(std::move(shape), std::move(defaults), std::move(params), placement, config),
          placement};
}

}  // namespace microdex::device
