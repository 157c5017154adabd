#include "server/device_bridge_execution.h"

#include <atomic>
#include <charconv>
#include <cmath>
#include <deque>
#include <numbers>

#include "device/core/trajectory.h"
#include "planner/trajectory/closed_loop.h"
#include "planner/trajectory/finger_trajectory.h"
#include "planner/trajectory/plan_geometry.h"

namespace microdex::server {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kDefaultSpeedUmPerS = 100.0;
// The accepted finger speeds, link timeouts and execution lengths: outside them a
// request is a mistake (a goal of 1e11 s, a heartbeat interval that overflows).
constexpr double kMinSpeedUmPerS = 0.1;
constexpr double kMaxSpeedUmPerS = 10000.0;
constexpr double kMinLinkTimeoutMs = 10.0;
constexpr double kMaxLinkTimeoutMs = 60000.0;
constexpr double kMaxExecutionS = 3600.0;
// How long the fingers hold still at the start grasp before the plan runs.
constexpr double kSettleS = 0.1;
// How long the device may take to show up, to answer a goal, to report a fresh
// frame or stage state, and beyond a goal's duration to finish it.
constexpr milliseconds kDeviceWait(5000);
constexpr milliseconds kAnswerWait(3000);
constexpr milliseconds kFreshWait(3000);
constexpr double kFinishGraceS = 10.0;

std::atomic<std::uint64_t> goal_counter{0};

// `value` as the shortest text that reads back the same ("1e-09", not "0.000000").
std::string Number(double value) {
  char text[32];
  return std::string(text, std::to_chars(text, text + sizeof text, value).ptr);
}

// The device's events for one execution, queued by the bridge's thread.
class EventQueue {
 public:
  explicit EventQueue(DeviceBridge& bridge) : bridge_(bridge) {
    id_ = bridge_.Subscribe([this](const DeviceEvent& event) {
      {
        std::lock_guard lock(mutex_);
        events_.push_back(event);
      }
      ready_.notify_one();
    });
  }
  ~EventQueue() { bridge_.Unsubscribe(id_); }

  std::optional<DeviceEvent> Next(milliseconds timeout) {
    std::unique_lock lock(mutex_);
    if (!ready_.wait_for(lock, timeout, [this] { return !events_.empty(); })) return std::nullopt;
    DeviceEvent event = std::move(events_.front());
    events_.pop_front();
    return event;
  }

 private:
  DeviceBridge& bridge_;
  std::uint64_t id_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<DeviceEvent> events_;
};

// The object's rotation, unwrapped over successive tracked poses (each frame turns
// the object by far less than half a turn).
class RotationTracker {
 public:
  explicit RotationTracker(const dds::ObjectPose& start)
      : start_rad_(start.pose_stage.theta_rad), last_raw_rad_(start_rad_), unwrapped_rad_(start_rad_),
        last_(start) {}

  // Frames where the tracker lost the object carry a stale pose: noted, not used.
  void Add(const dds::ObjectPose& pose) {
    if (pose.stamp_ns <= last_.stamp_ns) return;
    if (!pose.tracking_ok) {
      lost_ = true;
      return;
    }
    const double step = std::remainder(pose.pose_stage.theta_rad - last_raw_rad_, 2 * std::numbers::pi);
    last_raw_rad_ = pose.pose_stage.theta_rad;
    unwrapped_rad_ += step;
    last_ = pose;
  }
  /// The rotation since the start, degrees.
  double RotationDeg() const { return (unwrapped_rad_ - start_rad_) * kDegPerRad; }
  /// The latest pose with its unwrapped rotation.
  Pose2 Pose() const { return {last_.pose_stage.position_um, unwrapped_rad_}; }
  std::int64_t stamp_ns() const { return last_.stamp_ns; }
  bool lost() const { return lost_; }

 private:
  double start_rad_;
  double last_raw_rad_;
  double unwrapped_rad_;
  dds::ObjectPose last_;
  bool lost_ = false;
};

v1::GoalState ToProto(dds::GoalState state) {
  switch (state) {
    case dds::GoalState::kAccepted: return v1::GOAL_STATE_ACCEPTED;
    case dds::GoalState::kRejected: return v1::GOAL_STATE_REJECTED;
    case dds::GoalState::kExecuting: return v1::GOAL_STATE_EXECUTING;
    case dds::GoalState::kSucceeded: return v1::GOAL_STATE_SUCCEEDED;
    case dds::GoalState::kCanceled: return v1::GOAL_STATE_CANCELED;
    case dds::GoalState::kAborted: return v1::GOAL_STATE_ABORTED;
  }
  return v1::GOAL_STATE_UNSPECIFIED;
}

// Moves the fingers, free, from where they are to the first frame's positions, then
// engages the first frame's fingers and runs `frames` (times shifted after the
// approach). `speed` bounds the approach as BuildTrajectory bounds the plan.
device::Trajectory WithApproach(const std::vector<Vec2>& from, std::span<const TrajectoryFrame> frames,
                                double speed_um_per_s) {
  const device::Trajectory planned = device::ToStageTrajectory(frames);
  device::Trajectory trajectory;
  device::Waypoint start{0.0, {}};
  device::Waypoint arrive{0.0, {}};
  double distance = 0;
  for (size_t f = 0; f < from.size(); ++f) {
    start.fingers.push_back({from[f], false});
    arrive.fingers.push_back({planned.front().fingers[f].position_um, false});
    distance = std::max(distance, Norm(planned.front().fingers[f].position_um - from[f]));
  }
  arrive.t_s = std::max(distance / speed_um_per_s, kSettleS);
  trajectory.push_back(start);
  trajectory.push_back(arrive);
  for (device::Waypoint w : planned) {
    w.t_s += arrive.t_s + kSettleS;
    trajectory.push_back(std::move(w));
  }
  return trajectory;
}

// The outcome of one goal.
struct GoalOutcome {
  dds::GoalState state = dds::GoalState::kAborted;
  std::string reason;
  std::int64_t stamp_ns = 0;
};

class Execution {
 public:
  Execution(DeviceBridge& bridge, const CallControl& control, const ExecutionSink& sink,
            double link_timeout_ms)
      : bridge_(bridge), control_(control), sink_(sink), link_timeout_ms_(link_timeout_ms),
        events_(bridge) {}

  // Sends `trajectory` as one goal and waits for its end, reporting as it goes.
  GoalOutcome Run(device::Trajectory trajectory, int step, RotationTracker& rotation) {
    dds::TrajectoryGoal goal;
    goal.goal_id = bridge_.executor() + "-" + std::to_string(++goal_counter);
    goal.link_timeout_ms = link_timeout_ms_;
    const double duration_s = trajectory.back().t_s;
    goal.trajectory = std::move(trajectory);
    const std::string id = goal.goal_id;
    bridge_.SendGoal(std::move(goal));
    ++goals_;
    const Clock::time_point sent = Clock::now();
    const Clock::time_point give_up =
        sent + std::chrono::duration_cast<Clock::duration>(
                   std::chrono::duration<double>(duration_s + kFinishGraceS));
    bool answered = false, cancel_sent = false;
    while (true) {
      if (control_.IsCancelled() && !cancel_sent) {
        bridge_.Cancel(id);
        cancel_sent = true;
      }
      const Clock::time_point now = Clock::now();
      if ((!answered && now - sent > kAnswerWait) || now > give_up) {
        bridge_.Cancel(id);
        return {dds::GoalState::kAborted,
                answered ? "the device did not finish the goal in time" : "the device did not answer the goal",
                dds::NowNs()};
      }
      const std::optional<DeviceEvent> event = events_.Next(milliseconds(50));
      if (!event) continue;
      if (const auto* pose = std::get_if<dds::ObjectPose>(&*event)) {
        rotation.Add(*pose);
        v1::ExecuteEvent out;
        *out.mutable_pose() = PoseToProto(*pose);
        sink_.latest(std::move(out));
      } else if (const auto* feedback = std::get_if<dds::GoalFeedback>(&*event)) {
        if (feedback->goal_id != id) continue;
        v1::ExecuteEvent out;
        v1::ExecuteFeedback& f = *out.mutable_feedback();
        f.set_goal_id(id);
        f.set_t_s(feedback->t_s);
        f.set_waypoint_index(feedback->waypoint_index);
        f.set_waypoint_count(feedback->waypoint_count);
        f.set_max_following_error_um(feedback->max_following_error_um);
        f.set_step(step);
        sink_.latest(std::move(out));
      } else if (const auto* status = std::get_if<dds::GoalStatus>(&*event)) {
        if (status->goal_id != id) continue;
        answered = true;
        v1::ExecuteEvent out;
        *out.mutable_goal() = GoalToProto(*status);
        sink_.send(std::move(out));
        if (dds::IsTerminal(status->state)) return {status->state, status->reason, status->stamp_ns};
      }
    }
  }

  // Waits for a frame taken after `after_ns` (the end of a goal) and adds it.
  void WaitFreshPose(std::int64_t after_ns, RotationTracker& rotation) {
    const Clock::time_point end = Clock::now() + kFreshWait;
    while (rotation.stamp_ns() <= after_ns && Clock::now() < end) {
      const std::optional<DeviceEvent> event = events_.Next(milliseconds(50));
      if (event == std::nullopt) continue;
      if (const auto* pose = std::get_if<dds::ObjectPose>(&*event)) rotation.Add(*pose);
    }
    if (rotation.stamp_ns() <= after_ns) throw DeviceUnavailable("the device published no tracked pose");
  }

  // The fingers' measured positions after `after_ns`.
  std::vector<Vec2> FreshFingers(std::int64_t after_ns) const {
    const Clock::time_point end = Clock::now() + kFreshWait;
    while (Clock::now() < end) {
      const std::optional<dds::StageState> stage = bridge_.LatestStage();
      if (stage && stage->stamp_ns > after_ns) {
        std::vector<Vec2> fingers;
        for (const device::FingerTarget& f : stage->fingers) fingers.push_back(f.position_um);
        return fingers;
      }
      std::this_thread::sleep_for(milliseconds(10));
    }
    throw DeviceUnavailable("the device published no stage state");
  }

  int goals() const { return goals_; }

 private:
  DeviceBridge& bridge_;
  const CallControl& control_;
  const ExecutionSink& sink_;
  const double link_timeout_ms_;
  EventQueue events_;
  int goals_ = 0;
};

}  // namespace

v1::TrackedPose PoseToProto(const dds::ObjectPose& pose) {
  v1::TrackedPose out;
  out.set_x_um(pose.pose_stage.position_um.x);
  out.set_y_um(pose.pose_stage.position_um.y);
  out.set_theta_deg(pose.pose_stage.theta_rad * kDegPerRad);
  out.set_tracking_ok(pose.tracking_ok);
  out.set_score(pose.score);
  out.set_frame(pose.frame);
  out.set_stamp_ns(pose.stamp_ns);
  return out;
}

v1::GoalUpdate GoalToProto(const dds::GoalStatus& status) {
  v1::GoalUpdate out;
  out.set_goal_id(status.goal_id);
  out.set_state(ToProto(status.state));
  out.set_reason(status.reason);
  out.set_progress(status.progress);
  return out;
}

v1::ExecuteResult RunExecution(DeviceBridge& bridge, const Plan& found, const Problem& problem,
                               const v1::ExecuteRequest& request, const CallControl& control,
                               const ExecutionSink& sink) {
  TrajectoryOptions options;
  options.max_speed_um_per_s = request.has_finger_speed_um_per_s() ? request.finger_speed_um_per_s()
                                                                   : kDefaultSpeedUmPerS;
  if (!(options.max_speed_um_per_s >= kMinSpeedUmPerS && options.max_speed_um_per_s <= kMaxSpeedUmPerS)) {
    throw std::invalid_argument("finger_speed_um_per_s must be in " + Number(kMinSpeedUmPerS) + ".." +
                                Number(kMaxSpeedUmPerS) + ", got " + Number(options.max_speed_um_per_s));
  }
  const double link_timeout_ms = request.has_link_timeout_ms() ? request.link_timeout_ms() : 0.0;
  if (request.has_link_timeout_ms() &&
      !(link_timeout_ms >= kMinLinkTimeoutMs && link_timeout_ms <= kMaxLinkTimeoutMs)) {
    throw std::invalid_argument("link_timeout_ms must be in " + Number(kMinLinkTimeoutMs) + ".." +
                                Number(kMaxLinkTimeoutMs) + ", got " + Number(link_timeout_ms));
  }
  if (request.mode() != v1::EXECUTION_MODE_OPEN_LOOP && request.mode() != v1::EXECUTION_MODE_CLOSED_LOOP) {
    throw std::invalid_argument("mode must be open loop (0) or closed loop (1), got " +
                                std::to_string(request.mode()));
  }
  v1::ExecuteResult result;
  result.set_plan_status(static_cast<v1::PlanStatus>(static_cast<int>(found.status)));
  result.set_requested_deg(found.rotation_deg_requested);
  result.set_planned_reached_deg(found.rotation_deg_reached);
  if (found.status != PlanStatus::kFound) {
    result.set_reason("no plan to execute: the plan's status is " + ToString(found.status));
    return result;
  }
  if (found.goal_index == 0) {
    throw std::invalid_argument("the requested rotation of " + Number(found.rotation_deg_requested) +
                                " deg rounds to 0 rotation steps of " + Number(found.rotation_step_deg) +
                                " deg: nothing to execute");
  }
  Plan plan = found;
  FillPlanGeometry(plan, problem.sampled(), problem.hand());
  const std::vector<TrajectoryFrame> frames =
      BuildTrajectory(plan, problem.sampled(), problem.hand(), options);
  if (!frames.empty() && frames.back().time_s > kMaxExecutionS) {
    throw std::invalid_argument("the trajectory would take " + Number(frames.back().time_s) +
                                " s at finger_speed_um_per_s " + Number(options.max_speed_um_per_s) +
                                ", longer than " + Number(kMaxExecutionS) + " s: raise the speed");
  }
  if (!bridge.WaitForDevice(kDeviceWait)) {
    throw DeviceUnavailable("no microdex-device answers in DDS domain " + std::to_string(bridge.domain_id()));
  }
  const bool closed = request.mode() == v1::EXECUTION_MODE_CLOSED_LOOP;
  const int steps = static_cast<int>(plan.steps.size());

  const Clock::time_point started = Clock::now();
  // Five beats per link timeout (the device's default, 500 ms, when none is given).
  const milliseconds beat(static_cast<int>(link_timeout_ms > 0 ? std::max(10.0, link_timeout_ms / 5) : 100));
  const DeviceBridge::Lease lease(bridge, beat);
  Execution execution(bridge, control, sink, link_timeout_ms);
  const std::optional<dds::ObjectPose> first_pose = bridge.LatestPose();
  if (!first_pose) throw DeviceUnavailable("the device has published no tracked pose");
  RotationTracker rotation(*first_pose);
  const std::vector<Vec2> at_start = execution.FreshFingers(0);

  GoalOutcome outcome;
  if (!closed) {
    outcome = execution.Run(WithApproach(at_start, frames, options.max_speed_um_per_s), -1, rotation);
  } else {
    outcome = execution.Run(WithApproach(at_start, StepFrames(frames, 0), options.max_speed_um_per_s), 0,
                            rotation);
    for (int k = 1; k < steps && outcome.state == dds::GoalState::kSucceeded; ++k) {
      execution.WaitFreshPose(outcome.stamp_ns, rotation);
      const std::vector<Vec2> fingers = execution.FreshFingers(outcome.stamp_ns);
      const std::vector<TrajectoryFrame> step_frames = CorrectedStepFrames(
          plan, problem.sampled(), problem.hand(), k, rotation.Pose(), fingers, options,
          ClosedLoopRollEndRad(plan, problem.sampled(), k));
      outcome = execution.Run(device::ToStageTrajectory(step_frames), k, rotation);
    }
  }
  // The final rotation is the one tracked after the goal ended, also when it was
  // stopped (an emergency stop halts the object mid-roll).
  bool stale = false;
  try {
    execution.WaitFreshPose(outcome.stamp_ns, rotation);
  } catch (const DeviceUnavailable&) {
    if (outcome.state == dds::GoalState::kSucceeded) throw;
    stale = true;
  }
  result.set_completed(outcome.state == dds::GoalState::kSucceeded);
  if (!result.completed()) {
    result.set_reason("goal " + std::string(dds::ToString(outcome.state)) +
                      (outcome.reason.empty() ? "" : ": " + outcome.reason) +
                      (stale ? " (no tracked pose since: the final rotation is the last one tracked)" : ""));
  }
  result.set_tracked_final_deg(rotation.RotationDeg());
  const double tracked = result.tracked_final_deg();
  result.set_error_vs_planned_percent(100.0 * std::abs(tracked - plan.rotation_deg_reached) /
                                      std::abs(plan.rotation_deg_reached));
  result.set_error_vs_requested_percent(100.0 * std::abs(tracked - plan.rotation_deg_requested) /
                                        std::abs(plan.rotation_deg_requested));
  result.set_tracking_lost(rotation.lost());
  result.set_goals(execution.goals());
  result.set_seconds(std::chrono::duration<double>(Clock::now() - started).count());
  return result;
}

}  // namespace microdex::server
