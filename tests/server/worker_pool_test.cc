#include "server/worker_pool.h"

#include <atomic>
#include <chrono>
#include <future>
#include <thread>

#include <gtest/gtest.h>

namespace microdex::server {
namespace {

TEST(WorkerPoolTest, RejectsNewWorkPastItsCapacityButAcceptsContinuations) {
  WorkerPool pool(1, 2);
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::atomic<int> ran{0};
  std::promise<void> started;
  ASSERT_TRUE(pool.TrySubmit([&] {
    started.set_value();
    released.wait();
    ++ran;
  }));
  started.get_future().wait();
  EXPECT_TRUE(pool.TrySubmit([&] { ++ran; }));
  EXPECT_TRUE(pool.TrySubmit([&] { ++ran; }));
  EXPECT_FALSE(pool.TrySubmit([&] { ++ran; }));
  EXPECT_EQ(pool.queued(), 2u);
  EXPECT_EQ(pool.busy(), 1);
  pool.Submit([&] { ++ran; });
  EXPECT_EQ(pool.queued(), 3u);
  release.set_value();
  while (ran < 4) std::this_thread::yield();
  EXPECT_EQ(ran, 4);
}

TEST(WorkerPoolTest, RunsQueuedTasksBeforeItIsDestroyed) {
  std::atomic<int> ran{0};
  {
    WorkerPool pool(2, 100);
    for (int i = 0; i < 50; ++i) ASSERT_TRUE(pool.TrySubmit([&] { ++ran; }));
  }
  EXPECT_EQ(ran, 50);
}

// Verifies the finding "map computations share the workers with cached plans": with
// one background slot of two workers, a request runs while a computation blocks, and
// a second computation waits for the slot even though a worker is idle.
TEST(WorkerPoolTest, RequestsRunWhileTheBackgroundSlotsAreFull) {
  WorkerPool pool(2, 8, 1);
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::promise<void> first_started;
  std::atomic<bool> second_started{false};
  pool.SubmitBackground([&first_started, released] {
    first_started.set_value();
    released.wait();
  });
  first_started.get_future().wait();
  pool.SubmitBackground([&second_started] { second_started = true; });
  std::promise<void> request_ran;
  ASSERT_TRUE(pool.TrySubmit([&request_ran] { request_ran.set_value(); }));
  EXPECT_EQ(request_ran.get_future().wait_for(std::chrono::seconds(60)), std::future_status::ready);
  EXPECT_FALSE(second_started) << "only one background task may run at once";
  release.set_value();
  while (!second_started) std::this_thread::yield();
}

std::string ErrorOf(int workers, int capacity) {
  try {
    WorkerPool pool(workers, capacity);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(WorkerPoolTest, RejectsBadSizesNamingThem) {
  EXPECT_EQ(ErrorOf(0, 1), "workers must be at least 1, got 0");
  EXPECT_EQ(ErrorOf(1, -2), "queue capacity must be at least 1, got -2");
}

}  // namespace
}  // namespace microdex::server
