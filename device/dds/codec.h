#pragma once

#include <type_traits>

#include <dds/dds.h>

#include "device/dds/messages.h"

namespace microdex::dds::internal {

/// How each message of device/dds/messages.h travels as its idlc type: the type's
/// descriptor, a write (the C sample borrows the message's memory for the call) and
/// the conversion of a received C sample. Used by the typed readers and writers of
/// device/dds/participant.h; one overload per message.
const dds_topic_descriptor_t& Descriptor(std::type_identity<TrajectoryGoal>);
const dds_topic_descriptor_t& Descriptor(std::type_identity<CancelGoal>);
const dds_topic_descriptor_t& Descriptor(std::type_identity<GoalStatus>);
const dds_topic_descriptor_t& Descriptor(std::type_identity<GoalFeedback>);
const dds_topic_descriptor_t& Descriptor(std::type_identity<StageState>);
const dds_topic_descriptor_t& Descriptor(std::type_identity<ObjectPose>);
const dds_topic_descriptor_t& Descriptor(std::type_identity<EmergencyStop>);
const dds_topic_descriptor_t& Descriptor(std::type_identity<ExecutorHeartbeat>);
const dds_topic_descriptor_t& Descriptor(std::type_identity<DeviceCommand>);
const dds_topic_descriptor_t& Descriptor(std::type_identity<DeviceInfo>);

/// dds_write of `message` on `writer`; its return code.
dds_return_t WriteSample(dds_entity_t writer, const TrajectoryGoal& message);
dds_return_t WriteSample(dds_entity_t writer, const CancelGoal& message);
dds_return_t WriteSample(dds_entity_t writer, const GoalStatus& message);
dds_return_t WriteSample(dds_entity_t writer, const GoalFeedback& message);
dds_return_t WriteSample(dds_entity_t writer, const StageState& message);
dds_return_t WriteSample(dds_entity_t writer, const ObjectPose& message);
dds_return_t WriteSample(dds_entity_t writer, const EmergencyStop& message);
dds_return_t WriteSample(dds_entity_t writer, const ExecutorHeartbeat& message);
dds_return_t WriteSample(dds_entity_t writer, const DeviceCommand& message);
dds_return_t WriteSample(dds_entity_t writer, const DeviceInfo& message);

/// The message of a received C sample of the matching idlc type.
void FromSample(const void* sample, TrajectoryGoal& out);
void FromSample(const void* sample, CancelGoal& out);
void FromSample(const void* sample, GoalStatus& out);
void FromSample(const void* sample, GoalFeedback& out);
void FromSample(const void* sample, StageState& out);
void FromSample(const void* sample, ObjectPose& out);
void FromSample(const void* sample, EmergencyStop& out);
void FromSample(const void* sample, ExecutorHeartbeat& out);
void FromSample(const void* sample, DeviceCommand& out);
void FromSample(const void* sample, DeviceInfo& out);

}  // namespace microdex::dds::internal
