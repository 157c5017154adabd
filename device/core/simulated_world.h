#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "device/core/simulated_object.h"
#include "device/core/simulated_stage.h"
#include "device/core/stage_driver.h"

namespace microdex::device {

/// The simulated stage and the object it holds, stepped together: the ground truth
/// of a simulated execution. It is itself a StageDriver (commands, reads and stops go
/// to the stage), so a follower or the daemon drives it like any stage and the object
/// follows.
///
/// With a controller (an external stage, such as TcpStage) the fingers are the
/// controller's: commands, stops and limits go to it, and after each `Update` the
/// simulated stage follows its measured positions (SimulatedStage::Follow), so the
/// object and the camera see the fingers where the controller put them.
class SimulatedWorld : public StageDriver {
 public:
  SimulatedWorld(SimulatedStage stage, SimulatedObject object);

  const StageLimits& Limits() const override;
  void Command(std::span<const FingerTarget> setpoints) override;
  std::vector<Vec2> Read() const override { return stage_.Read(); }
  void Stop() override;
  /// One period: the stage moves (or the controller is polled), then the object
  /// follows the fingers' true world centres and engaged flags.
  void Update(double dt_s) override;
  std::optional<std::string> Fault() const override;

  /// Hands the fingers to `controller` (whose fingers must be the stage's); the
  /// simulated stage follows its positions from now on.
  /// @throws std::invalid_argument when its finger count differs from the stage's.
  void AttachController(std::unique_ptr<StageDriver> controller);
  /// Whether the fingers are an external controller's.
  bool has_controller() const { return controller_ != nullptr; }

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
  std::unique_ptr<StageDriver> controller_;
};

}  // namespace microdex::device
