#include "planner/experiment/run_experiment.h"

#include <chrono>
#include <mutex>
#include <stdexcept>
#include <string>

#include "planner/experiment/split_mix64.h"
#include "planner/maps/parallel_tasks.h"
#include "planner/search/planner.h"

namespace microdex {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The share of the progress bar given to preparing the objects.
constexpr double kPrepareShare = 0.1;

struct Task {
  int object = 0;
  int amplitude = 0;
  int trial = 0;
  int condition = 0;  // index into spec.conditions
};

TrialRecord RunTrial(const ExperimentSpec& spec, const StudyObject& study, const Task& task,
                     const ExperimentOptions& options, double& seconds) {
  const StopCondition& stop = options.stop;
  const std::string& name = spec.objects[task.object].shape.name;
  const Condition condition = spec.conditions[task.condition];
  TrialRecord record;
  record.object = name;
  record.condition = condition;
  record.rotation_deg = spec.rotations_deg[task.amplitude];
  record.trial = task.trial;
  record.start = DrawInitialGrasp(study.grasps, spec.seed, name, record.rotation_deg, task.trial);
  PlanRequest request;
  request.rotate_deg = record.rotation_deg;
  request.start.mode = StartMode::kExplicit;
  request.start.contacts.assign(record.start.begin(), record.start.end());
  request.max_expansions = spec.max_expansions;
  request.max_search_bytes = options.max_search_bytes;
  const Plan plan =
      PlanRotation(*study.maps[static_cast<int>(condition)]->lazy, *study.hand, request, stop);
  // A plan stopped by the caller's deadline is not a budget hit: the run is incomplete.
  record.status = plan.status == PlanStatus::kTimeout && plan.stop_reason == "time"
                      ? PlanStatus::kCancelled
                      : plan.status;
  record.expansions = plan.expansions;
  record.rotation_deg_reached = plan.rotation_deg_reached;
  if (plan.status == PlanStatus::kFound) {
    record.cost_um = plan.cost_um;
    record.roll_steps = plan.roll_steps;
    record.add_steps = plan.add_steps;
    record.readd_steps = plan.readd_steps;
    record.remove_steps = plan.remove_steps;
    record.gaiting_steps = plan.gaiting_steps;
  }
  seconds = plan.seconds;
  return record;
}

}  // namespace

bool InShard(const Shard& shard, int object, int amplitude, int trial, int amplitudes, int trials) {
  const std::uint64_t unit =
      (static_cast<std::uint64_t>(object) * amplitudes + amplitude) * trials + trial;
  return unit % static_cast<std::uint64_t>(shard.count) == static_cast<std::uint64_t>(shard.index);
}

std::array<StartContact, 2> DrawInitialGrasp(std::span<const std::array<StartContact, 2>> grasps,
                                             std::uint64_t seed, const std::string& object_name,
                                             double rotation_deg, int trial) {
  SplitMix64 stream(TrialSeed(seed, object_name, rotation_deg, trial));
  return grasps[stream.Below(grasps.size())];
}

ExperimentRun RunExperiment(const ExperimentSpec& spec, const ExperimentOptions& options) {
  ValidateExperimentSpec(spec);
  if (options.threads < 1) {
    throw std::invalid_argument("threads must be at least 1, got " + std::to_string(options.threads));
  }
  const auto started = Clock::now();
  const auto report = [&options](double fraction) {
    if (options.progress) options.progress(fraction);
  };
  ExperimentRun run;
  const int objects = static_cast<int>(spec.objects.size());
  for (int o = 0; o < objects; ++o) {
    const double lo = kPrepareShare * o / objects, hi = kPrepareShare * (o + 1) / objects;
    run.objects.push_back(PrepareStudyObject(spec.objects[o], spec.conditions, options.threads,
                                             options.stop,
                                             [&](double f) { report(lo + f * (hi - lo)); }));
  }
  run.timing.maps_seconds = SecondsSince(started);

  // Tasks in the layout's order (object, amplitude, trial, condition), so that records
  // placed by task index come out sorted.
  const int amplitudes = static_cast<int>(spec.rotations_deg.size());
  const int conditions = static_cast<int>(spec.conditions.size());
  std::vector<Task> tasks;
  for (int o = 0; o < objects; ++o) {
    for (int a = 0; a < amplitudes; ++a) {
      for (int t = 0; t < spec.trials; ++t) {
        if (!InShard(spec.shard, o, a, t, amplitudes, spec.trials)) continue;
        for (int c = 0; c < conditions; ++c) tasks.push_back({o, a, t, c});
      }
    }
  }
  run.records.resize(tasks.size());
  std::mutex seconds_mutex;
  double plan_seconds = 0;
  const ProgressFn plans_progress = [&](double f) { report(kPrepareShare + f * (1 - kPrepareShare)); };
  internal::ProgressMeter meter(plans_progress, static_cast<double>(tasks.size()));
  const bool finished = internal::RunTasks(
      static_cast<int>(tasks.size()), options.threads, options.stop, [&] {
        return [&](int i) {
          const Task& task = tasks[i];
          double seconds = 0;
          run.records[i] = RunTrial(spec, run.objects[task.object], task, options, seconds);
          if (options.on_record) options.on_record(run.records[i]);
          {
            std::lock_guard lock(seconds_mutex);
            plan_seconds += seconds;
          }
          meter.Add(1);
        };
      });
  run.complete = finished;
  for (const TrialRecord& r : run.records) run.complete &= r.status != PlanStatus::kCancelled;
  run.timing.plan_seconds = plan_seconds;
  run.timing.wall_seconds = SecondsSince(started);
  return run;
}

}  // namespace microdex
