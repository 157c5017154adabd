#pragma once

// What every benchmark prints beside its figures: CPU time (on a shared machine the
// figure to compare, as wall time depends on the other processes) and the load average.

#include <ctime>
#include <fstream>
#include <string>

namespace microdex::test {

/// The CPU seconds the calling thread has used.
inline double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/// The CPU seconds the whole process has used.
inline double ProcessCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/// The 1, 5 and 15 minute load averages of /proc/loadavg.
inline std::string LoadAverage() {
  std::ifstream file("/proc/loadavg");
  std::string one, five, fifteen;
  file >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen + " (1, 5, 15 min)";
}

}  // namespace microdex::test
