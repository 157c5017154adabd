// RunExperiment against a real microdex-server: progress then results that equal an
// in-process run of the same study; bad studies get INVALID_ARGUMENT with the reason,
// studies over the server's limits RESOURCE_EXHAUSTED; a deadline stops a long study
// and frees its worker.
#include <chrono>
#include <functional>
#include <thread>

#include <gtest/gtest.h>

#include "client/lib/remote_client.h"
#include "planner/experiment/experiment_report.h"
#include "planner/experiment/run_experiment.h"
#include "planner/io/builtin_objects.h"
#include "planner/io/config_file.h"
#include "proto/convert.h"
#include "tests/integration/server_process.h"
#include "tests/integration/wait_until.h"

namespace microdex {
namespace {

using client::RemoteClient;
using testing::ServerProcess;
using testing::TempDir;
using testing::WaitUntil;

// A small study of one built-in object: 2 amplitudes x 3 trials x 2 conditions.
ExperimentSpec SmallStudy(const std::string& name) {
  ExperimentSpec spec;
  ObjectShape shape = BuiltinObject(name);
  spec.objects.push_back({"builtin:" + name, shape, DefaultParamsFor("builtin:" + name)});
  spec.rotations_deg = {45, 90};
  spec.trials = 3;
  spec.seed = 7;
  return spec;
}

v1::ExperimentRequest BuiltinRequest(const std::string& name) {
  v1::ExperimentRequest request;
  request.add_objects()->mutable_object()->set_builtin(name);
  request.add_rotations_deg(90);
  request.set_trials(2);
  return request;
}

struct StudyAnswer {
  grpc::Status status;
  int progress_events = 0;
  std::vector<v1::ExperimentResult> results;
};

StudyAnswer RunStudy(const RemoteClient& client, const v1::ExperimentRequest& request,
                std::chrono::milliseconds timeout) {
  grpc::ClientContext context;
  client.Prepare(context, timeout);
  auto reader = client.stub().RunExperiment(&context, request);
  StudyAnswer answer;
  v1::ExperimentEvent event;
  while (reader->Read(&event)) {
    if (event.has_progress()) ++answer.progress_events;
    if (event.has_result()) answer.results.push_back(event.result());
  }
  answer.status = reader->Finish();
  return answer;
}

TEST(ExperimentRpcTest, ResultsEqualAnInProcessRunOfTheSameStudy) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache");
  const RemoteClient client(server.connect());
  const ExperimentSpec spec = SmallStudy("polygon");
  ExperimentOptions options;
  options.threads = 2;
  const ExperimentReport offline = MakeExperimentReport(spec, RunExperiment(spec, options));

  int progress_calls = 0;
  const client::RemoteExperiment remote =
      client.RunExperiment(spec, [&progress_calls](double) { ++progress_calls; });
  EXPECT_GT(progress_calls, 0);
  ASSERT_EQ(remote.results.size(), offline.summary.results.size());
  for (size_t i = 0; i < remote.results.size(); ++i) {
    const ConditionSummary& want = offline.summary.results[i];
    const v1::ExperimentResult& got = remote.results[i];
    EXPECT_EQ(got.object(), want.object);
    EXPECT_EQ(got.condition(), ToString(want.condition));
    EXPECT_EQ(got.rotation_deg(), want.rotation_deg);
    EXPECT_EQ(got.converged(), static_cast<int>(want.converged));
    EXPECT_EQ(got.cost_mean_um(), want.cost_um.mean);
    EXPECT_EQ(got.convergence_ci95_lo(), want.convergence_ci95.lo);
  }
  nlohmann::json offline_json = ExperimentReportToJson(offline);
  nlohmann::json remote_json = nlohmann::json::parse(remote.report_json);
  offline_json.erase("timing");
  remote_json.erase("timing");
  EXPECT_EQ(remote_json, offline_json);
  EXPECT_EQ(remote.figures.size(), 2u);  // M_2 overlay and D_3 slice
}

TEST(ExperimentRpcTest, BadStudiesGetInvalidArgumentWithTheReason) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache");
  const RemoteClient client(server.connect());
  v1::ExperimentRequest unknown_condition = BuiltinRequest("polygon");
  unknown_condition.add_conditions("slippery");
  v1::ExperimentRequest registered = BuiltinRequest("polygon");
  registered.mutable_objects(0)->mutable_object()->set_object_id(std::string(64, 'a'));
  v1::ExperimentRequest no_rotation = BuiltinRequest("polygon");
  no_rotation.clear_rotations_deg();
  v1::ExperimentRequest bad_shard = BuiltinRequest("polygon");
  bad_shard.set_shard_index(2);
  bad_shard.set_shard_count(2);
  v1::ExperimentRequest negative_shards = BuiltinRequest("polygon");  // was accepted as a whole study
  negative_shards.set_shard_count(-3);
  for (const auto& [request, reason] : std::vector<std::pair<v1::ExperimentRequest, std::string>>{
           {unknown_condition, "slippery"}, {registered, "object_id"}, {no_rotation, "amplitude"},
           {bad_shard, "2/2"}, {negative_shards, "0/-3"}}) {
    const StudyAnswer answer = RunStudy(client, request, std::chrono::seconds(60));
    EXPECT_EQ(answer.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << reason;
    EXPECT_NE(answer.status.error_message().find(reason), std::string::npos)
        << answer.status.error_message();
  }
}

TEST(ExperimentRpcTest, StudiesOverTheServersLimitsGetResourceExhausted) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache", {"--max-experiment-plans", "10", "--max-expansions", "500"});
  const RemoteClient client(server.connect());
  v1::ExperimentRequest too_many = BuiltinRequest("polygon");
  too_many.set_trials(6);  // 1 amplitude x 6 trials x 2 conditions = 12 plans
  v1::ExperimentRequest big_budget = BuiltinRequest("polygon");
  big_budget.set_max_expansions(501);
  for (const auto& [request, reason] : std::vector<std::pair<v1::ExperimentRequest, std::string>>{
           {too_many, "12 plans"}, {big_budget, "501"}}) {
    const StudyAnswer answer = RunStudy(client, request, std::chrono::seconds(60));
    EXPECT_EQ(answer.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << reason;
    EXPECT_NE(answer.status.error_message().find(reason), std::string::npos)
        << answer.status.error_message();
  }
  v1::ExperimentRequest within = BuiltinRequest("polygon");
  within.set_max_expansions(500);
  const StudyAnswer answer = RunStudy(client, within, std::chrono::seconds(120));
  EXPECT_TRUE(answer.status.ok()) << answer.status.error_message();
  EXPECT_EQ(answer.results.size(), 2u);  // sticky and non-sticky at 90 degrees
}

TEST(ExperimentRpcTest, DeadlineStopsALongStudyAndFreesItsWorker) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache", {"--workers", "1"});
  const RemoteClient client(server.connect());
  v1::ExperimentRequest slow = BuiltinRequest("disk");
  slow.mutable_objects(0)->mutable_params()->set_step_um(0.3);  // maps take tens of seconds
  const StudyAnswer answer = RunStudy(client, slow, std::chrono::milliseconds(1500));
  EXPECT_EQ(answer.status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED)
      << answer.status.error_message();
  ASSERT_TRUE(WaitUntil([&] { return server.Metric("microdex_workers_busy") == 0; },
                        std::chrono::seconds(10)));
  EXPECT_EQ(server.Metric("microdex_requests_total",
                          {{"method", "RunExperiment"}, {"code", "DEADLINE_EXCEEDED"}}) +
                server.Metric("microdex_requests_total",
                              {{"method", "RunExperiment"}, {"code", "CANCELLED"}}),
            1);
  // The single worker is free again: a small study is served.
  const StudyAnswer small = RunStudy(client, BuiltinRequest("polygon"), std::chrono::seconds(120));
  EXPECT_TRUE(small.status.ok()) << small.status.error_message();
  EXPECT_GT(small.progress_events, 0);
}

}  // namespace
}  // namespace microdex
