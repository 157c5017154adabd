#include "client/dashboard/upstreams.h"

#include <chrono>

#include <google/protobuf/util/json_util.h>
#include <nlohmann/json.hpp>

namespace microdex::dashboard {
namespace {

// Kept events of one job: every event of a study of the paper's size (1600 plans)
// and its figures.
constexpr std::size_t kJobEventsKept = 20000;
// Kept events of the device: late viewers get the latest pose and recent goals.
constexpr std::size_t kDeviceEventsKept = 256;
// Topics of finished jobs kept in memory.
constexpr std::size_t kFinishedJobTopics = 16;

std::int64_t NowMicros() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::string StatusJson(const grpc::Status& status) {
  return "{\"code\":" + std::to_string(status.error_code()) + ",\"message\":" +
         nlohmann::json(status.error_message()).dump() + "}";
}

}  // namespace

std::string ToJson(const google::protobuf::Message& message) {
  google::protobuf::util::JsonPrintOptions options;
  options.always_print_primitive_fields = true;
  options.preserve_proto_field_names = true;
  std::string json;
  if (!google::protobuf::util::MessageToJsonString(message, &json, options).ok()) return "{}";
  return json;
}

std::string Envelope(const std::string& kind, const std::string& json) {
  return "{\"kind\":\"" + kind + "\",\"dash_us\":" + std::to_string(NowMicros()) + ",\"data\":" +
         json + "}";
}

std::shared_ptr<EventTopic> Upstreams::Job(const std::string& id) {
  std::lock_guard lock(mutex_);
  if (const auto it = jobs_.find(id); it != jobs_.end()) return it->second;
  auto topic = std::make_shared<EventTopic>(kJobEventsKept);
  if (stopping_) {
    topic->Close();
    return topic;
  }
  jobs_[id] = topic;
  job_order_.push_back(id);
  Stream& stream = *streams_.emplace_back(std::make_unique<Stream>());
  server_.Prepare(stream.context);
  stream.thread = std::thread([this, id, topic, &stream] { WatchJob(id, topic, stream); });
  PruneLocked();
  return topic;
}

void Upstreams::WatchJob(const std::string& id, const std::shared_ptr<EventTopic>& topic,
                         Stream& stream) {
  v1::JobRequest request;
  request.set_job_id(id);
  auto reader = server_.stub().WatchJob(&stream.context, request);
  v1::JobEvent event;
  while (reader->Read(&event)) topic->Publish(Envelope("job", ToJson(event)));
  const grpc::Status status = reader->Finish();
  if (!status.ok()) topic->Publish(Envelope("error", StatusJson(status)));
  topic->Close();
}

std::shared_ptr<EventTopic> Upstreams::Device() {
  std::lock_guard lock(mutex_);
  if (device_ != nullptr) return device_;
  device_ = std::make_shared<EventTopic>(kDeviceEventsKept);
  if (stopping_) {
    device_->Close();
    return device_;
  }
  Stream& stream = *streams_.emplace_back(std::make_unique<Stream>());
  stream.thread = std::thread([this, topic = device_] { WatchDevice(topic); });
  return device_;
}

void Upstreams::WatchDevice(const std::shared_ptr<EventTopic>& topic) {
  // The device may come and go: watch again after a failure, until shutdown.
  while (true) {
    grpc::ClientContext context;
    server_.Prepare(context);
    {
      std::lock_guard lock(mutex_);
      if (stopping_) break;
      device_context_ = &context;
    }
    auto reader = server_.device_stub().Watch(&context, v1::WatchRequest());
    v1::WatchEvent event;
    while (reader->Read(&event)) {
      if (event.has_execution()) execution_.Add(event.execution());
      topic->Publish(Envelope("watch", ToJson(event)));
    }
    const grpc::Status status = reader->Finish();
    {
      std::lock_guard lock(mutex_);
      device_context_ = nullptr;
      if (stopping_) break;
    }
    topic->Publish(Envelope("device_error", StatusJson(status)));
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  topic->Close();
}

void Upstreams::PruneLocked() {
  std::vector<std::string> finished;
  for (const std::string& id : job_order_) {
    if (jobs_.at(id)->closed()) finished.push_back(id);
  }
  for (size_t i = 0; i + kFinishedJobTopics < finished.size(); ++i) {
    jobs_.erase(finished[i]);
    std::erase(job_order_, finished[i]);
  }
}

void Upstreams::Shutdown() {
  std::vector<std::unique_ptr<Stream>> streams;
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    for (auto& stream : streams_) stream->context.TryCancel();
    if (device_context_ != nullptr) device_context_->TryCancel();
    streams.swap(streams_);
  }
  for (auto& stream : streams) {
    if (stream->thread.joinable()) stream->thread.join();
  }
  std::lock_guard lock(mutex_);
  for (auto& [id, topic] : jobs_) topic->Close();
  if (device_ != nullptr) device_->Close();
}

}  // namespace microdex::dashboard
