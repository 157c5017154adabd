// Jobs against real microdex-server processes: a study run as a job is watched by an
// early and a late watcher with the same events as RunExperiment gives, survives a
// restart, is listed as interrupted (with its finished trials) after the server was
// killed while it ran, can be cancelled, is pruned by count; another replica names
// the one that runs a job; a corrupt job file is discarded, never served.
#include <signal.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "client/lib/remote_client.h"
#include "tests/integration/job_calls.h"
#include "tests/integration/server_process.h"
#include "tests/integration/wait_until.h"

namespace microdex {
namespace {

namespace fs = std::filesystem;
using client::RemoteClient;
using testing::ServerProcess;
using testing::TempDir;
using testing::WaitUntil;
using testing::job_calls::Cancel;
using testing::job_calls::kLong;
using testing::job_calls::List;
using testing::job_calls::SlowStudy;
using testing::job_calls::SmallStudy;
using testing::job_calls::Start;
using testing::job_calls::StartStudy;
using testing::job_calls::Watch;
using testing::job_calls::Watched;

// The non-progress events of RunExperiment for `study`, serialized, in order.
std::vector<std::string> DirectEvents(const RemoteClient& client, const v1::ExperimentRequest& study) {
  grpc::ClientContext context;
  client.Prepare(context, kLong);
  auto reader = client.stub().RunExperiment(&context, study);
  std::vector<std::string> events;
  v1::ExperimentEvent event;
  while (reader->Read(&event)) {
    if (!event.has_progress()) events.push_back(event.SerializeAsString());
  }
  EXPECT_TRUE(reader->Finish().ok());
  return events;
}

// The report JSON without its timing (which differs between runs).
std::string WithoutTiming(const std::vector<std::string>& events) {
  v1::ExperimentEvent last;
  EXPECT_TRUE(!events.empty() && last.ParseFromString(events.back()) && last.has_report_json());
  nlohmann::json json = nlohmann::json::parse(last.report_json());
  json.erase("timing");
  return json.dump();
}

// The events but the last (the report JSON, whose timing differs between runs).
std::vector<std::string> ButLast(std::vector<std::string> events) {
  if (!events.empty()) events.pop_back();
  return events;
}

TEST(JobsTest, EarlyAndLateWatchersGetTheStudyThatRunExperimentGives) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache", {"--workers", "2"});
  const RemoteClient client(server.connect());
  const v1::JobInfo started = StartStudy(client, SmallStudy());
  EXPECT_EQ(started.state(), v1::JOB_STATE_QUEUED);
  EXPECT_EQ(started.job_id().substr(started.job_id().find('@') + 1), server.address());

  const Watched early = Watch(client, started.job_id());
  ASSERT_TRUE(early.status.ok()) << early.status.error_message();
  EXPECT_EQ(early.last_state.state(), v1::JOB_STATE_SUCCEEDED);
  EXPECT_EQ(early.trials, 12);  // 2 amplitudes x 3 trials x 2 conditions
  EXPECT_EQ(early.last_state.trials_done(), 12);
  EXPECT_EQ(early.last_state.trials_total(), 12);
  EXPECT_GE(early.states, 2);  // the first, then succeeded
  const Watched late = Watch(client, started.job_id());
  EXPECT_EQ(late.study_events, early.study_events);
  EXPECT_EQ(late.trials, 12);
  EXPECT_EQ(late.events.front().state().state(), v1::JOB_STATE_SUCCEEDED);

  const std::vector<std::string> direct = DirectEvents(client, SmallStudy());
  EXPECT_EQ(ButLast(early.study_events), ButLast(direct));
  EXPECT_EQ(WithoutTiming(early.study_events), WithoutTiming(direct));
  // Both runs are listed (RunExperiment runs as a job), newest first.
  const std::vector<v1::JobInfo> jobs = List(client);
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[1].job_id(), started.job_id());
  EXPECT_EQ(jobs[0].state(), v1::JOB_STATE_SUCCEEDED);
}

TEST(JobsTest, FinishedJobsSurviveARestart) {
  TempDir dir;
  std::string id;
  std::vector<std::string> before;
  {
    ServerProcess server(dir.path() / "cache", {"--replica", "lab-a"});
    const RemoteClient client(server.connect());
    id = StartStudy(client, SmallStudy()).job_id();
    EXPECT_EQ(id.substr(id.find('@')), "@lab-a");
    before = Watch(client, id).study_events;
  }
  ServerProcess again(dir.path() / "cache", {"--replica", "lab-a"});
  const RemoteClient client(again.connect());
  const std::vector<v1::JobInfo> jobs = List(client);
  ASSERT_EQ(jobs.size(), 1u);
  EXPECT_EQ(jobs[0].job_id(), id);
  EXPECT_EQ(jobs[0].state(), v1::JOB_STATE_SUCCEEDED);
  const Watched after = Watch(client, id);
  EXPECT_EQ(after.study_events, before);
  EXPECT_EQ(after.trials, 12);
}

// The trial events in the job file of `id` under `jobs_dir` (0 when unreadable).
int TrialsOnDisk(const fs::path& jobs_dir, const std::string& id) {
  const std::string text = testing::ReadFile(jobs_dir / (id.substr(0, id.find('@')) + ".job"));
  v1::StoredJob stored;
  if (text.size() < 64 || !stored.ParseFromString(text.substr(64))) return 0;
  int trials = 0;
  for (const v1::JobEvent& event : stored.events()) trials += event.has_trial();
  return trials;
}

TEST(JobsTest, AJobRunningWhenTheServerDiedIsInterruptedWithWhatItHadFinished) {
  TempDir dir;
  v1::ExperimentRequest long_study = SmallStudy();
  long_study.set_trials(400);  // 1600 plans: far longer than the test waits
  std::string id;
  {
    ServerProcess server(dir.path() / "cache", {"--replica", "lab-a", "--workers", "1"});
    const RemoteClient client(server.connect());
    id = StartStudy(client, long_study).job_id();
    ASSERT_TRUE(WaitUntil([&] { return TrialsOnDisk(dir.path() / "cache" / "jobs", id) > 0; }, kLong));
    server.Stop(SIGKILL);
  }
  const int kept = TrialsOnDisk(dir.path() / "cache" / "jobs", id);
  ServerProcess again(dir.path() / "cache", {"--replica", "lab-a"});
  const RemoteClient client(again.connect());
  const std::vector<v1::JobInfo> jobs = List(client);
  ASSERT_EQ(jobs.size(), 1u);
  EXPECT_EQ(jobs[0].state(), v1::JOB_STATE_INTERRUPTED);
  EXPECT_NE(jobs[0].error().find("stopped"), std::string::npos) << jobs[0].error();
  const Watched watched = Watch(client, id);
  EXPECT_TRUE(watched.status.ok());
  EXPECT_GE(watched.trials, kept);
  EXPECT_GT(watched.trials, 0);
  EXPECT_EQ(watched.last_state.state(), v1::JOB_STATE_INTERRUPTED);
}

TEST(JobsTest, CancelStopsARunningJobAndFreesItsWorker) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache", {"--workers", "1"});
  const RemoteClient client(server.connect());
  const std::string id = StartStudy(client, SlowStudy()).job_id();
  // Wait until it runs, then cancel it from another call.
  ASSERT_TRUE(WaitUntil([&] { return List(client).at(0).state() == v1::JOB_STATE_RUNNING; }, kLong));
  EXPECT_EQ(Cancel(client, id).state(), v1::JOB_STATE_CANCELLED);
  ASSERT_TRUE(WaitUntil([&] { return server.Metric("microdex_workers_busy") == 0; }, kLong));
  EXPECT_EQ(Watch(client, id).last_state.state(), v1::JOB_STATE_CANCELLED);
}

TEST(JobsTest, MapsJobsAreKeptAndPrunedByCount) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache", {"--jobs-keep", "1"});
  const RemoteClient client(server.connect());
  v1::JobSpec spec;
  spec.mutable_maps()->mutable_object()->set_builtin("polygon");
  const std::string first = Start(client, spec).job_id();
  const Watched watched = Watch(client, first);
  EXPECT_EQ(watched.last_state.state(), v1::JOB_STATE_SUCCEEDED);
  ASSERT_GE(watched.events.size(), 3u);  // a state, the summary, the final state
  EXPECT_TRUE(watched.events.back().has_state());
  const v1::JobEvent& summary = watched.events[watched.events.size() - 2];
  ASSERT_TRUE(summary.has_maps());
  EXPECT_GT(summary.maps().summary().m().at(2), 0u);
  const std::string second = Start(client, spec).job_id();
  EXPECT_EQ(Watch(client, second).last_state.state(), v1::JOB_STATE_SUCCEEDED);
  const std::vector<v1::JobInfo> jobs = List(client);
  ASSERT_EQ(jobs.size(), 1u);
  EXPECT_EQ(jobs[0].job_id(), second);
  const Watched gone = Watch(client, first);
  EXPECT_EQ(gone.status.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_FALSE(fs::exists(dir.path() / "cache" / "jobs" / (first.substr(0, 16) + ".job")));
}

TEST(JobsTest, AnotherReplicaNamesTheOneThatRunsAJob) {
  TempDir dir;
  ServerProcess a(dir.path() / "a", {"--replica", "lab-a"});
  ServerProcess b(dir.path() / "b", {"--replica", "lab-b"});
  v1::JobSpec spec;
  spec.mutable_maps()->mutable_object()->set_builtin("polygon");
  const std::string id = Start(RemoteClient(a.connect()), spec).job_id();
  const Watched elsewhere = Watch(RemoteClient(b.connect()), id);
  EXPECT_EQ(elsewhere.status.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_NE(elsewhere.status.error_message().find("runs on replica lab-a"), std::string::npos)
      << elsewhere.status.error_message();
  const Watched malformed = Watch(RemoteClient(b.connect()), "no-replica");
  EXPECT_EQ(malformed.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(malformed.status.error_message().find("'no-replica'"), std::string::npos);
}

TEST(JobsTest, ACorruptJobFileIsDiscardedNeverServed) {
  TempDir dir;
  std::string id;
  {
    ServerProcess server(dir.path() / "cache");
    const RemoteClient client(server.connect());
    v1::JobSpec spec;
    spec.mutable_maps()->mutable_object()->set_builtin("polygon");
    id = Start(client, spec).job_id();
    Watch(client, id);
  }
  const fs::path file = dir.path() / "cache" / "jobs" / (id.substr(0, id.find('@')) + ".job");
  std::string bytes = testing::ReadFile(file);
  ASSERT_GT(bytes.size(), 80u);
  bytes[bytes.size() / 2] ^= 0x20;
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  ServerProcess again(dir.path() / "cache");
  EXPECT_TRUE(List(RemoteClient(again.connect())).empty());
  EXPECT_NE(again.Log().find("discarded corrupt job file"), std::string::npos) << again.Log();
  EXPECT_FALSE(fs::exists(file));
}

TEST(JobsTest, BadJobsGetTheReasonAtStart) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache");
  const RemoteClient client(server.connect());
  v1::ExperimentRequest bad = SmallStudy();
  bad.add_conditions("slippery");
  v1::StartJobRequest request;
  *request.mutable_spec()->mutable_study() = bad;
  grpc::ClientContext context;
  client.Prepare(context, std::chrono::seconds(30));
  v1::JobInfo info;
  const grpc::Status status = client.stub().StartJob(&context, request, &info);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(status.error_message().find("slippery"), std::string::npos) << status.error_message();
  EXPECT_TRUE(List(client).empty());
}

}  // namespace
}  // namespace microdex
