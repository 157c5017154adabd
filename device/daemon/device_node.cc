#include "device/daemon/device_node.h"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "device/core/trajectory_check.h"

namespace microdex::device {
namespace {

using Clock = std::chrono::steady_clock;

Clock::duration Period(double hz) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / hz));
}

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

void Log(const std::string& line) { std::cout << "microdex-device: " << line << std::endl; }

}  // namespace

DeviceNode::DeviceNode(const DaemonConfig& config, SimulatedLab lab)
    : config_(config),
      lab_(std::move(lab)),
      world_(*lab_.world),
      camera_(lab_, world_, config.errors.seed),
      participant_(config.domain_id),
      goals_(participant_.MakeReader(dds::kGoalTopic)),
      cancels_(participant_.MakeReader(dds::kCancelTopic)),
      estops_(participant_.MakeReader(dds::kEmergencyStopTopic)),
      heartbeats_(participant_.MakeReader(dds::kHeartbeatTopic)),
      status_(participant_.MakeWriter(dds::kGoalStatusTopic)),
      feedback_(participant_.MakeWriter(dds::kFeedbackTopic)),
      stage_state_(participant_.MakeWriter(dds::kStageStateTopic)),
      pose_(participant_.MakeWriter(dds::kObjectPoseTopic)),
      latest_pose_(participant_.MakeWriter(dds::kLatestPoseTopic)) {
  Log("camera calibrated: RMS reprojection " + Format("%.3f", camera_.reprojection_px()) +
      " px over " + std::to_string(camera_.inliers()) + " of " + std::to_string(camera_.points()) +
      " finger positions");
  waitset_.Attach(goals_);
  waitset_.Attach(cancels_);
  waitset_.Attach(estops_);
  waitset_.Attach(heartbeats_);
  scene_ = Snapshot(lab_);
  scene_stamp_ns_ = dds::NowNs();
  PublishPose(camera_.Capture(scene_), scene_stamp_ns_);
  next_publish_ = Clock::now();
  PublishPeriodic();
  receive_thread_ = std::thread([this] { ReceiveLoop(); });
  control_thread_ = std::thread([this] { ControlLoop(); });
  camera_thread_ = std::thread([this] { CameraLoop(); });
}

DeviceNode::~DeviceNode() {
  {
    std::lock_guard lock(stop_mutex_);
    stopping_ = true;
  }
  stop_.notify_all();
  waitset_.Wake();
  receive_thread_.join();
  control_thread_.join();
  camera_thread_.join();
  world_.Stop();
}

void DeviceNode::ReceiveLoop() {
  while (!stopping_) {
    waitset_.Wait(std::chrono::milliseconds(200));
    const Clock::time_point now = Clock::now();
    std::lock_guard lock(inbox_mutex_);
    for (dds::ExecutorHeartbeat& beat : heartbeats_.Take()) last_beat_[beat.executor] = now;
    for (dds::EmergencyStop& stop : estops_.Take()) inbox_.emplace_back(std::move(stop));
    for (dds::CancelGoal& cancel : cancels_.Take()) inbox_.emplace_back(std::move(cancel));
    for (dds::TrajectoryGoal& goal : goals_.Take()) inbox_.emplace_back(std::move(goal));
  }
}

void DeviceNode::ControlLoop() {
  const Clock::duration period = Period(config_.rate_hz);
  const double dt_s = 1.0 / config_.rate_hz;
  Clock::time_point next = Clock::now();
  while (!stopping_) {
    std::deque<Command> commands;
    {
      std::lock_guard lock(inbox_mutex_);
      commands.swap(inbox_);
    }
    for (Command& command : commands) {
      std::visit([this](auto& c) { Handle(std::move(c)); }, command);
    }
    CheckLink();
    if (active_) {
      follower_.Tick(dt_s, world_);
      if (follower_.succeeded()) Finish(dds::GoalState::kSucceeded, "");
      if (follower_.aborted()) {
        fault_reason_ = "follower stopped: " + follower_.reason();
        Finish(dds::GoalState::kAborted, fault_reason_);
      }
    } else {
      world_.Update(dt_s);
    }
    {
      std::lock_guard lock(scene_mutex_);
      scene_ = Snapshot(lab_);
      scene_stamp_ns_ = dds::NowNs();
    }
    PublishPeriodic();
    next += period;
    const Clock::time_point now = Clock::now();
    if (next < now) next = now;  // overrun: do not try to catch up
    std::this_thread::sleep_until(next);
  }
}

void DeviceNode::CameraLoop() {
  const Clock::duration period = Period(config_.camera_hz);
  Clock::time_point next = Clock::now() + period;
  while (true) {
    {
      std::unique_lock lock(stop_mutex_);
      if (stop_.wait_until(lock, next, [this] { return stopping_.load(); })) return;
    }
    next += period;
    if (next < Clock::now()) next = Clock::now();
    SceneSnapshot scene;
    std::int64_t captured_ns = 0;
    {
      std::lock_guard lock(scene_mutex_);
      scene = scene_;
      captured_ns = scene_stamp_ns_;
    }
    PublishPose(camera_.Capture(scene), captured_ns);
  }
}

std::optional<std::string> DeviceNode::Refusal(const dds::TrajectoryGoal& goal) const {
  if (goal.goal_id.empty()) return "the goal has no id";
  if (!std::isfinite(goal.link_timeout_ms) || goal.link_timeout_ms < 0) {
    return "link_timeout_ms must be 0 (the daemon's default) or positive, got " +
           Format("%g", goal.link_timeout_ms);
  }
  if (estop_reason_) return "emergency stop latched (" + *estop_reason_ + "); release it first";
  if (active_) return "goal '" + active_->goal_id + "' is executing";
  if (std::optional<std::string> reason = CheckTrajectory(goal.trajectory, world_.Limits())) {
    return reason;
  }
  const std::vector<Vec2> now = world_.Read();
  const std::vector<FingerTarget>& first = goal.trajectory.front().fingers;
  for (size_t f = 0; f < now.size(); ++f) {
    const double distance = Norm(first[f].position_um - now[f]);
    if (distance > config_.start_tolerance_um) {
      return "waypoint 0: finger " + std::to_string(f) + " starts " + Format("%.3f", distance) +
             " um from its current position (at most " + Format("%.3f", config_.start_tolerance_um) +
             " um)";
    }
  }
  return std::nullopt;
}

void DeviceNode::Handle(dds::TrajectoryGoal goal) {
  if (std::optional<std::string> reason = Refusal(goal)) {
    Log("goal '" + goal.goal_id + "' rejected: " + *reason);
    PublishStatus(goal.goal_id, dds::GoalState::kRejected, *reason, 0);
    return;
  }
  PublishStatus(goal.goal_id, dds::GoalState::kAccepted, "", 0);
  const double link_timeout_ms =
      goal.link_timeout_ms > 0 ? goal.link_timeout_ms : config_.link_timeout_ms;
  active_ = ActiveGoal{goal.goal_id, goal.executor, Clock::now(), link_timeout_ms,
                       goal.trajectory.back().t_s, static_cast<int>(goal.trajectory.size())};
  fault_reason_.clear();
  Log("goal '" + goal.goal_id + "' from '" + goal.executor + "': " +
      std::to_string(goal.trajectory.size()) + " waypoints, " +
      Format("%.3f", active_->duration_s) + " s");
  follower_.Start(std::move(goal.trajectory));
  PublishStatus(active_->goal_id, dds::GoalState::kExecuting, "", 0);
}

void DeviceNode::Handle(const dds::CancelGoal& cancel) {
  if (!active_ || active_->goal_id != cancel.goal_id) return;
  follower_.Cancel(world_);
  Finish(dds::GoalState::kCanceled, "cancelled by the executor");
}

void DeviceNode::Handle(const dds::EmergencyStop& stop) {
  if (stop.release) {
    if (estop_reason_) Log("emergency stop released by '" + stop.source + "'");
    estop_reason_.reset();
    return;
  }
  world_.Stop();
  estop_reason_ = "emergency stop from '" + stop.source + "': " + stop.reason;
  Log(*estop_reason_);
  if (active_) {
    follower_.Cancel(world_);
    Finish(dds::GoalState::kAborted, *estop_reason_);
  }
}

void DeviceNode::CheckLink() {
  if (!active_) return;
  Clock::time_point last = active_->accepted_at;
  {
    std::lock_guard lock(inbox_mutex_);
    auto it = last_beat_.find(active_->executor);
    if (it != last_beat_.end() && it->second > last) last = it->second;
  }
  const double silent_ms = std::chrono::duration<double, std::milli>(Clock::now() - last).count();
  if (silent_ms <= active_->link_timeout_ms) return;
  follower_.Cancel(world_);
  fault_reason_ = "lost the executor link: no heartbeat from '" + active_->executor + "' for " +
                  Format("%.0f", silent_ms) + " ms (link timeout " +
                  Format("%.0f", active_->link_timeout_ms) + " ms)";
  Finish(dds::GoalState::kAborted, fault_reason_);
}

void DeviceNode::Finish(dds::GoalState state, const std::string& reason) {
  Log("goal '" + active_->goal_id + "' " + std::string(dds::ToString(state)) +
      (reason.empty() ? "" : ": " + reason));
  PublishStatus(active_->goal_id, state, reason, follower_.progress());
  active_.reset();
  next_publish_ = Clock::now();  // the final stage state at once
}

void DeviceNode::PublishStatus(const std::string& goal_id, dds::GoalState state,
                               const std::string& reason, double progress) {
  status_.Write({goal_id, state, reason, progress, dds::NowNs()});
}

void DeviceNode::PublishPeriodic() {
  const Clock::time_point now = Clock::now();
  if (now < next_publish_) return;
  next_publish_ = now + Period(config_.feedback_hz);
  dds::StageState state;
  const std::vector<Vec2> positions = world_.Read();
  const std::vector<bool>& engaged = lab_.world->stage().Engaged();
  for (size_t f = 0; f < positions.size(); ++f) {
    state.fingers.push_back({positions[f], f < engaged.size() && engaged[f]});
  }
  state.halted = estop_reason_.has_value() || !fault_reason_.empty();
  state.halt_reason = estop_reason_ ? *estop_reason_ : fault_reason_;
  state.stamp_ns = dds::NowNs();
  stage_state_.Write(state);
  if (active_) {
    feedback_.Write({active_->goal_id, follower_.progress() * active_->duration_s,
                     static_cast<int>(follower_.current_waypoint()),
                     active_->waypoints,
                     follower_.max_following_error_um()});
  }
}

void DeviceNode::PublishPose(const vision::TrackResult& result, std::int64_t captured_ns) {
  // Stamped at capture, not at publication: a pose "after" a goal's end must show
  // the scene after it, however long rendering and tracking took.
  const dds::ObjectPose pose{result.pose_stage, result.ok, result.score, frame_++, captured_ns};
  pose_.Write(pose);
  latest_pose_.Write(pose);
}

}  // namespace microdex::device
