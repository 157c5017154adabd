#include "planner/search/plan_builder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "planner/search/contact_drift.h"
#include "planner/search/gaiting_path.h"

namespace microdex {
namespace {

double StepCost(StepAction action, int finger, const GraphState& before, const ModelParams& p,
                double d_um) {
  switch (action) {
    case StepAction::kStart:
      return 0;
    case StepAction::kRoll:
      return d_um;
    case StepAction::kAdd:
      return finger == before.last_removed ? p.cost_readd_um : p.cost_add_um;
    case StepAction::kRemove:
      return p.cost_remove_um;
  }
  return 0;
}

}  // namespace

void FillPlanFromPath(const SearchResult& path, const GraspModel& model, const HandModel& hand,
                      const RotationGrid& grid, double gaiting_clearance_um,
                      GaitingCache& gaiting_cache, Plan& plan) {
  const SampledContour& sampled = model.sampled();
  const ModelParams& params = model.params();
  const int fingers = hand.fingers();
  const double d = sampled.step_um();
  const StepCounts& counts = path.counts;
  plan.roll_steps = counts.roll;
  plan.add_steps = counts.add;
  plan.readd_steps = counts.readd;
  plan.remove_steps = counts.remove;
  plan.gaiting_steps = counts.gaiting();
  plan.cost_um = d * counts.roll + params.cost_add_um * counts.add +
                 params.cost_readd_um * counts.readd + params.cost_remove_um * counts.remove;
  plan.min_margin = std::numeric_limits<double>::infinity();
  plan.max_contact_drift_um = 0;
  plan.steps.clear();

  const ContourCurvature curvature(sampled, params.corner_deg);
  std::array<double, kMaxPlanFingers> drift{};
  const GraphState* before = nullptr;
  for (const GraphStep& step : path.steps) {
    const GraphState& s = step.state;
    const double theta = s.t * grid.dtheta_rad;
    PlanStep out;
    out.action = step.action;
    out.finger = step.finger;
    out.rotation_index = s.t;
    out.rotation_deg = theta * 180.0 / std::numbers::pi;
    out.cost_um = before == nullptr ? 0 : StepCost(step.action, step.finger, *before, params, d);
    std::vector<int> set;
    std::vector<Vec2> others;
    for (int f = 0; f < fingers; ++f) {
      if (s.sample[f] < 0) {
        out.fingers_object_um.push_back(std::nullopt);
        out.fingers_world_um.push_back(std::nullopt);
        continue;
      }
      const Sample& sample = sampled.sample(s.sample[f]);
      out.contacts.push_back({f, s.sample[f], sample.s_um});
      out.fingers_object_um.push_back(sample.centre_um);
      out.fingers_world_um.push_back(hand.ToWorld(sample.centre_um, theta));
      set.push_back(s.sample[f]);
      if (f != step.finger) others.push_back(sample.centre_um);
    }
    plan.min_margin = std::min(plan.min_margin, model.Margin(set));

    if (step.action == StepAction::kAdd || step.action == StepAction::kRemove) {
      const bool add = step.action == StepAction::kAdd;
      const int contact = add ? s.sample[step.finger] : before->sample[step.finger];
      const GaitingEnd at_contact{true, contact}, home{false, 0};
      const auto gaiting =
          PlanGaitingPath(sampled, hand, step.finger, theta, add ? home : at_contact,
                          add ? at_contact : home, others, gaiting_clearance_um, gaiting_cache);
      if (gaiting) out.path_world_um = *gaiting;
      drift[step.finger] = 0;
    } else if (step.action == StepAction::kRoll) {
      // docs/model.md section 6: the contact truly advances dtheta / (kappa + 1/r), the
      // model d; one roll step toward higher t moves contacts to lower abscissa.
      const int dir = s.t - before->t;
      for (int f = 0; f < fingers; ++f) {
        if (before->sample[f] < 0) continue;
        const double advance = curvature.RollAdvanceUm(before->sample[f], s.sample[f]);
        drift[f] += dir * (d - advance);
        plan.max_contact_drift_um = std::max(plan.max_contact_drift_um, std::abs(drift[f]));
      }
    }
    plan.steps.push_back(std::move(out));
    before = &step.state;
  }
  if (plan.steps.empty()) plan.min_margin = 0;
}

}  // namespace microdex
