#pragma once

#include "planner/contact/grasp_model.h"
#include "planner/geometry/vec.h"

namespace microdex::internal {

/// w_ext and w_sub in the wrench units of GraspModel (torque divided by L_c).
struct ModelLoads {
  Vec3 w_ext;
  Vec3 w_sub;
};

/// The loads of `model`'s parameters, formed exactly as GraspModel forms them, so that
/// tests built from them decide the same way as its predicates.
ModelLoads LoadsOf(const GraspModel& model);

/// True when I_k = M_k for every k: -w_ext - w_sub is -w_ext, which M_k already
/// holds, or zero (docs/model.md section 5, I_k).
bool IEqualsM(const GraspModel& model);

/// @throws std::invalid_argument unless 1 <= max_k <= kMaxFullK.
void CheckMaxK(int max_k);

}  // namespace microdex::internal
