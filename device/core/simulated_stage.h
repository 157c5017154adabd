#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "device/core/stage_driver.h"
#include "planner/geometry/pose.h"
#include "planner/search/hand_model.h"

namespace microdex::device {

/// How a simulated stage behaves. Positions are stage-frame centres of the fingers.
struct SimulatedStageConfig {
  StageLimits limits;            ///< one travel box per finger
  std::vector<Vec2> initial_um;  ///< start positions, one per finger (box centres if empty)
  double repeatability_um = 0;   ///< sd of the Gaussian landing error of each move, per axis
  double backlash_um = 0;        ///< dead band per axis on each reversal of direction
  double calibration_scale_error = 0.005;  ///< world = (1 + e) R(rot) stage
  double calibration_rotation_deg = 0.2;   ///< about the stage origin
  std::uint64_t seed = 1;                  ///< drives the repeatability noise
};

/// A simulated multi-finger stage: each finger's actuator moves toward its setpoint
/// at most `max_speed_um_per_s * dt` per `Update`, clamped to its travel box. Every
/// axis has backlash: after a reversal the actuator first takes up the dead band
/// before the finger moves. Each new setpoint is reached with a Gaussian landing
/// error of sd `repeatability_um` per axis, drawn when the setpoint changes. `Read`
/// is what the stage's own sensors report (stage frame, the finger position);
/// `TrueFingerCentres` is where the fingers really are in the world, which differs by
/// the calibration error (a scale and a rotation about the stage origin).
class SimulatedStage : public StageDriver {
 public:
  /// @throws std::invalid_argument for no fingers, a box whose min exceeds its max,
  /// a non-positive speed, negative repeatability or backlash, or initial positions
  /// whose count differs from the boxes', naming the value.
  explicit SimulatedStage(SimulatedStageConfig config);

  const StageLimits& Limits() const override { return config_.limits; }
  /// @throws std::invalid_argument when the count differs from the stage's fingers.
  void Command(std::span<const FingerTarget> setpoints) override;
  std::vector<Vec2> Read() const override { return positions_; }
  void Stop() override;
  void Update(double dt_s) override;
  /// Puts the fingers where an external controller measured them (stage frame, one
  /// per finger), at rest: the stage then only carries the calibration between stage
  /// and world and the engaged flags (SimulatedWorld with a controller).
  /// @throws std::invalid_argument when the count differs from the stage's fingers.
  void Follow(std::span<const Vec2> measured_um);

  /// The world positions of the finger centres: the calibration error applied to
  /// the stage positions.
  std::vector<Vec2> TrueFingerCentres() const;
  /// A world pose expressed in the stage frame (the calibration error undone): what a
  /// camera calibrated on the fingers' stage positions reports.
  Pose2 WorldToStage(const Pose2& world) const;
  /// The commanded engaged flags. The fingers are adhesive, so the simulated object
  /// takes them as the contact state: an engaged finger holds the object.
  const std::vector<bool>& Engaged() const { return engaged_; }
  int fingers() const { return static_cast<int>(positions_.size()); }

 private:
  struct Axis {
    double actuator = 0;  // the drive's position; the finger lags it by the backlash
    double target = 0;
  };
  double CalibrationAngleRad() const;
  void MoveAxis(Axis& axis, double& finger, double step_um);

  SimulatedStageConfig config_;
  std::mt19937_64 rng_;
  std::vector<Vec2> positions_;
  std::vector<Vec2> setpoints_;
  std::vector<Axis> x_axes_;
  std::vector<Axis> y_axes_;
  std::vector<bool> engaged_;
};

/// A stage for `hand`: the hand's travel boxes (or, for the unlimited default hand,
/// boxes of half-width 4 (L_c + r) about the object position, generous enough for
/// any plan's fingers), speed 1000 um/s, the fingers at their homes, no noise, no
/// backlash and no calibration error (set them after).
SimulatedStageConfig DefaultSimulatedStage(const HandModel& hand, const Contour& contour,
                                           double finger_radius_um);

}  // namespace microdex::device
