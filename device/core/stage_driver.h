#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "device/core/trajectory.h"
#include "planner/geometry/vec.h"

namespace microdex::device {

/// The axis-aligned travel box of one finger's centre, stage frame.
struct FingerTravel {
  Vec2 min_um;
  Vec2 max_um;
};

/// What a stage can do: one travel box per finger and a speed limit for every finger.
struct StageLimits {
  std::vector<FingerTravel> travel;
  double max_speed_um_per_s = 0;
};

/// A multi-finger stage (three 2-DOF piezo positioners in the paper). The simulated
/// stage implements it; a real driver plugs in behind the same interface. Calls come
/// from one thread (the daemon's control loop).
class StageDriver {
 public:
  virtual ~StageDriver() = default;

  /// The stage's travel and speed limits (fixed for the driver's lifetime).
  virtual const StageLimits& Limits() const = 0;
  /// Sets every finger's setpoint (one per finger, in order). The stage moves toward
  /// them during the following `Update` calls, no faster than its speed limit.
  virtual void Command(std::span<const FingerTarget> setpoints) = 0;
  /// The measured finger centres, stage frame, one per finger.
  virtual std::vector<Vec2> Read() const = 0;
  /// Halts every finger at once where it is and holds it there (the setpoints become
  /// the current positions) until the next `Command`.
  virtual void Stop() = 0;
  /// One control period of `dt_s` seconds has passed: the simulation moves; a real
  /// driver polls its controller here.
  virtual void Update(double dt_s) = 0;
  /// Why the stage cannot be driven now (a controller that stopped answering), or
  /// nullopt. The daemon halts the executing goal with this reason and refuses goals
  /// while it lasts. A stage that cannot fail keeps the default.
  virtual std::optional<std::string> Fault() const { return std::nullopt; }
};

}  // namespace microdex::device
