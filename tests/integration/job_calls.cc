#include "tests/integration/job_calls.h"

#include <gtest/gtest.h>

namespace microdex::testing::job_calls {

using client::RemoteClient;

v1::ExperimentRequest SmallStudy() {
  v1::ExperimentRequest request;
  request.add_objects()->mutable_object()->set_builtin("polygon");
  request.add_rotations_deg(45);
  request.add_rotations_deg(90);
  request.set_trials(3);
  request.set_seed(7);
  return request;
}

v1::ExperimentRequest SlowStudy() {
  v1::ExperimentRequest request = SmallStudy();
  request.mutable_objects(0)->mutable_object()->set_builtin("disk");
  request.mutable_objects(0)->mutable_params()->set_step_um(0.3);
  return request;
}

v1::JobInfo Start(const RemoteClient& client, const v1::JobSpec& spec) {
  grpc::ClientContext context;
  client.Prepare(context, std::chrono::seconds(60));
  v1::StartJobRequest request;
  *request.mutable_spec() = spec;
  v1::JobInfo info;
  const grpc::Status status = client.stub().StartJob(&context, request, &info);
  EXPECT_TRUE(status.ok()) << status.error_message();
  return info;
}

v1::JobInfo StartStudy(const RemoteClient& client, const v1::ExperimentRequest& study) {
  v1::JobSpec spec;
  *spec.mutable_study() = study;
  return Start(client, spec);
}


Watched Watch(const RemoteClient& client, const std::string& id,
              const std::function<bool(const v1::JobEvent&)>& keep_going) {
  grpc::ClientContext context;
  client.Prepare(context, kLong);
  v1::JobRequest request;
  request.set_job_id(id);
  auto reader = client.stub().WatchJob(&context, request);
  Watched watched;
  v1::JobEvent event;
  while (reader->Read(&event)) {
    watched.events.push_back(event);
    if (event.has_state()) {
      ++watched.states;
      watched.last_state = event.state();
    }
    if (event.has_trial()) ++watched.trials;
    if (event.has_study() && !event.study().has_progress()) {
      watched.study_events.push_back(event.study().SerializeAsString());
    }
    if (keep_going && !keep_going(event)) {
      context.TryCancel();
      break;
    }
  }
  watched.status = reader->Finish();
  return watched;
}

v1::JobInfo Cancel(const RemoteClient& client, const std::string& id) {
  grpc::ClientContext context;
  client.Prepare(context, std::chrono::seconds(30));
  v1::JobRequest request;
  request.set_job_id(id);
  v1::JobInfo info;
  const grpc::Status status = client.stub().CancelJob(&context, request, &info);
  EXPECT_TRUE(status.ok()) << status.error_message();
  return info;
}

std::vector<v1::JobInfo> List(const RemoteClient& client) {
  grpc::ClientContext context;
  client.Prepare(context, std::chrono::seconds(30));
  v1::ListJobsReply reply;
  EXPECT_TRUE(client.stub().ListJobs(&context, {}, &reply).ok());
  return {reply.jobs().begin(), reply.jobs().end()};
}

}  // namespace microdex::testing::job_calls
