#include "tests/integration/soak_oracle.h"

#include <memory>

#include "planner/contact/grasp_model.h"
#include "planner/experiment/experiment_report.h"
#include "planner/experiment/run_experiment.h"
#include "planner/geometry/sampling.h"
#include "planner/io/builtin_objects.h"
#include "planner/maps/lazy_maps.h"
#include "planner/search/hand_model.h"
#include "planner/search/start_spec.h"
#include "proto/convert.h"

namespace microdex::soak {
namespace {

SoakProblem Solve(std::string name, v1::ObjectRef object, const ObjectShape& shape,
                  ModelParams params, double rotate_deg, const std::string& start) {
  SoakProblem problem{std::move(name), std::move(object), std::move(params), {}, {}, {}};
  problem.request.rotate_deg = rotate_deg;
  problem.request.start = ParseStartSpec(start);
  // The server bounds every plan's search memory by this default too.
  problem.request.max_search_bytes = kDefaultMaxSearchBytes;
  auto sampled = std::make_shared<const SampledContour>(Contour::Make(shape), problem.params);
  auto model = std::make_shared<const GraspModel>(sampled, problem.params);
  if (ComputeFullMaps(*model, kMaxFullK, 1, StopCondition(), {}, problem.maps) != MapStatus::kComplete) {
    throw std::runtime_error("the offline maps of " + problem.name + " did not complete");
  }
  const HandModel hand(problem.params.hand, problem.params.fingers, sampled->contour(),
                       problem.params.radius_um, problem.params.object_position_um);
  problem.plan = Comparable(PlanRotation(LazyMaps(model), hand, problem.request));
  return problem;
}

SoakProblem Builtin(const std::string& name, double step_um, double rotate_deg, const std::string& start) {
  v1::ObjectRef object;
  object.set_builtin(name);
  ModelParams params = BuiltinScenarioParams(name);
  params.step_um = step_um;
  return Solve(name + " step " + std::to_string(step_um) + " " + start, object, BuiltinObject(name),
               params, rotate_deg, start);
}

}  // namespace

std::vector<SoakProblem> MakeSoakProblems() {
  std::vector<SoakProblem> problems;
  problems.push_back(Builtin("polygon", 4, 90, "best"));
  problems.push_back(Builtin("polygon", 5, 45, "random:3"));
  problems.push_back(Builtin("arbitrary", 6, 60, "best"));
  const ObjectShape kite{"kite", ContourKind::kPolygon, {{0, 0}, {50, -10}, {70, 30}, {10, 40}}};
  v1::ObjectRef inline_kite;
  *inline_kite.mutable_shape() = ShapeToProto(kite);
  ModelParams params;
  params.step_um = 3;
  problems.push_back(Solve("inline kite step 3", inline_kite, kite, params, 30, "random:11"));
  return problems;
}

SoakStudy MakeSoakStudy() {
  SoakStudy study;
  ModelParams params = BuiltinScenarioParams("polygon");
  params.step_um = 5;
  study.spec.objects.push_back({"builtin:polygon", BuiltinObject("polygon"), params});
  study.spec.rotations_deg = {45};
  study.spec.trials = 2;
  study.spec.conditions = {Condition::kSticky};
  ValidateExperimentSpec(study.spec);
  const ExperimentRun run = RunExperiment(study.spec, ExperimentOptions{});
  study.report = WithoutTiming(ExperimentReportToJson(MakeExperimentReport(study.spec, run)));
  return study;
}

v1::Plan Comparable(const Plan& plan) {
  v1::Plan message = PlanToProto(plan);
  message.clear_seconds();
  return message;
}

nlohmann::json WithoutTiming(nlohmann::json report) {
  report.erase("timing");
  return report;
}

}  // namespace microdex::soak
