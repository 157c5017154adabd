#include "device/core/simulated_world.h"

#include <stdexcept>

#include <fmt/format.h>

namespace microdex::device {

SimulatedWorld::SimulatedWorld(SimulatedStage stage, SimulatedObject object)
    : stage_(std::move(stage)), object_(std::move(object)) {}

const StageLimits& SimulatedWorld::Limits() const {
  return controller_ ? controller_->Limits() : stage_.Limits();
}

void SimulatedWorld::Command(std::span<const FingerTarget> setpoints) {
  stage_.Command(setpoints);  // the engaged flags (and, alone, the motion)
  if (controller_) controller_->Command(setpoints);
}

void SimulatedWorld::Stop() {
  stage_.Stop();
  if (controller_) controller_->Stop();
}

void SimulatedWorld::Update(double dt_s) {
  if (controller_) {
    controller_->Update(dt_s);
    stage_.Follow(controller_->Read());
  } else {
    stage_.Update(dt_s);
  }
  object_.Update(stage_.TrueFingerCentres(), stage_.Engaged());
}

std::optional<std::string> SimulatedWorld::Fault() const {
  return controller_ ? controller_->Fault() : std::nullopt;
}

void SimulatedWorld::AttachController(std::unique_ptr<StageDriver> controller) {
  const std::size_t fingers = controller->Limits().travel.size();
  if (fingers != static_cast<std::size_t>(stage_.fingers())) {
    throw std::invalid_argument(fmt::format(
        "the stage controller has {} fingers, the hand {}", fingers, stage_.fingers()));
  }
  controller_ = std::move(controller);
  stage_.Follow(controller_->Read());
}

}  // namespace microdex::device
