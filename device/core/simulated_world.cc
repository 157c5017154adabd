#include "device/core/simulated_world.h"

namespace microdex::device {

SimulatedWorld::SimulatedWorld(SimulatedStage stage, SimulatedObject object)
    : stage_(std::move(stage)), object_(std::move(object)) {}

void SimulatedWorld::Update(double dt_s) {
  stage_.Update(dt_s);
  object_.Update(stage_.TrueFingerCentres(), stage_.Engaged());
}

}  // namespace microdex::device
