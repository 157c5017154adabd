#include "device/daemon/simulated_lab.h"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "device/core/tcp_stage.h"

#include "planner/io/config_file.h"
#include "planner/io/object_file.h"

namespace microdex::device {

SimulatedLab MakeSimulatedLab(ObjectShape shape, ModelParams defaults, ModelParams params,
                              const Pose2& placement, const DaemonConfig& config) {
  Contour contour = Contour::Make(shape);
  HandModel hand(params.hand, params.fingers, contour, params.radius_um, params.object_position_um);
  SimulatedStageConfig stage = DefaultSimulatedStage(hand, contour, params.radius_um);
  const SimulationErrors& errors = config.errors;
  stage.limits.max_speed_um_per_s = config.max_speed_um_per_s;
  stage.repeatability_um = errors.repeatability_fraction_of_radius * params.radius_um;
  stage.calibration_scale_error = errors.calibration_scale_error;
  stage.calibration_rotation_deg = errors.calibration_rotation_deg;
  stage.seed = errors.seed;
  const double true_radius_um = params.radius_um * errors.finger_radius_scale;
  SimulatedObject object(contour, true_radius_um, placement);
  auto world = std::make_unique<SimulatedWorld>(SimulatedStage(std::move(stage)), std::move(object));
  return {std::move(shape),  std::move(contour), std::move(defaults), std::move(params),
          std::move(hand),   true_radius_um,     std::move(world)};
}

SimulatedLab MakeSimulatedLab(const DaemonConfig& config) {
  ModelParams defaults = DefaultParamsFor(config.object);
  ModelParams params = config.config_file.empty() ? defaults : ApplyConfigFile(config.config_file, defaults);
  const Pose2 placement = ConfiguredPlacement(params);
  return MakeSimulatedLab(ResolveObject(config.object), std::move(defaults), std::move(params), placement,
                          config);
}

Pose2 ConfiguredPlacement(const ModelParams& params) {
  return {params.object_position_um, params.object_rotation_deg * std::numbers::pi / 180.0};
}

Pose2 RandomPlacement(const ModelParams& params, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Uniform over the disk: the square root of a uniform radius fraction.
  const double distance = params.radius_um * std::sqrt(unit(rng));
  const double direction = 2 * std::numbers::pi * unit(rng);
  const double rotation = std::numbers::pi * (2 * unit(rng) - 1);
  return {params.object_position_um + distance * Vec2{std::cos(direction), std::sin(direction)}, rotation};
}

void AttachConfiguredStage(SimulatedLab& lab, const DaemonConfig& config) {
  const std::optional<std::pair<std::string, int>> address = TcpStageAddress(config.stage);
  if (!address) return;
  TcpStageOptions options;
  options.host = address->first;
  options.port = address->second;
  options.timeout = std::chrono::milliseconds(static_cast<long>(config.stage_timeout_ms));
  auto stage = std::make_unique<TcpStage>(options);
  try {
    lab.world->AttachController(std::move(stage));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(config.stage + ": " + e.what());
  }
}

void PlaceObject(SimulatedLab& lab, const Pose2& placement) {
  lab.world->ReplaceObject(SimulatedObject(lab.contour, lab.true_radius_um, placement));
}

}  // namespace microdex::device
