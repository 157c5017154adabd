#pragma once

#include <cstdint>
#include <mutex>
#include <optional>
#include <set>
#include <string>

#include "device/dds/messages.h"
#include "device/recording/recording_writer.h"

namespace microdex::device {

/// The daemon's recordings (docs/recording.md): one per execution, from the start of
/// its first trajectory goal to the first tracked frame after its end. The goals of
/// one execution share the `plan.execution_id` their executor gives (a goal without
/// one is an execution of its own). An execution ends when a goal of it ends other
/// than succeeded, when its last goal (`plan.last`) succeeds, when another goal
/// starts, when no further goal of it starts within kExecutionGapS, or when the
/// daemon stops. Calls may come from any thread. A recording that cannot be written
/// (a full disk) is dropped with a log line; the daemon goes on.
class Recorder {
 public:
  /// `store.keep` 0 records nothing.
  explicit Recorder(RecordingStore store);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// The longest pause between two goals of one execution, seconds.
  static constexpr double kExecutionGapS = 30.0;

  /// A trajectory goal starts now; `device` holds the device's part of the header
  /// (device, stage driver, object, hand).
  void GoalStarted(const RecordingHeader& device, const dds::TrajectoryGoal& goal);
  void Status(const dds::GoalStatus& status);
  void Feedback(const dds::GoalFeedback& feedback);
  void Stage(const dds::StageState& state);
  void Pose(const dds::ObjectPose& pose);

 private:
  template <typename Entry>
  void Write(const Entry& entry);  // mutex_ held
  void Finish(const RecordingEnd& end);  // mutex_ held

  const RecordingStore store_;
  std::mutex mutex_;
  std::optional<RecordingWriter> writer_;
  std::string execution_id_;
  std::set<std::string> goal_ids_;    // the open recording's goals
  std::set<std::string> last_goals_;  // those that were to be the execution's last
  int goals_ = 0;
  std::optional<dds::ObjectPose> last_pose_;
  std::optional<RecordingEnd> ending_;      // the end, once the last goal ended ...
  std::int64_t ending_after_ns_ = 0;        // ... written with the first frame after this
  std::optional<std::int64_t> idle_since_ns_;  // between goals of the execution
};

/// The default directory of the daemon's recordings: $XDG_STATE_HOME/microdex/recordings,
/// else $HOME/.local/state/microdex/recordings, else ./microdex-recordings.
std::string DefaultRecordingsDir();

}  // namespace microdex::device
