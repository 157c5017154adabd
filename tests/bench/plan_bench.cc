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

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "planner/io/builtin_objects.h"
#include "planner/maps/full_maps.h"
#include "planner/maps/lazy_maps.h"
#include "planner/search/planner.h"

namespace microdex::test {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kWarmTargetMs = 2.0;
constexpr double kColdTargetMs = 1000.0;

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

std::string LoadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string one, five;
  in >> one >> five;
  return one + " (1 min), " + five + " (5 min)";
}

double Percentile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const std::size_t i = static_cast<std::size_t>(q * (values.size() - 1) + 0.5);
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

// For information: random two-finger starts (as the paper's study draws them), each a
// fresh search over warm lazy maps with the expansion budget of the experiments.
void RunRandomStarts(const std::string& object, double pull_off_uN, int seeds) {
  ModelParams params = BuiltinScenarioParams(object);
  if (pull_off_uN >= 0) params.pull_off_uN = pull_off_uN;
  const auto sampled =
      std::make_shared<const SampledContour>(Contour::Make(BuiltinObject(object)), params);
  const auto model = std::make_shared<const GraspModel>(sampled, params);
  const HandModel hand(params.hand, params.fingers, sampled->contour(), params.radius_um,
                       params.object_position_um);
  LazyMaps maps(model);
  for (double deg : {90.0, 180.0}) {
    std::vector<double> cpu_ms;
    std::vector<double> expansions;
    int found = 0, no_path = 0, timeout = 0;
    for (int seed = 0; seed < seeds; ++seed) {
      PlanRequest request;
      request.rotate_deg = deg;
      request.start.mode = StartMode::kRandom;
      request.start.seed = static_cast<std::uint64_t>(seed);
      request.max_expansions = 100000;
      const double cpu_start = ThreadCpuSeconds();
      const Plan plan = PlanRotation(maps, hand, request);
      cpu_ms.push_back(1e3 * (ThreadCpuSeconds() - cpu_start));
      expansions.push_back(static_cast<double>(plan.expansions));
      found += plan.status == microdex::PlanStatus::kFound;
      no_path += plan.status == microdex::PlanStatus::kNoPath;
      timeout += plan.status == microdex::PlanStatus::kTimeout;
    }
    std::printf("%-9s %-12s %4.0f %5d %6d %6d %8d %10.0f %10.0f %9.3f %9.3f %9.3f\n",
                object.c_str(), pull_off_uN < 0 ? "scenario" : "non-sticky", deg, seeds, found,
                no_path, timeout, Percentile(expansions, 0.5), Percentile(expansions, 1.0),
                Percentile(cpu_ms, 0.5), Percentile(cpu_ms, 0.9), Percentile(cpu_ms, 1.0));
    std::fflush(stdout);
  }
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
  std::printf(
      "\nrandom starts (information; step 1 um, budget 100000 expansions, warm lazy maps)\n");
  std::printf("%-9s %-12s %4s %5s %6s %6s %8s %10s %10s %9s %9s %9s\n", "object", "variant", "deg",
              "seeds", "found", "nopath", "timeout", "exp_med", "exp_max", "cpu_med", "cpu_p90",
              "cpu_max");
  for (const std::string object : {"arbitrary", "polygon"}) {
    for (double pull_off : {-1.0, 0.0}) RunRandomStarts(object, pull_off, 20);
  }
  std::printf("load average at the end %s\n", LoadAverage().c_str());
  return 0;
}
