// The benchmark of the paper's study (MODEL.md section 9, statistics; docs/reproduction.md):
// both built-in scenario objects x 4 amplitudes x 50 trials x 2 conditions, run as
// `microdex experiment` runs it, on 2 threads unless told otherwise. Prints the wall
// time, the process CPU time, the load average before and after (on a shared machine,
// CPU time / threads is the better estimate of the wall time on idle cores), and where
// the expansions go (per object, condition and amplitude, and found against budget hit).
//
// Run: experiment_bench [THREADS] [MAX_EXPANSIONS]

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <string>
#include <tuple>

#include "planner/experiment/experiment_report.h"
#include "planner/experiment/run_experiment.h"
#include "planner/io/builtin_objects.h"
#include "tests/bench/bench_clock.h"

namespace microdex::test {
namespace {



ExperimentSpec PaperStudy(std::uint64_t max_expansions) {
  ExperimentSpec spec;
  for (const std::string name : {"arbitrary", "polygon"}) {
    spec.objects.push_back({"builtin:" + name, BuiltinObject(name), BuiltinScenarioParams(name)});
  }
  spec.rotations_deg = {45, 90, 135, 180};
  spec.trials = 50;
  spec.seed = 1;
  spec.max_expansions = max_expansions;
  return spec;
}

void PrintWhereTheExpansionsGo(const ExperimentRun& run, double cpu_seconds) {
  struct Tally {
    int plans = 0, found = 0, budget_hit = 0;
    std::uint64_t expansions = 0, found_expansions = 0, max_found = 0;
  };
  std::map<std::tuple<std::string, std::string, double>, Tally> by_group;
  Tally all;
  for (const TrialRecord& r : run.records) {
    for (Tally* t : {&by_group[{r.object, ToString(r.condition), r.rotation_deg}], &all}) {
      ++t->plans;
      t->expansions += r.expansions;
      if (r.status == PlanStatus::kFound) {
        ++t->found;
        t->found_expansions += r.expansions;
        t->max_found = std::max(t->max_found, r.expansions);
      }
      t->budget_hit += r.status == PlanStatus::kTimeout;
    }
  }
  std::printf("\n%-10s %-10s %5s %6s %6s %7s %12s %14s %14s\n", "object", "condition", "rot", "found",
              "budget", "plans", "expansions", "mean if found", "max if found");
  for (const auto& [key, t] : by_group) {
    std::printf("%-10s %-10s %5g %6d %6d %7d %12llu %14.0f %14llu\n", std::get<0>(key).c_str(),
                std::get<1>(key).c_str(), std::get<2>(key), t.found, t.budget_hit, t.plans,
                static_cast<unsigned long long>(t.expansions),
                t.found > 0 ? static_cast<double>(t.found_expansions) / t.found : 0.0,
                static_cast<unsigned long long>(t.max_found));
  }
  const std::uint64_t budget_expansions = all.expansions - all.found_expansions;
  std::printf("\nall: %d plans, %llu expansions (%.1f %% in %d plans that hit the budget, the rest "
              "in %d found or proven no-path plans); %.2f us CPU per expansion on average\n",
              all.plans, static_cast<unsigned long long>(all.expansions),
              100.0 * static_cast<double>(budget_expansions) / static_cast<double>(all.expansions),
              all.budget_hit, all.plans - all.budget_hit,
              1e6 * cpu_seconds / static_cast<double>(all.expansions));
}

}  // namespace
}  // namespace microdex::test

int main(int argc, char** argv) {
  using namespace microdex;
  const int threads = argc > 1 ? std::atoi(argv[1]) : 2;
  const std::uint64_t budget = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : kDefaultMaxExpansions;
  const ExperimentSpec spec = test::PaperStudy(budget);
  std::printf("paper study: 2 objects x 4 amplitudes x 50 trials x 2 conditions, %d threads, "
              "budget %llu expansions per plan\nload average before: %s\n",
              threads, static_cast<unsigned long long>(budget), test::LoadAverage().c_str());
  ExperimentOptions options;
  options.threads = threads;
  const double cpu_start = test::ProcessCpuSeconds();
  const auto start = std::chrono::steady_clock::now();
  const ExperimentRun run = RunExperiment(spec, options);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = test::ProcessCpuSeconds() - cpu_start;
  std::printf("load average after:  %s\n", test::LoadAverage().c_str());
  std::printf("wall %.2f s (maps %.2f s), process CPU %.2f s (CPU / threads %.2f s)\n", wall,
              run.timing.maps_seconds, cpu, cpu / threads);
  test::PrintWhereTheExpansionsGo(run, cpu);
  benchmark::DoNotOptimize(run.records.data());
  return 0;
}
