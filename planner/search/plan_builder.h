#pragma once

#include "planner/contact/grasp_model.h"
#include "planner/search/gaiting_path.h"
#include "planner/search/graph_search.h"
#include "planner/search/hand_model.h"
#include "planner/search/plan.h"

namespace microdex {

/// Writes the steps and totals of a found path into `plan` (docs/model.md section 8,
/// docs/formats.md plan JSON): per step the engaged contacts, finger centres in the
/// object and world frames (the object frame rotated CCW by t dtheta, then placed by
/// the hand), the gaiting path of adds and removes (docs/model.md section 7; empty when none
/// exists) and the step cost; the totals, the smallest grasp margin along the plan and
/// the largest contact drift (each contact's accumulated difference between its true
/// rolling advance and d, over its stay on the object). The gaiting paths reuse
/// `gaiting_cache`.
void FillPlanFromPath(const SearchResult& path, const GraspModel& model, const HandModel& hand,
                      const RotationGrid& grid, double gaiting_clearance_um,
                      GaitingCache& gaiting_cache, Plan& plan);

}  // namespace microdex
