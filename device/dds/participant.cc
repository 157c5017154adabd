#include "device/dds/participant.h"

#include <algorithm>
#include <stdexcept>
#include <thread>

namespace microdex::dds {

Entity::~Entity() {
  if (handle_ > 0) dds_delete(handle_);
}

Entity& Entity::operator=(Entity&& other) noexcept {
  if (this != &other) {
    if (handle_ > 0) dds_delete(handle_);
    handle_ = other.handle_;
    other.handle_ = 0;
  }
  return *this;
}

namespace internal {

dds_return_t Check(dds_return_t code, const std::string& what) {
  if (code < 0) throw std::runtime_error(what + ": " + dds_strretcode(code));
  return code;
}

dds_qos_t* MakeQos(const TopicQos& qos) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, qos.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_SECS(1));
  dds_qset_durability(q, qos.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL
                                             : DDS_DURABILITY_VOLATILE);
  if (qos.keep_last > 0) {
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, qos.keep_last);
  } else {
    dds_qset_history(q, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
  }
  return q;
}

Entity CreateEndpoint(dds_entity_t participant, dds_entity_t topic, const TopicQos& qos,
                      bool reader) {
  dds_qos_t* q = MakeQos(qos);
  const dds_entity_t handle = reader ? dds_create_reader(participant, topic, q, nullptr)
                                     : dds_create_writer(participant, topic, q, nullptr);
  dds_delete_qos(q);
  return Entity(Check(handle, reader ? "dds_create_reader" : "dds_create_writer"));
}

bool WaitForCount(const std::function<int()>& count, int at_least,
                  std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (count() < at_least) {
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

int MatchedCount(dds_entity_t endpoint, bool reader) {
  if (reader) {
    dds_subscription_matched_status_t status{};
    Check(dds_get_subscription_matched_status(endpoint, &status), "matched status");
    return static_cast<int>(status.current_count);
  }
  dds_publication_matched_status_t status{};
  Check(dds_get_publication_matched_status(endpoint, &status), "matched status");
  return static_cast<int>(status.current_count);
}

}  // namespace internal

WaitSet::WaitSet()
    : waitset_(internal::Check(dds_create_waitset(DDS_CYCLONEDDS_HANDLE), "dds_create_waitset")) {
  // Attached to itself, so that its trigger (Wake) wakes it.
  internal::Check(dds_waitset_attach(waitset_.get(), waitset_.get(), 0), "dds_waitset_attach");
}

void WaitSet::AttachEntity(dds_entity_t reader) {
  const dds_entity_t condition =
      internal::Check(dds_create_readcondition(reader, DDS_ANY_STATE), "dds_create_readcondition");
  internal::Check(dds_waitset_attach(waitset_.get(), condition, 1), "dds_waitset_attach");
}

bool WaitSet::Wait(std::chrono::nanoseconds timeout) const {
  dds_attach_t triggered[8];
  const dds_return_t n = dds_waitset_wait(waitset_.get(), triggered, 8, timeout.count());
  for (dds_return_t i = 0; i < std::min<dds_return_t>(n, 8); ++i) {
    if (triggered[i] == 1) return true;
  }
  return false;
}

void WaitSet::Wake() const { dds_waitset_set_trigger(waitset_.get(), true); }

Participant::Participant(int domain_id) : domain_id_(domain_id) {
  if (domain_id < 0 || domain_id > kMaxDomainId) {
    throw std::invalid_argument("DDS domain id must be in 0.." + std::to_string(kMaxDomainId) +
                                ", got " + std::to_string(domain_id));
  }
  entity_ = Entity(internal::Check(
      dds_create_participant(static_cast<dds_domainid_t>(domain_id), nullptr, nullptr),
      "cannot join DDS domain " + std::to_string(domain_id) +
          " (check CYCLONEDDS_URI and the domain id)"));
}

dds_entity_t Participant::TopicEntity(const char* name, const dds_topic_descriptor_t& descriptor) {
  std::lock_guard lock(mutex_);
  auto it = topics_.find(name);
  if (it != topics_.end()) return it->second;
  const dds_entity_t topic = internal::Check(
      dds_create_topic(entity_.get(), &descriptor, name, nullptr, nullptr),
      std::string("dds_create_topic ") + name);
  topics_.emplace(name, topic);
  return topic;
}

}  // namespace microdex::dds
