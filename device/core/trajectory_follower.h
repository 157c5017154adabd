#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "device/core/stage_driver.h"
#include "device/core/trajectory.h"

namespace microdex::device {

/// When a follower gives up or is done. The following error is the largest distance
/// between a finger's commanded and measured centre. The follower stalls when it is
/// above `stall_error_um` for longer than `stall_timeout_s` of follower time; it
/// succeeds once the last waypoint's time has passed and the error is at most
/// `settle_error_um`, and aborts when that does not happen within `stall_timeout_s`.
struct FollowerOptions {
  double stall_error_um = 20.0;
  double stall_timeout_s = 0.5;
  double settle_error_um = 5.0;
};

/// The state of a follower.
enum class FollowerState {
  kIdle,       ///< nothing started yet
  kRunning,    ///< following a trajectory
  kSucceeded,  ///< the last waypoint was reached (time over and the error small)
  kAborted,    ///< stopped: stall or cancel; `reason()` says which
};

/// A fixed-rate trajectory follower (the daemon calls `Tick` once per control period).
/// Each tick advances the follower's clock, commands the setpoint interpolated at
/// that time (linear between waypoints; engaged flags of the waypoint reached),
/// advances the stage, and compares the commanded with the measured positions.
/// `Start` does not validate; `StartChecked` does.
class TrajectoryFollower {
 public:
  explicit TrajectoryFollower(FollowerOptions options = {});

  /// Starts following `trajectory` (not empty) from its time 0.
  /// @throws std::invalid_argument for an empty trajectory.
  void Start(Trajectory trajectory);
  /// Starts `trajectory` if CheckTrajectory accepts it for `limits`; otherwise leaves
  /// the follower as it was (nothing moves) and returns the refusal.
  std::optional<std::string> StartChecked(Trajectory trajectory, const StageLimits& limits);
  /// One control period of `dt_s` seconds: command, `stage.Update(dt_s)`, read,
  /// compare (see FollowerOptions). A stall or a failure to settle stops the stage and
  /// aborts with a reason. Does nothing unless running.
  void Tick(double dt_s, StageDriver& stage);
  /// Aborts a running trajectory with reason "cancelled" and stops `stage`.
  void Cancel(StageDriver& stage);

  FollowerState state() const { return state_; }
  bool running() const { return state_ == FollowerState::kRunning; }
  bool succeeded() const { return state_ == FollowerState::kSucceeded; }
  bool aborted() const { return state_ == FollowerState::kAborted; }
  /// Why the follower aborted (empty otherwise).
  const std::string& reason() const { return reason_; }
  /// Elapsed follower time over the trajectory's duration, in [0, 1].
  double progress() const;
  /// The index of the last waypoint whose time has passed.
  std::size_t current_waypoint() const { return current_waypoint_; }
  /// The largest following error seen since `Start`, um.
  double max_following_error_um() const { return max_error_um_; }
  /// The setpoint at follower time `t_s` (clamped to the trajectory's span).
  std::vector<FingerTarget> SetpointAt(double t_s) const;

 private:
  void Abort(StageDriver& stage, std::string reason);

  FollowerOptions options_;
  Trajectory trajectory_;
  FollowerState state_ = FollowerState::kIdle;
  std::string reason_;
  double time_s_ = 0;
  double stalled_for_s_ = 0;
  double settling_for_s_ = 0;
  std::size_t current_waypoint_ = 0;
  double max_error_um_ = 0;
};

}  // namespace microdex::device
