// Every plan of a study, one at a time: the CPU time and the search's peak memory of
// each, for the per-plan targets (a study's own output reports neither, since
// its results must depend only on its flags). The trials are those `microdex experiment`
// runs for the same objects, configuration and step (same seed, same initial grasps),
// under both conditions at every paper amplitude.
//
// Run: study_bench OBJECTS CONFIG|- STEP_UM|0 [MAX_EXPANSIONS] [SHOW_ABOVE_S] [THREADS]
//   OBJECTS         comma-separated builtin:NAME or object files
//   CONFIG          a configuration file over each object's defaults, or - for none
//   STEP_UM         sampling step over the configuration, 0 to keep it
//   MAX_EXPANSIONS  per-plan cap, so that a run ends (a plan that reaches it is
//                   counted undecided); default none
//   SHOW_ABOVE_S    list every plan slower than this many CPU seconds [1]
//   THREADS         plans run on this many threads, each timed by its own CPU clock [2]
// Prints the load average before and after: on a shared machine CPU time is the figure.

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "planner/experiment/run_experiment.h"
#include "planner/experiment/study_object.h"
#include "planner/io/builtin_objects.h"
#include "planner/io/config_file.h"
#include "planner/io/object_file.h"
#include "planner/search/planner.h"
#include "tests/bench/bench_clock.h"

namespace microdex::test {
namespace {



ExperimentObject LoadObject(const std::string& source, const std::string& config, double step_um) {
  ExperimentObject object;
  object.source = source;
  object.shape = ResolveObject(source);
  const bool builtin = source.rfind("builtin:", 0) == 0;
  object.shape.name = builtin ? source.substr(8) : std::filesystem::path(source).stem().string();
  object.params = builtin ? BuiltinScenarioParams(source.substr(8)) : ModelParams{};
  if (config != "-") object.params = ApplyConfigFile(config, object.params);
  if (step_um > 0) object.params.step_um = step_um;
  return object;
}

struct Trial {
  int object = 0;
  double rotation_deg = 0;
  int trial = 0;
  Condition condition = Condition::kSticky;
};

struct Outcome {
  PlanStatus status = PlanStatus::kNoPath;
  double cpu_seconds = 0;
  double peak_mb = 0;
  std::uint64_t expansions = 0;
};

double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, static_cast<std::size_t>(q * values.size()))];
}

}  // namespace
}  // namespace microdex::test

int main(int argc, char** argv) {
  using namespace microdex;
  using namespace microdex::test;
  if (argc < 4) {
    std::fprintf(stderr, "usage: study_bench OBJECTS CONFIG|- STEP_UM|0 [MAX_EXPANSIONS] [SHOW_ABOVE_S] [THREADS]\n");
    return 2;
  }
  const std::string config = argv[2];
  const double step_um = std::atof(argv[3]);
  const std::uint64_t cap = argc > 4 ? std::strtoull(argv[4], nullptr, 10) : 0;
  const double show_above = argc > 5 ? std::atof(argv[5]) : 1.0;
  const int threads = argc > 6 ? std::max(1, std::atoi(argv[6])) : 2;
  std::vector<ExperimentObject> objects;
  std::stringstream list(argv[1]);
  for (std::string source; std::getline(list, source, ',');) {
    objects.push_back(LoadObject(source, config, step_um));
  }
  std::printf("study_bench %s config %s step %s, cap %llu expansions, %d threads\nload average before: %s\n",
              argv[1], config.c_str(), argv[3], static_cast<unsigned long long>(cap), threads,
              LoadAverage().c_str());
  const std::vector<Condition> conditions{Condition::kSticky, Condition::kNonSticky};
  std::vector<StudyObject> studies;
  std::vector<Trial> trials;
  const ExperimentSpec defaults;
  for (std::size_t o = 0; o < objects.size(); ++o) {
    studies.push_back(PrepareStudyObject(objects[o], conditions, threads, StopCondition{}, {}));
    for (double rotation : {45.0, 90.0, 135.0, 180.0}) {
      for (int t = 0; t < defaults.trials; ++t) {
        for (Condition c : conditions) trials.push_back({static_cast<int>(o), rotation, t, c});
      }
    }
  }
  std::vector<Outcome> outcomes(trials.size());
  std::atomic<std::size_t> next{0};
  std::mutex print;
  const auto work = [&] {
    for (std::size_t i; (i = next++) < trials.size();) {
      const Trial& trial = trials[i];
      const StudyObject& study = studies[trial.object];
      const std::string& name = objects[trial.object].shape.name;
      const auto start = DrawInitialGrasp(study.grasps, defaults.seed, name, trial.rotation_deg, trial.trial);
      PlanRequest request;
      request.rotate_deg = trial.rotation_deg;
      request.start.mode = StartMode::kExplicit;
      request.start.contacts.assign(start.begin(), start.end());
      request.max_expansions = cap;
      request.max_search_bytes = 0;  // measured, not limited
      const double cpu_start = ThreadCpuSeconds();
      const Plan plan = PlanRotation(*study.maps[static_cast<int>(trial.condition)]->lazy, *study.hand,
                                     request, StopCondition{});
      Outcome& out = outcomes[i];
      out.status = plan.status;
      out.cpu_seconds = ThreadCpuSeconds() - cpu_start;
      out.peak_mb = static_cast<double>(plan.search_peak_bytes) / (1 << 20);
      out.expansions = plan.expansions;
      if (out.cpu_seconds > show_above || plan.status == PlanStatus::kTimeout) {
        std::lock_guard lock(print);
        std::printf("  %s %s %g trial %d start %d:%d,%d:%d: %s, %llu expansions, %.2f s CPU, %.1f MiB\n",
                    name.c_str(), ToString(trial.condition).c_str(), trial.rotation_deg, trial.trial,
                    start[0].finger, start[0].sample, start[1].finger, start[1].sample,
                    ToString(plan.status).c_str(), static_cast<unsigned long long>(plan.expansions),
                    out.cpu_seconds, out.peak_mb);
        std::fflush(stdout);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(work);
  for (std::thread& t : pool) t.join();
  std::printf("load average after:  %s\n", LoadAverage().c_str());
  std::vector<double> found, proofs;
  int undecided = 0;
  double peak_mb = 0;
  for (const Outcome& o : outcomes) {
    peak_mb = std::max(peak_mb, o.peak_mb);
    if (o.status == PlanStatus::kFound) found.push_back(o.cpu_seconds);
    else if (o.status == PlanStatus::kNoPath) proofs.push_back(o.cpu_seconds);
    else ++undecided;
  }
  std::printf("%zu plans: %zu found, %zu no_path, %d undecided\n", outcomes.size(), found.size(),
              proofs.size(), undecided);
  std::printf("found CPU s: median %.4f p99 %.3f max %.3f; no_path CPU s: median %.4f max %.3f; "
              "search peak max %.1f MiB\n",
              Quantile(found, 0.5), Quantile(found, 0.99), Quantile(found, 1.0), Quantile(proofs, 0.5),
              Quantile(proofs, 1.0), peak_mb);
  return 0;
}
