#pragma once

#include <cstdint>
#include <memory>

#include "device/core/simulated_world.h"
#include "device/daemon/daemon_config.h"
#include "planner/geometry/contour.h"
#include "planner/contact/params.h"
#include "planner/search/hand_model.h"

namespace microdex::device {

/// What the simulated stage of a daemon holds: the object (as planned: its contour,
/// parameters and hand) and the simulated world that executes motions with the
/// configured error sources (true finger radius, calibration, repeatability).
struct SimulatedLab {
  ObjectShape shape;      ///< the object as described (what a new lab for it starts from)
  Contour contour;
  ModelParams defaults;   ///< the object's default parameters, before any configuration
  ModelParams params;     ///< the defaults under the configuration: what plans use
  HandModel hand;
  double true_radius_um;  ///< the fingers' real radius (the planned one times the error)
  std::unique_ptr<SimulatedWorld> world;
};

/// The lab of `shape` under `params` (the configuration over `defaults`): the stage of DefaultSimulatedStage for its hand
/// with the configured speed, repeatability (a fraction of the planned radius),
/// calibration error and seed, the fingers at their homes; the object at world pose
/// `placement`, held by fingers of the true radius.
/// @throws std::invalid_argument naming a bad object, configuration or value.
SimulatedLab MakeSimulatedLab(ObjectShape shape, ModelParams defaults, ModelParams params,
                              const Pose2& placement, const DaemonConfig& config);

/// The lab of `config`: the object of `config.object` under its defaults and
/// `config.config_file`, at the configuration's placement (ConfiguredPlacement).
/// @throws std::invalid_argument naming a bad object, configuration or value.
SimulatedLab MakeSimulatedLab(const DaemonConfig& config);

/// Where a lab puts the object of `params` when not told otherwise: the configuration's
/// placement (object_position_um, object_rotation_deg).
Pose2 ConfiguredPlacement(const ModelParams& params);

/// A random placement of the object of `params` near the hand's centre, drawn from
/// `seed`: within one finger radius of the object position, at any rotation.
Pose2 RandomPlacement(const ModelParams& params, std::uint64_t seed);

/// Hands the fingers of `lab` to the stage driver `config.stage` names: nothing for
/// "sim"; for "tcp:HOST:PORT" the external controller there (TcpStage, with
/// `config.stage_timeout_ms`), whose positions the simulated world follows from now on.
/// @throws std::runtime_error when the controller cannot be reached or does not fit
/// the hand (another number of fingers).
void AttachConfiguredStage(SimulatedLab& lab, const DaemonConfig& config);

/// Replaces the object of `lab` by a fresh one (no contacts) at world pose `placement`.
void PlaceObject(SimulatedLab& lab, const Pose2& placement);

}  // namespace microdex::device
