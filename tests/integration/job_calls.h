#pragma once

// The job calls of the integration tests (StartJob, WatchJob, ListJobs) against a real
// server, and two studies of known size.
#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "client/lib/remote_client.h"

namespace microdex::testing::job_calls {

/// The longest a test waits for a job.
inline constexpr auto kLong = std::chrono::seconds(240);

/// The polygon at 45 and 90 degrees, 3 trials, seed 7: 12 plans.
v1::ExperimentRequest SmallStudy();
/// A study whose maps take tens of seconds (cancelled long before).
v1::ExperimentRequest SlowStudy();

/// StartJob of `spec` (a failure is a test failure).
v1::JobInfo Start(const client::RemoteClient& client, const v1::JobSpec& spec);
/// StartJob of `study`.
v1::JobInfo StartStudy(const client::RemoteClient& client, const v1::ExperimentRequest& study);

/// What a watcher of a job got, to its end.
struct Watched {
  grpc::Status status;
  std::vector<v1::JobEvent> events;
  int states = 0;
  int trials = 0;
  v1::JobInfo last_state;
  std::vector<std::string> study_events;  ///< serialized ExperimentEvents, in order
};

/// WatchJob of `id` to its end (or until `keep_going` says no).
Watched Watch(const client::RemoteClient& client, const std::string& id,
              const std::function<bool(const v1::JobEvent&)>& keep_going = nullptr);

/// CancelJob of `id` (a failure is a test failure); the info it answers.
v1::JobInfo Cancel(const client::RemoteClient& client, const std::string& id);

/// ListJobs.
std::vector<v1::JobInfo> List(const client::RemoteClient& client);

}  // namespace microdex::testing::job_calls
