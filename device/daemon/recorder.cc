#include "device/daemon/recorder.h"

#include <cstdlib>
#include <iostream>
#include <numbers>

namespace microdex::device {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

void Log(const std::string& line) { std::cout << "microdex-device: " << line << std::endl; }

}  // namespace

std::string DefaultRecordingsDir() {
  if (const char* state = std::getenv("XDG_STATE_HOME"); state != nullptr && *state != '\0') {
    return std::string(state) + "/microdex/recordings";
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    return std::string(home) + "/.local/state/microdex/recordings";
  }
  return "microdex-recordings";
}

Recorder::Recorder(RecordingStore store) : store_(std::move(store)) {}

Recorder::~Recorder() {
  std::lock_guard lock(mutex_);
  if (writer_) Finish({dds::NowNs(), ending_ ? ending_->state : "stopped", ending_ ? ending_->reason : "the daemon stopped", goals_});
}

void Recorder::GoalStarted(const RecordingHeader& device, const dds::TrajectoryGoal& goal) {
  if (store_.keep <= 0) return;
  std::lock_guard lock(mutex_);
  const std::string execution = goal.plan.execution_id.empty() ? goal.goal_id : goal.plan.execution_id;
  if (writer_ && (execution != execution_id_ || goal.plan.execution_id.empty())) {
    Finish({dds::NowNs(), "superseded", "goal '" + goal.goal_id + "' of another execution started", goals_});
  }
  const std::int64_t now = dds::NowNs();
  if (!writer_) {
    RecordingHeader header = device;
    header.t_ns = now;
    header.execution_id = execution;
    header.scenario = goal.plan.scenario;
    header.requested_deg = goal.plan.requested_rad * kDegPerRad;
    header.planned_deg = goal.plan.planned_rad * kDegPerRad;
    try {
      writer_.emplace(store_, header);
    } catch (const std::runtime_error& e) {
      Log("no recording: " + std::string(e.what()));
      return;
    }
    execution_id_ = execution;
    goal_ids_.clear();
    last_goals_.clear();
    goals_ = 0;
    // The scene before the first goal: where the tracked rotation starts.
    if (last_pose_) Write(*last_pose_);
  }
  ending_.reset();
  idle_since_ns_.reset();
  goal_ids_.insert(goal.goal_id);
  if (goal.plan.last) last_goals_.insert(goal.goal_id);
  ++goals_;
  RecordedGoal recorded{now, goal.goal_id, goal.executor, goal.trajectory, {}};
  for (const dds::PlannedRotation& p : goal.plan.planned) {
    recorded.planned.push_back({p.t_s, (p.theta_rad - goal.plan.start_rad) * kDegPerRad, p.step});
  }
  Write(recorded);
}

void Recorder::Status(const dds::GoalStatus& status) {
  std::lock_guard lock(mutex_);
  if (!writer_) return;
  if (!goal_ids_.contains(status.goal_id)) {
    // Another goal (a Home) runs between the goals of the execution: it is over.
    if (idle_since_ns_ && status.state != dds::GoalState::kRejected) {
      Finish({dds::NowNs(), "superseded", "goal '" + status.goal_id + "' ran after the execution's goals", goals_});
    }
    return;
  }
  Write(RecordedStatus{status.stamp_ns, status.goal_id, std::string(dds::ToString(status.state)), status.reason,
                       status.progress});
  if (!writer_ || !dds::IsTerminal(status.state)) return;
  ending_ = RecordingEnd{0, std::string(dds::ToString(status.state)), status.reason, goals_};
  ending_after_ns_ = status.stamp_ns;
  const bool over = status.state != dds::GoalState::kSucceeded || status.goal_id == execution_id_ ||
                    last_goals_.contains(status.goal_id);
  if (!over) idle_since_ns_ = status.stamp_ns;  // open for the execution's next goal
}

void Recorder::Feedback(const dds::GoalFeedback& f) {
  std::lock_guard lock(mutex_);
  if (writer_ && goal_ids_.contains(f.goal_id)) {
    Write(RecordedFeedback{dds::NowNs(), f});
  }
}

void Recorder::Stage(const dds::StageState& state) {
  std::lock_guard lock(mutex_);
  if (writer_) Write(state);
}

void Recorder::Pose(const dds::ObjectPose& pose) {
  std::lock_guard lock(mutex_);
  last_pose_ = pose;
  if (!writer_) return;
  Write(*last_pose_);
  if (!writer_ || !ending_ || pose.stamp_ns <= ending_after_ns_) return;
  if (!idle_since_ns_) {
    Finish({pose.stamp_ns, ending_->state, ending_->reason, goals_});
  } else if (static_cast<double>(pose.stamp_ns - *idle_since_ns_) * 1e-9 > kExecutionGapS) {
    Finish({pose.stamp_ns, "incomplete", "no further goal of the execution came within 30 s", goals_});
  }
}

template <typename Entry>
void Recorder::Write(const Entry& entry) {
  try {
    writer_->Write(entry);
  } catch (const std::runtime_error& e) {
    Log("recording dropped: " + std::string(e.what()));
    writer_.reset();
  }
}

void Recorder::Finish(const RecordingEnd& end) {
  try {
    Log("recording written: " + writer_->Finish(end).string());
  } catch (const std::runtime_error& e) {
    Log("recording dropped: " + std::string(e.what()));
  }
  writer_.reset();
  ending_.reset();
  idle_since_ns_.reset();
}

}  // namespace microdex::device
