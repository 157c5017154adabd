#include "planner/maps/map_rules.h"

#include <stdexcept>
#include <string>

#include "planner/maps/full_maps.h"

namespace microdex::internal {

ModelLoads LoadsOf(const GraspModel& model) {
  const double lc = model.sampled().contour().characteristic_length_um();
  const Vec3& ext = model.params().w_ext;
  const Vec3& sub = model.params().w_sub;
  return {.w_ext = {ext.x, ext.y, ext.z / lc}, .w_sub = {sub.x, sub.y, sub.z / lc}};
}

bool IEqualsM(const GraspModel& model) {
  const ModelLoads loads = LoadsOf(model);
  return loads.w_sub == Vec3{} || loads.w_ext + loads.w_sub == Vec3{};
}

void CheckMaxK(int max_k) {
  if (max_k < 1 || max_k > kMaxFullK) {
    throw std::invalid_argument("max_k must be in 1.." + std::to_string(kMaxFullK) + ", got " +
                                std::to_string(max_k));
  }
}

}  // namespace microdex::internal
