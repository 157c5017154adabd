#pragma once

#include <deque>
#include <functional>
#include <optional>

#include "microdex/v1/microdex.pb.h"
#include "planner/experiment/experiment_spec.h"
#include "planner/experiment/trial_record.h"
#include "planner/maps/stop_condition.h"
#include "server/problem.h"
#include "server/server_config.h"

namespace microdex::server {

/// The study that `request` asks for, exactly as `microdex experiment` would run it
/// from the same objects and flags: every object resolved by `problems` (so that the
/// server's limits on points, perimeter, samples and map bytes hold, and the
/// parameters are those a plan would use), then ValidateExperimentSpec.
/// Appends the objects' warnings (Problem::warnings) to `warnings` when given.
/// @throws std::invalid_argument naming a bad value (an object id, an unknown
/// condition, a malformed shard, ValidateExperimentSpec's reasons); LimitError for an
/// expansion budget over `limits.max_expansions` (unset or 0: none) or more plans than
/// `limits.max_experiment_plans`.
ExperimentSpec StudyFromProto(const v1::ExperimentRequest& request, ProblemBuilder& problems,
                              const ServerLimits& limits,
                              std::vector<std::string>* warnings = nullptr);

/// Runs `spec` on `threads` threads of the calling worker and returns the events that
/// answer it: one result per object, condition and amplitude, the map figures (whole
/// studies only) and the Experiment JSON, last. None when `stop` fired first.
/// `on_record` (may be null) receives each trial as it finishes (ExperimentOptions).
/// @throws std::invalid_argument when an object cannot be prepared (RunExperiment).
std::optional<std::deque<v1::ExperimentEvent>> RunStudy(const ExperimentSpec& spec, int threads,
                                                        const StopCondition& stop,
                                                        const ProgressFn& progress,
                                                        std::function<void(const TrialRecord&)> on_record);

}  // namespace microdex::server
