#include "planner/search/planner.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "planner/search/gaiting_path.h"
#include "planner/search/gaiting_reach.h"
#include "planner/search/graph_search.h"
#include "planner/search/initial_grasp.h"
#include "planner/search/plan_builder.h"

namespace microdex {
namespace {

constexpr int kMaxCachedRotations = 1 << 20;

// Whether finger f's point at sample j (object frame; one point per sample) lies in
// its travel region at rotation index t; the same arithmetic as HandModel::Reaches,
// with the rotations of the grid's indices computed once (when there are not too many).
class RegionTest {
 public:
  using Rotations = std::shared_ptr<const std::vector<Vec2>>;  // (cos, sin) per t - t_min

  static Rotations RotationsOf(const RotationGrid& grid) {
    auto rotations = std::make_shared<std::vector<Vec2>>();
    if (static_cast<long long>(grid.t_max) - grid.t_min < kMaxCachedRotations) {
      for (int t = grid.t_min; t <= grid.t_max; ++t) {
        const double theta = t * grid.dtheta_rad;
        rotations->push_back({std::cos(theta), std::sin(theta)});
      }
    }
    return rotations;
  }

  RegionTest(std::vector<Vec2> points_um, const HandModel& hand, const RotationGrid& grid,
             Rotations rotations)
      : points_um_(std::move(points_um)),
        hand_(hand),
        grid_(grid),
        rotations_(std::move(rotations)) {}

  bool operator()(int finger, int sample, int t) const {
    const Vec2 c = points_um_[sample];
    if (rotations_->empty()) return hand_.Reaches(finger, c, t * grid_.dtheta_rad);
    const Vec2 cs = (*rotations_)[t - grid_.t_min];
    const Vec2 world{cs.x * c.x - cs.y * c.y, cs.y * c.x + cs.x * c.y};
    return hand_.ReachesWorld(finger, world + hand_.object_position_um());
  }

 private:
  std::vector<Vec2> points_um_;
  const HandModel& hand_;
  RotationGrid grid_;
  Rotations rotations_;
};

// The travel-region tests of `hand` (none for the default hand) and, when the request
// checks them, the gaiting paths (docs/model.md section 7).
SearchHooks HooksFor(const SampledContour& sampled, const HandModel& hand, const RotationGrid& grid,
                     const PlanRequest& request, GaitingCache& gaiting_cache) {
  SearchHooks hooks;
  if (!hand.unlimited()) {
    std::vector<Vec2> centres, detach_points;
    for (const Sample& s : sampled.samples()) {
      centres.push_back(s.centre_um);
      detach_points.push_back(s.centre_um + 2 * sampled.radius_um() * s.normal);
    }
    const RegionTest::Rotations rotations = RegionTest::RotationsOf(grid);
    hooks.reaches = RegionTest(std::move(centres), hand, grid, rotations);
    if (request.check_gaiting) {
      hooks.detach_reaches = RegionTest(std::move(detach_points), hand, grid, rotations);
    }
  }
  if (!request.check_gaiting) return hooks;
  const double clearance_um = request.gaiting_clearance_um;
  if (!hand.unlimited()) {
    auto reach = std::make_shared<GaitingReach>(sampled, hand, grid.dtheta_rad, grid.t_min,
                                                grid.t_max, clearance_um, gaiting_cache);
    hooks.may_gait = [reach](int finger, int sample, int t) {
      return reach->MayGait(finger, sample, t);
    };
  }
  hooks.gaiting = [&sampled, &hand, grid, clearance_um, &gaiting_cache](
                      int finger, const GraphState& from, const GraphState& to) {
    const bool add = to.sample[finger] >= 0;
    const GraphState& engaged = add ? from : to;
    std::vector<Vec2> others;
    for (int f = 0; f < hand.fingers(); ++f) {
      if (engaged.sample[f] >= 0) others.push_back(sampled.sample(engaged.sample[f]).centre_um);
    }
    const GaitingEnd contact{true, add ? to.sample[finger] : from.sample[finger]};
    const GaitingEnd home{false, 0};
    return PlanGaitingPath(sampled, hand, finger, to.t * grid.dtheta_rad, add ? home : contact,
                           add ? contact : home, others, clearance_um, gaiting_cache)
        .has_value();
  };
  return hooks;
}

}  // namespace

Plan PlanRotation(const LazyMaps& maps, const HandModel& hand, const PlanRequest& request,
                  const StopCondition& stop) {
  return internal::PlanRotationWith(&SearchManipulationGraph, maps, hand, request, stop);
}

Plan internal::PlanRotationWith(GraphSearchFn search, const LazyMaps& maps, const HandModel& hand,
                                const PlanRequest& request, const StopCondition& stop) {
  const auto started = std::chrono::steady_clock::now();
  const GraspModel& model = maps.model();
  const SampledContour& sampled = model.sampled();
  const int fingers = model.params().fingers;
  if (hand.fingers() != fingers) {
    throw std::invalid_argument("the hand has " + std::to_string(hand.fingers()) +
                                " fingers but the model has " + std::to_string(fingers));
  }
  if (!(request.gaiting_clearance_um >= 0) || !std::isfinite(request.gaiting_clearance_um)) {
    throw std::invalid_argument(fmt::format("gaiting_clearance_um must be non-negative, got {:g}",
                                            request.gaiting_clearance_um));
  }
  const RotationGrid grid =
      MakeRotationGrid(sampled.step_um(), sampled.radius_um(), request.rotate_deg);
  Plan plan;
  plan.goal_index = grid.goal_index;
  plan.rotation_step_deg = grid.dtheta_rad * 180.0 / std::numbers::pi;
  plan.rotation_deg_requested = request.rotate_deg;
  plan.rotation_deg_reached = grid.goal_index * plan.rotation_step_deg;
  plan.samples = sampled.size();
  plan.step_um = sampled.step_um();
  const auto finish = [&] {
    plan.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return plan;
  };

  SearchProblem problem;
  problem.grid = grid;
  problem.fingers = fingers;
  problem.max_expansions = request.max_expansions;
  problem.max_bytes = request.max_search_bytes;
  problem.canonical = hand.unlimited();
  switch (request.start.mode) {
    case StartMode::kExplicit: {
      StartCheck check = CheckExplicitStart(maps, hand, request.start.contacts);
      if (!check.reason.empty()) {
        plan.status = PlanStatus::kInvalidStart;
        plan.reason = std::move(check.reason);
        return finish();
      }
      problem.starts.push_back(check.state);
      break;
    }
    case StartMode::kRandom: {
      const std::optional<GraphState> start = DrawRandomStart(maps, hand, request.start.seed);
      if (!start) {
        plan.status = PlanStatus::kNoPath;
        plan.reason = "no admissible two-finger initial grasp exists";
        return finish();
      }
      problem.starts.push_back(*start);
      break;
    }
    case StartMode::kBest:
      break;
  }
  GaitingCache gaiting_cache;  // shared by the search's checks and the plan's paths
  problem.hooks = HooksFor(sampled, hand, grid, request, gaiting_cache);
  const SearchResult result = search(maps, problem, stop);
  plan.status = result.status;
  plan.stop_reason = result.stop_reason;
  plan.expansions = result.expansions;
  plan.search_peak_bytes = result.peak_bytes;
  if (result.status == PlanStatus::kFound) {
    FillPlanFromPath(result, model, hand, grid, request.gaiting_clearance_um, gaiting_cache, plan);
  }
  return finish();
}

}  // namespace microdex
