#include "device/core/simulated_stage.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace microdex::device {
namespace {

void Validate(const SimulatedStageConfig& config) {
  const StageLimits& limits = config.limits;
  if (limits.travel.empty()) throw std::invalid_argument("a stage needs at least one finger");
  for (std::size_t f = 0; f < limits.travel.size(); ++f) {
    const FingerTravel& box = limits.travel[f];
    if (!(box.min_um.x <= box.max_um.x) || !(box.min_um.y <= box.max_um.y)) {
      throw std::invalid_argument(
          fmt::format("finger {}: travel min ({:g}, {:g}) um exceeds max ({:g}, {:g}) um", f, box.min_um.x,
                     box.min_um.y, box.max_um.x, box.max_um.y));
    }
  }
  if (!(limits.max_speed_um_per_s > 0) || !std::isfinite(limits.max_speed_um_per_s)) {
    throw std::invalid_argument(
        fmt::format("max_speed_um_per_s must be positive, got {:g}", limits.max_speed_um_per_s));
  }
  if (!(config.repeatability_um >= 0)) {
    throw std::invalid_argument(
        fmt::format("repeatability_um must not be negative, got {:g}", config.repeatability_um));
  }
  if (!(config.backlash_um >= 0)) {
    throw std::invalid_argument(
        fmt::format("backlash_um must not be negative, got {:g}", config.backlash_um));
  }
  if (!config.initial_um.empty() && config.initial_um.size() != limits.travel.size()) {
    throw std::invalid_argument(fmt::format("{} initial positions for {} fingers",
                                           config.initial_um.size(), limits.travel.size()));
  }
}

Vec2 BoxCentre(const FingerTravel& box) { return 0.5 * (box.min_um + box.max_um); }

}  // namespace

SimulatedStage::SimulatedStage(SimulatedStageConfig config)
    : config_(std::move(config)), rng_(config_.seed) {
  Validate(config_);
  const std::size_t n = config_.limits.travel.size();
  for (std::size_t f = 0; f < n; ++f) {
    const Vec2 p =
        config_.initial_um.empty() ? BoxCentre(config_.limits.travel[f]) : config_.initial_um[f];
    positions_.push_back(p);
    setpoints_.push_back(p);
    x_axes_.push_back({p.x, p.x});
    y_axes_.push_back({p.y, p.y});
  }
  engaged_.assign(n, false);
}

void SimulatedStage::Command(std::span<const FingerTarget> setpoints) {
  if (setpoints.size() != positions_.size()) {
    throw std::invalid_argument(fmt::format("{} setpoints for a stage of {} fingers",
                                           setpoints.size(), positions_.size()));
  }
  std::normal_distribution<double> noise(0.0, config_.repeatability_um);
  for (std::size_t f = 0; f < setpoints.size(); ++f) {
    engaged_[f] = setpoints[f].engaged;
    const Vec2 p = setpoints[f].position_um;
    if (p == setpoints_[f]) continue;
    setpoints_[f] = p;
    // Repeatability: where a move lands scatters about the setpoint.
    const Vec2 landing = config_.repeatability_um > 0 ? p + Vec2{noise(rng_), noise(rng_)} : p;
    const FingerTravel& box = config_.limits.travel[f];
    x_axes_[f].target = std::clamp(landing.x, box.min_um.x, box.max_um.x);
    y_axes_[f].target = std::clamp(landing.y, box.min_um.y, box.max_um.y);
  }
}

void SimulatedStage::Stop() {
  for (std::size_t f = 0; f < positions_.size(); ++f) {
    x_axes_[f].target = x_axes_[f].actuator;
    y_axes_[f].target = y_axes_[f].actuator;
    setpoints_[f] = positions_[f];
  }
}

void SimulatedStage::Follow(std::span<const Vec2> measured_um) {
  if (measured_um.size() != positions_.size()) {
    throw std::invalid_argument(fmt::format("{} measured positions for a stage of {} fingers",
                                           measured_um.size(), positions_.size()));
  }
  for (std::size_t f = 0; f < positions_.size(); ++f) {
    const Vec2 p = measured_um[f];
    positions_[f] = p;
    setpoints_[f] = p;
    x_axes_[f] = {p.x, p.x};
    y_axes_[f] = {p.y, p.y};
  }
}

void SimulatedStage::MoveAxis(Axis& axis, double& finger, double step_um) {
  axis.actuator += std::clamp(axis.target - axis.actuator, -step_um, step_um);
  // Backlash: the finger follows the drive with a dead band of backlash_um.
  const double half = 0.5 * config_.backlash_um;
  finger = std::clamp(finger, axis.actuator - half, axis.actuator + half);
}

void SimulatedStage::Update(double dt_s) {
  const double step = config_.limits.max_speed_um_per_s * dt_s;
  for (std::size_t f = 0; f < positions_.size(); ++f) {
    MoveAxis(x_axes_[f], positions_[f].x, step);
    MoveAxis(y_axes_[f], positions_[f].y, step);
  }
}

double SimulatedStage::CalibrationAngleRad() const {
  return config_.calibration_rotation_deg * std::numbers::pi / 180.0;
}

std::vector<Vec2> SimulatedStage::TrueFingerCentres() const {
  const double scale = 1.0 + config_.calibration_scale_error;
  std::vector<Vec2> world;
  for (const Vec2& p : positions_) world.push_back(scale * Rotate(p, CalibrationAngleRad()));
  return world;
}

Pose2 SimulatedStage::WorldToStage(const Pose2& world) const {
  const double scale = 1.0 + config_.calibration_scale_error;
  return {(1.0 / scale) * Rotate(world.position_um, -CalibrationAngleRad()),
          world.theta_rad - CalibrationAngleRad()};
}

SimulatedStageConfig DefaultSimulatedStage(const HandModel& hand, const Contour& contour,
                                           double finger_radius_um) {
  SimulatedStageConfig config;
  config.limits.max_speed_um_per_s = 1000.0;
  config.calibration_scale_error = 0;
  config.calibration_rotation_deg = 0;
  const double reach = 4.0 * (contour.characteristic_length_um() + finger_radius_um);
  const Vec2 o = hand.object_position_um();
  for (int f = 0; f < hand.fingers(); ++f) {
    if (hand.unlimited()) {
      config.limits.travel.push_back({o - Vec2{reach, reach}, o + Vec2{reach, reach}});
    } else {
      const FingerBase& base = hand.bases()[f];
      config.limits.travel.push_back({base.region_min_um, base.region_max_um});
    }
    config.initial_um.push_back(hand.HomeWorld(f));
  }
  return config;
}

}  // namespace microdex::device
