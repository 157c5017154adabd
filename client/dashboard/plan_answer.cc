#include "client/dashboard/plan_answer.h"

#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "client/cli_options.h"
#include "client/commands.h"
#include "planner/figures/animation_html.h"
#include "planner/figures/plan_comparison.h"
#include "planner/figures/storyboard.h"
#include "planner/io/plan_json.h"
#include "planner/trajectory/finger_trajectory.h"
#include "planner/trajectory/plan_geometry.h"
#include "proto/convert.h"

namespace microdex::dashboard {
namespace {

using nlohmann::json;

// One plan of `call` under `params`, planned by the server, with the geometry its
// figures need.
ComparedPlan PlanSide(const client::RemoteClient& server, const PlanCall& call,
                      const std::string& label, const ModelParams& params,
                      std::chrono::milliseconds timeout, std::string& cache_tier) {
  grpc::ClientContext context;
  server.Prepare(context, timeout);
  v1::PlanReply reply;
  client::ThrowIfFailed(server.stub().Plan(
      &context, client::PlanRequestMessage(call.object, params, call.request), &reply));
  cache_tier = reply.cache_tier();
  SampledContour sampled(Contour::Make(call.setup.shape), params);
  HandModel hand(params.hand, params.fingers, sampled.contour(), params.radius_um,
                 params.object_position_um);
  Plan plan = PlanFromProto(reply.plan());
  if (plan.status == PlanStatus::kFound) FillPlanGeometry(plan, sampled, hand);
  return {label, std::move(plan), params, std::move(sampled), std::move(hand)};
}

// The page's fields of one side: its plan JSON, where its maps came from and, for a
// found plan, the storyboard, the animation and the trajectory, as `microdex plan` writes them.
json SideJson(const std::string& object_name, const ComparedPlan& side,
              const std::string& cache_tier) {
  json out;
  out["plan"] = PlanToJson(side.plan);
  out["cache_tier"] = cache_tier;
  if (side.plan.status != PlanStatus::kFound) return out;
  StoryboardOptions board;
  board.mu = side.params.mu;
  out["storyboard_svg"] = FigureSvg(StoryboardFigure(side.plan, side.sampled, side.hand, board));
  AnimationOptions animation;
  animation.title = object_name + (side.label.empty() ? "" : " (" + side.label + ")") + ": " +
                    fmt::format("{:.1f}", side.plan.rotation_deg_reached) + " deg";
  out["animation_html"] = AnimationHtml(side.plan, side.sampled, side.hand, animation);
  std::ostringstream csv;
  WriteTrajectoryCsv(BuildTrajectory(side.plan, side.sampled, side.hand, animation.trajectory), csv);
  out["trajectory_csv"] = csv.str();
  return out;
}

}  // namespace

json PlanAnswer(const client::RemoteClient& server, const PlanCall& call,
                std::chrono::milliseconds timeout) {
  json out;
  out["object"] = call.setup.name;
  out["spec"] = call.setup.spec;
  std::string cache_tier;
  if (!call.compare) {
    out.update(SideJson(call.setup.name,
                        PlanSide(server, call, "", call.setup.params, timeout, cache_tier),
                        cache_tier));
    return out;
  }
  std::vector<ComparedPlan> sides;
  for (const cli::CompareSide& side : *call.compare) {
    sides.push_back(PlanSide(server, call, side.label, side.params, timeout, cache_tier));
    json side_json = SideJson(call.setup.name, sides.back(), cache_tier);
    side_json["label"] = side.label;
    out["sides"].push_back(std::move(side_json));
  }
  out["comparison_svg"] = FigureSvg(ComparisonFigure(call.setup.name, sides[0], sides[1]));
  out["comparison_rows"] = ComparisonRows(sides[0], sides[1]);
  return out;
}

}  // namespace microdex::dashboard
