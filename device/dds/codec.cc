#include "device/dds/codec.h"

#include <chrono>
#include <stdexcept>

#include "device/dds/microdex_device.h"

namespace microdex::dds {

std::string_view ToString(GoalState state) {
  switch (state) {
    case GoalState::kAccepted: return "accepted";
    case GoalState::kRejected: return "rejected";
    case GoalState::kExecuting: return "executing";
    case GoalState::kSucceeded: return "succeeded";
    case GoalState::kCanceled: return "canceled";
    case GoalState::kAborted: return "aborted";
  }
  return "unknown";
}

bool IsTerminal(GoalState state) {
  return state != GoalState::kAccepted && state != GoalState::kExecuting;
}

std::int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

namespace internal {
namespace {

// The C samples only borrow the messages' strings for the duration of dds_write,
// which does not modify them.
char* Borrow(const std::string& text) { return const_cast<char*>(text.c_str()); }

std::string Text(const char* text) { return text != nullptr ? std::string(text) : std::string(); }

template <typename Sequence, typename Element>
void BorrowSequence(Sequence& sequence, std::vector<Element>& elements) {
  sequence._maximum = sequence._length = static_cast<uint32_t>(elements.size());
  sequence._buffer = elements.data();
  sequence._release = false;
}

std::vector<microdex_dds_FingerPoint> ToPoints(const std::vector<device::FingerTarget>& fingers) {
  std::vector<microdex_dds_FingerPoint> points;
  points.reserve(fingers.size());
  for (const device::FingerTarget& f : fingers) {
    points.push_back({f.position_um.x, f.position_um.y, f.engaged});
  }
  return points;
}

std::vector<device::FingerTarget> FromPoints(const dds_sequence_microdex_dds_FingerPoint& points) {
  std::vector<device::FingerTarget> fingers;
  fingers.reserve(points._length);
  for (uint32_t i = 0; i < points._length; ++i) {
    const microdex_dds_FingerPoint& p = points._buffer[i];
    fingers.push_back({Vec2{p.x_um, p.y_um}, p.engaged});
  }
  return fingers;
}

microdex_dds_GoalState ToWire(GoalState state) {
  switch (state) {
    case GoalState::kAccepted: return microdex_dds_GOAL_ACCEPTED;
    case GoalState::kRejected: return microdex_dds_GOAL_REJECTED;
    case GoalState::kExecuting: return microdex_dds_GOAL_EXECUTING;
    case GoalState::kSucceeded: return microdex_dds_GOAL_SUCCEEDED;
    case GoalState::kCanceled: return microdex_dds_GOAL_CANCELED;
    case GoalState::kAborted: return microdex_dds_GOAL_ABORTED;
  }
  throw std::invalid_argument("unknown goal state " + std::to_string(static_cast<int>(state)));
}

GoalState FromWire(microdex_dds_GoalState state) {
  switch (state) {
    case microdex_dds_GOAL_ACCEPTED: return GoalState::kAccepted;
    case microdex_dds_GOAL_REJECTED: return GoalState::kRejected;
    case microdex_dds_GOAL_EXECUTING: return GoalState::kExecuting;
    case microdex_dds_GOAL_SUCCEEDED: return GoalState::kSucceeded;
    case microdex_dds_GOAL_CANCELED: return GoalState::kCanceled;
    case microdex_dds_GOAL_ABORTED: return GoalState::kAborted;
  }
  // Network input: an unknown state is a rejected goal, never a success.
  return GoalState::kRejected;
}

}  // namespace

const dds_topic_descriptor_t& Descriptor(std::type_identity<TrajectoryGoal>) {
  return microdex_dds_TrajectoryGoal_desc;
}
const dds_topic_descriptor_t& Descriptor(std::type_identity<CancelGoal>) {
  return microdex_dds_CancelGoal_desc;
}
const dds_topic_descriptor_t& Descriptor(std::type_identity<GoalStatus>) {
  return microdex_dds_GoalStatus_desc;
}
const dds_topic_descriptor_t& Descriptor(std::type_identity<GoalFeedback>) {
  return microdex_dds_GoalFeedback_desc;
}
const dds_topic_descriptor_t& Descriptor(std::type_identity<StageState>) {
  return microdex_dds_StageState_desc;
}
const dds_topic_descriptor_t& Descriptor(std::type_identity<ObjectPose>) {
  return microdex_dds_ObjectPose_desc;
}
const dds_topic_descriptor_t& Descriptor(std::type_identity<EmergencyStop>) {
  return microdex_dds_EmergencyStop_desc;
}
const dds_topic_descriptor_t& Descriptor(std::type_identity<ExecutorHeartbeat>) {
  return microdex_dds_ExecutorHeartbeat_desc;
}

dds_return_t WriteSample(dds_entity_t writer, const TrajectoryGoal& message) {
  std::vector<std::vector<microdex_dds_FingerPoint>> points;
  std::vector<microdex_dds_Waypoint> waypoints;
  points.reserve(message.trajectory.size());
  waypoints.reserve(message.trajectory.size());
  for (const device::Waypoint& w : message.trajectory) {
    points.push_back(ToPoints(w.fingers));
    microdex_dds_Waypoint& wire = waypoints.emplace_back();
    wire.t_s = w.t_s;
    BorrowSequence(wire.fingers, points.back());
  }
  microdex_dds_TrajectoryGoal sample{};
  sample.goal_id = Borrow(message.goal_id);
  sample.executor = Borrow(message.executor);
  sample.link_timeout_ms = message.link_timeout_ms;
  BorrowSequence(sample.waypoints, waypoints);
  return dds_write(writer, &sample);
}

dds_return_t WriteSample(dds_entity_t writer, const CancelGoal& message) {
  microdex_dds_CancelGoal sample{Borrow(message.goal_id)};
  return dds_write(writer, &sample);
}

dds_return_t WriteSample(dds_entity_t writer, const GoalStatus& message) {
  microdex_dds_GoalStatus sample{Borrow(message.goal_id), ToWire(message.state),
                                 Borrow(message.reason), message.progress, message.stamp_ns};
  return dds_write(writer, &sample);
}

dds_return_t WriteSample(dds_entity_t writer, const GoalFeedback& message) {
  microdex_dds_GoalFeedback sample{Borrow(message.goal_id), message.t_s, message.waypoint_index,
                                   message.waypoint_count, message.max_following_error_um};
  return dds_write(writer, &sample);
}

dds_return_t WriteSample(dds_entity_t writer, const StageState& message) {
  std::vector<microdex_dds_FingerPoint> points = ToPoints(message.fingers);
  microdex_dds_StageState sample{};
  BorrowSequence(sample.fingers, points);
  sample.halted = message.halted;
  sample.halt_reason = Borrow(message.halt_reason);
  sample.stamp_ns = message.stamp_ns;
  return dds_write(writer, &sample);
}

dds_return_t WriteSample(dds_entity_t writer, const ObjectPose& message) {
  microdex_dds_ObjectPose sample{message.pose_stage.position_um.x,
                                 message.pose_stage.position_um.y,
                                 message.pose_stage.theta_rad,
                                 message.tracking_ok,
                                 message.score,
                                 message.frame,
                                 message.stamp_ns};
  return dds_write(writer, &sample);
}

dds_return_t WriteSample(dds_entity_t writer, const EmergencyStop& message) {
  microdex_dds_EmergencyStop sample{Borrow(message.source), Borrow(message.reason),
                                    message.release};
  return dds_write(writer, &sample);
}

dds_return_t WriteSample(dds_entity_t writer, const ExecutorHeartbeat& message) {
  microdex_dds_ExecutorHeartbeat sample{Borrow(message.executor), message.stamp_ns};
  return dds_write(writer, &sample);
}

void FromSample(const void* sample, TrajectoryGoal& out) {
  const auto& wire = *static_cast<const microdex_dds_TrajectoryGoal*>(sample);
  out.goal_id = Text(wire.goal_id);
  out.executor = Text(wire.executor);
  out.link_timeout_ms = wire.link_timeout_ms;
  out.trajectory.clear();
  out.trajectory.reserve(wire.waypoints._length);
  for (uint32_t i = 0; i < wire.waypoints._length; ++i) {
    const microdex_dds_Waypoint& w = wire.waypoints._buffer[i];
    out.trajectory.push_back({w.t_s, FromPoints(w.fingers)});
  }
}

void FromSample(const void* sample, CancelGoal& out) {
  out.goal_id = Text(static_cast<const microdex_dds_CancelGoal*>(sample)->goal_id);
}

void FromSample(const void* sample, GoalStatus& out) {
  const auto& wire = *static_cast<const microdex_dds_GoalStatus*>(sample);
  out = {Text(wire.goal_id), FromWire(wire.state), Text(wire.reason), wire.progress, wire.stamp_ns};
}

void FromSample(const void* sample, GoalFeedback& out) {
  const auto& wire = *static_cast<const microdex_dds_GoalFeedback*>(sample);
  out = {Text(wire.goal_id), wire.t_s, wire.waypoint_index, wire.waypoint_count,
         wire.max_following_error_um};
}

void FromSample(const void* sample, StageState& out) {
  const auto& wire = *static_cast<const microdex_dds_StageState*>(sample);
  out = {FromPoints(wire.fingers), wire.halted, Text(wire.halt_reason), wire.stamp_ns};
}

void FromSample(const void* sample, ObjectPose& out) {
  const auto& wire = *static_cast<const microdex_dds_ObjectPose*>(sample);
  out = {Pose2{Vec2{wire.x_um, wire.y_um}, wire.theta_rad}, wire.tracking_ok, wire.score,
         wire.frame, wire.stamp_ns};
}

void FromSample(const void* sample, EmergencyStop& out) {
  const auto& wire = *static_cast<const microdex_dds_EmergencyStop*>(sample);
  out = {Text(wire.source), Text(wire.reason), wire.release};
}

void FromSample(const void* sample, ExecutorHeartbeat& out) {
  const auto& wire = *static_cast<const microdex_dds_ExecutorHeartbeat*>(sample);
  out = {Text(wire.executor), wire.stamp_ns};
}

}  // namespace internal
}  // namespace microdex::dds
