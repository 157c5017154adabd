#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <type_traits>
#include <vector>

#include <dds/dds.h>

#include "device/dds/codec.h"
#include "device/dds/topics.h"

namespace microdex::dds {

/// A Cyclone DDS entity handle, deleted (with its children) when the owner goes.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  ~Entity();
  Entity(Entity&& other) noexcept : handle_(other.handle_) { other.handle_ = 0; }
  Entity& operator=(Entity&& other) noexcept;
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;

  dds_entity_t get() const { return handle_; }

 private:
  dds_entity_t handle_ = 0;
};

namespace internal {

/// `code` if it is a handle or success; else throws std::runtime_error "<what>: <reason>".
dds_return_t Check(dds_return_t code, const std::string& what);
/// The QoS of `qos` as a Cyclone QoS object (the caller deletes it).
dds_qos_t* MakeQos(const TopicQos& qos);
/// Creates a reader or writer (`reader` true: reader) of `topic` under `participant`.
Entity CreateEndpoint(dds_entity_t participant, dds_entity_t topic, const TopicQos& qos,
                      bool reader);
/// Waits until `count()` reaches `at_least` or `timeout` passes (polls every 10 ms).
bool WaitForCount(const std::function<int()>& count, int at_least,
                  std::chrono::milliseconds timeout);
/// The matched endpoints of a reader or writer (its publication / subscription
/// matched status).
int MatchedCount(dds_entity_t endpoint, bool reader);

}  // namespace internal

/// A typed writer of one topic.
template <typename Message>
class Writer {
 public:
  explicit Writer(Entity entity) : entity_(std::move(entity)) {}

  /// Publishes `message`.
  /// @throws std::runtime_error with Cyclone's reason when the write fails (for a
  /// reliable topic also when a reader's history stays full for a second).
  void Write(const Message& message) const {
    internal::Check(internal::WriteSample(entity_.get(), message), "dds_write");
  }
  /// The readers this writer is matched with now.
  int MatchedReaders() const { return internal::MatchedCount(entity_.get(), false); }
  /// Waits until at least `count` readers are matched; false at `timeout`.
  bool WaitForReaders(int count, std::chrono::milliseconds timeout) const {
    return internal::WaitForCount([this] { return MatchedReaders(); }, count, timeout);
  }
  dds_entity_t entity() const { return entity_.get(); }

 private:
  Entity entity_;
};

/// A typed reader of one topic, with a read condition to wait on.
template <typename Message>
class Reader {
 public:
  explicit Reader(Entity entity)
      : entity_(std::move(entity)),
        waitset_(internal::Check(dds_create_waitset(DDS_CYCLONEDDS_HANDLE), "dds_create_waitset")) {
    condition_ = internal::Check(dds_create_readcondition(entity_.get(), DDS_ANY_STATE),
                                 "dds_create_readcondition");
    internal::Check(dds_waitset_attach(waitset_.get(), condition_, 0), "dds_waitset_attach");
  }

  /// Takes up to `max` received messages (oldest first), removing them from the
  /// reader; messages without valid data (disposals) are skipped.
  std::vector<Message> Take(int max = 64) const {
    std::vector<void*> samples(static_cast<size_t>(max), nullptr);
    std::vector<dds_sample_info_t> infos(static_cast<size_t>(max));
    const dds_return_t n = internal::Check(
        dds_take(entity_.get(), samples.data(), infos.data(), max, static_cast<uint32_t>(max)),
        "dds_take");
    std::vector<Message> messages;
    for (dds_return_t i = 0; i < n; ++i) {
      if (infos[i].valid_data) internal::FromSample(samples[i], messages.emplace_back());
    }
    if (n > 0) dds_return_loan(entity_.get(), samples.data(), n);
    return messages;
  }
  /// Waits until the reader holds a message or `timeout` passes; whether it holds one.
  bool WaitForData(std::chrono::nanoseconds timeout) const {
    return dds_waitset_wait(waitset_.get(), nullptr, 0, timeout.count()) > 0;
  }
  /// Waits up to `timeout` and takes what arrived (possibly nothing).
  std::vector<Message> WaitAndTake(std::chrono::nanoseconds timeout) const {
    return WaitForData(timeout) ? Take() : std::vector<Message>();
  }
  /// The writers this reader is matched with now.
  int MatchedWriters() const { return internal::MatchedCount(entity_.get(), true); }
  /// Waits until at least `count` writers are matched; false at `timeout`.
  bool WaitForWriters(int count, std::chrono::milliseconds timeout) const {
    return internal::WaitForCount([this] { return MatchedWriters(); }, count, timeout);
  }
  dds_entity_t entity() const { return entity_.get(); }

 private:
  Entity entity_;
  Entity waitset_;
  dds_entity_t condition_ = 0;  // a child of the reader
};

/// Waits on several readers at once (a Cyclone waitset with a read condition per
/// reader), for a thread that serves them all.
class WaitSet {
 public:
  WaitSet();
  /// Wakes `Wait` when `reader` holds a message; the reader must outlive the waitset.
  template <typename Message>
  void Attach(const Reader<Message>& reader) {
    AttachEntity(reader.entity());
  }
  /// Waits until an attached reader holds a message, `Wake` is called or `timeout`
  /// passes; whether a reader holds one.
  bool Wait(std::chrono::nanoseconds timeout) const;
  /// Makes the current or next `Wait` return at once (for shutdown).
  void Wake() const;

 private:
  void AttachEntity(dds_entity_t reader);

  Entity waitset_;
};

/// A domain participant: joins DDS domain `domain_id` with the configuration that
/// CYCLONEDDS_URI names (deploy/dds/cyclonedds-loopback.xml in tests and the demo),
/// and makes typed readers and writers of the topics of device/dds/topics.h. Readers
/// and writers must not outlive it. Thread-safe.
class Participant {
 public:
  /// @throws std::invalid_argument for a domain id outside 0..230 (Cyclone's port
  /// mapping), std::runtime_error with Cyclone's reason when it cannot join.
  explicit Participant(int domain_id);

  template <typename Message>
  Writer<Message> MakeWriter(const Topic<Message>& topic) {
    return Writer<Message>(internal::CreateEndpoint(
        entity_.get(), TopicEntity(topic.name, internal::Descriptor(std::type_identity<Message>())),
        topic.qos, false));
  }
  template <typename Message>
  Reader<Message> MakeReader(const Topic<Message>& topic) {
    return Reader<Message>(internal::CreateEndpoint(
        entity_.get(), TopicEntity(topic.name, internal::Descriptor(std::type_identity<Message>())),
        topic.qos, true));
  }

  int domain_id() const { return domain_id_; }

 private:
  dds_entity_t TopicEntity(const char* name, const dds_topic_descriptor_t& descriptor);

  int domain_id_;
  Entity entity_;
  std::mutex mutex_;
  std::map<std::string, dds_entity_t> topics_;  // children of the participant
};

/// The largest domain id that Cyclone's default port mapping allows with the
/// loopback configuration's participant indices.
inline constexpr int kMaxDomainId = 230;

}  // namespace microdex::dds
