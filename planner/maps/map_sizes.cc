#include "planner/maps/map_sizes.h"

#include "planner/maps/combinatorics.h"
#include "planner/maps/map_rules.h"

namespace microdex {

MapSizes CountSizes(const FullMaps& maps) {
  MapSizes sizes;
  for (int k = 1; k <= maps.max_k; ++k) {
    sizes.M[k] = maps.M[k].Count();
    sizes.D[k] = maps.D[k].Count();
    sizes.I[k] = maps.i_equals_m ? sizes.M[k] : maps.I[k].Count();
  }
  return sizes;
}

std::uint64_t FullMapsBytes(const GraspModel& model, int max_k) {
  internal::CheckMaxK(max_k);
  const bool i_equals_m = internal::IEqualsM(model);
  std::uint64_t bits = 0;
  for (int k = 1; k <= max_k; ++k) {
    const std::uint64_t sets = Binomial(model.samples(), k);
    // One word of rounding per vector, as BitVector stores them.
    const auto stored = [](std::uint64_t n) { return (n + 63) / 64 * 64; };
    bits += stored(sets) + (k >= 2 ? stored(k * sets) : 0) + (i_equals_m ? 0 : stored(sets));
  }
  return bits / 8;
}

}  // namespace microdex
