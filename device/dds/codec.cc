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

std::string_view ToString(CommandKind kind) {
  return kind == CommandKind::kHome ? "home" : "reset scene";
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
const dds_topic_descriptor_t& Descriptor(std::type_identity<DeviceCommand>) {
  return microdex_dds_DeviceCommand_desc;
}
const dds_topic_descriptor_t& Descriptor(std::type_identity<DeviceInfo>) {
  return microdex_dds_DeviceInfo_desc;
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
  sample.object_id = Borrow(message.object_id);
  sample.hand_digest = Borrow(message.hand_digest);
  const GoalPlan& plan = message.plan;
  std::vector<microdex_dds_PlannedRotation> planned;
  for (const PlannedRotation& p : plan.planned) planned.push_back({p.t_s, p.theta_rad, p.step});
  sample.plan = {Borrow(plan.execution_id), Borrow(plan.scenario), plan.last, plan.start_rad,
                 plan.requested_rad,        plan.planned_rad,        {}};
  BorrowSequence(sample.plan.planned, planned);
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

dds_return_t WriteSample(dds_entity_t writer, const DeviceCommand& message) {
  microdex_dds_DeviceCommand sample{};
  sample.goal_id = Borrow(message.goal_id);
  sample.executor = Borrow(message.executor);
  sample.link_timeout_ms = message.link_timeout_ms;
  sample.kind = message.kind == CommandKind::kHome ? microdex_dds_COMMAND_HOME
                                                   : microdex_dds_COMMAND_RESET_SCENE;
  sample.has_pose = message.pose.has_value();
  if (message.pose) {
    sample.x_um = message.pose->position_um.x;
    sample.y_um = message.pose->position_um.y;
    sample.theta_rad = message.pose->theta_rad;
  }
  sample.has_seed = message.seed.has_value();
  sample.seed = message.seed.value_or(0);
  sample.object_spec = Borrow(message.object_spec);
  sample.object_json = Borrow(message.object_json);
  sample.config_json = Borrow(message.config_json);
  return dds_write(writer, &sample);
}

dds_return_t WriteSample(dds_entity_t writer, const DeviceInfo& message) {
  std::vector<microdex_dds_HandBase> bases;
  for (const FingerBase& b : message.bases) {
    bases.push_back({b.home_um.x, b.home_um.y, b.region_min_um.x, b.region_min_um.y, b.region_max_um.x,
                     b.region_max_um.y});
  }
  microdex_dds_DeviceInfo sample{};
  sample.device_id = Borrow(message.device_id);
  sample.stage_driver = Borrow(message.stage_driver);
  sample.software_version = Borrow(message.software_version);
  sample.object_name = Borrow(message.object_name);
  sample.object_id = Borrow(message.object_id);
  sample.object_json = Borrow(message.object_json);
  sample.config_json = Borrow(message.config_json);
  sample.hand_digest = Borrow(message.hand_digest);
  sample.finger_radius_um = message.finger_radius_um;
  BorrowSequence(sample.bases, bases);
  sample.calibration_rms_px = message.calibration_rms_px;
  sample.calibrated_at_ns = message.calibrated_at_ns;
  sample.stamp_ns = message.stamp_ns;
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
  out.object_id = Text(wire.object_id);
  out.hand_digest = Text(wire.hand_digest);
  const microdex_dds_GoalPlan& plan = wire.plan;
  out.plan = {Text(plan.execution_id), Text(plan.scenario), plan.last,
              plan.start_rad,          plan.requested_rad,  plan.planned_rad, {}};
  for (uint32_t i = 0; i < plan.planned._length; ++i) {
    const microdex_dds_PlannedRotation& p = plan.planned._buffer[i];
    out.plan.planned.push_back({p.t_s, p.theta_rad, p.step});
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

void FromSample(const void* sample, DeviceCommand& out) {
  const auto& wire = *static_cast<const microdex_dds_DeviceCommand*>(sample);
  out.goal_id = Text(wire.goal_id);
  out.executor = Text(wire.executor);
  out.link_timeout_ms = wire.link_timeout_ms;
  // Network input: an unknown kind is taken as the harmless one (home), whose
  // trajectory the daemon still checks.
  out.kind = wire.kind == microdex_dds_COMMAND_RESET_SCENE ? CommandKind::kResetScene : CommandKind::kHome;
  out.pose.reset();
  if (wire.has_pose) out.pose = Pose2{Vec2{wire.x_um, wire.y_um}, wire.theta_rad};
  out.seed.reset();
  if (wire.has_seed) out.seed = wire.seed;
  out.object_spec = Text(wire.object_spec);
  out.object_json = Text(wire.object_json);
  out.config_json = Text(wire.config_json);
}

void FromSample(const void* sample, DeviceInfo& out) {
  const auto& wire = *static_cast<const microdex_dds_DeviceInfo*>(sample);
  out.device_id = Text(wire.device_id);
  out.stage_driver = Text(wire.stage_driver);
  out.software_version = Text(wire.software_version);
  out.object_name = Text(wire.object_name);
  out.object_id = Text(wire.object_id);
  out.object_json = Text(wire.object_json);
  out.config_json = Text(wire.config_json);
  out.hand_digest = Text(wire.hand_digest);
  out.finger_radius_um = wire.finger_radius_um;
  out.bases.clear();
  for (uint32_t i = 0; i < wire.bases._length; ++i) {
    const microdex_dds_HandBase& b = wire.bases._buffer[i];
    out.bases.push_back({Vec2{b.home_x_um, b.home_y_um}, Vec2{b.min_x_um, b.min_y_um}, Vec2{b.max_x_um, b.max_y_um}});
  }
  out.calibration_rms_px = wire.calibration_rms_px;
  out.calibrated_at_ns = wire.calibrated_at_ns;
  out.stamp_ns = wire.stamp_ns;
}

}  // namespace internal
}  // namespace microdex::dds
