#pragma once

#include <array>
#include <cstdint>

#include "planner/contact/grasp_model.h"
#include "planner/maps/full_maps.h"

namespace microdex {

/// The reported sizes of the maps (docs/model.md section 5): M[k] and I[k] count sets,
/// D[k] counts (set, removable member) pairs; zero beyond the computed k.
struct MapSizes {
  std::array<std::uint64_t, 6> M{}, D{}, I{};
};

/// The sizes of the maps that `maps` holds.
MapSizes CountSizes(const FullMaps& maps);

/// The bytes of bit storage that `ComputeFullMaps(model, max_k, ...)` allocates, so
/// that a caller can choose between full and lazy maps before computing.
/// @throws std::invalid_argument for max_k outside 1 .. kMaxFullK.
std::uint64_t FullMapsBytes(const GraspModel& model, int max_k);

}  // namespace microdex
