// Plan latency (ARCHITECTURE.md, "Performance"): PlanRotation with the best start for
// 90 and 180 degree rotations of the built-in scenario objects (MODEL.md section 9:
// sticky, their hands) at steps of 1 um and 0.25 um, with warm maps (full maps, or lazy
// maps warmed by a previous identical plan) and with cold lazy maps (a fresh memo per
// plan; the sampled contour and grasp model are built once, outside the timing). Also,
// for information, the same without adhesion and with the default hand.
//
// Prints the median and 90th percentile of wall and thread CPU time per case and the
// targets: warm at most 2 ms median, cold at 0.25 um at most 1 s median. On a shared
// machine compare the CPU columns. Then, for information, random two-finger starts at
// the scenario step (status counts, expansions, CPU ms).
//
// Run: plan_bench [REPEATS]   (default 31 warm and 11 cold plans per case)

#include <benchmark/benchmark.h>
#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "planner/io/builtin_objects.h"
#include "planner/maps/full_maps.h"
#include "planner/maps/lazy_maps.h"
#include "planner/search/planner.h"
#include "tests/bench/baseline/previous_graph_search.h"
#include "tests/bench/bench_clock.h"

namespace microdex::test {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kWarmTargetMs = 2.0;
constexpr double kColdTargetMs = 1000.0;



double Percentile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const auto i = static_cast<std::size_t>(std::llround(q * static_cast<double>(values.size() - 1)));
  return values[std::min(i, values.size() - 1)];
}

enum class Maps { kWarmFull, kWarmLazy, kCold };

const char* Name(Maps maps) {
  switch (maps) {
    case Maps::kWarmFull:
      return "warm (full maps)";
    case Maps::kWarmLazy:
      return "warm (lazy, reused)";
    case Maps::kCold:
      return "cold (lazy, fresh)";
  }
  return "";
}

struct Variant {
  const char* label;
  double pull_off_uN;  // < 0: the scenario's
  const char* hand;    // nullptr: the scenario's
  bool targeted;
};

void RunCase(const std::string& object, const Variant& variant, double step_um, double deg,
             Maps kind, int repeats) {
  ModelParams params = BuiltinScenarioParams(object);
  params.step_um = step_um;
  if (variant.pull_off_uN >= 0) params.pull_off_uN = variant.pull_off_uN;
  if (variant.hand != nullptr) params.hand.preset = variant.hand;
  const auto sampled =
      std::make_shared<const SampledContour>(Contour::Make(BuiltinObject(object)), params);
  const auto model = std::make_shared<const GraspModel>(sampled, params);
  const HandModel hand(params.hand, params.fingers, sampled->contour(), params.radius_um,
                       params.object_position_um);
  std::shared_ptr<const FullMaps> full;
  if (kind == Maps::kWarmFull) {
    auto computed = std::make_shared<FullMaps>();
    ComputeFullMaps(
        *model, 3, 2, StopCondition(), [](double) {}, *computed);
    full = std::move(computed);
  }
  PlanRequest request;
  request.rotate_deg = deg;
  auto maps = std::make_unique<LazyMaps>(model, full);
  if (kind != Maps::kCold) PlanRotation(*maps, hand, request);  // warms the memo

  std::vector<double> wall_ms, cpu_ms;
  Plan plan;
  for (int i = 0; i < repeats; ++i) {
    const auto start = Clock::now();
    const double cpu_start = ThreadCpuSeconds();
    if (kind == Maps::kCold) maps = std::make_unique<LazyMaps>(model, full);
    plan = PlanRotation(*maps, hand, request);
    benchmark::DoNotOptimize(plan.cost_um);
    cpu_ms.push_back(1e3 * (ThreadCpuSeconds() - cpu_start));
    wall_ms.push_back(1e3 * std::chrono::duration<double>(Clock::now() - start).count());
  }
  const bool cold = kind == Maps::kCold;
  const double target = cold ? (step_um < 0.5 ? kColdTargetMs : 0.0) : kWarmTargetMs;
  const double median_cpu = Percentile(cpu_ms, 0.5);
  std::string verdict = "-";
  if (variant.targeted && target > 0) verdict = median_cpu <= target ? "meets" : "MISSES";
  std::printf("%-9s %-12s %5.2f %4.0f %-20s %5d %-8s %3d %8llu %9.3f %9.3f %9.3f %9.3f %7s %s\n",
              object.c_str(), variant.label, step_um, deg, Name(kind), sampled->size(),
              ToString(plan.status).c_str(), plan.gaiting_steps,
              static_cast<unsigned long long>(plan.expansions), Percentile(wall_ms, 0.5),
              Percentile(wall_ms, 0.9), median_cpu, Percentile(cpu_ms, 0.9),
              target > 0 ? std::to_string(static_cast<int>(target)).c_str() : "-", verdict.c_str());
  std::fflush(stdout);
}

// The expansion budget of the previous search on random starts (the former default of
// the experiments), so that its hard cases end.
constexpr std::uint64_t kBaselineBudget = 100000;
// The time limit of the current search per random start, so that the bench ends; a
// plan that reaches it is counted as a timeout (the target is 1 s per found plan and
// 5 s per proof).
constexpr double kCurrentSeconds = 20;

// The statuses and costs of one search over the random starts of a case.
struct SearchTally {
  int found = 0, no_path = 0, timeout = 0;
  std::vector<double> expansions, cpu_ms, peak_mb;
  void Add(const Plan& plan, double cpu) {
    found += plan.status == PlanStatus::kFound;
    no_path += plan.status == PlanStatus::kNoPath;
    timeout += plan.status == PlanStatus::kTimeout;
    expansions.push_back(static_cast<double>(plan.expansions));
    cpu_ms.push_back(cpu);
    peak_mb.push_back(plan.search_peak_bytes / 1e6);
  }
  void Print(const char* object, const char* condition, const char* search) const {
    std::printf("%-9s %-10s %-9s %6d %6d %6d %9.0f %9.0f %9.0f %8.2f %8.1f %8.1f %7.1f %7.1f %7.1f\n",
                object, condition, search, found, no_path, timeout, Percentile(expansions, 0.5),
                Percentile(expansions, 0.99), Percentile(expansions, 1.0), Percentile(cpu_ms, 0.5),
                Percentile(cpu_ms, 0.99), Percentile(cpu_ms, 1.0), Percentile(peak_mb, 0.5),
                Percentile(peak_mb, 0.99), Percentile(peak_mb, 1.0));
  }
};

// The resident memory a plan adds to a process of its own: a child process (forked,
// so it shares the warm maps) returns its free heap to the system, resets its
// high-water mark, plans once and reports VmHWM less the resident size before the
// plan, in MB; negative on failure.
double SinglePlanProcessPeakMb(const LazyMaps& maps, const HandModel& hand,
                               const PlanRequest& request) {
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    close(pipe_fds[0]);
    const auto status_kb = [](const char* field) {
      std::ifstream in("/proc/self/status");
      std::string line;
      while (std::getline(in, line)) {
        if (line.rfind(field, 0) == 0) return std::atof(line.c_str() + std::strlen(field));
      }
      return -1.0;
    };
    malloc_trim(0);  // freed memory of the parent's plans would otherwise be reused unseen
    std::ofstream("/proc/self/clear_refs") << "5";
    const double before_kb = status_kb("VmRSS:");
    const Plan plan = PlanRotation(maps, hand, request);
    benchmark::DoNotOptimize(plan.cost_um);
    const double peak_mb = (status_kb("VmHWM:") - before_kb) / 1e3;
    if (write(pipe_fds[1], &peak_mb, sizeof peak_mb) != sizeof peak_mb) _exit(1);
    _exit(0);
  }
  close(pipe_fds[1]);
  double peak_mb = -1;
  if (pid < 0 || read(pipe_fds[0], &peak_mb, sizeof peak_mb) != sizeof peak_mb) peak_mb = -1;
  close(pipe_fds[0]);
  if (pid > 0) waitpid(pid, nullptr, 0);
  return peak_mb;
}

// Random two-finger starts (as the paper's study draws them) at 180 degrees with the
// scenario's hand, each a fresh search over warm lazy maps: the current search without
// a budget and the previous one (baseline/) with kBaselineBudget expansions, on the
// same starts in the same run. Wherever the previous search decided a plan, the
// current one must give the same answer (the same cost and gaiting steps, or no path
// again); disagreements are printed and counted.
int RunRandomStarts(const std::string& object, double pull_off_uN, int seeds) {
  ModelParams params = BuiltinScenarioParams(object);
  if (pull_off_uN >= 0) params.pull_off_uN = pull_off_uN;
  const char* condition = pull_off_uN < 0 ? "sticky" : "non-sticky";
  const auto sampled =
      std::make_shared<const SampledContour>(Contour::Make(BuiltinObject(object)), params);
  const auto model = std::make_shared<const GraspModel>(sampled, params);
  const HandModel hand(params.hand, params.fingers, sampled->contour(), params.radius_um,
                       params.object_position_um);
  LazyMaps maps(model);
  SearchTally current, previous;
  int disagreements = 0;
  PlanRequest hardest;
  std::uint64_t hardest_bytes = 0;
  for (int seed = 0; seed < seeds; ++seed) {
    PlanRequest request;
    request.rotate_deg = 180;
    request.start.mode = StartMode::kRandom;
    request.start.seed = static_cast<std::uint64_t>(seed);
    request.max_expansions = kBaselineBudget;
    double cpu_start = ThreadCpuSeconds();
    const Plan before = internal::PlanRotationWith(&baseline::PreviousSearchManipulationGraph, maps,
                                                   hand, request, StopCondition());
    previous.Add(before, 1e3 * (ThreadCpuSeconds() - cpu_start));
    request.max_expansions = 0;
    cpu_start = ThreadCpuSeconds();
    const Plan now = PlanRotation(maps, hand, request, StopCondition::After(kCurrentSeconds));
    current.Add(now, 1e3 * (ThreadCpuSeconds() - cpu_start));
    if (std::getenv("PLAN_BENCH_VERBOSE") != nullptr) {
      std::fprintf(stderr, "%s %s seed %d: previous %s %llu exp %.1f ms, current %s %llu exp %.1f ms %.1f MB\n",
                   object.c_str(), condition, seed, ToString(before.status).c_str(),
                   static_cast<unsigned long long>(before.expansions), previous.cpu_ms.back(),
                   ToString(now.status).c_str(), static_cast<unsigned long long>(now.expansions),
                   current.cpu_ms.back(), now.search_peak_bytes / 1e6);
    }
    if (now.search_peak_bytes > hardest_bytes) {
      hardest_bytes = now.search_peak_bytes;
      hardest = request;
    }
    const bool same =
        before.status == PlanStatus::kTimeout ||
        (before.status == now.status &&
         (now.status != PlanStatus::kFound ||
          (std::abs(before.cost_um - now.cost_um) <= 1e-9 * std::max(1.0, now.cost_um) &&
           before.gaiting_steps == now.gaiting_steps)));
    if (!same) {
      ++disagreements;
      std::printf("  DISAGREE %s %s seed %d: previous %s %.3f (%d gaiting), current %s %.3f (%d)\n",
                  object.c_str(), condition, seed, ToString(before.status).c_str(), before.cost_um,
                  before.gaiting_steps, ToString(now.status).c_str(), now.cost_um,
                  now.gaiting_steps);
    }
  }
  current.Print(object.c_str(), condition, "current");
  previous.Print(object.c_str(), condition, "previous");
  std::printf("%-9s %-10s largest search peak %.1f MB (seed %llu); a process planning it alone "
              "grows by %.1f MB; %d disagreements\n",
              object.c_str(), condition, hardest_bytes / 1e6,
              static_cast<unsigned long long>(hardest.start.seed),
              SinglePlanProcessPeakMb(maps, hand, hardest), disagreements);
  std::fflush(stdout);
  return disagreements;
}

}  // namespace
}  // namespace microdex::test

int main(int argc, char** argv) {
  using namespace microdex::test;
  const int warm_repeats = argc > 1 ? std::atoi(argv[1]) : 31;
  const int cold_repeats = argc > 1 ? std::max(3, warm_repeats / 3) : 11;
  std::printf("plan_bench: best start, load average %s\n", LoadAverage().c_str());
  std::printf("%-9s %-12s %5s %4s %-20s %5s %-8s %3s %8s %9s %9s %9s %9s %7s %s\n", "object",
              "variant", "step", "deg", "maps", "S", "status", "gait", "expans", "wall_med",
              "wall_p90", "cpu_med", "cpu_p90", "target", "");
  std::printf("%-9s %-12s %5s %4s %-20s %5s %-8s %3s %8s %9s %9s %9s %9s %7s\n", "", "", "um", "",
              "", "", "", "", "", "ms", "ms", "ms", "ms", "ms");
  const Variant scenario{"scenario", -1.0, nullptr, true};
  const Variant non_sticky{"non-sticky", 0.0, nullptr, false};
  const Variant default_hand{"default-hand", -1.0, "default", false};
  for (const Variant& variant : {scenario, non_sticky, default_hand}) {
    if (warm_repeats <= 0) break;  // REPEATS 0: the random starts only
    for (const std::string object : {"arbitrary", "polygon"}) {
      for (double step : {1.0, 0.25}) {
        for (double deg : {90.0, 180.0}) {
          if (step == 1.0) RunCase(object, variant, step, deg, Maps::kWarmFull, warm_repeats);
          RunCase(object, variant, step, deg, Maps::kWarmLazy, warm_repeats);
          RunCase(object, variant, step, deg, Maps::kCold, cold_repeats);
        }
      }
    }
  }
  const int seeds = argc > 2 ? std::atoi(argv[2]) : 200;
  std::printf("\nrandom starts: %d seeds per case, 180 degrees, scenario hands, step 1 um, warm lazy "
              "maps; current search without a budget (%.0f s time limit), previous with %llu "
              "expansions\n",
              seeds, kCurrentSeconds, static_cast<unsigned long long>(kBaselineBudget));
  std::printf("%-9s %-10s %-9s %6s %6s %6s %9s %9s %9s %8s %8s %8s %7s %7s %7s\n", "object",
              "condition", "search", "found", "nopath", "timeout", "exp_med", "exp_p99", "exp_max",
              "cpu_med", "cpu_p99", "cpu_max", "MB_med", "MB_p99", "MB_max");
  int disagreements = 0;
  // An optional third argument runs one case, OBJECT/CONDITION (e.g. polygon/non-sticky),
  // so that the four cases can run as separate processes.
  const std::string only = argc > 3 ? argv[3] : "";
  for (const std::string object : {"arbitrary", "polygon"}) {
    for (double pull_off : {-1.0, 0.0}) {
      const std::string name = object + (pull_off < 0 ? "/sticky" : "/non-sticky");
      if (only.empty() || only == name) disagreements += RunRandomStarts(object, pull_off, seeds);
    }
  }
  std::printf("load average at the end %s\n", LoadAverage().c_str());
  return disagreements == 0 ? 0 : 1;
}
