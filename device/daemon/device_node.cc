#include "device/daemon/device_node.h"

#include <cmath>
#include <iostream>
#include <numbers>

#include <fmt/format.h>

#include "device/core/trajectory_check.h"
#include "device/daemon/scene_request.h"
#include "identity/content_id.h"
#include "planner/io/config_file.h"
#include "planner/io/object_file.h"

namespace microdex::device {
namespace {

using Clock = std::chrono::steady_clock;

Clock::duration Period(double hz) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / hz));
}

void Log(const std::string& line) { std::cout << "microdex-device: " << line << std::endl; }

// The shortest Home move (one already at home still runs this long, and succeeds).
constexpr double kMinHomeS = 0.1;

}  // namespace

DeviceNode::DeviceNode(const DaemonConfig& config, SimulatedLab lab)
    : config_(config),
      lab_(std::move(lab)),
      participant_(config.domain_id),
      goals_(participant_.MakeReader(dds::kGoalTopic)),
      commands_(participant_.MakeReader(dds::kCommandTopic)),
      cancels_(participant_.MakeReader(dds::kCancelTopic)),
      estops_(participant_.MakeReader(dds::kEmergencyStopTopic)),
      heartbeats_(participant_.MakeReader(dds::kHeartbeatTopic)),
      status_(participant_.MakeWriter(dds::kGoalStatusTopic)),
      feedback_(participant_.MakeWriter(dds::kFeedbackTopic)),
      stage_state_(participant_.MakeWriter(dds::kStageStateTopic)),
      pose_(participant_.MakeWriter(dds::kObjectPoseTopic)),
      latest_pose_(participant_.MakeWriter(dds::kLatestPoseTopic)),
      info_(participant_.MakeWriter(dds::kDeviceInfoTopic)),
      recorder_({config.recordings_dir.empty() ? DefaultRecordingsDir() : config.recordings_dir,
                 config.recordings_keep}),
      camera_(std::make_unique<SceneCamera>(lab_, world(), config.errors.seed, config.motion_prediction)),
      calibrated_at_ns_(dds::NowNs()) {
  Log("camera calibrated: RMS reprojection " + fmt::format("{:.3f}", camera_->reprojection_px()) +
      " px over " + std::to_string(camera_->inliers()) + " of " + std::to_string(camera_->points()) +
      " finger positions");
  RestartMotionModel();
  waitset_.Attach(goals_);
  waitset_.Attach(commands_);
  waitset_.Attach(cancels_);
  waitset_.Attach(estops_);
  waitset_.Attach(heartbeats_);
  PublishInfo();
  TakeSnapshot();
  PublishLocalisation();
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
  world().Stop();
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
    for (dds::DeviceCommand& command : commands_.Take()) inbox_.emplace_back(std::move(command));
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
      follower_.Tick(dt_s, world());
      if (follower_.succeeded()) Finish(dds::GoalState::kSucceeded, "");
      if (follower_.aborted()) {
        fault_reason_ = "follower stopped: " + follower_.reason();
        Finish(dds::GoalState::kAborted, fault_reason_);
      }
    } else {
      world().Update(dt_s);
    }
    CheckStage();
    TakeSnapshot();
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
    // The camera first, then the scene: a scene taken before a reset never meets the
    // tracker restarted by it.
    std::lock_guard camera_lock(camera_mutex_);
    CaptureLatestScene();
  }
}

void DeviceNode::CaptureLatestScene() {
  SceneSnapshot scene;
  std::int64_t captured_ns = 0;
  {
    std::lock_guard lock(scene_mutex_);
    scene = scene_;
    captured_ns = scene_stamp_ns_;
  }
  PublishPose(camera_->Capture(scene), captured_ns);
}

void DeviceNode::PublishLocalisation() {
  const vision::Localisation& found = camera_->localisation();
  std::int64_t captured_ns = 0;
  {
    std::lock_guard lock(scene_mutex_);
    captured_ns = scene_stamp_ns_;
  }
  PublishPose({found.pose_stage, found.found, found.confidence}, captured_ns);
}

void DeviceNode::TakeSnapshot() {
  motion_model_->Update(lab_);
  SceneSnapshot scene = Snapshot(lab_, *motion_model_);
  std::lock_guard lock(scene_mutex_);
  scene_ = std::move(scene);
  scene_stamp_ns_ = dds::NowNs();
}

std::optional<std::string> DeviceNode::BusyRefusal(const std::string& goal_id,
                                                    double link_timeout_ms) const {
  if (goal_id.empty()) return "the goal has no id";
  if (!std::isfinite(link_timeout_ms) || link_timeout_ms < 0) {
    return "link_timeout_ms must be 0 (the daemon's default) or positive, got " +
           fmt::format("{:g}", link_timeout_ms);
  }
  if (estop_reason_) return "emergency stop latched (" + *estop_reason_ + "); release it first";
  if (std::optional<std::string> fault = world().Fault()) return "the stage is faulted: " + *fault;
  if (active_) return "goal '" + active_->goal_id + "' is executing";
  return std::nullopt;
}

std::optional<std::string> DeviceNode::Refusal(const dds::TrajectoryGoal& goal) const {
  if (std::optional<std::string> reason = BusyRefusal(goal.goal_id, goal.link_timeout_ms)) return reason;
  if (std::optional<std::string> reason = IdentityRefusal(goal)) return reason;
  if (std::optional<std::string> reason = CheckTrajectory(goal.trajectory, world().Limits())) {
    return reason;
  }
  const std::vector<Vec2> now = world().Read();
  const std::vector<FingerTarget>& first = goal.trajectory.front().fingers;
  for (size_t f = 0; f < now.size(); ++f) {
    const double distance = Norm(first[f].position_um - now[f]);
    if (distance > config_.start_tolerance_um) {
      return "waypoint 0: finger " + std::to_string(f) + " starts " + fmt::format("{:.3f}", distance) +
             " um from its current position (at most " + fmt::format("{:.3f}", config_.start_tolerance_um) +
             " um)";
    }
  }
  return std::nullopt;
}

std::optional<std::string> DeviceNode::IdentityRefusal(const dds::TrajectoryGoal& goal) const {
  if (goal.object_id.empty() && goal.hand_digest.empty()) {
    for (const Waypoint& w : goal.trajectory) {
      for (const FingerTarget& f : w.fingers) {
        if (f.engaged) return "the goal engages the object but names no object_id and hand_digest";
      }
    }
    return std::nullopt;  // a free motion
  }
  if (goal.object_id != object_id_) {
    return "the goal was planned for object id " + goal.object_id + ", the stage holds '" + lab_.contour.name() +
           "' (id " + object_id_ + ")";
  }
  if (goal.hand_digest != hand_digest_) {
    return "the goal was planned for hand " + goal.hand_digest + ", the stage's hand is " + hand_digest_;
  }
  return std::nullopt;
}

RecordingHeader DeviceNode::RecordingIdentity() const {
  RecordingHeader header;
  header.device_id = config_.device_id;
  header.software_version = MICRODEX_VERSION;
  header.stage_driver = config_.stage;
  header.object_name = lab_.contour.name();
  header.object_id = object_id_;
  header.hand_digest = hand_digest_;
  header.fingers = lab_.hand.fingers();
  header.finger_radius_um = lab_.params.radius_um;
  return header;
}

void DeviceNode::PublishInfo() {
  object_id_ = ObjectId(lab_.contour);
  hand_digest_ = HandDigest(lab_.hand);
  dds::DeviceInfo info;
  info.device_id = config_.device_id;
  info.stage_driver = config_.stage;
  info.software_version = MICRODEX_VERSION;
  info.object_name = lab_.contour.name();
  info.object_id = object_id_;
  info.object_json = ObjectToJson(lab_.shape);
  info.config_json = ParamsToJson(lab_.params).dump();
  info.hand_digest = hand_digest_;
  info.finger_radius_um = lab_.params.radius_um;
  info.bases = lab_.hand.bases();
  info.calibration_rms_px = camera_->reprojection_px();
  info.calibrated_at_ns = calibrated_at_ns_;
  info.stamp_ns = dds::NowNs();
  info_.Write(info);
}

void DeviceNode::Handle(dds::TrajectoryGoal goal) {
  if (std::optional<std::string> reason = Refusal(goal)) {
    Log("goal '" + goal.goal_id + "' rejected: " + *reason);
    PublishStatus(goal.goal_id, dds::GoalState::kRejected, *reason, 0);
    return;
  }
  recorder_.GoalStarted(RecordingIdentity(), goal);
  StartGoal(goal.goal_id, goal.executor, goal.link_timeout_ms, std::move(goal.trajectory));
}

void DeviceNode::StartGoal(const std::string& goal_id, const std::string& executor,
                           double link_timeout_ms, Trajectory trajectory) {
  PublishStatus(goal_id, dds::GoalState::kAccepted, "", 0);
  active_ = ActiveGoal{goal_id, executor, Clock::now(),
                       link_timeout_ms > 0 ? link_timeout_ms : config_.link_timeout_ms,
                       trajectory.back().t_s, static_cast<int>(trajectory.size())};
  fault_reason_.clear();
  Log("goal '" + goal_id + "' from '" + executor + "': " + std::to_string(trajectory.size()) +
      " waypoints, " + fmt::format("{:.3f}", active_->duration_s) + " s");
  follower_.Start(std::move(trajectory));
  PublishStatus(goal_id, dds::GoalState::kExecuting, "", 0);
}

std::vector<Vec2> DeviceNode::Homes() const {
  std::vector<Vec2> homes;
  for (int f = 0; f < lab_.hand.fingers(); ++f) homes.push_back(lab_.hand.HomeWorld(f));
  return homes;
}

void DeviceNode::Handle(const dds::DeviceCommand& command) {
  const std::string what = std::string(dds::ToString(command.kind));
  std::optional<std::string> refusal = BusyRefusal(command.goal_id, command.link_timeout_ms);
  if (!refusal && command.kind == dds::CommandKind::kHome) {
    // Half the speed limit: the checked limit is never grazed.
    Trajectory home = FreeMove(world().Read(), Homes(), config_.max_speed_um_per_s / 2, kMinHomeS);
    refusal = CheckTrajectory(home, world().Limits());
    if (!refusal) {
      Log(what + " '" + command.goal_id + "' accepted");
      StartGoal(command.goal_id, command.executor, command.link_timeout_ms, std::move(home));
      return;
    }
  }
  if (!refusal) {
    PublishStatus(command.goal_id, dds::GoalState::kAccepted, "", 0);
    refusal = ResetScene(command);
  }
  if (refusal) {
    Log(what + " '" + command.goal_id + "' rejected: " + *refusal);
    PublishStatus(command.goal_id, dds::GoalState::kRejected, *refusal, 0);
    return;
  }
  if (!camera_->localisation().found) {
    // The scene changed, but no execution may start from a guess.
    const std::string reason = "the object was placed, but " + camera_->localisation().reason;
    Log(what + " '" + command.goal_id + "' aborted: " + reason);
    PublishStatus(command.goal_id, dds::GoalState::kAborted, reason, 1);
    next_publish_ = Clock::now();
    return;
  }
  fault_reason_.clear();
  Log(what + " '" + command.goal_id + "' succeeded");
  PublishStatus(command.goal_id, dds::GoalState::kSucceeded, "", 1);
  next_publish_ = Clock::now();  // the new stage state at once
}

std::optional<std::string> DeviceNode::ResetScene(const dds::DeviceCommand& command) {
  const std::vector<Vec2> now = world().Read();
  const std::vector<Vec2> homes = Homes();
  for (size_t f = 0; f < now.size(); ++f) {
    const double distance = Norm(now[f] - homes[f]);
    if (distance > config_.start_tolerance_um) {
      return "finger " + std::to_string(f) + " is " + fmt::format("{:.3f}", distance) +
             " um from its home (at most " + fmt::format("{:.3f}", config_.start_tolerance_um) +
             " um): send Home first";
    }
  }
  SceneRequest request;
  try {
    request = ResolveSceneRequest(command, lab_, config_);
  } catch (const std::invalid_argument& e) {
    return std::string(e.what());
  }
  if (request.lab && world().has_controller()) {
    return "another object or hand needs another stage: the fingers are the controller's at " +
           config_.stage + " (restart the daemon with a controller for the new hand)";
  }
  std::lock_guard camera_lock(camera_mutex_);
  if (request.lab) {
    std::unique_ptr<SceneCamera> camera;
    try {
      camera = std::make_unique<SceneCamera>(*request.lab, *request.lab->world, config_.errors.seed,
                                             config_.motion_prediction);
    } catch (const std::runtime_error& e) {
      return "the camera does not calibrate on the new hand: " + std::string(e.what());
    }
    lab_ = std::move(*request.lab);
    camera_ = std::move(camera);
    calibrated_at_ns_ = dds::NowNs();
    PublishInfo();
    Log("new lab: " + lab_.contour.name() + ", " + std::to_string(lab_.hand.fingers()) +
        " fingers, camera RMS reprojection " + fmt::format("{:.3f}", camera_->reprojection_px()) + " px");
  } else {
    PlaceObject(lab_, request.placement);
    camera_->Restart(lab_);
  }
  RestartMotionModel();
  Log("object placed at (" + fmt::format("{:.3f}", request.placement.position_um.x) + ", " +
      fmt::format("{:.3f}", request.placement.position_um.y) + ") um, " +
      fmt::format("{:.3f}", request.placement.theta_rad * 180 / std::numbers::pi) + " deg");
  TakeSnapshot();
  PublishLocalisation();
  return std::nullopt;
}

void DeviceNode::RestartMotionModel() {
  const vision::Localisation& found = camera_->localisation();
  motion_model_.emplace(lab_, found.pose_stage);
  if (!found.found) {
    Log(found.reason);
    return;
  }
  Log("object localised at (" + fmt::format("{:.3f}", found.pose_stage.position_um.x) + ", " +
      fmt::format("{:.3f}", found.pose_stage.position_um.y) + ") um, " +
      fmt::format("{:.3f}", found.pose_stage.theta_rad * 180 / std::numbers::pi) + " deg (outline symmetry: " +
      found.symmetry.Describe() + "), confidence " + fmt::format("{:.3f}", found.confidence));
}

void DeviceNode::Handle(const dds::CancelGoal& cancel) {
  if (!active_ || active_->goal_id != cancel.goal_id) return;
  follower_.Cancel(world());
  Finish(dds::GoalState::kCanceled, "cancelled by the executor");
}

void DeviceNode::Handle(const dds::EmergencyStop& stop) {
  if (stop.release) {
    if (estop_reason_) Log("emergency stop released by '" + stop.source + "'");
    estop_reason_.reset();
    return;
  }
  world().Stop();
  estop_reason_ = "emergency stop from '" + stop.source + "': " + stop.reason;
  Log(*estop_reason_);
  if (active_) {
    follower_.Cancel(world());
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
  follower_.Cancel(world());
  fault_reason_ = "lost the executor link: no heartbeat from '" + active_->executor + "' for " +
                  fmt::format("{:.0f}", silent_ms) + " ms (link timeout " +
                  fmt::format("{:.0f}", active_->link_timeout_ms) + " ms)";
  Finish(dds::GoalState::kAborted, fault_reason_);
}

void DeviceNode::CheckStage() {
  const std::optional<std::string> fault = world().Fault();
  if (!fault) {
    if (stage_faulted_) Log("the stage answers again");
    stage_faulted_ = false;
    return;
  }
  const std::string reason = "stage fault: " + *fault;
  if (!stage_faulted_) Log(reason);
  stage_faulted_ = true;
  fault_reason_ = reason;
  if (!active_) return;
  follower_.Cancel(world());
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
  const dds::GoalStatus status{goal_id, state, reason, progress, dds::NowNs()};
  status_.Write(status);
  recorder_.Status(status);
}

void DeviceNode::PublishPeriodic() {
  const Clock::time_point now = Clock::now();
  if (now < next_publish_) return;
  next_publish_ = now + Period(config_.feedback_hz);
  dds::StageState state;
  const std::vector<Vec2> positions = world().Read();
  const std::vector<bool>& engaged = world().stage().Engaged();
  for (size_t f = 0; f < positions.size(); ++f) {
    state.fingers.push_back({positions[f], f < engaged.size() && engaged[f]});
  }
  state.halted = estop_reason_.has_value() || !fault_reason_.empty();
  state.halt_reason = estop_reason_ ? *estop_reason_ : fault_reason_;
  state.stamp_ns = dds::NowNs();
  stage_state_.Write(state);
  recorder_.Stage(state);
  if (active_) {
    const dds::GoalFeedback feedback{active_->goal_id, follower_.progress() * active_->duration_s,
                                     static_cast<int>(follower_.current_waypoint()), active_->waypoints,
                                     follower_.max_following_error_um()};
    feedback_.Write(feedback);
    recorder_.Feedback(feedback);
  }
}

void DeviceNode::PublishPose(const vision::TrackResult& result, std::int64_t captured_ns) {
  // Stamped at capture, not at publication: a pose "after" a goal's end must show
  // the scene after it, however long rendering and tracking took.
  const dds::ObjectPose pose{result.pose_stage, result.ok, result.score, frame_++, captured_ns};
  pose_.Write(pose);
  latest_pose_.Write(pose);
  recorder_.Pose(pose);
}

}  // namespace microdex::device
