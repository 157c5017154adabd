#pragma once

#include <span>
#include <vector>

#include "device/core/simulated_object.h"
#include "device/core/simulated_stage.h"
#include "device/core/stage_driver.h"

namespace microdex::device {

/// The simulated stage and the object it holds, stepped together: the ground truth
/// of a simulated execution. It is itself a StageDriver (commands, reads and stops go
/// to the stage), so a follower or the daemon drives it like any stage and the object
/// follows.
class SimulatedWorld : public StageDriver {
 public:
  SimulatedWorld(SimulatedStage stage, SimulatedObject object);

  const StageLimits& Limits() const override { return stage_.Limits(); }
  void Command(std::span<const FingerTarget> setpoints) override { stage_.Command(setpoints); }
  std::vector<Vec2> Read() const override { return stage_.Read(); }
  void Stop() override { stage_.Stop(); }
  /// One period: the stage moves, then the object follows the fingers' true world
  /// centres and engaged flags.
  void Update(double dt_s) override;

  /// Puts `object` on the stage in place of the current one (an operator changing
  /// or re-placing the part); it takes contacts from the next `Update`.
  void ReplaceObject(SimulatedObject object) { object_ = std::move(object); }

  const SimulatedStage& stage() const { return stage_; }
  const SimulatedObject& object() const { return object_; }
  /// The object's true pose (world frame).
  const Pose2& ObjectPose() const { return object_.pose(); }
  /// The object's true pose in the stage frame (SimulatedStage::WorldToStage): the
  /// frame the plan and the pose sources speak.
  Pose2 ObjectPoseInStage() const { return stage_.WorldToStage(object_.pose()); }

 private:
  SimulatedStage stage_;
  SimulatedObject object_;
};

}  // namespace microdex::device
