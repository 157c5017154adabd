#include "device/core/trajectory_follower.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "device/core/trajectory_check.h"

namespace microdex::device {


TrajectoryFollower::TrajectoryFollower(FollowerOptions options) : options_(options) {}

void TrajectoryFollower::Start(Trajectory trajectory) {
  if (trajectory.empty()) throw std::invalid_argument("the trajectory has no waypoints");
  trajectory_ = std::move(trajectory);
  state_ = FollowerState::kRunning;
  reason_.clear();
  time_s_ = 0;
  stalled_for_s_ = 0;
  settling_for_s_ = 0;
  current_waypoint_ = 0;
  max_error_um_ = 0;
}

std::optional<std::string> TrajectoryFollower::StartChecked(Trajectory trajectory,
                                                            const StageLimits& limits) {
  if (auto refusal = CheckTrajectory(trajectory, limits)) return refusal;
  Start(std::move(trajectory));
  return std::nullopt;
}

std::vector<FingerTarget> TrajectoryFollower::SetpointAt(double t_s) const {
  const auto after = std::upper_bound(trajectory_.begin(), trajectory_.end(), t_s,
                                      [](double t, const Waypoint& w) { return t < w.t_s; });
  if (after == trajectory_.begin()) return trajectory_.front().fingers;
  if (after == trajectory_.end()) return trajectory_.back().fingers;
  const Waypoint& a = *(after - 1);
  const Waypoint& b = *after;
  const double f = (t_s - a.t_s) / (b.t_s - a.t_s);
  std::vector<FingerTarget> setpoint = a.fingers;
  for (std::size_t i = 0; i < setpoint.size(); ++i) {
    setpoint[i].position_um =
        a.fingers[i].position_um + f * (b.fingers[i].position_um - a.fingers[i].position_um);
  }
  return setpoint;
}

void TrajectoryFollower::Tick(double dt_s, StageDriver& stage) {
  if (!running()) return;
  time_s_ += dt_s;
  while (current_waypoint_ + 1 < trajectory_.size() &&
         trajectory_[current_waypoint_ + 1].t_s <= time_s_) {
    ++current_waypoint_;
  }
  const std::vector<FingerTarget> setpoint = SetpointAt(time_s_);
  stage.Command(setpoint);
  stage.Update(dt_s);
  const std::vector<Vec2> measured = stage.Read();
  double error = 0;
  for (std::size_t f = 0; f < setpoint.size() && f < measured.size(); ++f) {
    error = std::max(error, Norm(measured[f] - setpoint[f].position_um));
  }
  max_error_um_ = std::max(max_error_um_, error);
  if (time_s_ >= trajectory_.back().t_s) {
    if (error <= options_.settle_error_um) {
      state_ = FollowerState::kSucceeded;
      return;
    }
    settling_for_s_ += dt_s;
    if (settling_for_s_ > options_.stall_timeout_s) {
      Abort(stage, fmt::format("did not settle: following error {:.3f} um above {:.3f} um {:.3f} s after "
                              "the last waypoint",
                              error, options_.settle_error_um, settling_for_s_));
      return;
    }
  }
  stalled_for_s_ = error > options_.stall_error_um ? stalled_for_s_ + dt_s : 0;
  if (stalled_for_s_ > options_.stall_timeout_s) {
    Abort(stage, fmt::format("stalled: following error {:.3f} um above {:.3f} um for more than {:.3f} s "
                            "at t = {:.3f} s",
                            error, options_.stall_error_um, options_.stall_timeout_s, time_s_));
  }
}

void TrajectoryFollower::Abort(StageDriver& stage, std::string reason) {
  stage.Stop();
  state_ = FollowerState::kAborted;
  reason_ = std::move(reason);
}

void TrajectoryFollower::Cancel(StageDriver& stage) {
  if (running()) Abort(stage, "cancelled");
}

double TrajectoryFollower::progress() const {
  if (trajectory_.empty()) return 0;
  const double duration = trajectory_.back().t_s;
  if (duration <= 0) return state_ == FollowerState::kIdle ? 0 : 1;
  return std::clamp(time_s_ / duration, 0.0, 1.0);
}

}  // namespace microdex::device
