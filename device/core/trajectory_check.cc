#include "device/core/trajectory_check.h"

#include <cmath>

#include <fmt/format.h>

namespace microdex::device {

namespace {

constexpr double kSpeedTolerance = 1e-6;  // relative

std::optional<std::string> CheckAxis(std::size_t k, std::size_t f, char axis, double value,
                                     double lo, double hi) {
  if (value >= lo && value <= hi) return std::nullopt;
  return fmt::format(
      "waypoint {}: finger {} at {} = {:.3f} um is outside its travel [{:.3f}, {:.3f}] um", k, f, axis,
      value, lo, hi);
}

std::optional<std::string> CheckWaypoint(const Trajectory& trajectory, std::size_t k,
                                         const StageLimits& limits) {
  const Waypoint& w = trajectory[k];
  if (w.fingers.size() != limits.travel.size()) {
    return fmt::format("waypoint {}: {} fingers, the stage has {}", k, w.fingers.size(),
                      limits.travel.size());
  }
  if (!std::isfinite(w.t_s)) return fmt::format("waypoint {}: time {:g} s is not finite", k, w.t_s);
  if (k == 0 && w.t_s < 0) return fmt::format("waypoint 0: time {:g} s is negative", w.t_s);
  if (k > 0 && !(w.t_s > trajectory[k - 1].t_s)) {
    return fmt::format("waypoint {}: time {:.6f} s does not follow {:.6f} s of waypoint {}", k, w.t_s,
                      trajectory[k - 1].t_s, k - 1);
  }
  for (std::size_t f = 0; f < w.fingers.size(); ++f) {
    const Vec2 p = w.fingers[f].position_um;
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      return fmt::format("waypoint {}: finger {} at ({:g}, {:g}) um is not finite", k, f, p.x, p.y);
    }
    const FingerTravel& box = limits.travel[f];
    if (auto bad = CheckAxis(k, f, 'x', p.x, box.min_um.x, box.max_um.x)) return bad;
    if (auto bad = CheckAxis(k, f, 'y', p.y, box.min_um.y, box.max_um.y)) return bad;
    if (k == 0) continue;
    const double distance = Norm(p - trajectory[k - 1].fingers[f].position_um);
    const double speed = distance / (w.t_s - trajectory[k - 1].t_s);
    if (speed > limits.max_speed_um_per_s * (1 + kSpeedTolerance)) {
      return fmt::format("waypoint {}: finger {} moves at {:.3f} um/s, above the limit of {:.3f} um/s",
                        k, f, speed, limits.max_speed_um_per_s);
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> CheckTrajectory(const Trajectory& trajectory,
                                           const StageLimits& limits) {
  if (trajectory.empty()) return "the trajectory has no waypoints";
  for (std::size_t k = 0; k < trajectory.size(); ++k) {
    if (auto bad = CheckWaypoint(trajectory, k, limits)) return bad;
  }
  return std::nullopt;
}

}  // namespace microdex::device
