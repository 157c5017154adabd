#pragma once

// The paper's two scenarios planned in-process, for the device tests.

#include <memory>
#include <string>

#include "planner/contact/grasp_model.h"
#include "planner/io/builtin_objects.h"
#include "planner/maps/lazy_maps.h"
#include "planner/search/planner.h"
#include "planner/trajectory/plan_geometry.h"

namespace microdex::device::testing {

/// A built-in object's scenario (MODEL.md section 9) and its optimal plan.
struct Scenario {
  std::shared_ptr<const SampledContour> sampled;
  ModelParams params;
  HandModel hand;
  Plan plan;
};

/// Plans built-in `name` with its scenario parameters and default rotation.
inline Scenario PlanScenario(const std::string& name) {
  const ModelParams params = BuiltinScenarioParams(name);
  auto sampled = std::make_shared<const SampledContour>(Contour::Make(BuiltinObject(name)), params);
  HandModel hand(params.hand, params.fingers, sampled->contour(), params.radius_um,
                 params.object_position_um);
  PlanRequest request;
  request.rotate_deg = BuiltinDefaultRotationDeg(name);
  const LazyMaps maps(std::make_shared<const GraspModel>(sampled, params));
  Plan plan = PlanRotation(maps, hand, request, StopCondition());
  FillPlanGeometry(plan, *sampled, hand);
  return {sampled, params, std::move(hand), std::move(plan)};
}

}  // namespace microdex::device::testing
