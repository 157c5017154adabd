#pragma once

#include <memory>
#include "device/core/simulated_world.h"
#include "device/daemon/daemon_config.h"
#include "planner/geometry/contour.h"
#include "planner/params.h"
#include "planner/search/hand_model.h"

namespace microdex::device {

/// What the simulated stage of a daemon holds: the object (as planned: its contour,
/// parameters and hand) and the simulated world that executes motions with the
/// configured error sources (true finger radius, calibration, repeatability).
struct SimulatedLab {
  Contour contour;
  ModelParams params;
  HandModel hand;
  double true_radius_um;  ///< the fingers' real radius (the planned one times the error)
  std::unique_ptr<SimulatedWorld> world;
};

/// The lab of `config`: the object of `config.object` under its defaults and
/// `config.config_file`; the stage of DefaultSimulatedStage with the configured speed,
/// repeatability (a fraction of the planned radius), calibration error and seed; the
/// object at the planned placement (the object position, rotation 0), held by
/// fingers of the true radius.
/// @throws std::invalid_argument naming a bad object, configuration or value.
SimulatedLab MakeSimulatedLab(const DaemonConfig& config);

}  // namespace microdex::device
