#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "planner/experiment/experiment_spec.h"
#include "planner/experiment/study_object.h"
#include "planner/experiment/trial_record.h"
#include "planner/maps/stop_condition.h"

namespace microdex {

/// How a study runs (none of it changes the results).
struct ExperimentOptions {
  int threads = 1;
  /// Each plan's search memory bound; a plan that reaches it is a timeout (stop
  /// reason "memory"), like one that spends its expansion budget.
  std::uint64_t max_search_bytes = kDefaultMaxSearchBytes;
  StopCondition stop;
  ProgressFn progress;
  /// Receives each record as its plan finishes (in any order, from the planning
  /// threads, possibly concurrently): for live views of a running study.
  std::function<void(const TrialRecord&)> on_record;
};

/// Wall-clock times of a run, in seconds: reported, never compared.
struct ExperimentTiming {
  double wall_seconds = 0;  ///< the whole run
  double maps_seconds = 0;  ///< preparing the objects (full maps, candidate grasps)
  double plan_seconds = 0;  ///< the sum over plans of their own time
};

/// The outcome of a study run.
struct ExperimentRun {
  /// False when `stop` ended the run early: the records are then incomplete and must
  /// not be used.
  bool complete = true;
  std::vector<StudyObject> objects;   ///< by spec object
  std::vector<TrialRecord> records;   ///< this shard's trials, in the layout's order
  ExperimentTiming timing;
};

/// The trial units of a study (object, amplitude, trial) are numbered
/// u = (object * amplitudes + amplitude) * trials + trial; shard i/N runs u mod N == i.
bool InShard(const Shard& shard, int object, int amplitude, int trial, int amplitudes, int trials);

/// The initial grasp of trial `trial` of `object_name` at `rotation_deg`: entry
/// SplitMix64(TrialSeed(seed, ...)).Below(grasps.size()) of `grasps`.
std::array<StartContact, 2> DrawInitialGrasp(std::span<const std::array<StartContact, 2>> grasps,
                                             std::uint64_t seed, const std::string& object_name,
                                             double rotation_deg, int trial);

/// Runs the trials of `spec` in its shard (docs/model.md section 9, statistics): prepares
/// every object, then plans every (trial unit, condition) on `options.threads` threads
/// with an explicit start, the spec's expansion budget and gaiting paths checked,
/// placing each record by its index, so that the records depend only on the spec.
/// @throws std::invalid_argument when ValidateExperimentSpec does or an object cannot
/// be prepared; `options.threads` < 1.
ExperimentRun RunExperiment(const ExperimentSpec& spec, const ExperimentOptions& options);

}  // namespace microdex
