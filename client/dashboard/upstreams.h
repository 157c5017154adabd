#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <google/protobuf/message.h>
#include <grpcpp/grpcpp.h>

#include "client/dashboard/event_topic.h"
#include "client/dashboard/live_execution.h"
#include "client/lib/remote_client.h"

namespace microdex::dashboard {

/// `message` as JSON (proto field names, defaults printed).
std::string ToJson(const google::protobuf::Message& message);

/// One SSE message: {"kind": kind, "dash_us": <when the dashboard got it>, "data": json}.
std::string Envelope(const std::string& kind, const std::string& json);

/// The dashboard's upstream streams from microdex-server: one WatchJob per job and one
/// device Watch, however many browsers follow them, each feeding an EventTopic. Reads
/// use the dashboard's own connection (its --token-file). Thread-safe.
class Upstreams {
 public:
  explicit Upstreams(const client::RemoteClient& server) : server_(server) {}
  ~Upstreams() { Shutdown(); }

  /// The topic of job `id`, watched from the server once (started by the first caller).
  std::shared_ptr<EventTopic> Job(const std::string& id);
  /// The topic of the device (tracked poses, goals, executions, emergency stops).
  std::shared_ptr<EventTopic> Device();
  /// The latest execution's figure, from the device topic's progress events.
  const LiveExecution& execution() const { return execution_; }
  /// Cancels every upstream stream, joins its thread and closes every topic.
  void Shutdown();

 private:
  // A stream being read on its own thread.
  struct Stream {
    grpc::ClientContext context;
    std::thread thread;
  };
  void WatchJob(const std::string& id, const std::shared_ptr<EventTopic>& topic, Stream& stream);
  void WatchDevice(const std::shared_ptr<EventTopic>& topic);
  // Drops the topics of finished jobs beyond the newest few (a browser that opens one
  // later starts a new watch, which replays the job from the server).
  void PruneLocked();

  const client::RemoteClient& server_;
  std::mutex mutex_;
  bool stopping_ = false;
  std::map<std::string, std::shared_ptr<EventTopic>> jobs_;
  std::vector<std::string> job_order_;  // oldest first
  std::shared_ptr<EventTopic> device_;
  LiveExecution execution_;
  std::vector<std::unique_ptr<Stream>> streams_;
  grpc::ClientContext* device_context_ = nullptr;
};

}  // namespace microdex::dashboard
