#include "server/experiment_call.h"

#include <stdexcept>
#include <string>

#include "planner/experiment/experiment_report.h"
#include "planner/experiment/run_experiment.h"
#include "planner/experiment/study_figures.h"
#include "planner/io/builtin_objects.h"
#include "proto/convert.h"

namespace microdex::server {
namespace {

// The object of `study` as the CLI gives it: the built-in or inline shape (named
// "object" when it has no name), the parameters a plan of it would use, its source.
ExperimentObject ObjectFromProto(const v1::StudyObject& study, ProblemBuilder& problems,
                                 std::vector<std::string>* warnings) {
  const v1::ObjectRef& ref = study.object();
  if (ref.has_object_id()) {
    throw std::invalid_argument("experiments take built-in or inline objects, got object_id '" +
                                ref.object_id() + "'");
  }
  const std::shared_ptr<const Problem> problem = problems.Build(ref, study.params());
  if (warnings != nullptr) {
    warnings->insert(warnings->end(), problem->warnings().begin(), problem->warnings().end());
  }
  ExperimentObject object;
  object.shape = ref.has_builtin() ? BuiltinObject(ref.builtin()) : ShapeFromProto(ref.shape());
  if (object.shape.name.empty()) object.shape.name = "object";
  object.source = !study.source().empty() ? study.source()
                  : ref.has_builtin()     ? "builtin:" + ref.builtin()
                                          : object.shape.name;
  object.params = problem->params();
  return object;
}

// Unset or 0 is no budget, as offline: the study's deadline and each plan's memory
// bound protect the server.
std::uint64_t ExpansionBudget(const v1::ExperimentRequest& request, const ServerLimits& limits) {
  if (!request.has_max_expansions()) return kDefaultMaxExpansions;
  const std::uint64_t asked = request.max_expansions();
  if (asked > limits.max_expansions) {
    throw LimitError("max_expansions " + std::to_string(asked) +
                     " is over the server's limit of " + std::to_string(limits.max_expansions) +
                     " per plan");
  }
  return asked;
}

v1::ExperimentResult ResultToProto(const ConditionSummary& summary) {
  v1::ExperimentResult result;
  result.set_object(summary.object);
  result.set_condition(ToString(summary.condition));
  result.set_rotation_deg(summary.rotation_deg);
  result.set_trials(static_cast<int>(summary.trials));
  result.set_converged(static_cast<int>(summary.converged));
  result.set_convergence_rate(summary.convergence_rate);
  result.set_convergence_ci95_lo(summary.convergence_ci95.lo);
  result.set_convergence_ci95_hi(summary.convergence_ci95.hi);
  result.set_cost_mean_um(summary.cost_um.mean);
  result.set_cost_sd_um(summary.cost_um.sd);
  result.set_gaiting_steps_mean(summary.gaiting_steps_mean);
  return result;
}

}  // namespace

ExperimentSpec StudyFromProto(const v1::ExperimentRequest& request, ProblemBuilder& problems,
                              const ServerLimits& limits, std::vector<std::string>* warnings) {
  ExperimentSpec spec;
  for (const v1::StudyObject& object : request.objects()) {
    spec.objects.push_back(ObjectFromProto(object, problems, warnings));
  }
  spec.rotations_deg.assign(request.rotations_deg().begin(), request.rotations_deg().end());
  if (request.trials() != 0) spec.trials = request.trials();
  spec.seed = request.seed();
  if (!request.conditions().empty()) {
    spec.conditions.clear();
    for (const std::string& condition : request.conditions()) {
      spec.conditions.push_back(ParseCondition(condition));
    }
  }
  spec.max_expansions = ExpansionBudget(request, limits);
  if (request.shard_count() != 0 || request.shard_index() != 0) {  // 0/0: not sharded
    spec.shard = ParseShard(std::to_string(request.shard_index()) + "/" +
                            std::to_string(request.shard_count()));
  }
  ValidateExperimentSpec(spec);
  const std::uint64_t plans = spec.objects.size() * spec.rotations_deg.size() *
                              static_cast<std::uint64_t>(spec.trials) * spec.conditions.size();
  if (plans > limits.max_experiment_plans) {
    throw LimitError("the experiment has " + std::to_string(plans) +
                     " plans, more than the server's limit of " +
                     std::to_string(limits.max_experiment_plans));
  }
  return spec;
}

std::optional<std::deque<v1::ExperimentEvent>> RunStudy(const ExperimentSpec& spec, int threads,
                                                        const StopCondition& stop,
                                                        const ProgressFn& progress,
                                                        std::function<void(const TrialRecord&)> on_record) {
  ExperimentOptions options;
  options.on_record = std::move(on_record);
  options.threads = threads;
  options.stop = stop;
  options.progress = progress;
  const ExperimentRun run = RunExperiment(spec, options);
  if (!run.complete) return std::nullopt;
  const ExperimentReport report = MakeExperimentReport(spec, run);
  std::deque<v1::ExperimentEvent> events;
  for (const ConditionSummary& summary : report.summary.results) {
    *events.emplace_back().mutable_result() = ResultToProto(summary);
  }
  if (!report.shard) {
    for (const StudyFigure& figure : StudyMapFigures(run, spec)) {
      v1::StudyFigure* message = events.emplace_back().mutable_figure();
      message->set_object(figure.object);
      message->set_suffix(figure.suffix);
      message->set_png(FigurePng(figure.figure));
      message->set_svg(FigureSvg(figure.figure));
    }
  }
  events.emplace_back().set_report_json(ExperimentReportToJson(report).dump(2) + "\n");
  return events;
}

}  // namespace microdex::server
