#include "server/device_bridge_execution.h"

#include <atomic>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "device/core/trajectory.h"
#include "identity/content_id.h"
#include "planner/base/number_text.h"
#include "planner/geometry/symmetry.h"
#include "planner/trajectory/closed_loop.h"
#include "planner/trajectory/finger_trajectory.h"
#include "planner/trajectory/plan_geometry.h"
#include "server/device_event_queue.h"
#include "server/goal_plan.h"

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
// How long beyond a goal's duration the device may take to finish it.
constexpr double kFinishGraceS = 10.0;

std::atomic<std::uint64_t> goal_counter{0};
std::atomic<std::uint64_t> execution_counter{0};

// The object's rotation, unwrapped over successive tracked poses (each frame turns
// the object by far less than half a turn).
class RotationTracker {
 public:
  // `plan_start_rad`: the plan's start rotation (of the object as placed), which the
  // measured start stands for: the requested rotation counts from where the camera
  // found the object.
  RotationTracker(const dds::ObjectPose& start, double plan_start_rad)
      : start_rad_(start.pose_stage.theta_rad), start_um_(start.pose_stage.position_um),
        last_raw_rad_(start_rad_), unwrapped_rad_(start_rad_),
        plan_offset_rad_(start_rad_ - plan_start_rad), last_(start) {}

  // Frames where the tracker lost the object carry a stale pose: noted, not used.
  // A daemon numbers its frames from 0, so a newer pose with a frame number not above
  // the last one is a restarted daemon's: its scene is not the one this execution
  // moved, and its pose is not used either.
  void Add(const dds::ObjectPose& pose) {
    if (pose.stamp_ns <= last_.stamp_ns) return;
    if (pose.frame <= last_.frame) {
      device_restarted_ = true;
      return;
    }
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
  /// The latest pose with its unwrapped rotation, counted from the plan's start: the
  /// plan runs from where the camera found the object, not from where it was meant
  /// to lie.
  Pose2 Pose() const { return {last_.pose_stage.position_um, unwrapped_rad_ - plan_offset_rad_}; }
  /// The latest position less the start's, um.
  Vec2 DisplacementUm() const { return last_.pose_stage.position_um - start_um_; }
  std::int64_t stamp_ns() const { return last_.stamp_ns; }
  bool lost() const { return lost_; }
  /// A restarted daemon published a pose: the tracked rotation stops at the last pose
  /// of the daemon that executed.
  bool device_restarted() const { return device_restarted_; }

 private:
  double start_rad_;
  Vec2 start_um_;
  double last_raw_rad_;
  double unwrapped_rad_;
  double plan_offset_rad_;
  dds::ObjectPose last_;
  bool lost_ = false;
  bool device_restarted_ = false;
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

// A goal's trajectory and the time in it at which the plan's frames begin (after an
// approach; 0 without one).
struct GoalMotion {
  device::Trajectory trajectory;
  double plan_start_s = 0;
};

// Moves the fingers, free, from where they are to the first frame's positions, then
// engages the first frame's fingers and runs `frames` (times shifted after the
// approach). `speed` bounds the approach as BuildTrajectory bounds the plan.
GoalMotion WithApproach(const std::vector<Vec2>& from, std::span<const TrajectoryFrame> frames,
                        double speed_um_per_s) {
  const device::Trajectory planned = device::ToStageTrajectory(frames);
  std::vector<Vec2> grasp;
  for (const device::FingerTarget& f : planned.front().fingers) grasp.push_back(f.position_um);
  device::Trajectory trajectory = device::FreeMove(from, grasp, speed_um_per_s, kSettleS);
  const double plan_start_s = trajectory.back().t_s + kSettleS;
  for (device::Waypoint w : planned) {
    w.t_s += plan_start_s;
    trajectory.push_back(std::move(w));
  }
  return {std::move(trajectory), plan_start_s};
}

// `frames` moved by `offset_um` (the measured object position less the planned one).
std::vector<TrajectoryFrame> Translated(std::vector<TrajectoryFrame> frames, Vec2 offset_um) {
  for (TrajectoryFrame& frame : frames) {
    for (Vec2& finger : frame.fingers_world_um) finger = finger + offset_um;
  }
  return frames;
}

// The plan step under way and the planned rotation from the start (degrees) at time
// `t_s` of the planned `frames` (linear between frames, the last one after the end).
std::pair<int, double> PlannedAt(std::span<const TrajectoryFrame> frames, double t_s) {
  const double t = frames.front().time_s + t_s;
  const auto after = std::upper_bound(frames.begin(), frames.end(), t,
                                      [](double time, const TrajectoryFrame& f) { return time < f.time_s; });
  const double start_rad = frames.front().theta_rad;
  if (after == frames.begin()) return {frames.front().step, 0.0};
  const TrajectoryFrame& before = *(after - 1);
  if (after == frames.end()) return {before.step, (before.theta_rad - start_rad) * kDegPerRad};
  const double share = (t - before.time_s) / (after->time_s - before.time_s);
  const double theta_rad = before.theta_rad + share * (after->theta_rad - before.theta_rad);
  return {after->step, (theta_rad - start_rad) * kDegPerRad};
}

// The outcome of one goal.
struct GoalOutcome {
  dds::GoalState state = dds::GoalState::kAborted;
  std::string reason;
  std::int64_t stamp_ns = 0;
};

// One execution of the planned `frames`: its goals sent one after the other, and
// what it reports as it goes (goal updates, feedback, poses, ExecutionProgress).
class Execution {
 public:
  Execution(DeviceBridge& bridge, const CallControl& control, const ExecutionSink& sink,
            double link_timeout_ms, const dds::DeviceInfo& device,
            const std::vector<TrajectoryFrame>& frames, int steps, dds::GoalPlan plan)
      : bridge_(bridge), control_(control), sink_(sink), link_timeout_ms_(link_timeout_ms),
        object_id_(device.object_id), hand_digest_(device.hand_digest), frames_(frames),
        steps_(steps), plan_(std::move(plan)), events_(bridge) {}

  // Sends `motion` (ending with the planned `frames`; the execution's `last` goal or
  // not) as one goal and waits for its end, reporting as it goes. `step` is the plan
  // step it executes, -1 for all of them (open loop).
  GoalOutcome Run(GoalMotion motion, std::span<const TrajectoryFrame> frames, bool last, int step,
                  RotationTracker& rotation) {
    device::Trajectory& trajectory = motion.trajectory;
    // The trajectory time of the plan at the goal's time 0.
    const double plan_time_at_goal_s = plan_time_s_ - motion.plan_start_s;
    dds::TrajectoryGoal goal;
    goal.plan = GoalPlanOf(plan_, trajectory, frames, last);
    goal.goal_id = bridge_.executor() + "-" + std::to_string(++goal_counter);
    goal.link_timeout_ms = link_timeout_ms_;
    goal.object_id = object_id_;
    goal.hand_digest = hand_digest_;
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
        if (rotation.device_restarted()) {
          return {dds::GoalState::kAborted, "the device restarted during the goal", dds::NowNs()};
        }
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
        // On the device's own goal clock (a simulated stage under load runs it slower
        // than the wall clock, so the poses' stamps would not match it), with the
        // rotation tracked last.
        const double plan_time_s = plan_time_at_goal_s + feedback->t_s;
        if (plan_time_s >= 0) SendProgress(plan_time_s, step, rotation, false);
      } else if (const auto* status = std::get_if<dds::GoalStatus>(&*event)) {
        if (status->goal_id != id) continue;
        answered = true;
        v1::ExecuteEvent out;
        *out.mutable_goal() = GoalToProto(*status);
        sink_.send(std::move(out));
        if (dds::IsTerminal(status->state)) {
          plan_time_s_ = plan_time_at_goal_s + duration_s;
          return {status->state, status->reason, status->stamp_ns};
        }
      }
    }
  }

  // Waits for a frame taken after `after_ns` (the end of a goal) and adds it.
  void WaitFreshPose(std::int64_t after_ns, RotationTracker& rotation) {
    const Clock::time_point end = Clock::now() + kFreshWait;
    while (rotation.stamp_ns() <= after_ns && !rotation.device_restarted() && Clock::now() < end) {
      const std::optional<DeviceEvent> event = events_.Next(milliseconds(50));
      if (event == std::nullopt) continue;
      if (const auto* pose = std::get_if<dds::ObjectPose>(&*event)) rotation.Add(*pose);
    }
    if (rotation.device_restarted()) {
      throw DeviceUnavailable("the device restarted before it tracked the object after the goal");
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

  // The last progress event, after the execution ended: at the end of the
  // trajectory when every goal succeeded, else where the last one was.
  void SendFinalProgress(bool completed, RotationTracker& rotation) {
    SendProgress(completed ? std::max(plan_time_s_, last_progress_s_) : last_progress_s_, -1, rotation,
                 true);
  }

  int goals() const { return goals_; }

 private:
  // Sends where the execution is at trajectory time `plan_time_s` to the caller and
  // every watcher; `step` -1: the planned step at that time.
  void SendProgress(double plan_time_s, int step, const RotationTracker& rotation, bool final) {
    const auto [planned_step, planned_deg] = PlannedAt(frames_, plan_time_s);
    v1::ExecutionProgress progress;
    progress.set_execution_id(plan_.execution_id);
    progress.set_step(step >= 0 ? step : planned_step);
    progress.set_steps(steps_);
    progress.set_t_s(plan_time_s);
    progress.set_planned_deg(planned_deg);
    progress.set_tracked_deg(rotation.RotationDeg());
    progress.set_tracked_dx_um(rotation.DisplacementUm().x);
    progress.set_tracked_dy_um(rotation.DisplacementUm().y);
    progress.set_final(final);
    last_progress_s_ = plan_time_s;
    bridge_.Announce(progress);
    v1::ExecuteEvent out;
    *out.mutable_execution() = std::move(progress);
    sink_.send(std::move(out));
  }

  DeviceBridge& bridge_;
  const CallControl& control_;
  const ExecutionSink& sink_;
  const double link_timeout_ms_;
  const std::string object_id_;
  const std::string hand_digest_;
  const std::vector<TrajectoryFrame>& frames_;
  const int steps_;
  const dds::GoalPlan plan_;  // what every goal's recording says of the execution
  DeviceEventQueue events_;
  int goals_ = 0;
  double plan_time_s_ = 0;      // the trajectory time reached by the goals done
  double last_progress_s_ = 0;  // the trajectory time of the last progress event
};

// How far the tracked object may lie, before any motion, from where it was measured
// when the plan was made: a few frames' noise (about 0.2 um and 0.1 degree) is far
// below; an object moved meanwhile (a reset) would make the planned grasps miss it.
constexpr double kStartToleranceUm = 2.0;
constexpr double kStartToleranceDeg = 2.0;

// Why the plan must not start from the tracked pose `tracked` (stage frame), planned
// for the object at `start` (its rotation on the branch of the outline's symmetry
// nearest to the tracked one).
std::optional<std::string> StartMismatch(const Pose2& tracked, const Pose2& start) {
  const double distance = Norm(tracked.position_um - start.position_um);
  const double turn_deg = std::abs(tracked.theta_rad - start.theta_rad) * kDegPerRad;
  if (distance <= kStartToleranceUm && turn_deg <= kStartToleranceDeg) return std::nullopt;
  return fmt::format(
      "the object lies at ({:.3f}, {:.3f}) um, {:.2f} deg, the plan starts it at ({:.3f}, {:.3f}) um, {:.2f} deg "
      "(at most {:.1f} um and {:.1f} deg apart): it moved since the plan was made; execute again",
      tracked.position_um.x, tracked.position_um.y, tracked.theta_rad * kDegPerRad, start.position_um.x,
      start.position_um.y, start.theta_rad * kDegPerRad, kStartToleranceUm, kStartToleranceDeg);
}

// The device's info, waiting for it a moment after the device shows up.
std::optional<dds::DeviceInfo> FreshInfo(const DeviceBridge& bridge) {
  const Clock::time_point end = Clock::now() + kFreshWait;
  while (!bridge.LatestInfo()) {
    if (Clock::now() >= end) throw DeviceUnavailable("the device published no device info");
    std::this_thread::sleep_for(milliseconds(10));
  }
  return bridge.LatestInfo();
}

// What an ExecuteRequest asks for besides its plan, checked.
struct ExecutionSettings {
  TrajectoryOptions trajectory;  // at the requested finger speed
  double link_timeout_ms = 0;    // 0: the daemon's default
  bool closed_loop = false;
};

// The settings of `request`.
// @throws std::invalid_argument for a speed, link timeout or mode out of range.
ExecutionSettings SettingsOf(const v1::ExecuteRequest& request) {
  ExecutionSettings settings;
  double& speed = settings.trajectory.max_speed_um_per_s;
  speed = request.has_finger_speed_um_per_s() ? request.finger_speed_um_per_s() : kDefaultSpeedUmPerS;
  if (!(speed >= kMinSpeedUmPerS && speed <= kMaxSpeedUmPerS)) {
    throw std::invalid_argument("finger_speed_um_per_s must be in " + NumberText(kMinSpeedUmPerS) + ".." +
                                NumberText(kMaxSpeedUmPerS) + ", got " + NumberText(speed));
  }
  settings.link_timeout_ms = request.has_link_timeout_ms() ? request.link_timeout_ms() : 0.0;
  if (request.has_link_timeout_ms() &&
      !(settings.link_timeout_ms >= kMinLinkTimeoutMs && settings.link_timeout_ms <= kMaxLinkTimeoutMs)) {
    throw std::invalid_argument("link_timeout_ms must be in " + NumberText(kMinLinkTimeoutMs) + ".." +
                                NumberText(kMaxLinkTimeoutMs) + ", got " + NumberText(settings.link_timeout_ms));
  }
  if (request.mode() != v1::EXECUTION_MODE_OPEN_LOOP && request.mode() != v1::EXECUTION_MODE_CLOSED_LOOP) {
    throw std::invalid_argument("mode must be open loop (0) or closed loop (1), got " +
                                std::to_string(request.mode()));
  }
  settings.closed_loop = request.mode() == v1::EXECUTION_MODE_CLOSED_LOOP;
  return settings;
}

// The planned trajectory of `plan` (whose geometry this fills in) at the settings' speed.
// @throws std::invalid_argument when it would run longer than kMaxExecutionS.
std::vector<TrajectoryFrame> PlannedFrames(Plan& plan, const Problem& problem,
                                           const TrajectoryOptions& options) {
  FillPlanGeometry(plan, problem.sampled(), problem.hand());
  std::vector<TrajectoryFrame> frames = BuildTrajectory(plan, problem.sampled(), problem.hand(), options);
  if (!frames.empty() && frames.back().time_s > kMaxExecutionS) {
    throw std::invalid_argument("the trajectory would take " + NumberText(frames.back().time_s) +
                                " s at finger_speed_um_per_s " + NumberText(options.max_speed_um_per_s) +
                                ", longer than " + NumberText(kMaxExecutionS) + " s: raise the speed");
  }
  return frames;
}

// Runs the goals of `plan` from the fingers' positions `at_start`: open loop, one goal
// (approach and the whole trajectory `frames`, already at the measured position);
// closed loop, the approach with the first step, then each further step corrected
// from the pose tracked after the previous one (at its measured position), while the
// steps succeed. The outcome of the last goal sent.
GoalOutcome RunGoals(Execution& execution, const Plan& plan, const Problem& problem,
                     const std::vector<TrajectoryFrame>& frames, const ExecutionSettings& settings,
                     const std::vector<Vec2>& at_start, RotationTracker& rotation) {
  const double speed = settings.trajectory.max_speed_um_per_s;
  if (!settings.closed_loop) return execution.Run(WithApproach(at_start, frames, speed), frames, true, -1, rotation);
  const int steps = static_cast<int>(plan.steps.size());
  const std::vector<TrajectoryFrame> first = StepFrames(frames, 0);
  GoalOutcome outcome = execution.Run(WithApproach(at_start, first, speed), first, steps == 1, 0, rotation);
  for (int k = 1; k < steps && outcome.state == dds::GoalState::kSucceeded; ++k) {
    execution.WaitFreshPose(outcome.stamp_ns, rotation);
    const std::vector<Vec2> fingers = execution.FreshFingers(outcome.stamp_ns);
    const std::vector<TrajectoryFrame> step_frames = CorrectedStepFrames(
        plan, problem.sampled(), problem.hand(), k, rotation.Pose(), fingers, settings.trajectory,
        ClosedLoopRollEndRad(plan, problem.sampled(), k));
    outcome = execution.Run({device::ToStageTrajectory(step_frames), 0.0}, step_frames, k + 1 == steps, k,
                            rotation);
  }
  return outcome;
}

// Fills `result` with how the execution ended (`outcome`) and the rotation tracked
// after it. The final rotation is the one tracked after the goal ended, also when it
// was stopped (an emergency stop halts the object mid-roll).
// @throws DeviceUnavailable when no pose comes after a successful goal.
void FinishResult(Execution& execution, const Plan& plan, const GoalOutcome& outcome,
                  RotationTracker& rotation, v1::ExecuteResult& result) {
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
}

}  // namespace

dds::ObjectPose FreshPose(const DeviceBridge& bridge, std::int64_t after_ns) {
  const Clock::time_point end = Clock::now() + kFreshWait;
  while (true) {
    const std::optional<dds::ObjectPose> pose = bridge.LatestPose();
    if (pose && pose->stamp_ns > after_ns) return *pose;
    if (Clock::now() >= end) throw DeviceUnavailable("the device published no tracked pose");
    std::this_thread::sleep_for(milliseconds(10));
  }
}

std::optional<std::string> IdentityMismatch(const Problem& problem, const dds::DeviceInfo& info) {
  if (problem.object_id() != info.object_id) {
    return "the plan is for object '" + problem.object_name() + "' (id " + problem.object_id() +
           "), the device '" + info.device_id + "' holds '" + info.object_name + "' (id " + info.object_id + ")";
  }
  const std::string hand = HandDigest(problem.hand());
  if (hand != info.hand_digest) {
    return "the plan is for hand " + hand + " (" + std::to_string(problem.hand().fingers()) +
           " fingers), the device '" + info.device_id + "' has hand " + info.hand_digest + " (" +
           std::to_string(info.bases.size()) + " fingers)";
  }
  return std::nullopt;
}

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

MeasuredStart MeasureStart(const DeviceBridge& bridge, const Problem& problem) {
  if (!bridge.WaitForDevice(kDeviceWait)) {
    throw DeviceUnavailable("no microdex-device answers in DDS domain " + std::to_string(bridge.domain_id()));
  }
  MeasuredStart start{*FreshInfo(bridge), {}, 0.0};
  if (std::optional<std::string> mismatch = IdentityMismatch(problem, start.device)) throw DeviceMismatch(*mismatch);
  // A frame taken after the call began: the latest pose kept by the bridge may be a
  // previous daemon's, or show the scene before a reset.
  start.pose = FreshPose(bridge, dds::NowNs());
  if (!start.pose.tracking_ok) {
    throw DeviceMismatch("the device's camera has not found the object (placed out of its view, or lost by its "
                         "tracker): reset the scene");
  }
  const RotationalSymmetry symmetry = SymmetryOf(problem.sampled().contour());
  const double deg = symmetry.Reduce(start.pose.pose_stage.theta_rad) * kDegPerRad;
  start.placed_rotation_deg = std::round(deg * 10) / 10 + 0.0;  // + 0.0: no -0
  return start;
}

v1::ExecuteResult RunExecution(DeviceBridge& bridge, const Plan& found, const Problem& problem,
                               const v1::ExecuteRequest& request, const std::optional<MeasuredStart>& measured,
                               const CallControl& control, const ExecutionSink& sink) {
  const ExecutionSettings settings = SettingsOf(request);
  v1::ExecuteResult result;
  result.set_plan_status(static_cast<v1::PlanStatus>(static_cast<int>(found.status)));
  result.set_requested_deg(found.rotation_deg_requested);
  result.set_planned_reached_deg(found.rotation_deg_reached);
  if (found.status != PlanStatus::kFound) {
    result.set_reason("no plan to execute: the plan's status is " + ToString(found.status));
    return result;
  }
  if (found.goal_index == 0) {
    throw std::invalid_argument("the requested rotation of " + NumberText(found.rotation_deg_requested) +
                                " deg rounds to 0 rotation steps of " + NumberText(found.rotation_step_deg) +
                                " deg: nothing to execute");
  }
  // Every check that needs no motion comes first (the device's identity came with
  // the measured start): the trajectory's length, then where the object lies.
  Plan plan = found;
  MeasuredStart start = measured ? *measured : MeasureStart(bridge, problem);
  if (!measured) start.placed_rotation_deg = 0;  // the plan was made for the outline as given
  const std::vector<TrajectoryFrame> frames = PlannedFrames(plan, problem, settings.trajectory);
  if (!bridge.WaitForDevice(kDeviceWait)) {
    throw DeviceUnavailable("no microdex-device answers in DDS domain " + std::to_string(bridge.domain_id()));
  }

  const Clock::time_point started = Clock::now();
  // Heartbeats go out while the lease lives: the daemon stops the goal if they stop.
  const DeviceBridge::Lease lease(bridge, HeartbeatPeriod(settings.link_timeout_ms));
  dds::GoalPlan execution_plan;
  execution_plan.execution_id = bridge.executor() + "-x" + std::to_string(++execution_counter);
  execution_plan.scenario = problem.object_name() + " " + NumberText(plan.rotation_deg_requested) + " deg, " +
                            (settings.closed_loop ? "closed loop" : "open loop");
  execution_plan.start_rad = RotationRad(problem.sampled(), plan.steps.front().rotation_index);
  execution_plan.requested_rad = plan.rotation_deg_requested / kDegPerRad;
  execution_plan.planned_rad = plan.rotation_deg_reached / kDegPerRad;
  Execution execution(bridge, control, sink, settings.link_timeout_ms, start.device, frames,
                      static_cast<int>(plan.steps.size()), std::move(execution_plan));
  // The object must still lie where it was measured for the plan (planning took a
  // while); a symmetric outline's rotation is compared on the branch of its symmetry
  // nearest to what the camera reports.
  const dds::ObjectPose first_pose = FreshPose(bridge, dds::NowNs());
  if (!first_pose.tracking_ok) {
    throw DeviceMismatch("the device's camera lost the object since the plan was made: reset the scene");
  }
  const double plan_start_rad = RotationRad(problem.sampled(), plan.steps.front().rotation_index);
  const RotationalSymmetry symmetry = SymmetryOf(problem.sampled().contour());
  const Pose2 planned_start{start.pose.pose_stage.position_um,
                            symmetry.Nearest(start.placed_rotation_deg / kDegPerRad + plan_start_rad,
                                             first_pose.pose_stage.theta_rad)};
  if (std::optional<std::string> away = StartMismatch(first_pose.pose_stage, planned_start)) {
    throw DeviceMismatch(*away);
  }
  *result.mutable_start_pose() = PoseToProto(start.pose);
  result.set_start_placed_rotation_deg(start.placed_rotation_deg);
  result.set_start_symmetry(symmetry.Describe());
  RotationTracker rotation(first_pose, plan_start_rad);
  const std::vector<Vec2> at_start = execution.FreshFingers(0);
  // The plan is made at the configuration's object position; the object lies at the
  // measured one.
  const Vec2 offset_um = first_pose.pose_stage.position_um - problem.hand().object_position_um();
  const GoalOutcome outcome =
      RunGoals(execution, plan, problem, Translated(frames, offset_um), settings, at_start, rotation);
  FinishResult(execution, plan, outcome, rotation, result);
  execution.SendFinalProgress(result.completed(), rotation);
  result.set_seconds(std::chrono::duration<double>(Clock::now() - started).count());
  return result;
}

}  // namespace microdex::server
