// Jobs shared by two real microdex-server replicas through one real redis-server on
// 127.0.0.1 with a password: each replica lists the other's jobs, watches one live
// with the events its owner sends, and cancels one, which its owner then stops.
#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "client/lib/remote_client.h"
#include "tests/integration/job_calls.h"
#include "tests/integration/redis_process.h"
#include "tests/integration/server_process.h"
#include "tests/integration/wait_until.h"

namespace microdex {
namespace {

using client::RemoteClient;
using testing::RedisProcess;
using testing::ServerProcess;
namespace job_calls = testing::job_calls;

std::vector<std::string> Replica(const RedisProcess& redis, const std::string& name) {
  return {"--replica", name, "--workers", "2", "--redis", redis.address(), "--redis-password-file",
          redis.password_file()};
}

// The job of `id` in `jobs` (a default one when absent).
v1::JobInfo Listed(const std::vector<v1::JobInfo>& jobs, const std::string& id) {
  for (const v1::JobInfo& job : jobs) {
    if (job.job_id() == id) return job;
  }
  return {};
}

TEST(SharedJobsTest, AReplicaListsWatchesAndCancelsTheJobsOfAnother) {
  testing::TempDir dir;
  RedisProcess redis;
  ServerProcess a(dir.path() / "a", Replica(redis, "lab-a"));
  ServerProcess b(dir.path() / "b", Replica(redis, "lab-b"));
  const RemoteClient on_a(a.connect());
  const RemoteClient on_b(b.connect());

  // lab-b lists lab-a's slow study as running, follows it live and cancels it; lab-a
  // stops it, and lab-b's watcher ends on the cancelled state.
  const std::string slow = job_calls::StartStudy(on_a, job_calls::SlowStudy()).job_id();
  const auto running_on_b = [&] { return Listed(job_calls::List(on_b), slow).state() == v1::JOB_STATE_RUNNING; };
  ASSERT_TRUE(testing::WaitUntil(running_on_b, job_calls::kLong));
  job_calls::Watched slow_through_b;
  std::atomic<bool> watching{false};
  std::thread watcher([&] {
    slow_through_b = job_calls::Watch(on_b, slow, [&](const v1::JobEvent&) { return watching = true; });
  });
  ASSERT_TRUE(testing::WaitUntil([&] { return watching.load(); }, job_calls::kLong));  // then cancel: it sees the end live
  EXPECT_EQ(job_calls::Cancel(on_b, slow).job_id(), slow);
  const job_calls::Watched cancelled = job_calls::Watch(on_a, slow);
  EXPECT_EQ(cancelled.last_state.state(), v1::JOB_STATE_CANCELLED);
  EXPECT_NE(cancelled.last_state.error().find("through replica lab-b"), std::string::npos)
      << cancelled.last_state.error();
  watcher.join();
  ASSERT_TRUE(slow_through_b.status.ok()) << slow_through_b.status.error_message();
  ASSERT_FALSE(slow_through_b.events.empty());
  EXPECT_EQ(slow_through_b.events.front().state().state(), v1::JOB_STATE_RUNNING);
  EXPECT_EQ(slow_through_b.last_state.state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(slow_through_b.last_state.error(), cancelled.last_state.error());

  // A study of lab-a watched through lab-b from its start gets what lab-a's own
  // watcher gets, event for event; so does a late watcher on lab-b.
  const std::string small = job_calls::StartStudy(on_a, job_calls::SmallStudy()).job_id();
  const job_calls::Watched through_b = job_calls::Watch(on_b, small);
  ASSERT_TRUE(through_b.status.ok()) << through_b.status.error_message();
  EXPECT_EQ(through_b.last_state.state(), v1::JOB_STATE_SUCCEEDED);
  EXPECT_EQ(through_b.trials, 12);  // 2 amplitudes x 3 trials x 2 conditions
  const job_calls::Watched through_a = job_calls::Watch(on_a, small);
  EXPECT_EQ(through_b.study_events, through_a.study_events);
  EXPECT_EQ(through_a.trials, 12);
  EXPECT_EQ(job_calls::Watch(on_b, small).study_events, through_a.study_events);

  // Both replicas list both jobs, final, and agree.
  for (const RemoteClient* client : {&on_a, &on_b}) {
    const std::vector<v1::JobInfo> jobs = job_calls::List(*client);
    EXPECT_EQ(Listed(jobs, slow).state(), v1::JOB_STATE_CANCELLED);
    EXPECT_EQ(Listed(jobs, small).state(), v1::JOB_STATE_SUCCEEDED);
    EXPECT_EQ(Listed(jobs, small).trials_done(), 12);
  }
}

TEST(SharedJobsTest, AJobTheStoreDoesNotHoldIsNamedWithItsReplica) {
  testing::TempDir dir;
  RedisProcess redis;
  ServerProcess b(dir.path() / "b", Replica(redis, "lab-b"));
  const job_calls::Watched unknown = job_calls::Watch(RemoteClient(b.connect()), "0123456789abcdef@lab-a");
  EXPECT_EQ(unknown.status.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_NE(unknown.status.error_message().find("runs on replica lab-a"), std::string::npos)
      << unknown.status.error_message();
  EXPECT_NE(unknown.status.error_message().find("the shared store does not hold it"), std::string::npos)
      << unknown.status.error_message();
}

}  // namespace
}  // namespace microdex
