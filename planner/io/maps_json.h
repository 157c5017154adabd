#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planner/maps/d3_share.h"
#include "planner/maps/map_sizes.h"
#include "planner/contact/params.h"

namespace microdex {

/// The statistics of one computation of the full maps.
struct MapsStats {
  MapSizes sizes;
  double seconds = 0;
  D3Share slice_share;  ///< D_3 among M_2 for the slice's removed sample
  D3Share total_share;  ///< D_3 among M_2 over every removed sample
};

/// What `microdex maps` reports (docs/formats.md, Maps JSON).
struct MapsReport {
  std::string object;  ///< the object spec as given ("builtin:arbitrary" or a path)
  std::string object_name;
  ModelParams params;
  int samples = 0;
  double step_um = 0;  ///< the actual step d = L / S
  int admissible_samples = 0;
  int vertex_samples = 0;
  int max_k = 0;               ///< maps hold k = 1 .. max_k
  int d3_removed_sample = -1;  ///< the D_3 slice's removed sample, -1 for none
  double d3_removed_s_um = 0;
  MapsStats maps;                       ///< under `params`
  std::optional<MapsStats> non_sticky;  ///< the same with pull_off_uN = 0, when params are sticky
  std::vector<std::pair<std::string, std::string>> images;  ///< (kind, path) of written images
};

/// The Maps JSON of `report`: object, object_name, params (ParamsToJson), samples,
/// step_um, admissible_samples, vertex_samples, M, D, I ({"k": count}), fractions
/// ({"M": {"k": count / C(S, k)}, "D": ..., "I": ...}, docs/model.md section 5), seconds,
/// d3_share ({removed_sample, removed_s_um, slice, all}, each share as {compatible,
/// removable, fraction}), non_sticky (the same counts, fractions, seconds and shares)
/// when present, and images ({kind: path}) when any were written.
nlohmann::json MapsToJson(const MapsReport& report);

}  // namespace microdex
