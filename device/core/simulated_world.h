#pragma once

#include <vector>

#include "device/core/simulated_object.h"
#include "device/core/simulated_stage.h"

namespace microdex::device {

/// The simulated stage and the object it holds, stepped together: the ground truth
/// of a simulated execution.
class SimulatedWorld {
 public:
  SimulatedWorld(SimulatedStage stage, SimulatedObject object);

  /// One period: the stage moves, then the object follows the fingers' true world
  /// centres and engaged flags.
  void Update(double dt_s);

  SimulatedStage& stage() { return stage_; }
  const SimulatedStage& stage() const { return stage_; }
  const SimulatedObject& object() const { return object_; }
  /// The object's true pose (world frame).
  const Pose2& ObjectPose() const { return object_.pose(); }

 private:
  SimulatedStage stage_;
  SimulatedObject object_;
};

}  // namespace microdex::device
