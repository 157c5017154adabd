#include "common/stop_signals.h"

#include <signal.h>

#include <gtest/gtest.h>

#include <thread>

namespace microdex {
namespace {

// Verifies that a SIGTERM sent to the process while a worker thread runs is taken by
// the wait (the worker inherited the mask, so the signal cannot end the process there).
TEST(StopSignalsTest, WaitReturnsTheSignalSentToTheProcess) {
  BlockStopSignals();
  std::thread worker([] { kill(getpid(), SIGTERM); });
  EXPECT_EQ(WaitForStopSignal(), SIGTERM);
  worker.join();
  kill(getpid(), SIGINT);
  EXPECT_EQ(WaitForStopSignal(), SIGINT);
}

}  // namespace
}  // namespace microdex
