#pragma once

#include <nlohmann/json.hpp>
#include <string_view>

#include "planner/search/plan.h"

namespace microdex {

/// The plan JSON of docs/formats.md: status, cost_um, goal_index, rotation_step_deg,
/// rotation_deg_requested, rotation_deg_reached, samples, step_um, roll_steps,
/// add_steps, readd_steps, remove_steps, gaiting_steps, min_margin,
/// max_contact_drift_um, expansions, seconds, stop_reason and reason (only when set),
/// and steps: {action, finger (null for start and roll), rotation_index, rotation_deg,
/// contacts [{finger, sample, s_um}], fingers_object_um and fingers_world_um ([x, y] or
/// null per finger), path_world_um, cost_um}.
nlohmann::json PlanToJson(const Plan& plan);

/// The plan that `PlanToJson` wrote (numbers round-trip exactly).
/// @throws std::invalid_argument naming the key of a missing or mistyped value, or an
/// unknown status or action.
Plan PlanFromJson(const nlohmann::json& json);

/// `PlanFromJson` of the JSON text `text`.
/// @throws std::invalid_argument for text that is not JSON, or as `PlanFromJson`.
Plan ParsePlanJson(std::string_view text);

}  // namespace microdex
