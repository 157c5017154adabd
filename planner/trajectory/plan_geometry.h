#pragma once

#include <cstddef>
#include <string>

#include "planner/geometry/sampling.h"
#include "planner/search/hand_model.h"
#include "planner/search/plan.h"

namespace microdex {

/// The object rotation of rotation index `t`: t * dtheta with dtheta = d / r
/// (docs/model.md section 6).
double RotationRad(const SampledContour& sampled, int rotation_index);

/// Fills what the search left empty in `plan` (docs/model.md section 8): per step, the
/// rotation in degrees (always, from the rotation index), the finger centres in the object and
/// world frames (one entry per finger of `hand`, none for a free finger) and, for add and remove
/// steps, the gaiting waypoints (world frame): a removed finger goes from its contact to its home,
/// an added one from its home to its contact, avoiding the fingers engaged after the step with
/// `clearance_um` (docs/model.md section 7). A gaiting path that does not exist is left
/// empty. Fields already filled (centres: one entry per finger) are kept.
/// @throws std::invalid_argument naming the step when a contact's finger or sample
/// is out of range, or an add/remove step names no valid finger.
void FillPlanGeometry(Plan& plan, const SampledContour& sampled, const HandModel& hand,
                      double clearance_um = 0.0);

/// The sample that finger `finger` touches after `step`, or -1 when it is free.
int ContactSample(const PlanStep& step, int finger);

namespace internal {

/// Throws std::invalid_argument("plan step <step>: <what>").
[[noreturn]] void ThrowForStep(std::size_t step, const std::string& what);

}  // namespace internal

}  // namespace microdex
