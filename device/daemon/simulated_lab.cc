#include "device/daemon/simulated_lab.h"

#include "planner/io/config_file.h"
#include "planner/io/object_file.h"

namespace microdex::device {

SimulatedLab MakeSimulatedLab(const DaemonConfig& config) {
  Contour contour = Contour::Make(ResolveObject(config.object));
  ModelParams params = DefaultParamsFor(config.object);
  if (!config.config_file.empty()) params = ApplyConfigFile(config.config_file, params);
  HandModel hand(params.hand, params.fingers, contour, params.radius_um, params.object_position_um);
  SimulatedStageConfig stage = DefaultSimulatedStage(hand, contour, params.radius_um);
  const SimulationErrors& errors = config.errors;
  stage.limits.max_speed_um_per_s = config.max_speed_um_per_s;
  stage.repeatability_um = errors.repeatability_fraction_of_radius * params.radius_um;
  stage.calibration_scale_error = errors.calibration_scale_error;
  stage.calibration_rotation_deg = errors.calibration_rotation_deg;
  stage.seed = errors.seed;
  const double true_radius_um = params.radius_um * errors.finger_radius_scale;
  SimulatedObject object(contour, true_radius_um,
                         Pose2{params.object_position_um, 0.0});
  auto world = std::make_unique<SimulatedWorld>(SimulatedStage(std::move(stage)), std::move(object));
  return {std::move(contour), std::move(params), std::move(hand), true_radius_um, std::move(world)};
}

}  // namespace microdex::device
